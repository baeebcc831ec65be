// What the screenshot and UI tests do with images: read PNGs, compare with a golden under the
// one tolerance policy, and the "not blank" statistics of the window smoke test.
#pragma once

#include <string>

#include "drape/result.h"
#include "render/image.h"

namespace drape {

/// Reads a PNG (any channel count, converted to RGBA8).
Result<Image> read_png(const std::string& path);

/// The golden-image comparison policy, in one place.
struct CompareTolerance {
    /// Largest per-channel difference (0..255) that still counts as the same pixel.
    int channel = 2;
    /// Largest fraction of pixels allowed to differ by more than `channel`.
    double max_fraction = 0.001;
};
/// The tolerance every screenshot test uses (see image.cpp for why these numbers).
CompareTolerance golden_tolerance();

/// What a comparison found.
struct CompareResult {
    bool same_size = false;      ///< dimensions agree (if not, nothing else is compared)
    long long differing = 0;     ///< pixels with some channel off by more than the tolerance
    long long total = 0;         ///< pixels compared
    int max_channel_diff = 0;    ///< largest channel difference seen
    bool pass = false;           ///< within the tolerance
    Image diff;                  ///< differing pixels red over a dimmed grey copy of `expected`
};
/// Compares `actual` with `expected` under `tol`; builds the diff image.
CompareResult compare_images(const Image& expected, const Image& actual, const CompareTolerance& tol);

/// Summary statistics used by the "not blank" checks.
struct ImageStats {
    double luma_variance = 0.0;  ///< variance of the luma over all pixels (0..255 scale)
    long long near_color = 0;    ///< pixels whose colour is near the probe colour's hue
};
/// Luma variance, and how many pixels have the chromaticity of `probe` (r, g, b in 0..1):
/// same hue direction at any brightness (lit or in shade), saturated enough to not be grey.
ImageStats image_stats(const Image& img, const float probe[3]);

}  // namespace drape
