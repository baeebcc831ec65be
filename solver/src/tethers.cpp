// The tethers' rest distances: a multi-source Dijkstra from every pin over the rest shape's
// constraint graph (common/tethers.h says why geodesic).
#include "common/tethers.h"

#include <algorithm>
#include <queue>
#include <tuple>

#include "drape/metrics.h"
#include "drape/tunables.h"

namespace drape {

namespace {

using Graph = TetherGraph;

bool usable(const DistanceConstraint& c, int n) {
    return c.a >= 0 && c.b >= 0 && c.a < n && c.b < n && c.a != c.b && c.rest >= 0.0f;
}

// Each particle's arcs counted into place in constraint order, then its few sorted by neighbour
// and rest and the repeats dropped: the lists one sort of all 2m arcs gave, at a tenth of its
// cost. Rows in particle order, with room after them for the rows a repair appends.
Graph make_graph(int n, const std::vector<DistanceConstraint>& constraints) {
    std::vector<int32_t> start(n + 1, 0);
    for (const DistanceConstraint& c : constraints)
        if (usable(c, n)) ++start[c.a + 1], ++start[c.b + 1];
    for (int i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<std::pair<int32_t, float>> arcs(start[n]);
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (const DistanceConstraint& c : constraints)
        if (usable(c, n)) arcs[fill[c.a]++] = {c.b, c.rest}, arcs[fill[c.b]++] = {c.a, c.rest};
    Graph g;
    g.begin.assign(n, 0);
    g.end.assign(n, 0);
    g.edges.reserve(arcs.size() + arcs.size() / 8 + 64);
    for (int i = 0; i < n; ++i) {
        std::sort(arcs.begin() + start[i], arcs.begin() + start[i + 1]);
        g.begin[i] = static_cast<int32_t>(g.edges.size());
        for (int k = start[i]; k < start[i + 1]; ++k)
            if (k == start[i] || arcs[k].first != arcs[k - 1].first) g.edges.push_back(arcs[k]);
        g.end[i] = static_cast<int32_t>(g.edges.size());
    }
    return g;
}

// The torn cloth's graph from the old cloth's, in place: a particle the tear did not change
// keeps its row where it is (its constraints are as they were, TearResult::changed), the
// changed ones and the copies get theirs from the constraints again, appended. Once the rows
// left behind outweigh the live ones the graph is made anew, in particle order. Row by row
// equal to make_graph on the torn cloth.
void patch_graph(Graph& g, int n, const std::vector<int>& changed, const std::vector<DistanceConstraint>& constraints) {
    const int old_n = static_cast<int>(g.begin.size());
    std::vector<char> remade(n, 0);
    for (int i : changed) remade[i] = 1;
    for (int i = old_n; i < n; ++i) remade[i] = 1;
    // The remade rows' arcs in one pass (few), sorted by particle, neighbour and rest.
    std::vector<std::pair<int32_t, std::pair<int32_t, float>>> arcs;
    for (const DistanceConstraint& c : constraints)
        if (usable(c, n) && (remade[c.a] || remade[c.b])) {
            if (remade[c.a]) arcs.push_back({c.a, {c.b, c.rest}});
            if (remade[c.b]) arcs.push_back({c.b, {c.a, c.rest}});
        }
    std::sort(arcs.begin(), arcs.end());
    g.begin.resize(n, 0);
    g.end.resize(n, 0);
    size_t live = 0, dropped = 0;  // the remade rows' arcs, less the repeats
    for (int i = 0; i < n; ++i)
        if (!remade[i]) live += static_cast<size_t>(g.end[i] - g.begin[i]);
    for (size_t k = 1; k < arcs.size(); ++k)
        dropped += arcs[k].first == arcs[k - 1].first && arcs[k].second.first == arcs[k - 1].second.first;
    live += arcs.size() - dropped;
    if (g.edges.size() + arcs.size() > 2 * live) {
        g = make_graph(n, constraints);
        return;
    }
    for (int i = 0; i < n; ++i)
        if (remade[i]) g.begin[i] = g.end[i] = 0;  // rows without arcs
    for (size_t k = 0; k < arcs.size(); ++k) {
        const int i = arcs[k].first;
        if (k == 0 || i != arcs[k - 1].first) g.begin[i] = static_cast<int32_t>(g.edges.size());
        else if (arcs[k].second.first == arcs[k - 1].second.first) continue;  // a repeat: the shorter came first
        g.edges.push_back(arcs[k].second);
        g.end[i] = static_cast<int32_t>(g.edges.size());
    }
}

// The torn cloth's graph: the old one patched where it is the old cloth's (`old_n` rows).
Graph torn_graph(Graph old, size_t old_n, int n, const std::vector<int>& changed,
                 const std::vector<DistanceConstraint>& constraints) {
    if (old.begin.size() != old_n || old.end.size() != old_n) return make_graph(n, constraints);
    patch_graph(old, n, changed, constraints);
    return old;
}

// A queue entry: the tentative distance, the pin it comes from, the particle. Popped smallest
// first in this order, which is the tie-break common/tethers.h promises.
using Entry = std::tuple<double, int32_t, int32_t>;
using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

// (d, pin) before particle j's label: a smaller distance, then a smaller pin (none yet: any).
bool better(double d, int32_t pin, const Tethers& t, int j) {
    return t.dist[j] < 0.0 || d < t.dist[j] || (d == t.dist[j] && pin < t.from[j]);
}

// The Dijkstra: each entry popped with its particle's label relaxes its arcs. An entry whose
// particle has since taken a better label is skipped, so every label is final when popped.
void settle(const Graph& g, Tethers& t, Queue& queue) {
    while (!queue.empty()) {
        const auto [d, pin, i] = queue.top();
        queue.pop();
        if (d != t.dist[i] || pin != t.from[i]) continue;
        for (int e = g.begin[i]; e < g.end[i]; ++e) {
            const auto [j, rest] = g.edges[e];
            const double nd = d + static_cast<double>(rest);
            if (!better(nd, pin, t, j)) continue;
            t.dist[j] = nd;
            t.from[j] = pin;
            queue.emplace(nd, pin, j);
        }
    }
}

// Pins, rests and the count from the labels.
void finish(Tethers& t, const std::vector<float>& inv_mass) {
    for (size_t i = 0; i < inv_mass.size(); ++i) {
        if (inv_mass[i] == 0.0f || t.from[i] < 0) continue;  // a pin itself, or no pin reachable
        t.pin[i] = t.from[i];
        t.rest[i] = static_cast<float>(t.dist[i] * (1.0 + static_cast<double>(kTetherSlack)));
        ++t.count;
    }
    t.reach = t.rest;
}

// A particle's label with nothing holding it up: a pin its own, any other none.
void clear_label(Tethers& t, const std::vector<float>& inv_mass, int i) {
    const bool pin = inv_mass[i] == 0.0f;
    t.dist[i] = pin ? 0.0 : -1.0;
    t.from[i] = pin ? i : -1;
}

// Particle j's label is what an arc from a neighbour with a smaller label gives it (or a pin's own).
bool held(const Graph& g, const Tethers& t, const std::vector<float>& inv_mass, int j) {
    if (inv_mass[j] == 0.0f && t.dist[j] == 0.0 && t.from[j] == j) return true;
    for (int e = g.begin[j]; e < g.end[j]; ++e) {
        const auto [i, rest] = g.edges[e];
        if (t.dist[i] < 0.0 || t.from[i] != t.from[j] || t.dist[i] >= t.dist[j]) continue;
        if (t.dist[i] + static_cast<double>(rest) == t.dist[j]) return true;
    }
    return false;
}

}  // namespace

Tethers build_tethers(int n, const std::vector<DistanceConstraint>& constraints, const std::vector<float>& inv_mass) {
    Tethers t;
    t.pin.assign(n, -1);
    t.rest.assign(n, 0.0f);
    if (n <= 0 || inv_mass.size() != static_cast<size_t>(n)) return t;
    if (std::find(inv_mass.begin(), inv_mass.end(), 0.0f) == inv_mass.end()) return t;  // no pin: no graph
    t.graph = make_graph(n, constraints);
    const Graph& g = t.graph;
    t.dist.assign(n, -1.0);  // -1: not reached yet
    t.from.assign(n, -1);
    Queue queue;
    for (int i = 0; i < n; ++i)
        if (inv_mass[i] == 0.0f) {
            clear_label(t, inv_mass, i);
            queue.emplace(0.0, i, i);
        }
    settle(g, t, queue);
    finish(t, inv_mass);
    return t;
}

Tethers repair_tethers(Tethers old, const std::vector<int>& source, const std::vector<int>& changed,
                       const std::vector<DistanceConstraint>& constraints, const std::vector<float>& inv_mass) {
    const int n = static_cast<int>(source.size());
    if (old.dist.empty() || inv_mass.size() != source.size()) return build_tethers(n, constraints, inv_mass);
    Tethers t;
    t.pin.assign(n, -1);
    t.rest.assign(n, 0.0f);
    t.dist.resize(n);
    t.from.resize(n);
    for (int i = 0; i < n; ++i) {  // old particles keep their labels, copies take their source's
        const int s = source[i];
        if (s < 0 || static_cast<size_t>(s) >= old.dist.size()) return build_tethers(n, constraints, inv_mass);
        t.dist[i] = old.dist[s];
        t.from[i] = old.from[s];
        if (s != i && inv_mass[i] == 0.0f) clear_label(t, inv_mass, i);  // a pin's copy is a pin of its own
    }
    t.graph = torn_graph(std::move(old.graph), old.dist.size(), n, changed, constraints);
    const Graph& g = t.graph;
    // Smallest label first, so whatever held a label up is settled before it: a label no arc
    // holds any more is cleared, and the neighbours it may have held become suspects.
    std::vector<char> seen(n, 0), cleared(n, 0);
    Queue suspects;
    auto suspect = [&](int i) {
        if (seen[i] || t.dist[i] < 0.0) return;
        seen[i] = 1;
        suspects.emplace(t.dist[i], t.from[i], i);
    };
    for (int i : changed) suspect(i);
    while (!suspects.empty()) {
        const auto [d, pin, j] = suspects.top();
        suspects.pop();
        if (held(g, t, inv_mass, j)) continue;
        clear_label(t, inv_mass, j);
        cleared[j] = 1;
        for (int e = g.begin[j]; e < g.end[j]; ++e) {
            const auto [k, rest] = g.edges[e];
            if (t.from[k] == pin && t.dist[k] == d + static_cast<double>(rest)) suspect(k);
        }
    }
    // The Dijkstra again from what borders the change: the changed particles, the cleared ones
    // and their neighbours, with the labels they hold now.
    Queue queue;
    std::vector<char> queued(n, 0);
    auto push = [&](int i) {
        if (queued[i] || t.dist[i] < 0.0) return;
        queued[i] = 1;
        queue.emplace(t.dist[i], t.from[i], i);
    };
    for (int i : changed) push(i);
    for (int j = 0; j < n; ++j) {
        if (!cleared[j]) continue;
        push(j);
        for (int e = g.begin[j]; e < g.end[j]; ++e) push(g.edges[e].first);
    }
    settle(g, t, queue);
    finish(t, inv_mass);
    return t;
}

void tether_reach(Tethers& t, const std::vector<Vec3>& x) {
    t.reach = t.rest;
    if (x.size() != t.pin.size()) return;
    for (size_t i = 0; i < x.size(); ++i) {
        if (t.pin[i] < 0) continue;
        const float len = length(x[i] - x[t.pin[i]]);
        if (len > t.rest[i]) t.reach[i] = len;
    }
}

bool HandedReach::pending(const std::vector<float>& now_w, std::vector<float>& out) const {
    if (reach.empty()) return false;
    if (!pins_differ(w, now_w)) out = reach;
    return true;
}

void settle_reach(Tethers& t, const std::vector<Vec3>& x, const std::vector<float>& built_w, HandedReach& handed) {
    if (handed.reach.size() == t.pin.size() && !pins_differ(handed.w, built_w)) t.reach = std::move(handed.reach);
    else tether_reach(t, x);
    handed = HandedReach{};
}

bool tethers_outlast_tear(const std::vector<float>& built_w, const std::vector<float>& w,
                          const std::vector<float>& torn_w, const std::vector<int>& source) {
    if (pins_differ(w, built_w) || source.size() != torn_w.size()) return false;
    for (size_t i = 0; i < source.size(); ++i) {
        const int s = source[i];
        if (s < 0 || static_cast<size_t>(s) >= built_w.size() || (torn_w[i] == 0.0f) != (built_w[s] == 0.0f))
            return false;
    }
    return true;
}

bool pins_differ(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return true;
    for (size_t i = 0; i < a.size(); ++i)
        if ((a[i] == 0.0f) != (b[i] == 0.0f)) return true;
    return false;
}

int tethered_particles(const ClothModel& model, const std::vector<float>& inv_mass) {
    return build_tethers(model.num_particles(), model.constraints, inv_mass).count;
}

}  // namespace drape
