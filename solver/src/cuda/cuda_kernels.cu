// Per-stage kernels: one thread per particle or per constraint, one launch per stage.
#include "cuda/cuda_kernels.h"
#include "cuda/cuda_launch.cuh"
#include "cuda/cuda_ops.cuh"
#include "cuda/cuda_util.h"

namespace drape {
namespace cuda {
namespace {

int blocks_for(int n) { return (n + kBlock - 1) / kBlock; }

// Launches `kernel` on `blocks` x kBlock threads, as a programmatic dependent launch if `pdl`.
template <class... Params, class... Args>
void launch(void (*kernel)(Params...), int blocks, bool pdl, cudaStream_t stream, const char* name,
            Args... args) {
    launch_kernel(kernel, blocks, kBlock, 0, pdl, stream, name, args...);
}

__global__ void __launch_bounds__(kBlock) k_integrate(DeviceView d, SubstepConsts c, int fold) {
    pdl_launch_dependents();
    pdl_wait();
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < d.num_particles) integrate_item(d, c, i, fold != 0);
}

__global__ void __launch_bounds__(kBlock) k_velocity(DeviceView d, SubstepConsts c) {
    pdl_launch_dependents();
    pdl_wait();
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < d.num_particles) velocity_item(d, c, i);
}

__global__ void __launch_bounds__(kBlock) k_independent(DeviceView d, SubstepConsts c, int begin, int end) {
    pdl_launch_dependents();
    int k = begin + blockIdx.x * blockDim.x + threadIdx.x;
    DistanceConstraint con{};
    if (k < end) con = load_constraint(d.cons, k);
    pdl_wait();
    if (k < end) independent_at(c, con, d.x + con.a, d.x + con.b);
}

__global__ void __launch_bounds__(kBlock) k_jacobi_correction(DeviceView d, SubstepConsts c, int begin, int end) {
    pdl_launch_dependents();
    int k = begin + blockIdx.x * blockDim.x + threadIdx.x;
    DistanceConstraint con{};
    if (k < end) con = load_constraint(d.cons, k);
    pdl_wait();
    if (k < end) d.g[k] = jacobi_correction_at(c, con, d.x + con.a, d.x + con.b);
}

__global__ void __launch_bounds__(kBlock) k_jacobi_rate(DeviceView d, SubstepConsts c, const int32_t* offsets,
                                                        const int32_t* entries) {
    pdl_launch_dependents();
    pdl_wait();
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < d.num_particles) jacobi_rate_item(d, c, offsets, entries, i);
}

__global__ void __launch_bounds__(kBlock) k_jacobi_fraction(DeviceView d, int begin, int end) {
    pdl_launch_dependents();
    pdl_wait();
    int k = begin + blockIdx.x * blockDim.x + threadIdx.x;
    if (k < end) jacobi_fraction_item(d, k);
}

__global__ void __launch_bounds__(kBlock) k_jacobi_gather(DeviceView d, const int32_t* offsets, const int32_t* entries) {
    pdl_launch_dependents();
    pdl_wait();
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < d.num_particles) jacobi_gather_item(d, offsets, entries, i);
}

__global__ void __launch_bounds__(kBlock) k_air_triangles(DeviceView d, AirConsts c) {
    pdl_launch_dependents();
    pdl_wait();
    int t = blockIdx.x * blockDim.x + threadIdx.x;
    if (t < d.num_triangles) air_triangle_item(d, c, t);
}

__global__ void __launch_bounds__(kBlock) k_air_particles(DeviceView d, AirConsts c) {
    pdl_launch_dependents();
    pdl_wait();
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < d.num_particles) air_particle_item(d, c, i);
}

__global__ void __launch_bounds__(kBlock) k_attach(DeviceView d, SubstepConsts c, int i) {
    pdl_launch_dependents();
    pdl_wait();
    if (blockIdx.x == 0 && threadIdx.x == 0) attach_item(d, c, i);
}

