// Self-collision and colliders on the GPU. A substep runs:
//   k_moved        the box of displacements since the last rebuild (integer atomics on
//                  ordered keys: min and max are exact in any order)
//   k_cells        (stale) cell, bucket and bucket count of every particle (integer atomics)
//   k_scan_*       (stale) exclusive prefix sums of the bucket counts (integer, deterministic)
//   k_fill         (stale) particles into their buckets (slots by atomics: any order)
//   k_sort_buckets (stale) each bucket sorted ascending: the order the CPU's ordered fill gives
//   k_entry_copies (stale) each entry's cell and position copied next to it
//   k_query        (stale) each particle's contact list (self_query, as on the CPU)
//   k_self_solve   each particle's new position from its contacts (gathered)
//   k_self_apply   positions replaced; the box and the forced flag reset
//   k_colliders    every particle against the colliders
// "(stale)": the kernel runs only when the lists are stale (lists_stale on the box) or a
// rebuild is forced; every such kernel reads the same box, so all of them agree.
// The per-item arithmetic is the CPU's (common/*_math.h), so the bits are the serial backend's.
#include "cuda/cuda_self_collision.h"

#include <algorithm>

#include "cuda/cuda_ops.cuh"
#include "drape/scene_colliders.h"

namespace drape {
namespace cuda {
namespace {

constexpr int kScanBlock = 1024;

int blocks_of(int n, int per) { return (n + per - 1) / per; }

__device__ __forceinline__ const float* floats(const float4* p) { return reinterpret_cast<const float*>(p); }

// flags: [0] forced, [1] rebuilds so far; box: DisplacementBox keys.
__device__ __forceinline__ bool stale(const int* flags, const int32_t* box, const SelfConsts& s) {
    return flags[0] != 0 || lists_stale(box, s);
}

__global__ void __launch_bounds__(kBlock) k_moved(DeviceView d, const float4* built, int32_t* box) {
    __shared__ int32_t part[6][kBlock / 32];
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    DisplacementBox b;
    if (i < d.num_particles) grow_box(b, xyz(d.x[i]), xyz(built[i]));
    const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
    for (int a = 0; a < 6; ++a) {
        int32_t v = b.k[a];
        for (int o = 16; o > 0; o >>= 1) {
            const int32_t u = __shfl_down_sync(0xffffffffu, v, o);
            v = a < 3 ? min(v, u) : max(v, u);
        }
        if (lane == 0) part[a][warp] = v;
    }
    __syncthreads();
    if (threadIdx.x < 6) {
        const int a = threadIdx.x;
        int32_t v = part[a][0];
        for (int w = 1; w < kBlock / 32; ++w) v = a < 3 ? min(v, part[a][w]) : max(v, part[a][w]);
        if (a < 3) atomicMin(&box[a], v);
        else atomicMax(&box[a], v);
    }
}

__global__ void __launch_bounds__(kBlock) k_cells(DeviceView d, SelfConsts s, int32_t* cells, int32_t* bucket_of,
                                                  float4* built, int32_t* counts, const int* flags,
                                                  const int32_t* box) {
    if (!stale(flags, box, s)) return;
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= d.num_particles) return;
    const float4 x = d.x[i];
    const Cell c = cell_of(xyz(x), s.inv_cell);
    cells[3 * i] = c.x;
    cells[3 * i + 1] = c.y;
    cells[3 * i + 2] = c.z;
    const uint32_t b = cell_bucket(c.x, c.y, c.z, s.table);
    bucket_of[i] = static_cast<int32_t>(b);
    built[i] = x;
    atomicAdd(&counts[b], 1);
}

// Inclusive scan of one value per thread over a block of kScanBlock threads; returns the
// thread's inclusive sum and the block's total in *total.
__device__ int block_inclusive_scan(int v, int* total) {
    __shared__ int warp_sums[kScanBlock / 32];
    const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
    int x = v;
    for (int o = 1; o < 32; o <<= 1) {
        const int y = __shfl_up_sync(0xffffffffu, x, o);
        if (lane >= o) x += y;
    }
    if (lane == 31) warp_sums[warp] = x;
    __syncthreads();
    if (warp == 0) {
        int w = warp_sums[lane];
        for (int o = 1; o < 32; o <<= 1) {
            const int y = __shfl_up_sync(0xffffffffu, w, o);
            if (lane >= o) w += y;
        }
        warp_sums[lane] = w;
    }
    __syncthreads();
    if (warp > 0) x += warp_sums[warp - 1];
    *total = warp_sums[31];
    __syncthreads();  // warp_sums is reused by the next call
    return x;
}

__global__ void __launch_bounds__(kScanBlock) k_scan_blocks(const int32_t* counts, int32_t* starts, int32_t* block_sums,
                                                            int n, const int* flags, const int32_t* box,
                                                            SelfConsts s) {
    if (!stale(flags, box, s)) return;
    const int i = blockIdx.x * kScanBlock + threadIdx.x;
    const int v = i < n ? counts[i] : 0;
    int total = 0;
    const int inc = block_inclusive_scan(v, &total);
    if (i < n) starts[i] = inc - v;
    if (threadIdx.x == 0) block_sums[blockIdx.x] = total;
}

// One block turns the block totals into exclusive offsets, a chunk at a time.
__global__ void __launch_bounds__(kScanBlock) k_scan_sums(int32_t* block_sums, int n, const int* flags,
                                                          const int32_t* box, SelfConsts s) {
    if (!stale(flags, box, s)) return;
    int carry = 0;
    for (int base = 0; base < n; base += kScanBlock) {
        const int i = base + threadIdx.x;
        const int v = i < n ? block_sums[i] : 0;
        int total = 0;
        const int inc = block_inclusive_scan(v, &total);
        if (i < n) block_sums[i] = carry + inc - v;
        carry += total;
    }
}

__global__ void __launch_bounds__(kScanBlock) k_scan_add(int32_t* starts, int32_t* cursor, int32_t* counts,
                                                         const int32_t* block_sums, int n, const int* flags,
                                                         const int32_t* box, SelfConsts s) {
    if (!stale(flags, box, s)) return;
    const int i = blockIdx.x * kScanBlock + threadIdx.x;
    if (i >= n) return;
    const int32_t st = starts[i] + block_sums[blockIdx.x];
    starts[i] = st;
    cursor[i] = st;
    counts[i] = 0;  // ready for the next rebuild
}

__global__ void __launch_bounds__(kBlock) k_fill(int np, const int32_t* bucket_of, int32_t* cursor, int32_t* entries,
                                                 const int* flags, const int32_t* box, SelfConsts s) {
    if (!stale(flags, box, s)) return;
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < np) entries[atomicAdd(&cursor[bucket_of[i]], 1)] = i;
}

__global__ void __launch_bounds__(kBlock) k_sort_buckets(int table, const int32_t* starts, int32_t* entries,
                                                         const int* flags, const int32_t* box, SelfConsts s) {
    if (!stale(flags, box, s)) return;
    const int b = blockIdx.x * blockDim.x + threadIdx.x;
    if (b >= table) return;
    const int begin = starts[b], end = starts[b + 1];
    for (int k = begin + 1; k < end; ++k) {  // insertion sort: buckets hold a few particles
        const int32_t v = entries[k];
        int m = k - 1;
        while (m >= begin && entries[m] > v) {
            entries[m + 1] = entries[m];
            --m;
        }
        entries[m + 1] = v;
    }
}

// Copies of each entry's cell and position next to it (the CPU's rebuild makes the same).
__global__ void __launch_bounds__(kBlock) k_entry_copies(int np, const int32_t* entries, const int32_t* cells,
                                                         const float4* built, int32_t* entry_cells, float4* entry_x,
                                                         const int* flags, const int32_t* box, SelfConsts s) {
    if (!stale(flags, box, s)) return;
    const int k = blockIdx.x * blockDim.x + threadIdx.x;
    if (k >= np) return;
    const int j = entries[k];
    for (int a = 0; a < 3; ++a) entry_cells[3 * k + a] = cells[3 * j + a];
    entry_x[k] = built[j];
}

__global__ void __launch_bounds__(kBlock) k_query(DeviceView d, SelfConsts s, const Vec3* rest, const int32_t* cells,
                                                  BucketView bv, int32_t* list, int32_t* list_count, int* flags,
                                                  const int32_t* box) {
    if (!stale(flags, box, s)) return;
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i == 0) flags[1] += 1;
    if (i >= d.num_particles) return;
    list_count[i] = self_query(i, xyz(d.x[i]), Cell{cells[3 * i], cells[3 * i + 1], cells[3 * i + 2]}, s, rest, bv,
                               list + static_cast<int64_t>(i) * kSelfMaxNeighbours);
}

