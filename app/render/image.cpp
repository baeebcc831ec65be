// PNG and JPEG writing through stb (linked as -lstb, which carries the implementations).
#include "render/image.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <cstring>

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

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* p = static_cast<const uint8_t*>(data);
    out->insert(out->end(), p, p + size);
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
    std::vector<uint8_t> bytes;
    bytes.reserve(img.rgba.size() / 4);
    const int ok = format == ImageFormat::Png
                       ? stbi_write_png_to_func(append_bytes, &bytes, img.width, img.height, 4, img.rgba.data(),
                                                img.width * 4)
                       : stbi_write_jpg_to_func(append_bytes, &bytes, img.width, img.height, 4, img.rgba.data(),
                                                kJpegQuality);
    if (!ok || bytes.empty()) return Status::failure("cannot encode " + path);
    AtomicFile f(path);
    f.write(bytes.data(), bytes.size());
    return f.commit();
}

}  // namespace

Result<ImageFormat> image_format_for(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    return Result<ImageFormat>::failure("cannot tell the image format of '" + path +
                                        "': name it .png or .jpg (a folder for a sequence ends in /)");
}

Status write_image_atomic(const std::string& path, const Image& img) {
    Result<ImageFormat> format = image_format_for(path);
    if (!format) return Status::failure(format.error());
    return write_encoded(path, img, format.value());
}

Status write_png_atomic(const std::string& path, const Image& img) { return write_encoded(path, img, ImageFormat::Png); }

}  // namespace drape
