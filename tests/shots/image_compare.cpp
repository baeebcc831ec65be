// Reading PNGs (stb) and the golden comparison policy of the screenshot and UI tests.
#include "image_compare.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace drape {

Result<Image> read_png(const std::string& path) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data) {
        const char* why = stbi_failure_reason();
        return Result<Image>::failure("cannot read image " + path + ": " + (why ? why : "unknown"));
    }
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
    stbi_image_free(data);
    return img;
}

CompareTolerance golden_tolerance() {
    // Why these numbers: llvmpipe on one Mesa build is bitwise reproducible (checked: two
    // processes, any LP_NUM_THREADS), so on the CI image the goldens match exactly. The slack is
    // for another Mesa/LLVM build rounding differently: shading off by 1-2 LSB everywhere (the
    // channel tolerance) and a few triangle-edge pixels covered differently (the fraction). It
    // stays tight enough to fail on real changes: the cloth moving by one pixel changes its
    // whole silhouette, which is several times 0.1% of a 320x240 shot, and a changed panel label
    // changes hundreds of text pixels by far more than 2 levels.
    CompareTolerance t;
    t.channel = 2;
    t.max_fraction = 0.001;
    return t;
}

CompareResult compare_images(const Image& expected, const Image& actual, const CompareTolerance& tol) {
    CompareResult r;
    r.same_size = expected.width == actual.width && expected.height == actual.height &&
                  expected.rgba.size() == actual.rgba.size();
    if (!r.same_size) return r;
    r.total = static_cast<long long>(expected.width) * expected.height;
    r.diff.width = expected.width;
    r.diff.height = expected.height;
    r.diff.rgba.resize(expected.rgba.size());
    for (long long i = 0; i < r.total; ++i) {
        const uint8_t* e = &expected.rgba[i * 4];
        const uint8_t* a = &actual.rgba[i * 4];
        int d = 0;
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(e[c]) - int(a[c])));
        r.max_channel_diff = std::max(r.max_channel_diff, d);
        uint8_t* o = &r.diff.rgba[i * 4];
        if (d > tol.channel) {
            ++r.differing;
            o[0] = 255; o[1] = 0; o[2] = 0;
        } else {
            // Dimmed grey context so the red differences stand out.
            const uint8_t g = static_cast<uint8_t>((e[0] * 77 + e[1] * 150 + e[2] * 29) >> 10);
            o[0] = o[1] = o[2] = g;
        }
        o[3] = 255;
    }
    r.pass = static_cast<double>(r.differing) <= tol.max_fraction * static_cast<double>(r.total);
    return r;
}

ImageStats image_stats(const Image& img, const float probe[3]) {
    ImageStats s;
    const long long n = static_cast<long long>(img.width) * img.height;
    if (n == 0) return s;
    const double ps = double(probe[0]) + probe[1] + probe[2];
    const double pc[3] = {probe[0] / ps, probe[1] / ps, probe[2] / ps};
    double sum = 0.0, sum2 = 0.0;
    for (long long i = 0; i < n; ++i) {
        const uint8_t* p = &img.rgba[i * 4];
        const double luma = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
        sum += luma;
        sum2 += luma * luma;
        const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
        const double t = double(p[0]) + p[1] + p[2];
        if (mx - mn < 24 || t <= 0.0) continue;  // grey: the ground, the sphere, the panels
        const double dc = std::fabs(p[0] / t - pc[0]) + std::fabs(p[1] / t - pc[1]) +
                          std::fabs(p[2] / t - pc[2]);
        if (dc < 0.06) ++s.near_color;
    }
    const double mean = sum / double(n);
    s.luma_variance = std::max(0.0, sum2 / double(n) - mean * mean);
    return s;
}

}  // namespace drape
