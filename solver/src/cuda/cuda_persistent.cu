// Persistent kernel: whole frames in one launch. Every stage is a grid-stride loop over the
// same per-item functions the per-stage kernels use, separated by barriers: __syncthreads
// when one block owns the cloth, a cooperative grid-wide barrier otherwise. This removes the
// launch gap between the ~13 dependent stages of a substep, the wall for small cloths.
#include <cooperative_groups.h>

#include "cuda/cuda_kernels.h"
#include "cuda/cuda_ops.cuh"
#include "cuda/cuda_util.h"

namespace cg = cooperative_groups;

namespace drape {
namespace cuda {
namespace {

template <bool kGrid>
__device__ __forceinline__ void barrier() {
    if constexpr (kGrid) {
        cg::this_grid().sync();  // includes the memory ordering other blocks' reads need
    } else {
        __syncthreads();
    }
}

template <bool kGrid>
__global__ void __launch_bounds__(kPersistentBlock) k_persistent(PersistentArgs a) {
    const int tid = blockIdx.x * blockDim.x + threadIdx.x;
    const int stride = gridDim.x * blockDim.x;
    const DeviceView& d = a.d;
    const int np = d.num_particles;
    for (int f = 0; f < a.frames; ++f) {
        for (int s = 0; s < a.substeps; ++s) {
            // The previous substep's velocity is folded in; a frame's last one is finished
            // before the normals, so every frame ends with a complete state.
            const bool fold = s > 0;
            for (int i = tid; i < np; i += stride) integrate_item(d, a.c, i, fold);
            barrier<kGrid>();
            for (int p = 0; p < a.num_passes; ++p) {
                const DevicePass ps = a.passes[p];
                if (ps.independent) {
                    for (int k = ps.begin + tid; k < ps.end; k += stride) independent_item(d, a.c, k);
                } else {
                    for (int k = ps.begin + tid; k < ps.end; k += stride) jacobi_correction_item(d, a.c, k);
                    barrier<kGrid>();
                    for (int i = tid; i < np; i += stride) jacobi_rate_item(d, a.c, ps.offsets, ps.entries, i);
                    barrier<kGrid>();
                    for (int i = tid; i < np; i += stride) jacobi_gather_item(d, ps.offsets, ps.entries, i);
                }
                barrier<kGrid>();
            }
        }
        for (int i = tid; i < np; i += stride) velocity_item(d, a.c, i);
        barrier<kGrid>();  // normals read the neighbours' finished positions
        for (int i = tid; i < np; i += stride) normal_item(d, i);
        if (f + 1 < a.frames) barrier<kGrid>();
    }
}

}  // namespace

int persistent_max_blocks(int device) {
    int per_sm = 0;
    CUDA_CHECK(cudaOccupancyMaxActiveBlocksPerMultiprocessor(&per_sm, k_persistent<true>, kPersistentBlock, 0));
    int sms = 0;
    CUDA_CHECK(cudaDeviceGetAttribute(&sms, cudaDevAttrMultiProcessorCount, device));
    int coop = 0;
    CUDA_CHECK(cudaDeviceGetAttribute(&coop, cudaDevAttrCooperativeLaunch, device));
    return coop ? per_sm * sms : 1;
}

void launch_persistent(const PersistentArgs& args, int blocks, cudaStream_t stream) {
    if (args.frames <= 0) return;
    if (blocks <= 1) {
        k_persistent<false><<<1, kPersistentBlock, 0, stream>>>(args);
        CUDA_CHECK_LAUNCH("k_persistent<block>");
        return;
    }
    PersistentArgs copy = args;
    void* params[] = {&copy};
    CUDA_CHECK(cudaLaunchCooperativeKernel(reinterpret_cast<const void*>(&k_persistent<true>), dim3(blocks),
                                           dim3(kPersistentBlock), params, 0, stream));
    CUDA_CHECK_LAUNCH("k_persistent<grid>");
}

}  // namespace cuda
}  // namespace drape
