// What every kernel file shares about launching: programmatic dependent launch (sm_90) and one
// checked cudaLaunchKernelEx.
#pragma once

#include <cuda_runtime.h>

#include "cuda/cuda_util.h"

namespace drape {
namespace cuda {

// Programmatic dependent launch (sm_90): a kernel lets the next one start launching at once,
// reads what no earlier kernel writes (constraints, plan arrays), then waits for the previous
// grid to finish before touching particles. Both are no-ops in a launch without the attribute.

/// Lets the next kernel of the stream start launching.
__device__ __forceinline__ void pdl_launch_dependents() {
#if defined(__CUDA_ARCH__) && __CUDA_ARCH__ >= 900
    asm volatile("griddepcontrol.launch_dependents;" ::: "memory");
#endif
}
/// Waits until the previous kernel of the stream has finished and its writes are visible.
__device__ __forceinline__ void pdl_wait() {
#if defined(__CUDA_ARCH__) && __CUDA_ARCH__ >= 900
    asm volatile("griddepcontrol.wait;" ::: "memory");
#endif
}

/// Launches `kernel` on `blocks` x `threads` with `smem` bytes of dynamic shared memory, as a
/// programmatic dependent launch if `pdl`; a failed launch throws naming `name`.
template <class... Params, class... Args>
void launch_kernel(void (*kernel)(Params...), int blocks, int threads, size_t smem, bool pdl, cudaStream_t stream,
                   const char* name, Args... args) {
    cudaLaunchConfig_t cfg{};
    cfg.gridDim = dim3(blocks);
    cfg.blockDim = dim3(threads);
    cfg.dynamicSmemBytes = smem;
    cfg.stream = stream;
    cudaLaunchAttribute attr{};
    attr.id = cudaLaunchAttributeProgrammaticStreamSerialization;
    attr.val.programmaticStreamSerializationAllowed = 1;
    cfg.attrs = pdl ? &attr : nullptr;
    cfg.numAttrs = pdl ? 1 : 0;
    check(cudaLaunchKernelEx(&cfg, kernel, args...), name, __FILE__, __LINE__);
    check(cudaGetLastError(), name, __FILE__, __LINE__);
}

}  // namespace cuda
}  // namespace drape
