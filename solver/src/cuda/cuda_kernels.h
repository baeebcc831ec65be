// Kernel launchers of the CUDA backend (host-callable, defined in cuda_kernels.cu). Every
// launcher enqueues on `stream` and checks the launch; none synchronises. `pdl` makes the
// launch a programmatic dependent launch (sm_90): it may start while the previous kernel
// drains, loads its constraints, and waits for that kernel before touching particles.
#pragma once

#include <cuda_runtime.h>

#include <cstdint>

#include "common/air_math.h"
#include "common/constraint_math.h"
#include "common/dashpot_math.h"
#include "common/tethers.h"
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
    Vec3* tri_force = nullptr;          ///< air: per-triangle vertex force (scratch)
    const float4* inputs = nullptr;     ///< FrameInputs: [0] the wind, [1] the drag target (xyz)
    float4* drag_anchor = nullptr;      ///< FrameInputs::anchor (xyz), moved on by the drag stage
    const int32_t* tether_pin = nullptr;  ///< tethers: per particle its pin, -1 none (common/tethers.h)
    const float* tether_rest = nullptr;   ///< tethers: per particle its rest distance (m)
    float* tether_reach = nullptr;        ///< tethers: per particle its reach (m), tightened by the stage
    /// The drag's dashpot: a sum per chunk of kDashpotChunk particles, then the shift (xyz).
    DashpotSum* dashpot = nullptr;
    int num_particles = 0;    ///< particles
    int num_constraints = 0;  ///< constraints
    int num_triangles = 0;    ///< triangles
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
/// One Jacobi pass: terms of [begin, end) into d.g, per-particle rates into d.rate, each
/// term scaled by its fraction, then a per-particle gather over the CSR.
void launch_jacobi(const DeviceView& d, const SubstepConsts& c, int begin, int end, const int32_t* offsets,
                   const int32_t* entries, cudaStream_t stream, bool pdl = false);
/// The air: every triangle's vertex force into d.tri_force, then every free particle moves by
/// its triangles' (ascending).
void launch_air(const DeviceView& d, const AirConsts& c, cudaStream_t stream, bool pdl = false);
/// The drag: its anchor a substep on toward the target d.inputs[1] (drag_anchor_step), then
/// particle `i` toward the anchor (attachment_position).
void launch_attach(const DeviceView& d, const SubstepConsts& c, int i, cudaStream_t stream, bool pdl = false);
/// The drag's dashpot (common/dashpot_math.h) for held particle `i`: each chunk's sum by a
/// block, the chunks' sums and the shift by one thread, then every free particle moved by it.
void launch_dashpot(const DeviceView& d, const SubstepConsts& c, int i, cudaStream_t stream, bool pdl = false);
/// The tethers: every particle with a pin back within its length of it (tether_position).
void launch_tether(const DeviceView& d, cudaStream_t stream, bool pdl = false);
/// Vertex normals by gathering over each vertex's triangles.
void launch_normals(const DeviceView& d, cudaStream_t stream, bool pdl = false);
/// Writes x y z nx ny nz floats per vertex to `out` (device memory).
void launch_write_vertices(const DeviceView& d, float* out, cudaStream_t stream);
/// Sets *flag (device int, zeroed first) to 1 when any position or velocity is not finite.
void launch_finite(const DeviceView& d, int* flag, cudaStream_t stream);

}  // namespace cuda
}  // namespace drape
