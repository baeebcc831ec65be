// An off-screen OpenGL 3.3 core context through OSMesa (Mesa's software GL, llvmpipe by
// default): the platform layer of `drape shot` and the UI tests. No display is needed.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drape/result.h"
#include "image.h"

namespace drape {

/// Largest width or height a shot accepts: 8192^2 RGBA is 256 MiB, the most a test or a
/// user sensibly asks of a software renderer (OSMesa's own limit is checked as well).
constexpr int kMaxShotSize = 8192;

/// Owns an OSMesa context and the client-memory colour buffer it renders into.
class OsmesaContext {
public:
    /// Creates a GL 3.3 core context of width x height, makes it current and loads GL through
    /// glad. Fails with one line for sizes outside 1..kMaxShotSize (or OSMesa's limit), for a
    /// Mesa that gives no core 3.3 context, or when the loader finds no GL.
    static Result<std::unique_ptr<OsmesaContext>> create(int width, int height);
    /// Destroys the context.
    ~OsmesaContext();
    /// Not copyable: owns the context and its buffer.
    OsmesaContext(const OsmesaContext&) = delete;
    /// Not copyable.
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    /// Makes this context current on the calling thread again.
    bool make_current();
    /// Finishes rendering and reads the default framebuffer, rows top to bottom, alpha 255.
    Image read_pixels() const;

    /// Width in pixels.
    int width() const { return width_; }
    /// Height in pixels.
    int height() const { return height_; }
    /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
    const std::string& description() const { return description_; }

private:
    OsmesaContext() = default;
    void* ctx_ = nullptr;            // OSMesaContext (kept opaque so GL headers stay out of here)
    std::vector<uint8_t> buffer_;    // colour buffer OSMesa renders into
    int width_ = 0;
    int height_ = 0;
    std::string description_;
};

/// Parses "WxH" (e.g. "320x240"); fails with one line for junk or sizes outside 1..kMaxShotSize.
Result<std::pair<int, int>> parse_size(const std::string& text);

}  // namespace drape
