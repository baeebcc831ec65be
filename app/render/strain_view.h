// The strain view: each drawn triangle painted flat by its stretch, the largest |l - l0| / l0
// of its three edges (l0 their rest length), on one colour scale from 0 to a settable range.
// The scale is described once here: the renderer's geometry shader takes these stops as
// uniforms, and the legend (app/viewer) and the tests read them from here.
#pragma once

#include <array>
#include <vector>

#include "drape/model.h"

namespace drape {

struct Rgb;

/// The colour scale's stops, evenly spaced from strain 0 (first) to the range (last): dark
/// blue, cyan, green, yellow, red; above the range stays red.
constexpr int kStrainStops = 5;
/// The stops as r, g, b in 0..1.
extern const std::array<std::array<float, 3>, kStrainStops> kStrainStopRgb;

/// The strain view's range at start (fraction, 0.05 = 5 %): woven cloth stretches a few % at
/// most, so red says "visibly overstretched". On the seed's scene after 60 frames the stretch
/// constraints' mean is 0.34 % in coloring and 1.1 % in Jacobi (docs/BENCHMARKS.md, "Strain
/// view"): on this scale one is dark blue, the other cyan and green, told apart at a glance.
constexpr float kDefaultStrainRange = 0.05f;
/// The range's bounds (fraction) for the legend's slider and `drape shot --strain-range`.
constexpr float kMinStrainRange = 0.001f;
/// Upper bound of the range (fraction): 100 %.
constexpr float kMaxStrainRange = 1.0f;

/// The scale's colour at `t` = strain / range, clamped to 0..1, linear between the stops (what
/// the shader computes).
Rgb strain_color(float t);

/// Rest length of each triangle's edges v0-v1, v1-v2, v2-v0 (3 per triangle), from `rest`.
std::vector<float> triangle_rest_lengths(const std::vector<Vec3>& rest, const std::vector<Triangle>& tris);

/// A triangle's strain: the largest |l - l0| / l0 of its edges at positions `x` (an edge of rest
/// length 0 counts nothing). `rest3` holds its three rest lengths.
float triangle_strain(const std::vector<Vec3>& x, const Triangle& t, const float* rest3);

}  // namespace drape
