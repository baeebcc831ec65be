// From a polygon soup to a cloth: weld, triangulate, clean, orient, place, constrain.
// Every loop runs in file order and maps are only used for lookups, so the result is the
// same bytes on every run.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "drape/mesh.h"

namespace drape {
namespace {

uint64_t edge_key(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

uint32_t float_bits(float f) {
    if (f == 0.0f) f = 0.0f;  // -0 and +0 are the same position
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

struct PosKey {
    uint32_t x, y, z;
    bool operator==(const PosKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PosKeyHash {
    size_t operator()(const PosKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (uint32_t w : {k.x, k.y, k.z}) h = (h ^ w) * 1099511628211ull;
        return static_cast<size_t>(h);
    }
};

// A triangle is degenerate when two corners coincide or its height over the longest side
// is below float resolution: its normal and rest shape are meaningless.
bool degenerate(const std::vector<Vec3>& x, int a, int b, int c) {
    if (a == b || b == c || a == c) return true;
    const Vec3 ab = x[b] - x[a], ac = x[c] - x[a], bc = x[c] - x[b];
    const double longest2 = std::max({dot(ab, ab), dot(ac, ac), dot(bc, bc)});
    const double area2 = length(cross(ab, ac));  // twice the area
    return !(area2 > 1e-6 * longest2);
}

// Splits a polygon into triangles: quads along the shorter diagonal, others as a fan.
void triangulate(const std::vector<int>& f, const std::vector<Vec3>& x, std::vector<std::array<int, 3>>* out) {
    if (f.size() == 4) {
        const Vec3 d02 = x[f[2]] - x[f[0]], d13 = x[f[3]] - x[f[1]];
        if (dot(d13, d13) < dot(d02, d02)) {
            out->push_back({f[0], f[1], f[3]});
            out->push_back({f[1], f[2], f[3]});
        } else {
            out->push_back({f[0], f[1], f[2]});
            out->push_back({f[0], f[2], f[3]});
        }
        return;
    }
    for (size_t k = 1; k + 1 < f.size(); ++k) out->push_back({f[0], f[k], f[k + 1]});
}

// True when triangle t walks the directed edge a->b.
bool has_directed(const std::array<int, 3>& t, int a, int b) {
    for (int k = 0; k < 3; ++k)
        if (t[k] == a && t[(k + 1) % 3] == b) return true;
    return false;
}

void warn(std::vector<std::string>* w, long long n, const std::string& what) {
    if (w && n > 0) w->push_back(std::to_string(n) + " " + what);
}

struct Edge {
    int a, b;       // in order of first appearance
    int t0, t1;     // triangles on each side (-1: none)
};

// Edges of the triangles in order of first appearance, with the (at most two) triangles on each.
std::vector<Edge> build_edges(const std::vector<std::array<int, 3>>& tris, std::unordered_map<uint64_t, int>* index) {
    std::vector<Edge> edges;
    index->clear();
    index->reserve(tris.size() * 2);
    for (int t = 0; t < static_cast<int>(tris.size()); ++t)
        for (int k = 0; k < 3; ++k) {
            const int a = tris[t][k], b = tris[t][(k + 1) % 3];
            auto [it, fresh] = index->emplace(edge_key(a, b), static_cast<int>(edges.size()));
            if (fresh) edges.push_back(Edge{a, b, t, -1});
            else edges[it->second].t1 = t;
        }
    return edges;
}

// Flips triangles so neighbours walk their shared edge in opposite directions (breadth first
// from the first triangle of each piece), then turns each piece to face +y on the whole.
void orient(std::vector<std::array<int, 3>>& tris, const std::vector<Vec3>& x, std::vector<std::string>* w) {
    std::unordered_map<uint64_t, int> index;
    const std::vector<Edge> edges = build_edges(tris, &index);
    const int nt = static_cast<int>(tris.size());
    std::vector<int> piece(nt, -1);
    long long flipped = 0, conflicts = 0;
    std::vector<int> queue;
    for (int seed = 0; seed < nt; ++seed) {
        if (piece[seed] >= 0) continue;
        queue.assign(1, seed);
        piece[seed] = seed;
        for (size_t q = 0; q < queue.size(); ++q) {
            const int t = queue[q];
            for (int k = 0; k < 3; ++k) {
                const int a = tris[t][k], b = tris[t][(k + 1) % 3];
                const Edge& e = edges[index.at(edge_key(a, b))];
                const int u = e.t0 == t ? e.t1 : e.t0;
                if (u < 0) continue;
                const bool consistent = !has_directed(tris[u], a, b);
                if (piece[u] >= 0) {
                    if (!consistent) ++conflicts;
                    continue;
                }
                if (!consistent) {
                    std::swap(tris[u][1], tris[u][2]);
                    ++flipped;
                }
                piece[u] = seed;
                queue.push_back(u);
            }
        }
        Vec3 n{};
        for (int t : queue) n += cross(x[tris[t][1]] - x[tris[t][0]], x[tris[t][2]] - x[tris[t][0]]);
        if (n.y < 0.0f)
            for (int t : queue) std::swap(tris[t][1], tris[t][2]);
    }
    warn(w, flipped, "triangles had the opposite winding of their neighbours and were flipped");
    warn(w, conflicts / 2, "edges cannot be oriented consistently (non-orientable surface); shading may show seams");
}

// Pins the two ends of the top edge (see MeshOptions::pins). A mesh that stands up has its top
// at the largest y; a flat one uses the grid's convention, the edge with the smallest z.
void apply_mesh_pins(ClothModel& m, Pins pins) {
    if (pins != Pins::TopCorners || m.positions.empty()) return;
    float lo[3] = {m.positions[0].x, m.positions[0].y, m.positions[0].z};
    float hi[3] = {lo[0], lo[1], lo[2]};
    for (const Vec3& p : m.positions) {
        const float c[3] = {p.x, p.y, p.z};
        for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], c[k]); hi[k] = std::max(hi[k], c[k]); }
    }
    const float size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const bool standing = hi[1] - lo[1] > 1e-3f * size;
    // Within 1% of the size of the top counts as the top edge, so rounded or jittered
    // outlines still give two corners rather than one vertex.
    const float tol = 0.01f * size;
    int left = -1, right = -1;
    for (int i = 0; i < m.num_particles(); ++i) {
        const Vec3& p = m.positions[i];
        if (standing ? p.y < hi[1] - tol : p.z > lo[2] + tol) continue;
        if (left < 0 || p.x < m.positions[left].x) left = i;
        if (right < 0 || p.x > m.positions[right].x) right = i;
    }
    if (left >= 0) m.inv_mass[left] = 0.0f;
    if (right >= 0) m.inv_mass[right] = 0.0f;
}

// "" when every coordinate is finite and every face index names a vertex.
std::string check_input(const PolygonMesh& mesh) {
    const int nv = static_cast<int>(mesh.vertices.size());
    for (const Vec3& p : mesh.vertices)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return "a vertex has a non-finite coordinate";
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            if (v < 0 || v >= nv)
                return "face " + std::to_string(f + 1) + " uses vertex " + std::to_string(v + 1) + ", but there are " +
                       std::to_string(nv) + " vertices";
    return "";
}

// Weld: every vertex maps to the first vertex (in file order) at the same position.
std::vector<int> weld(const std::vector<Vec3>& vertices) {
    std::vector<int> rep(vertices.size());
    std::unordered_map<PosKey, int, PosKeyHash> first;
    first.reserve(vertices.size());
    for (int i = 0; i < static_cast<int>(vertices.size()); ++i) {
        const Vec3& p = vertices[i];
        rep[i] = first.emplace(PosKey{float_bits(p.x), float_bits(p.y), float_bits(p.z)}, i).first->second;
    }
    return rep;
}

// Triangulates the welded faces, then keeps a triangle only if it is proper, new, and adds no
// third triangle to any edge (first come, first kept, in file order).
std::vector<std::array<int, 3>> usable_triangles(const PolygonMesh& mesh, const std::vector<int>& rep,
                                                 std::vector<std::string>* w) {
    std::vector<std::array<int, 3>> raw, tris;
    for (const std::vector<int>& f : mesh.faces) {
        std::vector<int> g(f.size());
        for (size_t k = 0; k < f.size(); ++k) g[k] = rep[f[k]];
        triangulate(g, mesh.vertices, &raw);
    }
    long long n_degenerate = 0, n_duplicate = 0, n_nonmanifold = 0;
    std::unordered_map<uint64_t, int> edge_use;
    std::unordered_set<std::string> seen;
    for (const auto& t : raw) {
        if (degenerate(mesh.vertices, t[0], t[1], t[2])) { ++n_degenerate; continue; }
        std::array<int, 3> s = t;  // the corner set, whatever the winding
        std::sort(s.begin(), s.end());
        const std::string key(reinterpret_cast<const char*>(s.data()), sizeof s);
        if (seen.count(key)) { ++n_duplicate; continue; }
        const uint64_t e[3] = {edge_key(t[0], t[1]), edge_key(t[1], t[2]), edge_key(t[2], t[0])};
        if (edge_use[e[0]] >= 2 || edge_use[e[1]] >= 2 || edge_use[e[2]] >= 2) { ++n_nonmanifold; continue; }
        for (uint64_t k : e) ++edge_use[k];
        seen.insert(key);
        tris.push_back(t);
    }
    warn(w, n_degenerate, "degenerate (zero-area) triangles skipped");
    warn(w, n_duplicate, "duplicate triangles skipped");
    warn(w, n_nonmanifold, "triangles skipped that would give an edge more than two triangles");
    return tris;
}

// Keeps only the vertices the triangles use, in file order: their positions, and the
// triangles renumbered. Fails above `max_particles`.
Result<std::vector<Vec3>> compact_vertices(const PolygonMesh& mesh, const std::vector<int>& rep,
                                           long long max_particles, std::vector<std::array<int, 3>>& tris,
                                           std::vector<std::string>* w) {
    const int nv_in = static_cast<int>(mesh.vertices.size());
    std::vector<int> remap(nv_in, -1);
    for (const auto& t : tris)
        for (int v : t) remap[v] = 0;
    int n = 0;
    long long unused = 0;
    for (int i = 0; i < nv_in; ++i) {
        if (remap[i] == 0) remap[i] = n++;
        else if (rep[i] == i) ++unused;
    }
    long long duplicates = 0;
    for (int i = 0; i < nv_in; ++i) duplicates += rep[i] != i;
    if (n > max_particles)
        return Result<std::vector<Vec3>>::failure("mesh has " + std::to_string(n) + " vertices, above the limit of " +
                                                  std::to_string(max_particles));
    warn(w, duplicates, "duplicate vertices welded (same position)");
    warn(w, unused, "vertices used by no triangle dropped");
    std::vector<Vec3> positions(n);
    for (int i = 0; i < nv_in; ++i)
        if (remap[i] >= 0 && rep[i] == i) positions[remap[i]] = mesh.vertices[i];
    for (auto& t : tris)
        for (int& v : t) v = remap[v];
    return positions;
}

// Placement: scales the larger horizontal extent to opt.width, centres in x-z, lowest at height.
// False when the scaled coordinates overflow.
bool place(std::vector<Vec3>& positions, const MeshOptions& opt) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Vec3& p : positions) {
        const double c[3] = {p.x, p.y, p.z};
        for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], c[k]); hi[k] = std::max(hi[k], c[k]); }
    }
    const double extent = std::max(hi[0] - lo[0], hi[2] - lo[2]);
    const double scale = (opt.width > 0.0f && extent > 0.0) ? opt.width / extent : 1.0;
    const double cx = 0.5 * (lo[0] + hi[0]), cz = 0.5 * (lo[2] + hi[2]);
    for (Vec3& p : positions)
        p = Vec3{static_cast<float>((p.x - cx) * scale), static_cast<float>((p.y - lo[1]) * scale + opt.height),
                 static_cast<float>((p.z - cz) * scale)};
    for (const Vec3& p : positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    return true;
}

