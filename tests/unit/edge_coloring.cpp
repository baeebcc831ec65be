// Misra-Gries edge coloring: particles are vertices, constraints edges; at most max valence + 1
// colors on a simple graph (Vizing's bound), where first-fit greedy may need up to 2*max - 1.
// Used by the mesh tests and the coloring study only; the solver colors with coloring.h.
#include "edge_coloring.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <unordered_set>
#include <vector>


namespace drape {
namespace {

class MisraGries {
public:
    MisraGries(const ClothModel& m, int colors) : m_(m), k_(colors), at_(m.positions.size() * colors, -1),
                                                 col_(m.constraints.size(), -1) {}

    // Colors edge e0 (uncolored); false when the graph is not simple there (no free color).
    bool color_edge(int e0) {
        const int u = m_.constraints[e0].a, v0 = m_.constraints[e0].b;
        // Maximal fan of u from v0: each next edge (u, w) is colored with a color free at the
        // previous fan vertex.
        std::vector<int> fan{v0}, fan_edge{e0};
        for (bool grown = true; grown;) {
            grown = false;
            const int last = fan.back();
            for (int c = 0; c < k_ && !grown; ++c) {
                if (at(last, c) >= 0) continue;
                const int e = at(u, c);
                if (e < 0) continue;
                const int w = other(e, u);
                if (std::find(fan.begin(), fan.end(), w) != fan.end()) continue;
                fan.push_back(w);
                fan_edge.push_back(e);
                grown = true;
            }
        }
        const int c = free_color(u), d = free_color(fan.back());
        if (c < 0 || d < 0) return false;
        if (c != d) invert_path(u, c, d);  // now d is free at u
        // First fan prefix that is still a fan and ends at a vertex where d is free.
        int stop = -1;
        for (size_t i = 0; i < fan.size() && stop < 0; ++i) {
            if (at(fan[i], d) >= 0) continue;
            bool is_fan = true;
            for (size_t j = 0; j + 1 <= i && is_fan; ++j) is_fan = at(fan[j], col_[fan_edge[j + 1]]) < 0;
            if (is_fan) stop = static_cast<int>(i);
        }
        if (stop < 0) return false;
        // Rotate: each fan edge takes the color of the next; the last one gets d.
        std::vector<int> next_color(stop + 1);
        for (int j = 0; j < stop; ++j) next_color[j] = col_[fan_edge[j + 1]];
        next_color[stop] = d;
        for (int j = 1; j <= stop; ++j) unset(fan_edge[j]);
        for (int j = 0; j <= stop; ++j) set(fan_edge[j], next_color[j]);
        return true;
    }

    const std::vector<int>& colors() const { return col_; }

private:
    int& at(int v, int c) { return at_[static_cast<size_t>(v) * k_ + c]; }
    int other(int e, int v) const { return m_.constraints[e].a == v ? m_.constraints[e].b : m_.constraints[e].a; }
    int free_color(int v) {
        for (int c = 0; c < k_; ++c)
            if (at(v, c) < 0) return c;
        return -1;
    }
    void set(int e, int c) {
        col_[e] = c;
        at(m_.constraints[e].a, c) = e;
        at(m_.constraints[e].b, c) = e;
    }
    void unset(int e) {
        at(m_.constraints[e].a, col_[e]) = -1;
        at(m_.constraints[e].b, col_[e]) = -1;
        col_[e] = -1;
    }
    // Swaps colors c and d on the path from u that starts with a d edge and alternates.
    void invert_path(int u, int c, int d) {
        std::vector<int> path;
        int x = u, cur = d;
        for (int e; (e = at(x, cur)) >= 0;) {
            path.push_back(e);
            x = other(e, x);
            cur = cur == d ? c : d;
        }
        std::vector<int> old(path.size());
        for (size_t i = 0; i < path.size(); ++i) {
            old[i] = col_[path[i]];
            unset(path[i]);
        }
        for (size_t i = 0; i < path.size(); ++i) set(path[i], old[i] == d ? c : d);
    }

    const ClothModel& m_;
    int k_;
    std::vector<int> at_;   // at_[v * k + c]: the edge of color c at v, or -1
    std::vector<int> col_;  // color per constraint, -1 = not yet
};

}  // namespace

Coloring vizing_color(const ClothModel& model, const std::vector<int>& ids) {
    std::vector<int> deg(model.positions.size(), 0);
    for (int id : ids) {
        ++deg[model.constraints[id].a];
        ++deg[model.constraints[id].b];
    }
    const int max_deg = deg.empty() ? 0 : *std::max_element(deg.begin(), deg.end());
    MisraGries mg(model, max_deg + 1);
    // Misra-Gries needs a simple graph: a repeated particle pair (or a loop) goes to first fit.
    std::vector<int> leftover;
    std::unordered_set<uint64_t> pairs;
    for (int id : ids) {
        const DistanceConstraint& d = model.constraints[id];
        const uint64_t key = (static_cast<uint64_t>(std::min(d.a, d.b)) << 32) | static_cast<uint32_t>(std::max(d.a, d.b));
        if (d.a == d.b || !pairs.insert(key).second || !mg.color_edge(id)) leftover.push_back(id);
    }

    Coloring out;
    out.color.assign(model.constraints.size(), -1);
    for (int id : ids) out.color[id] = mg.colors()[id];
    int used = 0;
    for (int c : out.color) used = std::max(used, c + 1);
    if (!leftover.empty()) {
        // First fit above the colors in use, against what is already colored.
        std::vector<std::vector<char>> busy;
        auto is_busy = [&](int c, int p) { return c < static_cast<int>(busy.size()) && busy[c][p]; };
        for (int id : ids) {
            const int c = out.color[id];
            if (c < 0) continue;
            while (static_cast<int>(busy.size()) <= c) busy.emplace_back(model.positions.size(), 0);
            busy[c][model.constraints[id].a] = busy[c][model.constraints[id].b] = 1;
        }
        for (int id : leftover) {
            const DistanceConstraint& d = model.constraints[id];
            int c = 0;
            while (is_busy(c, d.a) || is_busy(c, d.b)) ++c;
            while (static_cast<int>(busy.size()) <= c) busy.emplace_back(model.positions.size(), 0);
            busy[c][d.a] = busy[c][d.b] = 1;
            out.color[id] = c;
            used = std::max(used, c + 1);
        }
    }
    // Renumber by decreasing size (ties: lower color first), as the plans sort them anyway.
    std::vector<int> size(used, 0), rank(used);
    for (int c : out.color)
        if (c >= 0) ++size[c];
    std::vector<int> by_size(used);
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return size[a] > size[b]; });
    int n = 0;
    for (int c : by_size)
        if (size[c] > 0) rank[c] = n++;
    for (int& c : out.color)
        if (c >= 0) c = rank[c];
    out.num_colors = n;
    out.order = leftover.empty() ? "misra-gries" : "misra-gries+first-fit";
    return out;
}

}  // namespace drape
