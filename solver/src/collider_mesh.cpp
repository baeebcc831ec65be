// Collider meshes: welding a polygon soup, the exact distance queries (a bounding-volume
// hierarchy over the triangles; inside by the generalized winding number, ray parity kept
// for checks) and the signed distance field sampled from them at load.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "collider_topology.h"
#include "drape/collision.h"
#include "drape/tunables.h"
#include "dvec3.h"
#include "winding_number.h"

namespace drape {

namespace {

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

// A median-split BVH over the mesh's triangles with area (zero-area ones are left out).
struct TriangleBvh {
    struct Node {
        Box3 box;
        int left = -1, right = -1;  // children, or -1 for a leaf
        int first = 0, count = 0;   // leaf: triangles tri_[first .. first + count)
    };
    struct Tri {
        std::array<D3, 3> p;
        int id;  // index in the mesh's triangle list
        const D3& operator[](int k) const { return p[k]; }
    };
    std::vector<Tri> tri_;
    std::vector<Node> nodes_;

    explicit TriangleBvh(const ColliderMesh& m) {
        for (size_t i = 0; i < m.triangles.size(); ++i) {
            const Triangle& t = m.triangles[i];
            const std::array<D3, 3> p{d3(m.vertices[t.v[0]]), d3(m.vertices[t.v[1]]), d3(m.vertices[t.v[2]])};
            const D3 n = cross(p[1] - p[0], p[2] - p[0]);
            if (dot(n, n) > 0.0) tri_.push_back({p, static_cast<int>(i)});
        }
        if (!tri_.empty()) build(0, static_cast<int>(tri_.size()));
    }

    std::vector<std::array<D3, 3>> soup() const {
        std::vector<std::array<D3, 3>> out;
        out.reserve(tri_.size());
        for (const Tri& t : tri_) out.push_back(t.p);
        return out;
    }

    int build(int first, int count) {
        const int id = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        Box3 box, centres;
        for (int i = first; i < first + count; ++i) {
            for (const D3& p : tri_[i].p) box.add(p);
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
                         [k](const Tri& a, const Tri& b) {
                             return axis(a[0] + a[1] + a[2], k) < axis(b[0] + b[1] + b[2], k);
                         });
        const int l = build(first, mid - first);
        const int r = build(mid, first + count - mid);
        nodes_[id].left = l;
        nodes_[id].right = r;
        return id;
    }