// Inverse masses: a third of each incident triangle's area, normalised to a mean mass of 1 as for grids.
std::vector<float> area_inv_masses(const std::vector<Vec3>& x, const std::vector<std::array<int, 3>>& tris) {
    const int n = static_cast<int>(x.size());
    std::vector<double> area(n, 0.0);
    double total = 0.0;
    for (const auto& t : tris) {
        const Vec3 u = x[t[1]] - x[t[0]], v = x[t[2]] - x[t[0]];
        const double a = 0.5 * length(cross(u, v));
        for (int k : t) area[k] += a / 3.0;
        total += a;
    }
    std::vector<float> inv_mass(n);
    for (int i = 0; i < n; ++i) {
        const double mass = area[i] > 0.0 ? area[i] * n / total : 1.0;
        inv_mass[i] = static_cast<float>(1.0 / mass);
    }
    return inv_mass;
}

// Stretch per unique edge, then bending per interior edge, each in order of first appearance.
void add_constraints(ClothModel& m, const std::vector<std::array<int, 3>>& tris, const MeshOptions& opt,
                     std::vector<std::string>* w) {
    std::unordered_map<uint64_t, int> index;
    const std::vector<Edge> edges = build_edges(tris, &index);
    long long short_skipped = 0;
    auto add = [&](int a, int b, ConstraintType type) {
        const float rest = length(m.positions[a] - m.positions[b]);
        if (!(rest >= kMinConstraintLength)) { ++short_skipped; return; }
        m.constraints.push_back(DistanceConstraint{a, b, rest, type});
    };
    if (opt.stretch)
        for (const Edge& e : edges) add(e.a, e.b, ConstraintType::Stretch);
    if (opt.bending) {
        std::unordered_set<uint64_t> pairs;  // bending pairs taken, so none repeats
        for (const Edge& e : edges) {
            if (e.t1 < 0) continue;
            auto opposite = [&](int t) {
                for (int v : tris[t])
                    if (v != e.a && v != e.b) return v;
                return -1;
            };
            const int c = opposite(e.t0), d = opposite(e.t1);
            const uint64_t key = edge_key(c, d);
            // Skip a pair that already is an edge (e.g. closed corners) or another bending pair.
            if (c == d || index.count(key) || !pairs.insert(key).second) continue;
            add(c, d, ConstraintType::Bending);
        }
    }
    warn(w, short_skipped, "constraints shorter than the minimum length skipped");
}

}  // namespace

