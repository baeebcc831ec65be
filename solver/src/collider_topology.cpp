// Pieces, edges and orientation of a collider surface (collider_topology.h).
#include "collider_topology.h"

#include <algorithm>
#include <cstdint>

#include "dvec3.h"

namespace drape {

namespace {

struct EdgeUse {
    uint64_t key;  // (smaller vertex << 32) | larger vertex
    int face;
    bool forward;  // the face runs from the smaller vertex to the larger
};

std::vector<EdgeUse> edge_uses(const std::vector<Triangle>& tris) {
    std::vector<EdgeUse> uses;
    uses.reserve(tris.size() * 3);
    for (size_t f = 0; f < tris.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = static_cast<uint32_t>(tris[f].v[k]), b = static_cast<uint32_t>(tris[f].v[(k + 1) % 3]);
            const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
            uses.push_back({key, static_cast<int>(f), a < b});
        }
    std::sort(uses.begin(), uses.end(),
              [](const EdgeUse& x, const EdgeUse& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
    return uses;
}

struct Link {
    int face;
    bool same;  // both faces run the shared edge the same way (one must turn)
};

// Breadth-first over the two-face edges: labels pieces, and `turn` makes neighbours agree.
void label_pieces(const std::vector<std::vector<Link>>& links, SurfaceReport& r, std::vector<char>& turn) {
    const size_t n = links.size();
    r.component.assign(n, -1);
    turn.assign(n, 0);
    std::vector<int> queue;
    for (size_t seed = 0; seed < n; ++seed) {
        if (r.component[seed] >= 0) continue;
        const int id = r.components++;
        r.component[seed] = id;
        queue.assign(1, static_cast<int>(seed));
        for (size_t q = 0; q < queue.size(); ++q) {
            const int f = queue[q];
            for (const Link& l : links[f]) {
                const char want = static_cast<char>(turn[f] ^ (l.same ? 1 : 0));
                if (r.component[l.face] < 0) {
                    r.component[l.face] = id;
                    turn[l.face] = want;
                    queue.push_back(l.face);
                } else if (turn[l.face] != want && l.face > f) {
                    ++r.conflicts;
                }
            }
        }
    }
}

}  // namespace

SurfaceReport orient_surface(const std::vector<Vec3>& vertices, std::vector<Triangle>& tris) {
    SurfaceReport r;
    const std::vector<EdgeUse> uses = edge_uses(tris);
    std::vector<std::vector<Link>> links(tris.size());
    std::vector<std::pair<size_t, size_t>> groups;  // [begin, end) of each edge's uses
    for (size_t i = 0; i < uses.size();) {
        size_t j = i;
        while (j < uses.size() && uses[j].key == uses[i].key) ++j;
        groups.push_back({i, j});
        if (j - i == 1) ++r.open_edges;
        if (j - i > 2) ++r.nonmanifold_edges;
        if (j - i == 2) {
            const bool same = uses[i].forward == uses[i + 1].forward;
            links[uses[i].face].push_back({uses[i + 1].face, same});
            links[uses[i + 1].face].push_back({uses[i].face, same});
        }
        i = j;
    }
    std::vector<char> turn;
    label_pieces(links, r, turn);
    // Open: an edge that an odd number of the piece's own faces use (one, or three of many).
    r.open.assign(r.components, 0);
    for (const auto& [b, e] : groups)
        for (size_t i = b; i < e; ++i) {
            const int c = r.component[uses[i].face];
            size_t mine = 0;
            for (size_t j = b; j < e; ++j) mine += r.component[uses[j].face] == c ? 1 : 0;
            if (mine % 2 == 1) r.open[c] = 1;
        }
    for (char o : r.open) r.open_components += o;
    // Each piece's outside: the sign of its volume about its own centre after the turns.
    std::vector<Box3> box(r.components);
    for (size_t f = 0; f < tris.size(); ++f)
        for (int v : tris[f].v) box[r.component[f]].add(d3(vertices[v]));
    std::vector<double> volume(r.components, 0.0);
    for (size_t f = 0; f < tris.size(); ++f) {
        const int c = r.component[f];
        const D3 o = (box[c].lo + box[c].hi) * 0.5;
        const D3 a = d3(vertices[tris[f].v[0]]) - o, b = d3(vertices[tris[f].v[1]]) - o,
                 d = d3(vertices[tris[f].v[2]]) - o;
        const double v = dot(a, cross(b, d));
        volume[c] += turn[f] ? -v : v;
    }
    for (size_t f = 0; f < tris.size(); ++f) {
        const bool flip = (turn[f] != 0) != (volume[r.component[f]] < 0.0);
        if (!flip) continue;
        std::swap(tris[f].v[1], tris[f].v[2]);
        ++r.turned_faces;
    }
    return r;
}

std::string describe_surface(const SurfaceReport& r, int sheets) {
    if (r.components <= 1 && r.open_edges == 0 && r.nonmanifold_edges == 0 && r.turned_faces == 0) return "";
    const int closed = r.components - r.open_components;
    std::string s = std::to_string(r.components) + (r.components == 1 ? " piece" : " pieces") + " (" +
                    std::to_string(closed) + " closed, " + std::to_string(r.open_components) + " open";
    if (r.open_components > 0)
        s += ": " + std::to_string(sheets) + " thin sheets, two-sided, and " +
             std::to_string(r.open_components - sheets) + " closed across their holes";
    s += "), " + std::to_string(r.open_edges) + " open edges, " + std::to_string(r.nonmanifold_edges) +
         " non-manifold edges, " + std::to_string(r.turned_faces) + " faces turned to match their piece";
    if (r.conflicts > 0) s += " (" + std::to_string(r.conflicts) + " edges one-sided, as on a Moebius strip)";
    return s + "; inside is where the generalized winding number reaches 0.5";
}

}  // namespace drape