__global__ void __launch_bounds__(kBlock) k_self_solve(DeviceView d, SelfConsts s, const int32_t* list,
                                                       const int32_t* list_count, float4* out) {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= d.num_particles) return;
    const Vec3 p = self_contact_position(i, s, floats(d.x), floats(d.prev), 4, floats(d.x) + 3, 4,
                                         list + static_cast<int64_t>(i) * kSelfMaxNeighbours, 1, list_count[i]);
    out[i] = with_w(p, d.x[i].w);
}

// Positions replaced; after every reader of this substep's decision: the forced flag and the
// box reset for the next substep.
__global__ void __launch_bounds__(kBlock) k_self_apply(DeviceView d, const float4* out, int* flags, int32_t* box) {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i == 0) {
        flags[0] = 0;
        const DisplacementBox empty;
        for (int a = 0; a < 6; ++a) box[a] = empty.k[a];
    }
    if (i < d.num_particles) d.x[i] = out[i];
}

__global__ void __launch_bounds__(kBlock) k_colliders(DeviceView d, ColliderView v) {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= d.num_particles) return;
    const float4 xi = d.x[i];
    Vec3 p = xyz(xi);
    collide_particle(v, xi.w, xyz(d.prev[i]), p);
    d.x[i] = with_w(p, xi.w);
}

