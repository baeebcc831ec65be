// Kernel launchers of the CUDA backend (host-callable, defined in .cu files). Every launcher
// enqueues on `stream` and checks the launch; none synchronises. `pdl` makes the launch a
// programmatic dependent launch (sm_90): it may start while the previous kernel drains and
// waits for it inside, before touching particles.
#pragma once

#include <cuda_runtime.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/constraint_math.h"
#include "drape/model.h"

namespace drape {
namespace cuda {

/// Raw device pointers of one cloth (owned by CudaSolver).
struct DeviceView {
    float4* x = nullptr;      ///< positions xyz, inverse mass in w
    float4* prev = nullptr;   ///< positions at the substep's start (w unused)
    float4* v = nullptr;      ///< velocities (w unused)
    Vec3* normals = nullptr;  ///< vertex normals of the last frame
    JacobiTerm* g = nullptr;  ///< Jacobi terms per plan constraint
    float* rate = nullptr;    ///< Jacobi rates per particle
    const DistanceConstraint* cons = nullptr;  ///< constraints in plan order
    const Triangle* tris = nullptr;            ///< triangles
    const int32_t* vt_offsets = nullptr;       ///< vertex -> triangles CSR offsets
    const int32_t* vt_entries = nullptr;       ///< vertex -> triangles CSR entries (ascending)
    int num_particles = 0;    ///< particles
    int num_constraints = 0;  ///< constraints
};

/// One pass as the persistent kernel reads it from device memory.
struct DevicePass {
    int begin = 0;                       ///< first plan constraint
    int end = 0;                         ///< one past the last
    int independent = 1;                 ///< 1: Gauss-Seidel colour, 0: Jacobi
    const int32_t* offsets = nullptr;    ///< Jacobi: per-particle CSR offsets
    const int32_t* entries = nullptr;    ///< Jacobi: entries 2*plan_position + side
};

/// Threads per block of the per-stage kernels.
constexpr int kBlock = 256;

/// Integrate + collide every particle. With `fold_velocity` the previous substep's velocity
/// v = (x - prev) / dt is computed first (the velocity kernel folded into this one).
void launch_integrate(const DeviceView& d, const SubstepConsts& c, bool fold_velocity, cudaStream_t stream,
                      bool pdl = false);
/// End of a substep for every particle: back onto a surface it was pulled through, then
/// v = (x - prev) / dt (finish_substep).
void launch_velocity(const DeviceView& d, const SubstepConsts& c, cudaStream_t stream, bool pdl = false);
/// One independent pass over plan constraints [begin, end): each thread moves its two particles.
void launch_independent(const DeviceView& d, const SubstepConsts& c, int begin, int end, cudaStream_t stream,
                        bool pdl = false);
/// One Jacobi pass: terms of [begin, end) into d.g, per-particle rates into d.rate, then a
/// per-particle gather over the CSR.
void launch_jacobi(const DeviceView& d, const SubstepConsts& c, int begin, int end, const int32_t* offsets,
                   const int32_t* entries, cudaStream_t stream, bool pdl = false);
/// Vertex normals by gathering over each vertex's triangles.
void launch_normals(const DeviceView& d, cudaStream_t stream, bool pdl = false);
/// Writes x y z nx ny nz floats per vertex to `out` (device memory).
void launch_write_vertices(const DeviceView& d, float* out, cudaStream_t stream);
/// Sets *flag (device int, zeroed first) to 1 when any position or velocity is not finite.
void launch_finite(const DeviceView& d, int* flag, cudaStream_t stream);

/// Persistent kernel arguments: everything for `frames` whole frames in one launch.
struct PersistentArgs {
    DeviceView d;                        ///< the cloth
    SubstepConsts c;                     ///< substep constants
    const DevicePass* passes = nullptr;  ///< device array of the plan's passes
    int num_passes = 0;                  ///< passes
    int substeps = 1;                    ///< substeps per frame
    int frames = 1;                      ///< frames to run
};
/// Threads per block of the persistent kernel.
constexpr int kPersistentBlock = 1024;
/// Largest grid the cooperative persistent kernel can use on `device` (all blocks resident).
int persistent_max_blocks(int device);
/// Runs args.frames frames in one launch. blocks == 1 synchronises with __syncthreads; more
/// blocks use a cooperative launch with grid-wide barriers (blocks <= persistent_max_blocks).
void launch_persistent(const PersistentArgs& args, int blocks, cudaStream_t stream);

/// Threads per block of the cluster kernel.
constexpr int kClusterBlock = 1024;
/// How a cloth is split over one thread-block cluster.
struct ClusterConfig {
    int shift = 0;          ///< block r owns particles [r << shift, (r + 1) << shift)
    int blocks = 0;         ///< blocks in the cluster (the whole grid)
    size_t smem_bytes = 0;  ///< dynamic shared memory per block (x, v, prev of its slice)
};
/// Plans the cluster kernel for a cloth on `device` (sm_90+, up to 16 blocks, the slices in
/// shared memory). False with `why` when it cannot run there.
bool cluster_config(int device, int num_particles, ClusterConfig* out, std::string* why);
/// Runs args.frames frames in one cluster launch.
void launch_cluster(const PersistentArgs& args, const ClusterConfig& config, cudaStream_t stream);

}  // namespace cuda
}  // namespace drape
