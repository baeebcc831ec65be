#include "drape/plan.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "drape/tunables.h"
#include "tiling.h"

namespace drape {

namespace {

// Colors of `coloring` restricted to `ids`, largest first (ties: lower color first).
std::vector<std::vector<int>> classes_by_size(const Coloring& coloring, const std::vector<int>& ids) {
    std::vector<size_t> count(coloring.num_colors, 0);  // counted first: each class allocated once
    for (int id : ids) ++count[coloring.color[id]];
    std::vector<std::vector<int>> cls(coloring.num_colors);
    for (size_t c = 0; c < cls.size(); ++c) cls[c].reserve(count[c]);
    for (int id : ids) cls[coloring.color[id]].push_back(id);
    std::vector<int> idx(cls.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return cls[a].size() > cls[b].size(); });
    std::vector<std::vector<int>> out;
    for (int i : idx)
        if (!cls[i].empty()) out.push_back(std::move(cls[i]));
    return out;
}

// Mean solve rank of a class: bending 0, shear 1, stretch 2.
double type_rank(const ClothModel& model, const std::vector<int>& cls) {
    static const double rank[kNumConstraintTypes] = {2.0, 1.0, 0.0};  // by ConstraintType value
    double sum = 0.0;
    for (int id : cls) sum += rank[static_cast<int>(model.constraints[id].type)];
    return cls.empty() ? 0.0 : sum / static_cast<double>(cls.size());
}

// Gauss-Seidel satisfies best what it solves last, so the passes run bending, then shear,
// then stretch (stable: equal ranks stay largest first). Measured on grids 100 and 200
// (docs/BENCHMARKS.md): mean stretch error 0.0054 -> 0.0029 at 100x100 against the
// largest-first order, and below the seed's split at both sizes.
void order_for_accuracy(const ClothModel& model, std::vector<std::vector<int>>& classes) {
    std::vector<double> rank(classes.size());  // once per class, not once per comparison
    for (size_t i = 0; i < classes.size(); ++i) rank[i] = type_rank(model, classes[i]);
    std::vector<size_t> idx(classes.size());
    std::iota(idx.begin(), idx.end(), size_t{0});
    std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return rank[a] < rank[b]; });
    std::vector<std::vector<int>> sorted(classes.size());
    for (size_t i = 0; i < idx.size(); ++i) sorted[i] = std::move(classes[idx[i]]);
    classes = std::move(sorted);
}
struct Builder {
    const ClothModel& model;
    PassPlan& plan;
    void add_pass(const std::vector<int>& ids, bool independent, int color) {
        if (ids.empty()) return;
        Pass p;
        p.begin = static_cast<int>(plan.order.size());
        plan.order.insert(plan.order.end(), ids.begin(), ids.end());
        p.end = static_cast<int>(plan.order.size());
        p.independent = independent;
        p.color = color;
        plan.passes.push_back(p);
    }
    // A pass over order [begin, end), already in place.
    void add_placed(int begin, int end, bool independent, int color) {
        if (end <= begin) return;
        Pass p;
        p.begin = begin;
        p.end = end;
        p.independent = independent;
        p.color = color;
        plan.passes.push_back(p);
    }
    // A tiled pass: `ids` in the tiling's order, its segments moved to the pass's place.
    void add_tiled(const std::vector<int>& ids, Tiling tiling) {
        if (ids.empty()) return;
        const int begin = static_cast<int>(plan.order.size());
        add_pass(ids, false, -1);
        for (int32_t& s : tiling.segment_begin) s += begin;
        plan.passes.back().tiling = static_cast<int>(plan.tilings.size());
        plan.tilings.push_back(std::move(tiling));
    }
};

// Per constraint: whether it meets a hub (a particle with more than kMaxGaussSeidelValence
// constraints, tunables.h), which no mode solves by Gauss-Seidel.
std::vector<char> hub_constraints(const ClothModel& model) {
    std::vector<int> valence(model.positions.size(), 0);
    for (const DistanceConstraint& c : model.constraints) {
        ++valence[c.a];
        ++valence[c.b];
    }
    std::vector<char> hub(model.constraints.size());
    for (size_t k = 0; k < hub.size(); ++k) {
        const DistanceConstraint& c = model.constraints[k];
        hub[k] = valence[c.a] > kMaxGaussSeidelValence || valence[c.b] > kMaxGaussSeidelValence;
    }
    return hub;
}