// The held particles where their collider's item puts them (attached_position).
__global__ void __launch_bounds__(kBlock) k_carry(DeviceView d, const ColliderItem* items,
                                                  const ColliderAttachment* att, int count) {
    const int k = blockIdx.x * blockDim.x + threadIdx.x;
    if (k >= count) return;
    const ColliderAttachment a = att[k];
    d.x[a.particle] = with_w(attached_position(items[a.collider], a.local), d.x[a.particle].w);
}

}  // namespace

void CudaContacts::load(const ClothModel& model, const SimParams& params) {
    np_ = model.num_particles();
    model_radius_ = effective_collision_radius(model, 0.0f);
    rest_.upload(model.positions);
    start_ = model.start_positions();
    flags_.resize(2);
    CUDA_CHECK(cudaMemset(flags_.get(), 0, 2 * sizeof(int)));
    const DisplacementBox empty;
    box_.upload(std::vector<int32_t>(empty.k, empty.k + 6));
    meshes_.clear();
    set_params(params);
}

void CudaContacts::set_params(const SimParams& params) {
    const float radius = params.collision_radius > 0.0f ? params.collision_radius : model_radius_;
    self_on_ = params.self_collision && np_ > 1;
    self_ = make_self_consts(radius, params.friction, np_, contact_lift(params.frame_dt, params.substeps));
    if (self_on_) {
        const size_t n = static_cast<size_t>(np_), table = self_.table;
        built_.resize(n);
        out_.resize(n);
        cells_.resize(3 * n);
        bucket_of_.resize(n);
        counts_.resize(table);
        starts_.resize(table + 1);
        cursor_.resize(table);
        entries_.resize(n);
        entry_cells_.resize(3 * n);
        entry_x_.resize(n);
        list_.resize(n * kSelfMaxNeighbours);
        list_count_.resize(n);
        scan_blocks_ = blocks_of(static_cast<int>(table), kScanBlock);
        block_sums_.resize(static_cast<size_t>(scan_blocks_));
        CUDA_CHECK(cudaMemset(counts_.get(), 0, table * sizeof(int32_t)));
        CUDA_CHECK(cudaMemset(list_count_.get(), 0, n * sizeof(int32_t)));
        CUDA_CHECK(cudaMemcpy(starts_.get() + table, &np_, sizeof(int32_t), cudaMemcpyHostToDevice));
    }
    invalidate();

    const std::vector<Collider> after = after_solve_colliders(params);  // the integrate has the rest
    const ColliderSet set = make_collider_set(after);
    num_colliders_ = static_cast<int>(set.items.size());
    reach_ = params.thickness;
    lift_ = contact_lift(params.frame_dt, params.substeps);
    friction_ = params.friction;
    items_.upload(set.items);
    frames_.set(after, set, params.substeps, params.frame_dt);
    frame_items_.resize(frames_.frame_items().size());
    attached_ = collider_attachments(after, start_);
    attached_dev_.upload(attached_);
    std::vector<std::shared_ptr<const ColliderMesh>> meshes;
    for (const Collider& c : after)
        if (c.type == ColliderType::Mesh) meshes.push_back(c.mesh);
    if (meshes != meshes_) {  // SDFs are large: upload only when the meshes change
        sdf_.upload(set.sdf);
        meshes_ = meshes;
    }
}

void CudaContacts::invalidate() {
    if (flags_.size() < 2) return;
    const int one = 1;
    CUDA_CHECK(cudaMemcpy(flags_.get(), &one, sizeof(int), cudaMemcpyHostToDevice));
}

long long CudaContacts::rebuilds() const {
    if (flags_.size() < 2) return 0;
    int f[2] = {0, 0};
    CUDA_CHECK(cudaMemcpy(f, flags_.get(), sizeof f, cudaMemcpyDeviceToHost));
    return f[1];
}

