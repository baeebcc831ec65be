// Collider meshes: welding and checking a polygon soup, the exact distance queries (a
// bounding-volume hierarchy over the triangles, ray parity for inside) and the signed
// distance field sampled from them at load.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <unordered_map>

#include "drape/collision.h"
#include "drape/tunables.h"

namespace drape {

namespace {

struct D3 {
    double x = 0, y = 0, z = 0;
};
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
D3 d3(Vec3 v) { return {v.x, v.y, v.z}; }
double axis(D3 a, int k) { return k == 0 ? a.x : (k == 1 ? a.y : a.z); }

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
D3 closest_on_triangle(D3 p, D3 a, D3 b, D3 c) {
    const D3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const D3 bp = p - b;
    const double d3v = dot(ab, bp), d4 = dot(ac, bp);
    if (d3v >= 0 && d4 <= d3v) return b;
    const double vc = d1 * d4 - d3v * d2;
    if (vc <= 0 && d1 >= 0 && d3v <= 0) return a + ab * (d1 / (d1 - d3v));
    const D3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    const double va = d3v * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3v) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3v) / ((d4 - d3v) + (d5 - d6)));
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Box3 {
    D3 lo{1e300, 1e300, 1e300};
    D3 hi{-1e300, -1e300, -1e300};
    void add(D3 p) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    double dist2(D3 p) const {
        double s = 0;
        for (int k = 0; k < 3; ++k) {
            const double v = axis(p, k), l = axis(lo, k), h = axis(hi, k);
            const double e = v < l ? l - v : (v > h ? v - h : 0.0);
            s += e * e;
        }
        return s;
    }
    // Slab test for the ray o + t d, t > 0 (inv: 1 / d per axis).
    bool hit(D3 o, D3 inv) const {
        double t0 = 0.0, t1 = 1e300;
        for (int k = 0; k < 3; ++k) {
            double a = (axis(lo, k) - axis(o, k)) * axis(inv, k), b = (axis(hi, k) - axis(o, k)) * axis(inv, k);
            if (a > b) std::swap(a, b);
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
        }
        return t0 <= t1;
    }
};

// A median-split BVH over the mesh's triangles with area (zero-area ones are left out).
struct TriangleBvh {
    struct Node {
        Box3 box;
        int left = -1, right = -1;  // children, or -1 for a leaf
        int first = 0, count = 0;   // leaf: triangles tri_[first .. first + count)
    };
    std::vector<std::array<D3, 3>> tri_;
    std::vector<Node> nodes_;

    explicit TriangleBvh(const ColliderMesh& m) {
        for (const Triangle& t : m.triangles) {
            const std::array<D3, 3> p{d3(m.vertices[t.v[0]]), d3(m.vertices[t.v[1]]), d3(m.vertices[t.v[2]])};
            const D3 n = cross(p[1] - p[0], p[2] - p[0]);
            if (dot(n, n) > 0.0) tri_.push_back(p);
        }
        if (!tri_.empty()) build(0, static_cast<int>(tri_.size()));
    }

    int build(int first, int count) {
        const int id = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        Box3 box, centres;
        for (int i = first; i < first + count; ++i) {
            for (const D3& p : tri_[i]) box.add(p);
            centres.add((tri_[i][0] + tri_[i][1] + tri_[i][2]) * (1.0 / 3.0));
        }
        nodes_[id].box = box;
        if (count <= 4) {
            nodes_[id].first = first;
            nodes_[id].count = count;
            return id;
        }
        const D3 ext = centres.hi - centres.lo;
        const int k = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        const int mid = first + count / 2;
        std::nth_element(tri_.begin() + first, tri_.begin() + mid, tri_.begin() + first + count,
                         [k](const std::array<D3, 3>& a, const std::array<D3, 3>& b) {
                             return axis(a[0] + a[1] + a[2], k) < axis(b[0] + b[1] + b[2], k);
                         });
        const int l = build(first, mid - first);
        const int r = build(mid, first + count - mid);
        nodes_[id].left = l;
        nodes_[id].right = r;
        return id;
    }

