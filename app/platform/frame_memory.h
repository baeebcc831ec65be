// Whether a frame of a given size can be had before anything is built for it. Mesa does not
// check all of its own allocations: a GL context whose buffers do not fit crashes inside
// OSMesa or the driver (a segfault, not an error), so the commands ask first.
#pragma once

#include <cstdint>
#include <string>

#include "drape/result.h"

namespace drape {

/// Bytes per pixel of an off-screen frame: the client colour buffer OSMesa draws into, Mesa's
/// own colour buffer and its 24+8-bit depth/stencil buffer.
constexpr int kOffscreenFrameBytesPerPixel = 12;
/// Bytes per pixel of a window's frame: back buffer, depth/stencil and the copy shown.
constexpr int kWindowFrameBytesPerPixel = 12;
/// Bytes per pixel of a screenshot: the read-back image, stb's filtered rows and the PNG data
/// (at most about as large again when the image does not compress). A `drape shot` of 8192x8192
/// peaked at 5.1 such planes of 4 bytes resident, a viewer screenshot at 4.1 (docs/SANITIZERS.md).
constexpr int kScreenshotBytesPerPixel = 12;

/// The software renderer's own address space beyond the frame: llvmpipe starts two threads per
/// rasterizer thread, each with a stack and a malloc arena (about 68 MiB of address space each);
/// measured 172 MiB with one rasterizer thread, 1116 MiB with eight (docs/SANITIZERS.md).
constexpr uint64_t kRendererBaseBytes = 48ull << 20;
/// See kRendererBaseBytes: per rasterizer thread (LP_NUM_THREADS, else one per core, at most 32).
constexpr uint64_t kRendererBytesPerThread = 144ull << 20;

/// Address space the renderer needs for `width` x `height` at `bytes_per_pixel`.
uint64_t frame_memory_bytes(int width, int height, int bytes_per_pixel);

/// Reserves frame_memory_bytes() (the frame writable, as its buffers will be; the renderer's part
/// as address space, as its threads reserve it) and gives it back.
/// Fails with one line naming `what` (e.g. "--size 8192x8192"), the bytes and any address-space
/// limit when that much cannot be allocated now. The caller exits 3 (out of memory).
Status check_frame_memory(int width, int height, int bytes_per_pixel, const std::string& what);

}  // namespace drape
