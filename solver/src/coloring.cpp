#include "drape/coloring.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

#include "drape/tunables.h"

namespace drape {

std::vector<int> Coloring::sizes() const {
    std::vector<int> s(num_colors, 0);
    for (int c : color)
        if (c >= 0) ++s[c];
    return s;
}

Coloring greedy_color(const ClothModel& model, const std::vector<int>& ids) {
    const size_t n = model.positions.size();
    const size_t words = (n + 63) / 64;
    // One particle bitset per color: first-fit takes the lowest color whose bits are free
    // at both particles. Equivalent to the seed's "one sweep per set" and O(ids x colors).
    std::vector<std::vector<uint64_t>> used;
    Coloring out;
    out.color.assign(model.constraints.size(), -1);
    for (int id : ids) {
        const DistanceConstraint& c = model.constraints[id];
        const size_t wa = static_cast<size_t>(c.a) >> 6, wb = static_cast<size_t>(c.b) >> 6;
        const uint64_t ba = 1ull << (c.a & 63), bb = 1ull << (c.b & 63);
        size_t k = 0;
        for (;; ++k) {
            if (k == used.size()) used.emplace_back(words, 0ull);
            std::vector<uint64_t>& u = used[k];
            if (!(u[wa] & ba) && !(u[wb] & bb)) {
                u[wa] |= ba;
                u[wb] |= bb;
                break;
            }
        }
        out.color[id] = static_cast<int>(k);
    }
    out.num_colors = static_cast<int>(used.size());
    out.order = "natural";
    return out;
}

long long tail_size(const Coloring& coloring, int keep) {
    std::vector<int> s = coloring.sizes();
    std::sort(s.begin(), s.end(), std::greater<int>());
    long long tail = 0;
    for (size_t k = static_cast<size_t>(std::max(keep, 0)); k < s.size(); ++k) tail += s[k];
    return tail;
}

// Valence of each particle counted over `ids` only.
static std::vector<int> valences(const ClothModel& model, const std::vector<int>& ids) {
    std::vector<int> deg(model.positions.size(), 0);
    for (int id : ids) {
        ++deg[model.constraints[id].a];
        ++deg[model.constraints[id].b];
    }
    return deg;
}

static bool better(const Coloring& a, const Coloring& b, int keep) {
    if (a.num_colors != b.num_colors) return a.num_colors < b.num_colors;
    return tail_size(a, keep) < tail_size(b, keep);
}

Coloring color_constraints(const ClothModel& model, const std::vector<int>& ids) {
    std::vector<int> deg = valences(model, ids);
    const int keep = deg.empty() ? 0 : *std::max_element(deg.begin(), deg.end());

    Coloring best = greedy_color(model, ids);

    // Largest-valence-first (Welsh-Powell style): crowded particles pick colors first.
    std::vector<int> order = ids;
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
        const DistanceConstraint& cx = model.constraints[x];
        const DistanceConstraint& cy = model.constraints[y];
        return std::max(deg[cx.a], deg[cx.b]) > std::max(deg[cy.a], deg[cy.b]);
    });
    Coloring by_valence = greedy_color(model, order);
    by_valence.order = "valence";
    if (better(by_valence, best, keep)) best = by_valence;

    // Iterated greedy (Culberson): re-run first-fit with the constraints grouped by their
    // current color, highest color first. Keeping classes together can never add a color,
    // and moving the small late classes first lets them merge into the big ones.
    Coloring current = best;
    for (int round = 1; round <= kRecolorRounds; ++round) {
        order = ids;
        std::stable_sort(order.begin(), order.end(),
                         [&](int x, int y) { return current.color[x] > current.color[y]; });
        current = greedy_color(model, order);
        current.order = "recolor-" + std::to_string(round);
        if (better(current, best, keep)) best = current;
    }
    return best;
}

Coloring color_constraints(const ClothModel& model) {
    std::vector<int> ids(model.constraints.size());
    std::iota(ids.begin(), ids.end(), 0);
    return color_constraints(model, ids);
}

std::string check_coloring(const ClothModel& model, const Coloring& coloring) {
    if (coloring.color.size() != model.constraints.size()) return "coloring size differs from the constraint count";
    // last[p] = 1 + the color whose constraint last touched p, scanning colors in turn.
    std::vector<std::vector<int>> by_color(coloring.num_colors);
    for (size_t k = 0; k < coloring.color.size(); ++k) {
        int c = coloring.color[k];
        if (c < -1 || c >= coloring.num_colors) return "constraint " + std::to_string(k) + " has color out of range";
        if (c >= 0) by_color[c].push_back(static_cast<int>(k));
    }
    std::vector<int> last(model.positions.size(), 0);
    for (int c = 0; c < coloring.num_colors; ++c) {
        for (int k : by_color[c]) {
            const DistanceConstraint& d = model.constraints[k];
            for (int p : {d.a, d.b}) {
                if (last[p] == c + 1)
                    return "color " + std::to_string(c) + " has two constraints at particle " + std::to_string(p);
                last[p] = c + 1;
            }
        }
    }
    return "";
}

}  // namespace drape
