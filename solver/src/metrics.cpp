#include "drape/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace drape {

StretchError stretch_error(const ClothModel& model, const std::vector<Vec3>& x) {
    StretchError e;
    long long count = 0;
    for (const DistanceConstraint& c : model.constraints) {
        if (c.type != ConstraintType::Stretch || !(c.rest > 0.0f)) continue;
        double l = length(x[c.a] - x[c.b]);
        double r = std::fabs(l - c.rest) / c.rest;
        e.mean += r;
        e.max = std::max(e.max, r);
        ++count;
    }
    if (count > 0) e.mean /= static_cast<double>(count);
    return e;
}

double pin_stretch_max(const ClothModel& model, const std::vector<Vec3>& x, const std::vector<float>& inv_mass) {
    double worst = 0.0;
    for (const DistanceConstraint& c : model.constraints) {
        if (c.type != ConstraintType::Stretch || !(c.rest > 0.0f)) continue;
        if (inv_mass[c.a] != 0.0f && inv_mass[c.b] != 0.0f) continue;
        worst = std::max(worst, (static_cast<double>(length(x[c.a] - x[c.b])) - c.rest) / c.rest);
    }
    return worst;
}

PositionStats position_stats(const std::vector<Vec3>& x, const SimParams& params) {
    PositionStats s;
    if (x.empty()) return s;
    s.min_y = x[0].y;
    double sum = 0.0;
    for (const Vec3& p : x) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) s.finite = false;
        s.min_y = std::min(s.min_y, static_cast<double>(p.y));
        sum += p.y;
        if (params.sphere) {
            double depth = params.sphere_radius - length(p - params.sphere_center);
            s.max_sphere_depth = std::max(s.max_sphere_depth, depth);
        }
    }
    s.mean_y = sum / static_cast<double>(x.size());
    return s;
}

uint64_t state_hash(const std::vector<Vec3>& x) {
    uint64_t h = 1469598103934665603ull;
    const unsigned char* bytes = reinterpret_cast<const unsigned char*>(x.data());
    const size_t n = x.size() * sizeof(Vec3);
    for (size_t i = 0; i < n; ++i) {
        h ^= bytes[i];
        h *= 1099511628211ull;
    }
    return h;
}

std::string hash_hex(uint64_t h) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

double max_abs_diff(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    if (a.size() != b.size()) return INFINITY;
    double d = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        d = std::max(d, static_cast<double>(std::fabs(a[i].x - b[i].x)));
        d = std::max(d, static_cast<double>(std::fabs(a[i].y - b[i].y)));
        d = std::max(d, static_cast<double>(std::fabs(a[i].z - b[i].z)));
    }
    return d;
}

}  // namespace drape