static_assert(kDashpotChunk == kBlock, "a block sums one chunk of the dashpot");

// One block per chunk: its terms in shared memory, then the tree of dashpot_chunk_level.
__global__ void __launch_bounds__(kBlock) k_dashpot_chunks(DeviceView d) {
    pdl_launch_dependents();
    pdl_wait();
    __shared__ DashpotSum a[kDashpotChunk];
    const int t = threadIdx.x, i = blockIdx.x * kDashpotChunk + t;
    a[t] = i < d.num_particles ? dashpot_term(d.x[i].w, xyz(d.v[i])) : dashpot_zero();
    __syncthreads();
    for (int half = kDashpotChunk / 2; half > 0; half /= 2) {
        if (t < half) dashpot_chunk_level(a, t, half);
        __syncthreads();
    }
    if (t == 0) d.dashpot[blockIdx.x] = a[0];
}

// One thread: the chunks' sums in order, the shift after them (the anchor before Attach moves it).
__global__ void __launch_bounds__(kBlock) k_dashpot_total(DeviceView d, SubstepConsts c, int i) {
    pdl_launch_dependents();
    pdl_wait();
    if (blockIdx.x != 0 || threadIdx.x != 0) return;
    const int chunks = dashpot_chunks(d.num_particles);
    const Vec3 s = dashpot_shift(c, dashpot_total(d.dashpot, chunks), d.x[i].w, xyz(*d.drag_anchor), xyz(d.inputs[1]));
    d.dashpot[chunks] = DashpotSum{s.x, s.y, s.z, 0.0f};
}

__global__ void __launch_bounds__(kBlock) k_dashpot_apply(DeviceView d) {
    pdl_launch_dependents();
    pdl_wait();
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= d.num_particles) return;
    const float4 xi = d.x[i];
    if (xi.w == 0.0f) return;
    const DashpotSum s = d.dashpot[dashpot_chunks(d.num_particles)];
    d.x[i] = with_w(xyz(xi) + Vec3{s.x, s.y, s.z}, xi.w);
}

__global__ void __launch_bounds__(kBlock) k_tether(DeviceView d) {
    pdl_launch_dependents();
    pdl_wait();
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < d.num_particles) tether_item(d, i);
}

__global__ void __launch_bounds__(kBlock) k_normals(DeviceView d) {
    pdl_launch_dependents();
    pdl_wait();
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < d.num_particles) normal_item(d, i);
}

__global__ void __launch_bounds__(kBlock) k_write_vertices(DeviceView d, float* out) {
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= d.num_particles) return;
    float4 x = d.x[i];
    Vec3 n = d.normals[i];
    float* o = out + 6 * static_cast<size_t>(i);
    o[0] = x.x; o[1] = x.y; o[2] = x.z;
    o[3] = n.x; o[4] = n.y; o[5] = n.z;
}

// OR-reduction: a block's threads vote, one thread per block raises the flag. Every writer
// stores the same value, so the result cannot depend on order.
__global__ void __launch_bounds__(kBlock) k_finite(DeviceView d, int* flag) {
    int i = blockIdx.x * blockDim.x + threadIdx.x;
    int bad = 0;
    if (i < d.num_particles) {
        float4 x = d.x[i];
        float4 v = d.v[i];
        bad = !(isfinite(x.x) && isfinite(x.y) && isfinite(x.z) && isfinite(v.x) && isfinite(v.y) && isfinite(v.z));
    }
    if (__syncthreads_or(bad) && threadIdx.x == 0) *flag = 1;
}

}  // namespace

void launch_integrate(const DeviceView& d, const SubstepConsts& c, bool fold_velocity, cudaStream_t stream, bool pdl) {
    if (d.num_particles == 0) return;
    launch(k_integrate, blocks_for(d.num_particles), pdl, stream, "k_integrate", d, c, fold_velocity ? 1 : 0);
}