void CudaContacts::begin_frame(double t0, cudaStream_t st) {
    if (!frames_.moving()) return;
    frames_.fill(t0);
    const std::vector<ColliderItem>& items = frames_.frame_items();
    // From pageable memory: the call returns once the bytes are staged, so the next frame's
    // fill may overwrite them.
    CUDA_CHECK(cudaMemcpyAsync(frame_items_.get(), items.data(), items.size() * sizeof(ColliderItem),
                               cudaMemcpyHostToDevice, st));
}

const ColliderItem* CudaContacts::substep_items(int substep) const {
    return frames_.moving() ? frame_items_.get() + static_cast<size_t>(substep) * num_colliders_ : items_.get();
}

void CudaContacts::enqueue_carry(const DeviceView& d, cudaStream_t st, int substep) const {
    const int count = static_cast<int>(attached_.size());
    if (count == 0) return;
    k_carry<<<blocks_of(count, kBlock), kBlock, 0, st>>>(d, substep_items(substep), attached_dev_.get(), count);
    CUDA_CHECK_LAUNCH("k_carry");
}

void CudaContacts::enqueue(const DeviceView& d, cudaStream_t st, int substep) const {
    const int np = d.num_particles;
    if (np == 0) return;
    const int pb = blocks_of(np, kBlock);
    if (self_on_) {
        const int table = static_cast<int>(self_.table);
        int* flags = flags_.get();
        int32_t* box = box_.get();
        const SelfConsts& s = self_;
        k_moved<<<pb, kBlock, 0, st>>>(d, built_.get(), box);
        CUDA_CHECK_LAUNCH("k_moved");
        k_cells<<<pb, kBlock, 0, st>>>(d, s, cells_.get(), bucket_of_.get(), built_.get(), counts_.get(), flags, box);
        CUDA_CHECK_LAUNCH("k_cells");
        k_scan_blocks<<<scan_blocks_, kScanBlock, 0, st>>>(counts_.get(), starts_.get(), block_sums_.get(), table,
                                                            flags, box, s);
        CUDA_CHECK_LAUNCH("k_scan_blocks");
        k_scan_sums<<<1, kScanBlock, 0, st>>>(block_sums_.get(), scan_blocks_, flags, box, s);
        CUDA_CHECK_LAUNCH("k_scan_sums");
        k_scan_add<<<scan_blocks_, kScanBlock, 0, st>>>(starts_.get(), cursor_.get(), counts_.get(), block_sums_.get(),
                                                         table, flags, box, s);
        CUDA_CHECK_LAUNCH("k_scan_add");
        k_fill<<<pb, kBlock, 0, st>>>(np, bucket_of_.get(), cursor_.get(), entries_.get(), flags, box, s);
        CUDA_CHECK_LAUNCH("k_fill");
        k_sort_buckets<<<blocks_of(table, kBlock), kBlock, 0, st>>>(table, starts_.get(), entries_.get(), flags, box, s);
        CUDA_CHECK_LAUNCH("k_sort_buckets");
        k_entry_copies<<<pb, kBlock, 0, st>>>(np, entries_.get(), cells_.get(), built_.get(), entry_cells_.get(),
                                              entry_x_.get(), flags, box, s);
        CUDA_CHECK_LAUNCH("k_entry_copies");
        BucketView bv;
        bv.start = starts_.get();
        bv.entries = entries_.get();
        bv.cells = entry_cells_.get();
        bv.x = reinterpret_cast<const float*>(entry_x_.get());
        bv.stride = 4;
        k_query<<<pb, kBlock, 0, st>>>(d, s, rest_.get(), cells_.get(), bv, list_.get(), list_count_.get(), flags, box);
        CUDA_CHECK_LAUNCH("k_query");
        k_self_solve<<<pb, kBlock, 0, st>>>(d, s, list_.get(), list_count_.get(), out_.get());
        CUDA_CHECK_LAUNCH("k_self_solve");
        k_self_apply<<<pb, kBlock, 0, st>>>(d, out_.get(), flags, box);
        CUDA_CHECK_LAUNCH("k_self_apply");
    }
    if (num_colliders_ > 0) {
        ColliderView v;
        v.items = substep_items(substep);
        v.count = num_colliders_;
        v.sdf = sdf_.get();
        v.reach = reach_;
        v.friction = friction_;
        v.lift = lift_;
        k_colliders<<<pb, kBlock, 0, st>>>(d, v);
        CUDA_CHECK_LAUNCH("k_colliders");
    }
}

}  // namespace cuda
}  // namespace drape
