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

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

}  // namespace

uint64_t frame_memory_bytes(int width, int height, int bytes_per_pixel) {
    const uint64_t pixels = static_cast<uint64_t>(std::max(width, 0)) * static_cast<uint64_t>(std::max(height, 0));
    return pixels * static_cast<uint64_t>(std::max(bytes_per_pixel, 0)) + kRendererBaseBytes +
           rasterizer_threads() * kRendererBytesPerThread;
}

Status check_frame_memory(int width, int height, int bytes_per_pixel, const std::string& what) {
    const uint64_t bytes = frame_memory_bytes(width, height, bytes_per_pixel);
    // mmap, not malloc: a malloc/free pair whose memory is never used may be optimized away.
    void* p = bytes <= SIZE_MAX ? mmap(nullptr, static_cast<size_t>(bytes), PROT_READ | PROT_WRITE,
                                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0)
                                : MAP_FAILED;
    if (p != MAP_FAILED) {
        munmap(p, static_cast<size_t>(bytes));
        return Status::success();
    }
    std::string limit;
    struct rlimit as {};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
        limit = " (address space limited to " + mib(as.rlim_cur) + ")";
    return Status::failure("out of memory: " + what + " needs about " + mib(bytes) +
                           " for its frame and the renderer, which cannot be allocated now" + limit);
}

}  // namespace drape