void launch_velocity(const DeviceView& d, const SubstepConsts& c, cudaStream_t stream, bool pdl) {
    if (d.num_particles == 0) return;
    launch(k_velocity, blocks_for(d.num_particles), pdl, stream, "k_velocity", d, c);
}

void launch_independent(const DeviceView& d, const SubstepConsts& c, int begin, int end, cudaStream_t stream,
                        bool pdl) {
    if (end <= begin) return;
    launch(k_independent, blocks_for(end - begin), pdl, stream, "k_independent", d, c, begin, end);
}

void launch_jacobi(const DeviceView& d, const SubstepConsts& c, int begin, int end, const int32_t* offsets,
                   const int32_t* entries, cudaStream_t stream, bool pdl) {
    if (end <= begin || d.num_particles == 0) return;
    launch(k_jacobi_correction, blocks_for(end - begin), pdl, stream, "k_jacobi_correction", d, c, begin, end);
    launch(k_jacobi_rate, blocks_for(d.num_particles), pdl, stream, "k_jacobi_rate", d, c, offsets, entries);
    launch(k_jacobi_fraction, blocks_for(end - begin), pdl, stream, "k_jacobi_fraction", d, begin, end);
    launch(k_jacobi_gather, blocks_for(d.num_particles), pdl, stream, "k_jacobi_gather", d, offsets, entries);
}

void launch_air(const DeviceView& d, const AirConsts& c, cudaStream_t stream, bool pdl) {
    if (d.num_particles == 0) return;
    if (d.num_triangles > 0)
        launch(k_air_triangles, blocks_for(d.num_triangles), pdl, stream, "k_air_triangles", d, c);
    launch(k_air_particles, blocks_for(d.num_particles), pdl, stream, "k_air_particles", d, c);
}

void launch_attach(const DeviceView& d, const SubstepConsts& c, int i, cudaStream_t stream, bool pdl) {
    if (i < 0 || i >= d.num_particles) return;
    launch(k_attach, 1, pdl, stream, "k_attach", d, c, i);
}

void launch_dashpot(const DeviceView& d, const SubstepConsts& c, int i, cudaStream_t stream, bool pdl) {
    if (i < 0 || i >= d.num_particles || d.dashpot == nullptr) return;
    launch(k_dashpot_chunks, dashpot_chunks(d.num_particles), pdl, stream, "k_dashpot_chunks", d);
    launch(k_dashpot_total, 1, pdl, stream, "k_dashpot_total", d, c, i);
    launch(k_dashpot_apply, blocks_for(d.num_particles), pdl, stream, "k_dashpot_apply", d);
}

void launch_tether(const DeviceView& d, cudaStream_t stream, bool pdl) {
    if (d.num_particles == 0 || d.tether_pin == nullptr) return;
    launch(k_tether, blocks_for(d.num_particles), pdl, stream, "k_tether", d);
}

void launch_normals(const DeviceView& d, cudaStream_t stream, bool pdl) {
    if (d.num_particles == 0) return;
    launch(k_normals, blocks_for(d.num_particles), pdl, stream, "k_normals", d);
}

void launch_write_vertices(const DeviceView& d, float* out, cudaStream_t stream) {
    if (d.num_particles == 0) return;
    k_write_vertices<<<blocks_for(d.num_particles), kBlock, 0, stream>>>(d, out);
    CUDA_CHECK_LAUNCH("k_write_vertices");
}

void launch_finite(const DeviceView& d, int* flag, cudaStream_t stream) {
    CUDA_CHECK(cudaMemsetAsync(flag, 0, sizeof(int), stream));
    if (d.num_particles == 0) return;
    k_finite<<<blocks_for(d.num_particles), kBlock, 0, stream>>>(d, flag);
    CUDA_CHECK_LAUNCH("k_finite");
}

}  // namespace cuda
}  // namespace drape
