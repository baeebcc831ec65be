#include "tiling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

#include "drape/tunables.h"

namespace drape {
namespace {

double component(Vec3 p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

// A typical distance between neighbouring particles: the median rest length of the stretch
// constraints (all constraints where there are none). A grid's spacing exactly.
double spacing(const ClothModel& m) {
    std::vector<float> len;
    for (const DistanceConstraint& c : m.constraints)
        if (c.type == ConstraintType::Stretch) len.push_back(c.rest);
    if (len.empty())
        for (const DistanceConstraint& c : m.constraints) len.push_back(c.rest);
    if (len.empty()) return 1.0;
    std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
    const double h = len[len.size() / 2];
    return h > 0.0 ? h : 1.0;
}

// Where the cells lie: the two widest axes of the rest shape, the corner of cell (0, 0) and
// the cell's side. The corner sits half a spacing below the lowest particle, so a grid's
// particles lie in the middle of their cells' rows and columns, never on a border.
struct CellFrame {
    int u = 0, v = 2;
    double u0 = 0.0, v0 = 0.0;
    double width = 1.0;
};

CellFrame make_frame(const ClothModel& m, int tile_size, double shift_spacings) {
    std::array<double, 3> lo{0.0, 0.0, 0.0}, hi{0.0, 0.0, 0.0};
    for (int axis = 0; axis < 3; ++axis) {
        lo[axis] = hi[axis] = m.positions.empty() ? 0.0 : component(m.positions[0], axis);
        for (const Vec3& p : m.positions) {
            lo[axis] = std::min(lo[axis], component(p, axis));
            hi[axis] = std::max(hi[axis], component(p, axis));
        }
    }
    std::array<int, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
    CellFrame f;
    f.u = std::min(axes[0], axes[1]);
    f.v = std::max(axes[0], axes[1]);
    const double h = spacing(m);
    f.width = tile_size * h;
    f.u0 = lo[f.u] - (0.5 + shift_spacings) * h;
    f.v0 = lo[f.v] - (0.5 + shift_spacings) * h;
    return f;
}

// The particles of one cell, ascending, into tiles of at most `cap`: a fuller cell is split
// into its four quarters (in the order (0,0), (1,0), (0,1), (1,1)), and again; particles
// that still do not fit after `depth` halvings (coincident points) are cut into runs.
void add_cell(const ClothModel& m, const CellFrame& f, std::vector<int>& parts, double cu, double cv, double w,
              int depth, size_t cap, std::vector<std::vector<int>>* tiles) {
    if (parts.size() <= cap) {
        tiles->push_back(parts);
        return;
    }
    if (depth == 0) {
        for (size_t k = 0; k < parts.size(); k += cap)
            tiles->emplace_back(parts.begin() + k, parts.begin() + std::min(parts.size(), k + cap));
        return;
    }
    const double half = 0.5 * w;
    std::vector<int> quarter[4];
    for (int p : parts) {
        const int qu = component(m.positions[p], f.u) >= cu + half ? 1 : 0;
        const int qv = component(m.positions[p], f.v) >= cv + half ? 1 : 0;
        quarter[qu + 2 * qv].push_back(p);
    }
    for (int q = 0; q < 4; ++q)
        if (!quarter[q].empty())
            add_cell(m, f, quarter[q], cu + (q & 1) * half, cv + (q >> 1) * half, half, depth - 1, cap, tiles);
}

// The particles by cell, rows of cells along v, cells along u, ascending within a cell
// (`cell`: each particle's (cv, cu)); counted into place where the cells' box is not much
// larger than the cloth (a tear's replan runs this twice), sorted where it is sparse.
std::vector<int> by_cell(const std::vector<std::array<int64_t, 2>>& cell) {
    const size_t n = cell.size();
    std::vector<int> out(n);
    std::array<int64_t, 2> lo{INT64_MAX, INT64_MAX}, hi{INT64_MIN, INT64_MIN};
    for (const std::array<int64_t, 2>& c : cell)
        for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    const uint64_t bound = 4 * static_cast<uint64_t>(n) + 64;
    const uint64_t wv = n ? static_cast<uint64_t>(hi[0] - lo[0]) + 1 : 0;
    const uint64_t wu = n ? static_cast<uint64_t>(hi[1] - lo[1]) + 1 : 0;
    if (n == 0 || wv > bound || wu > bound || wv * wu > bound) {
        std::iota(out.begin(), out.end(), 0);
        std::sort(out.begin(), out.end(), [&](int a, int b) { return cell[a] != cell[b] ? cell[a] < cell[b] : a < b; });
        return out;
    }
    auto key = [&](size_t i) {
        return static_cast<size_t>(cell[i][0] - lo[0]) * wu + static_cast<size_t>(cell[i][1] - lo[1]);
    };
    std::vector<int> start(wv * wu + 1, 0);
    for (size_t i = 0; i < n; ++i) ++start[key(i) + 1];
    for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    for (size_t i = 0; i < n; ++i) out[start[key(i)]++] = static_cast<int>(i);
    return out;
}

// Tiles of the cells of `f`: particle lists ascending, in cell order (rows of cells along v,
// cells along u), every particle in exactly one.
std::vector<std::vector<int>> cell_tiles(const ClothModel& m, const CellFrame& f, size_t cap) {
    std::vector<std::array<int64_t, 2>> cell(m.positions.size());
    for (size_t i = 0; i < cell.size(); ++i) {
        const Vec3 x = m.positions[i];
        cell[i] = {static_cast<int64_t>(std::floor((component(x, f.v) - f.v0) / f.width)),
                   static_cast<int64_t>(std::floor((component(x, f.u) - f.u0) / f.width))};
    }
    const std::vector<int> order = by_cell(cell);
    std::vector<std::vector<int>> tiles;
    std::vector<int> parts;
    for (size_t i = 0; i < order.size();) {
        const std::array<int64_t, 2> c = cell[order[i]];
        parts.clear();
        for (; i < order.size() && cell[order[i]] == c; ++i) parts.push_back(order[i]);
        add_cell(m, f, parts, f.u0 + static_cast<double>(c[1]) * f.width, f.v0 + static_cast<double>(c[0]) * f.width,
                 f.width, 12, cap, &tiles);
    }
    return tiles;
}

// `ids` (ascending) by the rank of their class, ascending within one: counted into place, so
// that each tile's constraints come out in solve order as they are handed out.
std::vector<int> by_rank(const std::vector<int>& ids, const std::vector<int>& rank) {
    int classes = 0;
    for (int id : ids) classes = std::max(classes, rank[id] + 1);
    std::vector<int> start(static_cast<size_t>(classes) + 1, 0), out(ids.size());
    for (int id : ids) ++start[rank[id] + 1];
    for (size_t r = 1; r < start.size(); ++r) start[r] += start[r - 1];
    for (int id : ids) out[start[rank[id]]++] = id;
    return out;
}

// Appends one tile: its particles, then its constraints (model indices) in segments, run one
// after another, the constraints of a segment at once. The order to reproduce is the colored
// mode's: by the solve rank of the class, then by index. Each constraint goes to the first
// segment after those of the constraints before it in that order that share a particle with
// it, so every particle sees the same updates in the same order as class by class would give
// (the same bits), in as few segments as that order allows: never more than the classes, and
// one where no two constraints meet (the clusters). `last`: per model particle, 0 (left so).
void append_tile(const ClothModel& m, const std::vector<int>& parts, std::vector<int> cons,
                 const std::vector<int>& rank, std::vector<int>& last, Tiling* t, std::vector<int>* order) {
    t->particles.entries.insert(t->particles.entries.end(), parts.begin(), parts.end());
    t->particles.offsets.push_back(static_cast<int32_t>(t->particles.entries.size()));
    auto solve_order = [&](int x, int y) { return rank[x] != rank[y] ? rank[x] < rank[y] : x < y; };
    if (!std::is_sorted(cons.begin(), cons.end(), solve_order)) std::sort(cons.begin(), cons.end(), solve_order);
    last.resize(m.positions.size(), 0);
    std::vector<int> level(cons.size());
    int levels = 0;
    for (size_t k = 0; k < cons.size(); ++k) {
        const DistanceConstraint& c = m.constraints[cons[k]];
        level[k] = std::max(last[c.a], last[c.b]);
        last[c.a] = last[c.b] = level[k] + 1;
        levels = std::max(levels, level[k] + 1);
    }
    std::vector<int> start(static_cast<size_t>(levels) + 1, 0);
    for (size_t k = 0; k < cons.size(); ++k) {
        ++start[level[k] + 1];
        last[m.constraints[cons[k]].a] = last[m.constraints[cons[k]].b] = 0;
    }
    for (int l = 0; l < levels; ++l) start[l + 1] += start[l];
    const size_t base = order->size();
    order->resize(base + cons.size());
    for (size_t k = 0; k < cons.size(); ++k) (*order)[base + start[level[k]]++] = cons[k];
    for (int l = 0; l < levels; ++l) t->segment_begin.push_back(static_cast<int32_t>(base + start[l]));
    t->tile_segments.push_back(static_cast<int32_t>(t->segment_begin.size()) - 1);
}

// Which tiling a constraint goes to when it is inside a tile of both. Stretch prefers the
// shifted one, whose pass runs last: then every bending and shear constraint near a stretch
// constraint is solved before it, as in the colored modes (Gauss-Seidel satisfies best what
// it solves last). The bending and shear constraints the shifted pass takes are those
// crossing the first tiling's borders, half a tile from the stretch it leaves to the first.
int preferred_tiling(ConstraintType type) { return type == ConstraintType::Stretch ? 1 : 0; }

// The particles `cons` touch, ascending.
std::vector<int> touched_by(const ClothModel& m, const std::vector<int>& cons) {
    std::vector<int> out;
    for (int id : cons) {
        out.push_back(m.constraints[id].a);
        out.push_back(m.constraints[id].b);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

// The same where all of them lie in `tile` (ascending; empty: not known): picked from the
// tile by marks, with no sort.
std::vector<int> touched_by(const ClothModel& m, const std::vector<int>& cons, const std::vector<int>& tile,
                            std::vector<char>& mark) {
    if (tile.empty()) return touched_by(m, cons);
    mark.resize(m.positions.size(), 0);
    for (int id : cons) mark[m.constraints[id].a] = mark[m.constraints[id].b] = 1;
    std::vector<int> out;
    for (int p : tile)
        if (mark[p]) out.push_back(p), mark[p] = 0;
    return out;
}

// The rest's connected components (constraints sharing particles), packed whole and in order
// of their first constraint into groups of at most `cap` particles; a component larger than
// that stays in `rest`. Components share no particle, so neither do the groups.
std::vector<std::vector<int>> pack_components(const ClothModel& m, std::vector<int>* rest, size_t cap) {
    std::vector<int> root(m.positions.size());
    for (size_t i = 0; i < root.size(); ++i) root[i] = static_cast<int>(i);
    auto find = [&](int q) {
        while (root[q] != q) q = root[q] = root[root[q]];
        return q;
    };
    for (int id : *rest) root[find(m.constraints[id].a)] = find(m.constraints[id].b);
    std::vector<int> comp_of(m.positions.size(), -1);  // root -> component, in order of first constraint
    std::vector<std::vector<int>> comps;
    for (int id : *rest) {
        int& c = comp_of[find(m.constraints[id].a)];
        if (c < 0) {
            c = static_cast<int>(comps.size());
            comps.emplace_back();
        }
        comps[c].push_back(id);
    }
    std::vector<std::vector<int>> groups;
    std::vector<int> left;
    size_t particles = cap + 1;  // of the group being filled
    for (const std::vector<int>& cons : comps) {
        const size_t size = touched_by(m, cons).size();
        if (size > cap) {
            left.insert(left.end(), cons.begin(), cons.end());
            continue;
        }
        if (particles + size > cap) {
            groups.emplace_back();
            particles = 0;
        }
        groups.back().insert(groups.back().end(), cons.begin(), cons.end());
        particles += size;
    }
    std::sort(left.begin(), left.end());
    *rest = left;
    for (std::vector<int>& g : groups) std::sort(g.begin(), g.end());
    return groups;
}

// A tiling of `tiles` (particle lists) and their constraints; `all`: every particle of a tile
// is listed (the first tiling, whose tiles may integrate them), else only those its
// constraints touch, and tiles without constraints are left out.
void build_tiling(const ClothModel& m, const std::vector<std::vector<int>>& tiles,
                  const std::vector<std::vector<int>>& inside, const std::vector<int>& rank, bool all, Tiling* t,
                  std::vector<int>* order) {
    std::vector<char> mark;
    std::vector<int> last;
    t->covers_all = all;
    t->tile_segments.assign(1, 0);
    t->segment_begin.assign(1, 0);
    t->particles.offsets.assign(1, 0);
    for (size_t k = 0; k < tiles.size(); ++k) {
        if (all) append_tile(m, tiles[k], inside[k], rank, last, t, order);
        else if (!inside[k].empty())
            append_tile(m, touched_by(m, inside[k], tiles[k], mark), inside[k], rank, last, t, order);
    }
}

}  // namespace

TileSplit split_into_tiles(const ClothModel& m, const std::vector<int>& ids, const std::vector<int>& rank,
                           int tile_size) {
    const size_t cap = std::min<size_t>(kMaxTileParticles, 2 * static_cast<size_t>(tile_size) * tile_size);
    const int n = m.num_particles();
    std::vector<std::vector<int>> tiles[2] = {cell_tiles(m, make_frame(m, tile_size, 0.0), cap),
                                              cell_tiles(m, make_frame(m, tile_size, tile_size / 2), cap)};
    std::vector<int> tile_of[2];
    for (int g = 0; g < 2; ++g) {
        tile_of[g].assign(n, -1);
        for (size_t t = 0; t < tiles[g].size(); ++t)
            for (int p : tiles[g][t]) tile_of[g][p] = static_cast<int>(t);
    }
    // Inside a tile of the constraint's preferred tiling, else inside one of the other, else
    // the rest.
    std::vector<std::vector<int>> inside[2] = {std::vector<std::vector<int>>(tiles[0].size()),
                                               std::vector<std::vector<int>>(tiles[1].size())};
    TileSplit out;
    for (int id : by_rank(ids, rank)) {
        const DistanceConstraint& c = m.constraints[id];
        const int first = preferred_tiling(c.type);
        bool placed = false;
        for (int g : {first, 1 - first})
            if (!placed && tile_of[g][c.a] == tile_of[g][c.b]) {
                inside[g][tile_of[g][c.a]].push_back(id);
                placed = true;
            }
        if (!placed) out.rest.push_back(id);
    }
    std::sort(out.rest.begin(), out.rest.end());
    for (int g = 0; g < 2; ++g) build_tiling(m, tiles[g], inside[g], rank, g == 0, &out.tiling[g], &out.order[g]);
    // What is inside neither lies where the two tilings' borders cross (and in long
    // constraints): small clusters, each a tile of the third tiling.
    const std::vector<std::vector<int>> groups = pack_components(m, &out.rest, cap);
    build_tiling(m, std::vector<std::vector<int>>(groups.size()), groups, rank, false, &out.tiling[2], &out.order[2]);
    return out;
}

namespace {

// Offsets of `rows` rows: `first` first, `last` last, never decreasing.
bool monotone(const std::vector<int32_t>& off, size_t rows, int32_t first, int32_t last) {
    if (off.size() != rows + 1 || off.front() != first || off.back() != last) return false;
    for (size_t k = 0; k + 1 < off.size(); ++k)
        if (off[k] > off[k + 1]) return false;
    return true;
}

}  // namespace

std::string check_tiling(const ClothModel& m, const PassPlan& plan, int p) {
    const Pass& pass = plan.passes[p];
    const std::string where = "tiled pass " + std::to_string(p);
    if (pass.tiling < 0 || pass.tiling >= static_cast<int>(plan.tilings.size())) return where + " has no tiling";
    const Tiling& t = plan.tilings[pass.tiling];
    const int tiles = t.num_tiles(), segments = t.num_segments();
    if (tiles < 1 || !monotone(t.tile_segments, tiles, 0, segments))
        return where + ": tile segments are not a partition of its segments";
    if (segments < 1 || !monotone(t.segment_begin, segments, pass.begin, pass.end))
        return where + ": segments are not a partition of its constraints";
    for (int s = 0; s < segments; ++s)
        if (t.segment_begin[s] == t.segment_begin[s + 1]) return where + ": segment " + std::to_string(s) + " is empty";
    if (!monotone(t.particles.offsets, tiles, 0, static_cast<int32_t>(t.particles.entries.size())))
        return where + ": tile particle lists are malformed";
    // owner[q]: the tile particle q belongs to.
    std::vector<int> owner(m.positions.size(), -1);
    for (int k = 0; k < tiles; ++k)
        for (int e = t.particles.offsets[k]; e < t.particles.offsets[k + 1]; ++e) {
            const int q = t.particles.entries[e];
            if (q < 0 || q >= m.num_particles()) return where + ": tile " + std::to_string(k) + " holds no particle " + std::to_string(q);
            if (e > t.particles.offsets[k] && t.particles.entries[e - 1] >= q)
                return where + ": tile " + std::to_string(k) + "'s particles are not ascending";
            if (owner[q] >= 0)
                return where + ": tiles " + std::to_string(owner[q]) + " and " + std::to_string(k) + " share particle " +
                       std::to_string(q);
            owner[q] = k;
        }
    if (t.covers_all)
        for (size_t q = 0; q < owner.size(); ++q)
            if (owner[q] < 0) return where + ": particle " + std::to_string(q) + " is in no tile";
    std::vector<int> stamp(m.positions.size(), -1);
    for (int k = 0; k < tiles; ++k)
        for (int s = t.tile_segments[k]; s < t.tile_segments[k + 1]; ++s)
            for (int i = t.segment_begin[s]; i < t.segment_begin[s + 1]; ++i)
                for (int q : {plan.constraints[i].a, plan.constraints[i].b}) {
                    if (owner[q] != k)
                        return where + ": constraint " + std::to_string(i) + " of tile " + std::to_string(k) +
                               " reaches particle " + std::to_string(q) + " outside it";
                    if (stamp[q] == s)
                        return where + ": color " + std::to_string(s - t.tile_segments[k]) + " of tile " +
                               std::to_string(k) + " touches particle " + std::to_string(q) + " twice";
                    stamp[q] = s;
                }
    return "";
}

}  // namespace drape