// Splits `ids` into those Gauss-Seidel may solve (neither particle a hub) and the rest, which go
// to the mode's Jacobi pass.
void split_by_valence(const ClothModel& model, const std::vector<int>& ids, std::vector<int>* colored,
                      std::vector<int>* jacobi) {
    const std::vector<char> hub = hub_constraints(model);
    colored->reserve(colored->size() + ids.size());  // untouched room costs no page
    for (int id : ids) (hub[id] ? jacobi : colored)->push_back(id);
}

// Incident constraints per particle for one Jacobi pass, entries 2*position+side, ascending.
Csr jacobi_adjacency(const PassPlan& plan, const Pass& pass, int num_particles) {
    Csr csr;
    csr.offsets.assign(num_particles + 1, 0);
    for (int k = pass.begin; k < pass.end; ++k) {
        ++csr.offsets[plan.constraints[k].a + 1];
        ++csr.offsets[plan.constraints[k].b + 1];
    }
    for (int i = 0; i < num_particles; ++i) csr.offsets[i + 1] += csr.offsets[i];
    csr.entries.resize(csr.offsets[num_particles]);
    std::vector<int32_t> fill(csr.offsets.begin(), csr.offsets.end() - 1);
    for (int k = pass.begin; k < pass.end; ++k) {
        csr.entries[fill[plan.constraints[k].a]++] = 2 * k;
        csr.entries[fill[plan.constraints[k].b]++] = 2 * k + 1;
    }
    return csr;
}

// The inputs make_plan refuses: a coloring of another model, an uncolored constraint in a mode
// that solves by colors, a tile size outside the tunables' range.
void check_plan_inputs(const ClothModel& model, const Coloring& coloring, SolveMode mode, int tile_size) {
    if (coloring.color.size() != model.constraints.size())
        throw std::invalid_argument("make_plan: the coloring does not match the model");
    if (mode == SolveMode::Auto) throw std::invalid_argument("make_plan: auto stands for a mode: resolve_mode first");
    if (mode == SolveMode::Coloring || mode == SolveMode::Hybrid || mode == SolveMode::Tiled)
        for (int c : coloring.color)
            if (c < 0 || c >= coloring.num_colors)
                throw std::invalid_argument("make_plan: every constraint must be colored");
    if (mode == SolveMode::Tiled && (tile_size < kMinTileSize || tile_size > kMaxTileSize))
        throw std::invalid_argument("make_plan: the tile size must be in [" + std::to_string(kMinTileSize) + ", " +
                                    std::to_string(kMaxTileSize) + "]");
}

// Coloring and hybrid: the Gauss-Seidel constraints by color; hybrid moves the colors smaller
// than hybrid_fraction of all constraints to the Jacobi tail, with the hubs. The classes are
// ordered as classes_by_size and order_for_accuracy order lists (largest first, ties the lower
// color; then by mean type rank, summed in constraint order), and the constraints counted into
// place in one pass in constraint order: each pass ascending, as the sorted lists were.
void plan_colored(Builder& b, const Coloring& coloring, bool hybrid, float hybrid_fraction) {
    static const double rank[kNumConstraintTypes] = {2.0, 1.0, 0.0};  // as type_rank
    const ClothModel& model = b.model;
    const int m = model.num_constraints(), colors = coloring.num_colors;
    const std::vector<char> hub = hub_constraints(model);
    std::vector<int> size(colors, 0);
    std::vector<double> rank_sum(colors, 0.0);
    for (int k = 0; k < m; ++k)
        if (!hub[k]) {
            ++size[coloring.color[k]];
            rank_sum[coloring.color[k]] += rank[static_cast<int>(model.constraints[k].type)];
        }
    std::vector<int> by_size(colors);
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(), [&](int x, int y) { return size[x] > size[y]; });
    const double threshold = hybrid ? static_cast<double>(hybrid_fraction) * m : 0.0;
    std::vector<int> colored;
    std::vector<char> to_tail(colors, 1);  // a small color's constraints go with the hubs
    int tail = 0;
    for (int k = 0; k < m; ++k) tail += hub[k];
    for (int c : by_size) {
        if (size[c] == 0) continue;
        if (!hybrid || static_cast<double>(size[c]) >= threshold) colored.push_back(c), to_tail[c] = 0;
        else tail += size[c];
    }
    std::stable_sort(colored.begin(), colored.end(),
                     [&](int x, int y) { return rank_sum[x] / size[x] < rank_sum[y] / size[y]; });
    // The Jacobi tail (small colors and hub constraints; the loosest solve) runs first
    // and the colored passes then correct what it leaves.
    std::vector<int> next(colors, 0);
    int place = tail;
    for (int c : colored) next[c] = place, place += size[c];
    PassPlan& plan = b.plan;
    plan.order.resize(m);
    plan.constraints.resize(m);  // copied here in constraint order: read in one sweep, not one a class
    int tail_next = 0;
    for (int k = 0; k < m; ++k) {
        const int c = coloring.color[k];
        const int at = hub[k] || to_tail[c] ? tail_next++ : next[c]++;
        plan.order[at] = k;
        plan.constraints[at] = model.constraints[k];
    }
    b.add_placed(0, tail, false, -1);
    for (int c : colored) b.add_placed(next[c] - size[c], next[c], true, c);
}

