// RGBA8 images for screenshots and their PNG files (written atomically: temp file, then rename).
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
};

/// Reverses the row order in place (glReadPixels gives rows bottom-up).
void flip_rows(Image& img);

/// Checks that `path` can be written (its directory exists and accepts a new file) without
/// leaving anything behind. Fails with one line naming the path and the cause.
Status check_writable(const std::string& path);

/// Encodes the image as PNG and writes it to a temporary file next to `path`, then renames it
/// over `path`: readers never see a half-written file. On failure nothing is left behind; out
/// of memory while encoding throws OutOfMemory.
Status write_png_atomic(const std::string& path, const Image& img);

}  // namespace drape
