// Cluster kernel (Hopper, sm_90+): a small cloth lives in the distributed shared memory of
// one thread-block cluster for whole frames. Block r owns particles [r*S, (r+1)*S) (S a power
// of two) in its shared memory; constraints reach any particle through the cluster's shared
// window; stages are separated by the hardware cluster barrier instead of a grid-wide one.
// Same per-item functions, same order, so the same bits as every other variant.
#include <cooperative_groups.h>

#include "cuda/cuda_kernels.h"
#include "cuda/cuda_ops.cuh"
#include "cuda/cuda_util.h"

namespace cg = cooperative_groups;

namespace drape {
namespace cuda {
namespace {

__global__ void __launch_bounds__(kClusterBlock, 1) k_cluster(PersistentArgs a, int shift) {
#if defined(__CUDA_ARCH__) && __CUDA_ARCH__ >= 900
    extern __shared__ float4 smem[];
    cg::cluster_group cluster = cg::this_cluster();
    const int S = 1 << shift;
    const int mask = S - 1;
    const int rank = static_cast<int>(cluster.block_rank());
    const int blocks = static_cast<int>(cluster.num_blocks());
    float4* xs = smem;
    float4* vs = smem + S;
    float4* ps = smem + 2 * S;
    const DeviceView& d = a.d;
    const int base = rank * S;
    const int own = min(S, d.num_particles - base);
    for (int i = threadIdx.x; i < own; i += blockDim.x) {
        xs[i] = d.x[base + i];
        vs[i] = d.v[base + i];
        ps[i] = d.prev[base + i];
    }
    cluster.sync();
    auto X = [&](int p) { return cluster.map_shared_rank(xs, p >> shift) + (p & mask); };
    const int t = rank * blockDim.x + threadIdx.x;
    const int stride = blocks * blockDim.x;
    for (int f = 0; f < a.frames; ++f) {
        for (int s = 0; s < a.substeps; ++s) {
            const bool fold = s > 0;  // the frame's last velocity is finished before the normals
            for (int i = threadIdx.x; i < own; i += blockDim.x) integrate_at(a.c, xs + i, vs + i, ps + i, fold);
            cluster.sync();
            for (int p = 0; p < a.num_passes; ++p) {
                const DevicePass pass = a.passes[p];
                if (pass.independent) {
                    for (int k = pass.begin + t; k < pass.end; k += stride) {
                        const DistanceConstraint con = load_constraint(d.cons, k);
                        independent_at(a.c, con, X(con.a), X(con.b));
                    }
                } else {
                    for (int k = pass.begin + t; k < pass.end; k += stride) {
                        const DistanceConstraint con = load_constraint(d.cons, k);
                        d.g[k] = jacobi_correction_at(a.c, con, X(con.a), X(con.b));
                    }
                    cluster.sync();  // release/acquire at cluster scope: g is visible to all
                    for (int i = threadIdx.x; i < own; i += blockDim.x)
                        jacobi_rate_at(a.c, pass.offsets, pass.entries, d.g, base + i, d.rate);
                    cluster.sync();  // and so are the rates
                    for (int i = threadIdx.x; i < own; i += blockDim.x)
                        jacobi_gather_at(d, pass.offsets, pass.entries, base + i, xs + i);
                }
                cluster.sync();
            }
        }
        for (int i = threadIdx.x; i < own; i += blockDim.x) velocity_at(a.c, xs + i, vs + i, ps + i);
        cluster.sync();  // normals read the neighbours' finished positions
        for (int i = threadIdx.x; i < own; i += blockDim.x) d.normals[base + i] = vertex_normal(d, base + i, X);
        cluster.sync();  // no block may leave (or move on) while others read its particles
    }
    for (int i = threadIdx.x; i < own; i += blockDim.x) {
        d.x[base + i] = xs[i];
        d.v[base + i] = vs[i];
        d.prev[base + i] = ps[i];
    }
#endif
}

}  // namespace

bool cluster_config(int device, int num_particles, ClusterConfig* out, std::string* why) {
    int major = 0;
    CUDA_CHECK(cudaDeviceGetAttribute(&major, cudaDevAttrComputeCapabilityMajor, device));
    if (major < 9) {
        if (why) *why = "thread-block clusters need compute capability 9.0";
        return false;
    }
    int smem_optin = 0;
    CUDA_CHECK(cudaDeviceGetAttribute(&smem_optin, cudaDevAttrMaxSharedMemoryPerBlockOptin, device));
    for (int max_blocks : {16, 8}) {
        int shift = 0;
        while ((1 << shift) * max_blocks < num_particles) ++shift;
        const int S = 1 << shift;
        const int blocks = (num_particles + S - 1) / S;
        const size_t smem = 3 * sizeof(float4) * static_cast<size_t>(S);
        if (smem > static_cast<size_t>(smem_optin)) continue;
        if (max_blocks > 8 &&
            cudaFuncSetAttribute(k_cluster, cudaFuncAttributeNonPortableClusterSizeAllowed, 1) != cudaSuccess) {
            cudaGetLastError();
            continue;
        }
        CUDA_CHECK(cudaFuncSetAttribute(k_cluster, cudaFuncAttributeMaxDynamicSharedMemorySize,
                                        static_cast<int>(smem)));
        cudaLaunchConfig_t cfg{};
        cudaLaunchAttribute attr{};
        attr.id = cudaLaunchAttributeClusterDimension;
        attr.val.clusterDim.x = blocks;
        attr.val.clusterDim.y = 1;
        attr.val.clusterDim.z = 1;
        cfg.gridDim = dim3(blocks);
        cfg.blockDim = dim3(kClusterBlock);
        cfg.dynamicSmemBytes = smem;
        cfg.attrs = &attr;
        cfg.numAttrs = 1;
        int clusters = 0;
        if (cudaOccupancyMaxActiveClusters(&clusters, k_cluster, &cfg) != cudaSuccess || clusters < 1) {
            cudaGetLastError();
            continue;
        }
        out->shift = shift;
        out->blocks = blocks;
        out->smem_bytes = smem;
        return true;
    }
    if (why) *why = "the cloth does not fit one cluster's shared memory";
    return false;
}

void launch_cluster(const PersistentArgs& args, const ClusterConfig& config, cudaStream_t stream) {
    if (args.frames <= 0) return;
    cudaLaunchConfig_t cfg{};
    cudaLaunchAttribute attr{};
    attr.id = cudaLaunchAttributeClusterDimension;
    attr.val.clusterDim.x = config.blocks;
    attr.val.clusterDim.y = 1;
    attr.val.clusterDim.z = 1;
    cfg.gridDim = dim3(config.blocks);
    cfg.blockDim = dim3(kClusterBlock);
    cfg.dynamicSmemBytes = config.smem_bytes;
    cfg.stream = stream;
    cfg.attrs = &attr;
    cfg.numAttrs = 1;
    CUDA_CHECK(cudaLaunchKernelEx(&cfg, k_cluster, args, config.shift));
    CUDA_CHECK_LAUNCH("k_cluster");
}

}  // namespace cuda
}  // namespace drape