// The seed's split: the stretch constraints colored on their own, the rest in one Jacobi pass.
// Returns the stretch coloring's number of colors.
int plan_seed_split(Builder& b) {
    const ClothModel& model = b.model;
    std::vector<int> all_stretch, stretch, rest;
    for (int k = 0; k < model.num_constraints(); ++k)
        (model.constraints[k].type == ConstraintType::Stretch ? all_stretch : rest).push_back(k);
    split_by_valence(model, all_stretch, &stretch, &rest);
    std::sort(rest.begin(), rest.end());
    Coloring sc = color_constraints(model, stretch);
    // As the seed's demo: the colored stretch passes, then one Jacobi pass for the rest.
    for (const std::vector<int>& cls : classes_by_size(sc, stretch)) b.add_pass(cls, true, sc.color[cls.front()]);
    b.add_pass(rest, false, -1);
    return sc.num_colors;
}

// Tiled: the coloring mode's classes, solved tile by tile (tiling.h) where a tile holds them.
void plan_tiled(Builder& b, const Coloring& coloring, const std::vector<int>& all, int tile_size) {
    std::vector<int> gauss_seidel, hubs;
    split_by_valence(b.model, all, &gauss_seidel, &hubs);
    // The coloring mode's classes in its order: each tile solves its part of them so.
    std::vector<std::vector<int>> classes = classes_by_size(coloring, gauss_seidel);
    order_for_accuracy(b.model, classes);
    std::vector<int> rank(all.size(), -1);
    for (size_t r = 0; r < classes.size(); ++r)
        for (int id : classes[r]) rank[id] = static_cast<int>(r);
    TileSplit split = split_into_tiles(b.model, gauss_seidel, rank, tile_size);
    // Hubs first, as in the colored modes; then the tiles, the shifted tiles, the
    // clusters inside neither and what no tile holds.
    b.add_pass(hubs, false, -1);
    for (int g = 0; g < 3; ++g) b.add_tiled(split.order[g], std::move(split.tiling[g]));
    for (const std::vector<int>& cls : classes) {  // the rest, by the same classes
        std::vector<int> part;
        for (int id : cls)
            if (std::binary_search(split.rest.begin(), split.rest.end(), id)) part.push_back(id);
        b.add_pass(part, true, coloring.color[cls.front()]);
    }
}

// What the backends read besides the order: the constraints copied in pass order, each
// slot's pass and every Jacobi pass's adjacency.
void finish_plan(const ClothModel& model, PassPlan& plan) {
    if (plan.constraints.size() != plan.order.size()) {  // not copied with the order
        plan.constraints.resize(plan.order.size());
        for (size_t k = 0; k < plan.order.size(); ++k) plan.constraints[k] = model.constraints[plan.order[k]];
    }
    plan.pass_of.assign(plan.order.size(), 0);
    for (size_t p = 0; p < plan.passes.size(); ++p) {
        Pass& pass = plan.passes[p];
        std::fill(plan.pass_of.begin() + pass.begin, plan.pass_of.begin() + pass.end, static_cast<int>(p));
        if (pass.jacobi()) {  // a tiled pass solves by tiles: no adjacency to build or load
            pass.adjacency = static_cast<int>(plan.adjacency.size());
            plan.adjacency.push_back(jacobi_adjacency(plan, pass, model.num_particles()));
        }
    }
}

}  // namespace

