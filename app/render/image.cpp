// PNG writing through stb (linked as -lstb, which carries the implementations).
#include "render/image.h"

#include <stb/stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>

#include <sys/stat.h>
#include <unistd.h>

#include "drape/out_of_memory.h"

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

// Temporary name in the same directory as the target, so rename() stays on one file system
// and is atomic; the pid keeps two concurrent writers of one path apart.
std::string temp_name(const std::string& path) {
    return path + ".tmp." + std::to_string(static_cast<long>(getpid()));
}

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* p = static_cast<const uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}

}  // namespace

Status check_writable(const std::string& path) {
    if (path.empty()) return Status::failure("output path is empty");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        return Status::failure("cannot write " + path + ": exists and is not a regular file");
    const std::string tmp = temp_name(path);
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return Status::failure("cannot write " + path + ": " + std::strerror(errno));
    std::fclose(f);
    std::remove(tmp.c_str());
    return Status::success();
}

Status write_png_atomic(const std::string& path, const Image& img) {
    if (img.width <= 0 || img.height <= 0 ||
        img.rgba.size() != static_cast<size_t>(img.width) * img.height * 4)
        return Status::failure("internal: image buffer does not match its size");
    std::vector<uint8_t> png;
    png.reserve(img.rgba.size() / 4);
    // With a valid image stb fails only when its buffers cannot be allocated.
    if (!stbi_write_png_to_func(append_bytes, &png, img.width, img.height, 4, img.rgba.data(),
                                img.width * 4) || png.empty())
        throw OutOfMemory("out of memory encoding the " + std::to_string(img.width) + "x" +
                          std::to_string(img.height) + " PNG for " + path);

    const std::string tmp = temp_name(path);
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return Status::failure("cannot write " + path + ": " + std::strerror(errno));
    const bool wrote = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    const int write_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!wrote || !closed) {
        std::remove(tmp.c_str());
        return Status::failure("cannot write " + path + ": " +
                               std::strerror(wrote ? errno : write_errno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        return Status::failure("cannot write " + path + ": " + std::strerror(e));
    }
    return Status::success();
}

}  // namespace drape