    // Squared distance to the nearest triangle; `nearest`: its mesh index (-1 if none).
    double distance2(D3 p, int* nearest = nullptr) const {
        double best = 1e300;
        if (nearest) *nearest = -1;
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
                    const double d2 = dot(d, d);
                    if (d2 < best && nearest) *nearest = tri_[i].id;
                    best = std::min(best, d2);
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
    bool inside_by_parity(D3 p) const {
        static const D3 dirs[3] = {{1.0, 0.000123457, 0.000234568}, {0.000345679, 1.0, 0.000456791},
                                   {0.000567913, 0.000679135, 1.0}};
        int votes = 0;
        for (const D3& d : dirs) votes += crossings(p, d) & 1;
        return votes >= 2;
    }
};

// The distance tree and the winding number of the same triangles.
struct MeshQueries {
    TriangleBvh bvh;
    WindingNumber winding;
    explicit MeshQueries(const ColliderMesh& m) : bvh(m), winding(bvh.soup(), kWindingBeta) {}
    bool inside(D3 p, bool exact) const { return (exact ? winding.exact(p) : winding.fast(p)) >= 0.5; }
};

}  // namespace

struct MeshDistance::Impl : MeshQueries {
    using MeshQueries::MeshQueries;
};

MeshDistance::MeshDistance(const ColliderMesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {}
MeshDistance::~MeshDistance() = default;
float MeshDistance::distance(Vec3 p) const { return static_cast<float>(std::sqrt(impl_->bvh.distance2(d3(p)))); }
bool MeshDistance::inside(Vec3 p) const { return impl_->inside(d3(p), false); }
double MeshDistance::winding_number(Vec3 p) const { return impl_->winding.fast(d3(p)); }
double MeshDistance::exact_winding_number(Vec3 p) const { return impl_->winding.exact(d3(p)); }
bool MeshDistance::inside_by_ray_parity(Vec3 p) const { return impl_->bvh.inside_by_parity(d3(p)); }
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


D3 node_point(const SdfGrid& g, int i, int j, int k) {
    return D3{g.origin.x + static_cast<double>(i) * g.cell, g.origin.y + static_cast<double>(j) * g.cell,
              g.origin.z + static_cast<double>(k) * g.cell};
}

// Closed pieces only: unsigned distance at every node, then the sign row by row along x: two
// neighbouring nodes whose empty balls (radius = their distance) overlap have no surface
// between them and share a sign (the winding number changes only across the surface); only
// where they do not (near the surface) is the winding number evaluated.
void sample_closed(SdfGrid& g, const MeshQueries& q, bool exact) {
#pragma omp parallel for schedule(dynamic, 1)
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j) {
            float* row = &g.values[static_cast<size_t>(g.nx) * (j + static_cast<size_t>(g.ny) * k)];
            double prev_d = -1.0;
            bool prev_in = false;
            for (int i = 0; i < g.nx; ++i) {
                const D3 p = node_point(g, i, j, k);
                const double d = std::sqrt(q.bvh.distance2(p));
                const bool in = prev_d + d > 1.001 * g.cell ? prev_in : q.inside(p, exact);
                row[i] = static_cast<float>(in ? -d : d);
                prev_d = d;
                prev_in = in;
            }
        }
}

// With open pieces the winding number also changes across their holes, away from the surface,
// so it is evaluated at every node. An open piece that no inside node more than half a cell
// away is nearest to encloses nothing (beside a sheet w comes within rounding of 0.5, and a
// lens thinner than a cell on a curved sheet's hollow side is the sheet): a thin sheet, whose
// field is the unsigned distance less kSheetShellCells (tunables.h says why) on both sides.
// Returns how many pieces are sheets.
int sample_open(SdfGrid& g, const MeshQueries& q, bool exact, const SurfaceReport& report) {
    std::vector<int> nearest(g.values.size(), -1);  // piece of the nearest triangle
#pragma omp parallel for schedule(dynamic, 1)
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j) {
            const size_t row = static_cast<size_t>(g.nx) * (j + static_cast<size_t>(g.ny) * k);
            for (int i = 0; i < g.nx; ++i) {
                const D3 p = node_point(g, i, j, k);
                int tri = -1;
                const double d = std::sqrt(q.bvh.distance2(p, &tri));
                const bool in = q.inside(p, exact);
                g.values[row + i] = static_cast<float>(in ? -d : d);
                nearest[row + i] = tri >= 0 ? report.component[tri] : -1;
            }
        }
    std::vector<char> sheet(report.open);
    for (size_t n = 0; n < nearest.size(); ++n)
        if (g.values[n] < -0.5f * g.cell && nearest[n] >= 0) sheet[nearest[n]] = 0;
    const float shell = kSheetShellCells * g.cell;
    for (size_t n = 0; n < nearest.size(); ++n)
        if (nearest[n] >= 0 && sheet[nearest[n]]) g.values[n] = std::fabs(g.values[n]) - shell;
    int sheets = 0;
    for (char s : sheet) sheets += s;
    return sheets;
}

// The grid around the mesh: "" or why it is refused (too large).
std::string size_grid(ColliderMesh& m, const ColliderMeshOptions& options) {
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
        return buf;
    }
    SdfGrid& g = m.sdf;
    g.cell = cell;
    g.origin = Vec3{m.min.x - pad, m.min.y - pad, m.min.z - pad};
    g.nx = static_cast<int>(nd[0]);
    g.ny = static_cast<int>(nd[1]);
    g.nz = static_cast<int>(nd[2]);
    g.values.assign(static_cast<size_t>(g.nx) * g.ny * static_cast<size_t>(g.nz), 0.0f);
    return "";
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
    err = size_grid(m, options);
    if (!err.empty()) return R::failure(err);

    const SurfaceReport report = orient_surface(m.vertices, m.triangles);
    const MeshQueries queries(m);
    int sheets = 0;
    if (report.open_components == 0) sample_closed(m.sdf, queries, options.exact_winding);
    else sheets = sample_open(m.sdf, queries, options.exact_winding, report);
    const std::string found = describe_surface(report, sheets);
    if (warnings && !found.empty()) warnings->push_back(found);
    if (flat > 0 && warnings)
        warnings->push_back(std::to_string(flat) + " degenerate faces (zero area) ignored in the distance field");
    return m;
}

}  // namespace drape
