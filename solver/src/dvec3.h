// Double-precision points for the collider mesh build (welding, distances, winding numbers):
// the SDF is sampled once at load, so exactness matters more than speed there.
#pragma once

#include <algorithm>

#include "drape/math.h"

namespace drape {

/// A point or vector in double precision.
struct D3 {
    double x = 0, y = 0, z = 0;
};
inline D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline D3 d3(Vec3 v) { return {v.x, v.y, v.z}; }
/// Component k (0 = x, 1 = y, 2 = z).
inline double axis(D3 a, int k) { return k == 0 ? a.x : (k == 1 ? a.y : a.z); }

/// An axis-aligned box in double precision (empty until a point is added).
struct Box3 {
    D3 lo{1e300, 1e300, 1e300};
    D3 hi{-1e300, -1e300, -1e300};
    void add(D3 p) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    /// Squared distance from p to the box (0 inside).
    double dist2(D3 p) const {
        double s = 0;
        for (int k = 0; k < 3; ++k) {
            const double v = axis(p, k), l = axis(lo, k), h = axis(hi, k);
            const double e = v < l ? l - v : (v > h ? v - h : 0.0);
            s += e * e;
        }
        return s;
    }
    /// Slab test for the ray o + t d, t > 0 (inv: 1 / d per axis).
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

}  // namespace drape
