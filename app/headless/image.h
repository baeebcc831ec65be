// RGBA8 images for screenshots: PNG read/write (atomic: temp file then rename) and the one
// comparison policy the golden-image tests use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drape/result.h"

namespace drape {

/// An 8-bit RGBA image, rows top to bottom (the PNG order, not GL's).
struct Image {
    int width = 0;                 ///< pixels
    int height = 0;                ///< pixels
    std::vector<uint8_t> rgba;     ///< width * height * 4 bytes

    /// Pointer to the pixel at (x, y), y counted from the top.
    const uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

/// Reverses the row order in place (glReadPixels gives rows bottom-up).
void flip_rows(Image& img);

/// Checks that `path` can be written (its directory exists and accepts a new file) without
/// leaving anything behind. Fails with one line naming the path and the cause.
Status check_writable(const std::string& path);

/// Encodes the image as PNG and writes it to a temporary file next to `path`, then renames it
/// over `path`: readers never see a half-written file. On failure nothing is left behind.
Status write_png_atomic(const std::string& path, const Image& img);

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
