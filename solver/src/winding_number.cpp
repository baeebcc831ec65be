// Generalized winding numbers: the exact sum and its dipole tree (winding_number.h).
#include "winding_number.h"

#include <algorithm>
#include <cmath>

namespace drape {

namespace {
constexpr double kInvFourPi = 0.25 / 3.14159265358979323846;
constexpr int kLeafTriangles = 8;

double norm(D3 a) { return std::sqrt(dot(a, a)); }
D3 centroid(const std::array<D3, 3>& t) { return (t[0] + t[1] + t[2]) * (1.0 / 3.0); }
}  // namespace

double triangle_solid_angle(D3 p, D3 a, D3 b, D3 c) {
    const D3 u = a - p, v = b - p, w = c - p;
    const double lu = norm(u), lv = norm(v), lw = norm(w);
    const double num = dot(u, cross(v, w));
    const double den = lu * lv * lw + dot(u, v) * lw + dot(v, w) * lu + dot(w, u) * lv;
    return 2.0 * std::atan2(num, den);
}

WindingNumber::WindingNumber(std::vector<std::array<D3, 3>> triangles, double beta)
    : tri_(std::move(triangles)), beta_(beta) {
    if (!tri_.empty()) build(0, static_cast<int>(tri_.size()));
}

// Median split on the longest extent of the centroids, as the distance tree does.
int WindingNumber::build(int first, int count) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Box3 centres;
    D3 weighted, area_normal;
    double area = 0.0;
    for (int i = first; i < first + count; ++i) {
        const D3 n = cross(tri_[i][1] - tri_[i][0], tri_[i][2] - tri_[i][0]) * 0.5;
        const double a = norm(n);
        const D3 c = centroid(tri_[i]);
        centres.add(c);
        weighted = weighted + c * a;
        area_normal = area_normal + n;
        area += a;
    }
    Node node;
    node.centre = area > 0.0 ? weighted * (1.0 / area) : centroid(tri_[first]);
    node.area_normal = area_normal;
    for (int i = first; i < first + count; ++i)
        for (const D3& v : tri_[i]) node.radius = std::max(node.radius, norm(v - node.centre));
    if (count <= kLeafTriangles) {
        node.first = first;
        node.count = count;
        nodes_[id] = node;
        return id;
    }
    const D3 ext = centres.hi - centres.lo;
    const int k = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    const int mid = first + count / 2;
    std::nth_element(tri_.begin() + first, tri_.begin() + mid, tri_.begin() + first + count,
                     [k](const std::array<D3, 3>& a, const std::array<D3, 3>& b) {
                         return axis(a[0] + a[1] + a[2], k) < axis(b[0] + b[1] + b[2], k);
                     });
    node.left = build(first, mid - first);
    node.right = build(mid, first + count - mid);
    nodes_[id] = node;
    return id;
}

double WindingNumber::exact(D3 p) const {
    double sum = 0.0;
    for (const std::array<D3, 3>& t : tri_) sum += triangle_solid_angle(p, t[0], t[1], t[2]);
    return sum * kInvFourPi;
}

double WindingNumber::fast(D3 p) const {
    if (nodes_.empty()) return 0.0;
    double angle = 0.0, dipoles = 0.0;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        const D3 r = n.centre - p;
        const double d2 = dot(r, r);
        if (d2 > beta_ * beta_ * n.radius * n.radius) {
            // Far: the node's triangles as one dipole, n . r / |r|^3 (4 pi w of a small patch).
            dipoles += dot(n.area_normal, r) / (d2 * std::sqrt(d2));
            continue;
        }
        if (n.left < 0) {
            for (int i = n.first; i < n.first + n.count; ++i)
                angle += triangle_solid_angle(p, tri_[i][0], tri_[i][1], tri_[i][2]);
            continue;
        }
        stack[top++] = n.right;
        stack[top++] = n.left;
    }
    return (angle + dipoles) * kInvFourPi;
}

}  // namespace drape