    double distance2(D3 p) const {
        double best = 1e300;
        if (nodes_.empty()) return best;
        int stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& n = nodes_[stack[--top]];
            if (n.box.dist2(p) >= best) continue;
            if (n.left < 0) {
                for (int i = n.first; i < n.first + n.count; ++i) {
                    const D3 d = p - closest_on_triangle(p, tri_[i][0], tri_[i][1], tri_[i][2]);
                    best = std::min(best, dot(d, d));
                }
                continue;
            }
            const double dl = nodes_[n.left].box.dist2(p), dr = nodes_[n.right].box.dist2(p);
            // Nearer child on top of the stack.
            if (dl < dr) { stack[top++] = n.right; stack[top++] = n.left; }
            else { stack[top++] = n.left; stack[top++] = n.right; }
        }
        return best;
    }

    // Crossings of the ray p + t dir (t > 0) with the triangles (Moller-Trumbore).
    int crossings(D3 p, D3 dir) const {
        if (nodes_.empty()) return 0;
        const D3 inv{1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z};
        int hits = 0;
        int stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& n = nodes_[stack[--top]];
            if (!n.box.hit(p, inv)) continue;
            if (n.left >= 0) {
                stack[top++] = n.left;
                stack[top++] = n.right;
                continue;
            }
            for (int i = n.first; i < n.first + n.count; ++i) {
                const D3 e1 = tri_[i][1] - tri_[i][0], e2 = tri_[i][2] - tri_[i][0];
                const D3 h = cross(dir, e2);
                const double a = dot(e1, h);
                if (a == 0.0) continue;
                const double f = 1.0 / a;
                const D3 s = p - tri_[i][0];
                const double u = f * dot(s, h);
                if (u < 0.0 || u > 1.0) continue;
                const D3 q = cross(s, e1);
                const double v = f * dot(dir, q);
                if (v < 0.0 || u + v > 1.0) continue;
                if (f * dot(e2, q) > 0.0) ++hits;
            }
        }
        return hits;
    }

    // Majority of three rays in skewed directions: a ray grazing an edge or a vertex (and
    // so counting a crossing twice or not at all) is outvoted by the other two.
    bool inside(D3 p) const {
        static const D3 dirs[3] = {{1.0, 0.000123457, 0.000234568}, {0.000345679, 1.0, 0.000456791},
                                   {0.000567913, 0.000679135, 1.0}};
        int votes = 0;
        for (const D3& d : dirs) votes += crossings(p, d) & 1;
        return votes >= 2;
    }
};

}  // namespace

struct MeshDistance::Impl : TriangleBvh {
    using TriangleBvh::TriangleBvh;
};

MeshDistance::MeshDistance(const ColliderMesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {}
MeshDistance::~MeshDistance() = default;
float MeshDistance::distance(Vec3 p) const { return static_cast<float>(std::sqrt(impl_->distance2(d3(p)))); }
bool MeshDistance::inside(Vec3 p) const { return impl_->inside(d3(p)); }
float MeshDistance::signed_distance(Vec3 p) const {
    const float d = distance(p);
    return inside(p) ? -d : d;
}

namespace {

std::string fmt_bytes(double b) {
    char buf[64];
    if (b >= 1024.0 * 1024.0 * 1024.0) std::snprintf(buf, sizeof buf, "%.1f GiB", b / (1024.0 * 1024.0 * 1024.0));
    else std::snprintf(buf, sizeof buf, "%.1f MiB", b / (1024.0 * 1024.0));
    return buf;
}

std::string fmt_point(Vec3 p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", static_cast<double>(p.x), static_cast<double>(p.y),
                  static_cast<double>(p.z));
    return buf;
}

// Every edge in exactly two triangles. "" or the message.
std::string check_closed(const ColliderMesh& m, std::vector<std::string>* warnings) {
    std::map<std::pair<int, int>, int> undirected;
    std::map<std::pair<int, int>, int> directed;
    for (const Triangle& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t.v[k], b = t.v[(k + 1) % 3];
            ++undirected[{std::min(a, b), std::max(a, b)}];
            ++directed[{a, b}];
        }
    long long open = 0, over = 0;
    std::pair<int, int> first{-1, -1};
    for (const auto& [e, n] : undirected) {
        if (n == 2) continue;
        (n == 1 ? open : over) += 1;
        if (first.first < 0) first = e;
    }
    if (open > 0 || over > 0)
        return "the surface is not closed: " + std::to_string(open) + " edges belong to one face only and " +
               std::to_string(over) + " to more than two (first between " + fmt_point(m.vertices[first.first]) +
               " and " + fmt_point(m.vertices[first.second]) + "); a collider must be watertight";
    long long flipped = 0;
    for (const auto& [e, n] : directed) flipped += n > 1 ? 1 : 0;
    if (flipped > 0 && warnings)
        warnings->push_back("faces are not consistently oriented (" + std::to_string(flipped) +
                            " edges run the same way in both faces): inside is still found by ray parity");
    return "";
}

// Welds equal positions, fans the polygons, drops faces that repeat a vertex.
std::string weld_and_fan(const std::vector<Vec3>& vertices, const std::vector<std::vector<int>>& faces, float scale,
                         ColliderMesh& m, std::vector<std::string>* warnings) {
    std::map<std::array<uint32_t, 3>, int> index;
    std::vector<int> remap(vertices.size(), -1);
    for (size_t i = 0; i < vertices.size(); ++i) {
        const Vec3 p{vertices[i].x * scale, vertices[i].y * scale, vertices[i].z * scale};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return "vertex " + std::to_string(i + 1) + " has a non-finite coordinate";
        std::array<uint32_t, 3> key;
        std::memcpy(key.data(), &p, sizeof key);
        auto [it, fresh] = index.emplace(key, static_cast<int>(m.vertices.size()));
        if (fresh) m.vertices.push_back(p);
        remap[i] = it->second;
    }
    long long repeated = 0;
    for (const std::vector<int>& f : faces) {
        for (int v : f)
            if (v < 0 || static_cast<size_t>(v) >= vertices.size()) return "a face uses a vertex that does not exist";
        for (size_t k = 1; k + 1 < f.size(); ++k) {
            Triangle t;
            t.v[0] = remap[f[0]];
            t.v[1] = remap[f[k]];
            t.v[2] = remap[f[k + 1]];
            if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[0] == t.v[2]) { ++repeated; continue; }
            m.triangles.push_back(t);
        }
    }
    if (repeated > 0 && warnings)
        warnings->push_back(std::to_string(repeated) + " degenerate faces (a repeated vertex) dropped");
    if (m.triangles.empty()) return "no faces with three distinct vertices";
    return "";
}