PassPlan make_plan(const ClothModel& model, const Coloring& coloring, SolveMode mode, float hybrid_fraction,
                   int tile_size) {
    check_plan_inputs(model, coloring, mode, tile_size);
    PassPlan plan;
    plan.mode = mode;
    plan.hybrid_fraction = mode == SolveMode::Hybrid ? hybrid_fraction : 0.0f;
    plan.num_colors = coloring.num_colors;
    plan.order.reserve(model.constraints.size());
    Builder b{model, plan};
    std::vector<int> all(mode == SolveMode::Jacobi || mode == SolveMode::Tiled ? model.num_constraints() : 0);
    std::iota(all.begin(), all.end(), 0);
    switch (mode) {
        case SolveMode::Jacobi: b.add_pass(all, false, -1); break;
        case SolveMode::Coloring:
        case SolveMode::Hybrid: plan_colored(b, coloring, mode == SolveMode::Hybrid, hybrid_fraction); break;
        case SolveMode::SeedSplit: plan.num_colors = plan_seed_split(b); break;
        case SolveMode::Tiled:
            plan.tile_size = tile_size;
            plan_tiled(b, coloring, all, tile_size);
            break;
        case SolveMode::Auto: break;  // refused by check_plan_inputs
    }
    finish_plan(model, plan);
    return plan;
}

std::string check_plan(const ClothModel& model, const PassPlan& plan) {
    const int m = model.num_constraints();
    if (static_cast<int>(plan.order.size()) != m) return "plan does not hold every constraint";
    std::vector<char> seen(m, 0);
    for (int k = 0; k < m; ++k) {
        int id = plan.order[k];
        if (id < 0 || id >= m || seen[id]) return "plan holds constraint " + std::to_string(id) + " twice or out of range";
        seen[id] = 1;
        const DistanceConstraint& a = plan.constraints[k];
        const DistanceConstraint& c = model.constraints[id];
        if (a.a != c.a || a.b != c.b || a.rest != c.rest || a.type != c.type) return "plan constraint copy differs";
    }
    int next = 0;
    std::vector<int> stamp(model.positions.size(), -1);
    for (size_t p = 0; p < plan.passes.size(); ++p) {
        const Pass& pass = plan.passes[p];
        if (pass.begin != next || pass.end <= pass.begin) return "passes are not contiguous";
        next = pass.end;
        if (pass.tiled()) {
            const std::string err = check_tiling(model, plan, static_cast<int>(p));
            if (!err.empty()) return err;
            continue;
        }
        if (!pass.independent) {
            if (pass.adjacency < 0 || pass.adjacency >= static_cast<int>(plan.adjacency.size()))
                return "Jacobi pass " + std::to_string(p) + " has no adjacency";
            continue;
        }
        for (int k = pass.begin; k < pass.end; ++k)
            for (int q : {plan.constraints[k].a, plan.constraints[k].b}) {
                if (stamp[q] == static_cast<int>(p))
                    return "independent pass " + std::to_string(p) + " touches particle " + std::to_string(q) + " twice";
                stamp[q] = static_cast<int>(p);
            }
    }
    if (next != m) return "passes do not cover every constraint";
    std::vector<int> uses(plan.tilings.size(), 0);
    for (const Pass& pass : plan.passes)
        if (pass.tiled()) ++uses[pass.tiling];
    for (size_t t = 0; t < uses.size(); ++t)
        if (uses[t] != 1) return "tiling " + std::to_string(t) + " is used by " + std::to_string(uses[t]) + " passes";
    return "";
}

void tile_colors(const PassPlan& plan, std::vector<int>* tile, std::vector<int>* color) {
    tile->assign(plan.order.size(), -1);
    color->assign(plan.order.size(), -1);
    for (const Pass& pass : plan.passes) {
        if (!pass.tiled()) continue;
        const Tiling& t = plan.tilings[pass.tiling];
        for (int k = 0; k < t.num_tiles(); ++k)
            for (int s = t.tile_segments[k]; s < t.tile_segments[k + 1]; ++s)
                for (int i = t.segment_begin[s]; i < t.segment_begin[s + 1]; ++i) {
                    (*tile)[i] = k;
                    (*color)[i] = s - t.tile_segments[k];
                }
    }
}

}  // namespace drape
