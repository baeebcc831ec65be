// PNG and JPEG writing through stb (linked as -lstb, which carries the implementations).
#include "render/image.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "drape/out_of_memory.h"
#include "drape/printable.h"

namespace drape {

void flip_rows(Image& img) {
    const size_t row = static_cast<size_t>(img.width) * 4;
    std::vector<uint8_t> tmp(row);
    for (int y = 0; y < img.height / 2; ++y) {
        uint8_t* a = &img.rgba[static_cast<size_t>(y) * row];
        uint8_t* b = &img.rgba[static_cast<size_t>(img.height - 1 - y) * row];
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
}

namespace {

// JPEG quality: 95 keeps the cloth's shading gradients free of visible blocks.
constexpr int kJpegQuality = 95;

// The encoded bytes; `full` once they could not all be kept (no exception may cross stb's C).
struct Encoded {
    std::vector<uint8_t> bytes;
    bool full = false;
};

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<Encoded*>(context);
    const auto* p = static_cast<const uint8_t*>(data);
    if (out->full) return;
    try {
        out->bytes.insert(out->bytes.end(), p, p + size);
    } catch (const std::bad_alloc&) {
        out->full = true;
    }
}

std::string lower_extension(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

Status write_encoded(const std::string& path, const Image& img, ImageFormat format) {
    if (img.width <= 0 || img.height <= 0 || img.rgba.size() != static_cast<size_t>(img.width) * img.height * 4)
        return Status::failure("internal: image buffer does not match its size");
    Encoded out;
    out.bytes.reserve(img.rgba.size() / 4);
    const int ok = format == ImageFormat::Png
                       ? stbi_write_png_to_func(append_bytes, &out, img.width, img.height, 4, img.rgba.data(),
                                                img.width * 4)
                       : stbi_write_jpg_to_func(append_bytes, &out, img.width, img.height, 4, img.rgba.data(),
                                                kJpegQuality);
    // With a valid image stb fails only when its own buffers cannot be allocated.
    if (!ok || out.full || out.bytes.empty())
        throw OutOfMemory("out of memory encoding the " + std::to_string(img.width) + "x" +
                          std::to_string(img.height) + " image for " + printable(path, 200));
    AtomicFile f(path);
    f.write(out.bytes.data(), out.bytes.size());
    return f.commit();
}

}  // namespace

Result<ImageFormat> image_format_for(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    return Result<ImageFormat>::failure("cannot tell the image format of " + drape::quoted(path, 200) +
                                        ": name it .png or .jpg (a folder for a sequence ends in /)");
}

Status write_image_atomic(const std::string& path, const Image& img) {
    Result<ImageFormat> format = image_format_for(path);
    if (!format) return Status::failure(format.error());
    return write_encoded(path, img, format.value());
}

Status write_png_atomic(const std::string& path, const Image& img) { return write_encoded(path, img, ImageFormat::Png); }

}  // namespace drape
