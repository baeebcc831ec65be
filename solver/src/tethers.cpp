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

// The constraint graph as adjacency lists sorted by neighbour: (neighbour, rest length). A
// pair joined by several constraints keeps its shortest.
struct Graph {
    std::vector<int32_t> offsets;
    std::vector<std::pair<int32_t, float>> edges;
};

Graph make_graph(int n, const std::vector<DistanceConstraint>& constraints) {
    std::vector<std::tuple<int32_t, int32_t, float>> arcs;
    arcs.reserve(2 * constraints.size());
    for (const DistanceConstraint& c : constraints) {
        if (c.a < 0 || c.b < 0 || c.a >= n || c.b >= n || c.a == c.b || !(c.rest >= 0.0f)) continue;
        arcs.emplace_back(c.a, c.b, c.rest);
        arcs.emplace_back(c.b, c.a, c.rest);
    }
    std::sort(arcs.begin(), arcs.end());  // by particle, neighbour, then the shortest rest first
    Graph g;
    g.offsets.assign(n + 1, 0);
    for (size_t k = 0; k < arcs.size(); ++k) {
        const auto [a, b, rest] = arcs[k];
        if (k > 0 && std::get<0>(arcs[k - 1]) == a && std::get<1>(arcs[k - 1]) == b) continue;
        g.edges.emplace_back(b, rest);
        ++g.offsets[a + 1];
    }
    for (int i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
    return g;
}

// A queue entry: the tentative distance, the pin it comes from, the particle. Popped smallest
// first in this order, which is the tie-break common/tethers.h promises.
using Entry = std::tuple<double, int32_t, int32_t>;

}  // namespace

Tethers build_tethers(int n, const std::vector<DistanceConstraint>& constraints, const std::vector<float>& inv_mass) {
    Tethers t;
    t.pin.assign(n, -1);
    t.rest.assign(n, 0.0f);
    if (n <= 0 || inv_mass.size() != static_cast<size_t>(n)) return t;
    if (std::find(inv_mass.begin(), inv_mass.end(), 0.0f) == inv_mass.end()) return t;  // no pin: no graph
    const Graph g = make_graph(n, constraints);
    std::vector<double> dist(n, -1.0);  // -1: not reached yet
    std::vector<int32_t> from(n, -1);
    std::vector<char> done(n, 0);
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (int i = 0; i < n; ++i)
        if (inv_mass[i] == 0.0f) {
            dist[i] = 0.0;
            from[i] = i;
            queue.emplace(0.0, i, i);
        }
    while (!queue.empty()) {
        const auto [d, pin, i] = queue.top();
        queue.pop();
        if (done[i]) continue;
        done[i] = 1;
        for (int e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
            const auto [j, rest] = g.edges[e];
            const double nd = d + static_cast<double>(rest);
            if (done[j]) continue;
            if (dist[j] >= 0.0 && (nd > dist[j] || (nd == dist[j] && pin >= from[j]))) continue;
            dist[j] = nd;
            from[j] = pin;
            queue.emplace(nd, pin, j);
        }
    }
    for (int i = 0; i < n; ++i) {
        if (inv_mass[i] == 0.0f || from[i] < 0) continue;  // a pin itself, or no pin reachable
        t.pin[i] = from[i];
        t.rest[i] = static_cast<float>(dist[i] * (1.0 + static_cast<double>(kTetherSlack)));
        ++t.count;
    }
    t.reach = t.rest;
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
