#include "platform/frame_memory.h"

#include <algorithm>
#include <cstdlib>
#include <thread>

#include <sys/mman.h>
#include <sys/resource.h>

namespace drape {

namespace {

// llvmpipe's rasterizer threads: LP_NUM_THREADS if set, else one per core, at most 32.
uint64_t rasterizer_threads() {
    long n = static_cast<long>(std::thread::hardware_concurrency());
    if (const char* env = std::getenv("LP_NUM_THREADS")) n = std::strtol(env, nullptr, 10);
    return static_cast<uint64_t>(std::clamp(n, 1L, 32L));
}

uint64_t renderer_bytes() { return kRendererBaseBytes + rasterizer_threads() * kRendererBytesPerThread; }

uint64_t frame_bytes(int width, int height, int bytes_per_pixel) {
    return static_cast<uint64_t>(std::max(width, 0)) * static_cast<uint64_t>(std::max(height, 0)) *
           static_cast<uint64_t>(std::max(bytes_per_pixel, 0));
}

// mmap, not malloc: a malloc/free pair whose memory is never used may be optimized away.
void* map(uint64_t bytes, int prot, int flags) {
    if (bytes > SIZE_MAX) return MAP_FAILED;
    return mmap(nullptr, static_cast<size_t>(bytes), prot, MAP_PRIVATE | MAP_ANONYMOUS | flags, -1, 0);
}

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

}  // namespace

uint64_t frame_memory_bytes(int width, int height, int bytes_per_pixel) {
    return frame_bytes(width, height, bytes_per_pixel) + renderer_bytes();
}

Status check_frame_memory(int width, int height, int bytes_per_pixel, const std::string& what) {
    // Held together: the frame as its buffers will be (writable, counted against the commit
    // limit), the renderer's part as its threads take it (address space only, as arenas and
    // stacks reserve it), so a machine with little memory and many cores is not refused.
    const uint64_t frame = frame_bytes(width, height, bytes_per_pixel), renderer = renderer_bytes();
    void* f = map(frame, PROT_READ | PROT_WRITE, 0);
    void* r = f == MAP_FAILED ? MAP_FAILED : map(renderer, PROT_NONE, MAP_NORESERVE);
    if (r != MAP_FAILED) munmap(r, static_cast<size_t>(renderer));
    if (f != MAP_FAILED) munmap(f, static_cast<size_t>(frame));
    if (r != MAP_FAILED) return Status::success();
    std::string limit;
    struct rlimit as {};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
        limit = " (address space limited to " + mib(as.rlim_cur) + ")";
    return Status::failure("out of memory: " + what + " needs about " + mib(frame + renderer) +
                           " for its frame and the renderer, which cannot be allocated now" + limit);
}

}  // namespace drape
