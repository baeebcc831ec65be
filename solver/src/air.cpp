// The air's host side: the gusts over time and the cloth's rest area (the per-triangle force
// is common/air_math.h).
#include <cmath>
#include <cstdint>

#include "common/air_math.h"
#include "drape/params.h"

namespace drape {

namespace {

// A value in [-1, 1] for lattice point k of a seed (SplitMix64's finaliser).
double lattice(int seed, int64_t k) {
    uint64_t z = (static_cast<uint64_t>(static_cast<uint32_t>(seed)) << 32) ^ static_cast<uint64_t>(k) ^ 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) / static_cast<double>(1ull << 52) - 1.0;
}

// Value noise: lattice values at the integers, smoothstep between (a C1 curve in [-1, 1]).
double value_noise(int seed, double s) {
    const double k = std::floor(s), f = s - k;
    const double a = lattice(seed, static_cast<int64_t>(k)), b = lattice(seed, static_cast<int64_t>(k) + 1);
    const double t = f * f * (3.0 - 2.0 * f);
    return a + (b - a) * t;
}

}  // namespace

Vec3 wind_at(const AirParams& a, double t) {
    if (a.gust == 0.0f) return a.wind;
    // Two octaves: slow swells and quicker puffs, weights summing to 1 so g stays in [-1, 1].
    const double s = t / a.gust_period;
    const double g = 0.7 * value_noise(a.seed, s) + 0.3 * value_noise(a.seed ^ 0x5bd1e995, 2.7 * s + 0.5);
    const float scale = static_cast<float>(1.0 + a.gust * g);
    return a.wind * scale;
}

double cloth_rest_area(const ClothModel& m) {
    double area = 0.0;
    for (const Triangle& t : m.triangles) {
        const Vec3 p0 = m.positions[t.v[0]], p1 = m.positions[t.v[1]], p2 = m.positions[t.v[2]];
        area += 0.5 * static_cast<double>(length(cross(p1 - p0, p2 - p0)));
    }
    return area;
}

}  // namespace drape