// Unsigned distance at every node, then the sign row by row along x: two neighbouring nodes
// whose empty balls (radius = their distance) overlap have no surface between them and share
// a sign; only where they do not (near the surface) is the sign found by casting rays.
void sample_sdf(ColliderMesh& m) {
    SdfGrid& g = m.sdf;
    const TriangleBvh bvh(m);
    auto node = [&](int i, int j, int k) {
        return D3{g.origin.x + static_cast<double>(i) * g.cell, g.origin.y + static_cast<double>(j) * g.cell,
                  g.origin.z + static_cast<double>(k) * g.cell};
    };
#pragma omp parallel for schedule(dynamic, 1)
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j) {
            float* row = &g.values[static_cast<size_t>(g.nx) * (j + static_cast<size_t>(g.ny) * k)];
            double prev_d = -1.0;
            bool prev_in = false;
            for (int i = 0; i < g.nx; ++i) {
                const D3 p = node(i, j, k);
                const double d = std::sqrt(bvh.distance2(p));
                const bool in = prev_d + d > 1.001 * g.cell ? prev_in : bvh.inside(p);
                row[i] = static_cast<float>(in ? -d : d);
                prev_d = d;
                prev_in = in;
            }
        }
}
}  // namespace

Result<ColliderMesh> build_collider_mesh(const std::vector<Vec3>& vertices, const std::vector<std::vector<int>>& faces,
                                         const ColliderMeshOptions& options, std::vector<std::string>* warnings) {
    using R = Result<ColliderMesh>;
    if (!std::isfinite(options.scale) || !(options.scale > 0.0f)) return R::failure("the collider scale must be > 0");
    if (!std::isfinite(options.cell) || options.cell < 0.0f)
        return R::failure("the SDF cell size must be finite and >= 0 (0 = automatic)");
    ColliderMesh m;
    std::string err = weld_and_fan(vertices, faces, options.scale, m, warnings);
    if (err.empty()) err = check_closed(m, warnings);
    if (!err.empty()) return R::failure(err);

    long long flat = 0;
    m.min = m.max = m.vertices[0];
    for (const Vec3& p : m.vertices) {
        m.min = Vec3{std::min(m.min.x, p.x), std::min(m.min.y, p.y), std::min(m.min.z, p.z)};
        m.max = Vec3{std::max(m.max.x, p.x), std::max(m.max.y, p.y), std::max(m.max.z, p.z)};
    }
    for (const Triangle& t : m.triangles) {
        const D3 n = cross(d3(m.vertices[t.v[1]]) - d3(m.vertices[t.v[0]]), d3(m.vertices[t.v[2]]) - d3(m.vertices[t.v[0]]));
        flat += dot(n, n) > 0.0 ? 0 : 1;
    }
    if (flat == static_cast<long long>(m.triangles.size())) return R::failure("every face has zero area");
    if (flat > 0 && warnings)
        warnings->push_back(std::to_string(flat) + " degenerate faces (zero area) ignored in the distance field");

    const Vec3 ext = m.max - m.min;
    const float largest = std::max(ext.x, std::max(ext.y, ext.z));
    const float cell = options.cell > 0.0f ? options.cell : largest / static_cast<float>(kSdfDefaultCells);
    const float pad = static_cast<float>(kSdfPadCells) * cell;
    const double nd[3] = {std::ceil((ext.x + 2.0 * pad) / cell) + 1.0, std::ceil((ext.y + 2.0 * pad) / cell) + 1.0,
                          std::ceil((ext.z + 2.0 * pad) / cell) + 1.0};
    const double bytes = nd[0] * nd[1] * nd[2] * 4.0;
    const long long limit = options.max_sdf_bytes > 0 ? options.max_sdf_bytes : kMaxSdfBytes;
    if (!(bytes <= static_cast<double>(limit))) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "the signed distance field would need %s (%.0f x %.0f x %.0f nodes of %g m), above the %s "
                      "limit: choose a coarser cell",
                      fmt_bytes(bytes).c_str(), nd[0], nd[1], nd[2], static_cast<double>(cell),
                      fmt_bytes(static_cast<double>(limit)).c_str());
        return R::failure(buf);
    }
    SdfGrid& g = m.sdf;
    g.cell = cell;
    g.origin = Vec3{m.min.x - pad, m.min.y - pad, m.min.z - pad};
    g.nx = static_cast<int>(nd[0]);
    g.ny = static_cast<int>(nd[1]);
    g.nz = static_cast<int>(nd[2]);
    g.values.assign(static_cast<size_t>(g.nx) * g.ny * static_cast<size_t>(g.nz), 0.0f);
    sample_sdf(m);
    return m;
}

}  // namespace drape