Result<ClothModel> build_mesh_cloth(const PolygonMesh& mesh, const MeshOptions& opt, std::vector<std::string>* w) {
    using R = Result<ClothModel>;
    const std::string bad = check_input(mesh);
    if (!bad.empty()) return R::failure(bad);
    const std::vector<int> rep = weld(mesh.vertices);
    std::vector<std::array<int, 3>> tris = usable_triangles(mesh, rep, w);
    if (tris.empty()) return R::failure("no usable triangles (all degenerate)");
    Result<std::vector<Vec3>> positions = compact_vertices(mesh, rep, opt.max_particles, tris, w);
    if (!positions) return R::failure(positions.error());

    ClothModel m;
    m.positions = positions.take();
    orient(tris, m.positions, w);
    if (!place(m.positions, opt)) return R::failure("coordinates overflow when the mesh is scaled to the scene");
    m.inv_mass = area_inv_masses(m.positions, tris);
    m.triangles.reserve(tris.size());
    for (const auto& t : tris) m.triangles.push_back(Triangle{{t[0], t[1], t[2]}});
    add_constraints(m, tris, opt, w);
    apply_mesh_pins(m, opt.pins);
    const std::string problem = validate_model(m);
    if (!problem.empty()) return R::failure(problem);
    return m;
}

}  // namespace drape
