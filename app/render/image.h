// RGBA8 images for screenshots and their files: PNG or JPEG by the name's extension, written
// atomically (temp file, then rename).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drape/atomic_file.h"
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

/// The image formats files are written in.
enum class ImageFormat { Png, Jpeg };

/// The format a file name asks for: .png, or .jpg / .jpeg (any case). Fails with one line for
/// any other name, so no file ever holds bytes of a format its name does not say.
Result<ImageFormat> image_format_for(const std::string& path);

/// Encodes the image in the format its name asks for (image_format_for; JPEG at quality 95,
/// alpha dropped) and writes it through an AtomicFile: readers never see a half-written file,
/// and on failure nothing is left behind; out of memory while encoding throws OutOfMemory.
Status write_image_atomic(const std::string& path, const Image& img);

/// Writes PNG whatever the name (tests' diff images and goldens); out of memory as above.
Status write_png_atomic(const std::string& path, const Image& img);

}  // namespace drape
