#include "render/strain_view.h"

#include <algorithm>
#include <cmath>

#include "render/renderer.h"

namespace drape {

const std::array<std::array<float, 3>, kStrainStops> kStrainStopRgb = {{
    {0.08f, 0.16f, 0.55f},  // 0: dark blue
    {0.10f, 0.62f, 0.88f},  // cyan
    {0.25f, 0.78f, 0.30f},  // green
    {0.96f, 0.84f, 0.15f},  // yellow
    {0.86f, 0.12f, 0.10f},  // the range and above: red
}};

Rgb strain_color(float t) {
    // Written as the shader's ramp() is: the same float operations, so the legend and the cloth agree.
    const float s = std::clamp(std::isnan(t) ? 1.0f : t, 0.0f, 1.0f) * static_cast<float>(kStrainStops - 1);
    const int i = std::min(static_cast<int>(s), kStrainStops - 2);
    const float f = s - static_cast<float>(i);
    const auto& a = kStrainStopRgb[i];
    const auto& b = kStrainStopRgb[i + 1];
    return Rgb{a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f};
}

std::vector<float> triangle_rest_lengths(const std::vector<Vec3>& rest, const std::vector<Triangle>& tris) {
    std::vector<float> out(tris.size() * 3);
    for (size_t t = 0; t < tris.size(); ++t)
        for (int k = 0; k < 3; ++k) out[t * 3 + k] = length(rest[tris[t].v[(k + 1) % 3]] - rest[tris[t].v[k]]);
    return out;
}

float triangle_strain(const std::vector<Vec3>& x, const Triangle& t, const float* rest3) {
    float s = 0.0f;
    for (int k = 0; k < 3; ++k) {
        const float l0 = rest3[k];
        if (l0 > 0.0f) s = std::max(s, std::fabs(length(x[t.v[(k + 1) % 3]] - x[t.v[k]]) - l0) / l0);
    }
    return s;
}

}  // namespace drape
