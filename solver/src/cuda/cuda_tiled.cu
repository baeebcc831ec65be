#include "cuda/cuda_tiled.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "cuda/cuda_launch.cuh"
#include "cuda/cuda_ops.cuh"
#include "drape/tunables.h"

namespace drape {
namespace cuda {
namespace {

static_assert(kMaxTileParticles <= 4096, "a TileConstraint holds 12-bit places in a tile");

// Particle indices a thread of a tile loads before the wait (a 16x16 tile: 2 a thread).
constexpr int kTilePrefetch = 4;

// A TileConstraint as a DistanceConstraint over the tile's particle list.
__device__ __forceinline__ DistanceConstraint load_tile_constraint(const TileConstraint* cons, int k) {
    const uint2 raw = __ldg(cons + k);
    DistanceConstraint c;
    c.a = static_cast<int32_t>(raw.x & 0xfffu);
    c.b = static_cast<int32_t>((raw.x >> 12) & 0xfffu);
    c.type = static_cast<ConstraintType>(raw.x >> 24);
    c.rest = __uint_as_float(raw.y);
    return c;
}

// One tile per block: positions to shared memory (integrated first with kIntegrate), the
// tile's classes in order, positions back.
template <bool kIntegrate>
__global__ void k_tiled(DeviceView d, SubstepConsts c, TilingView t, int fold) {
    extern __shared__ float4 sx[];
    __shared__ int32_t seg[kMaxTileSegments + 1];
    pdl_launch_dependents();
    const int tile = blockIdx.x;
    const int s0 = t.tile_segments[tile], ns = t.tile_segments[tile + 1] - s0;
    for (int i = threadIdx.x; i <= ns; i += blockDim.x) seg[i] = t.segment_begin[s0 + i];
    const int p0 = t.part_offsets[tile], np = t.part_offsets[tile + 1] - p0;
    __syncthreads();
    // The first color's constraint, loaded before the wait: constraints never change.
    int k = seg[0] + static_cast<int>(threadIdx.x);
    DistanceConstraint next{};
    if (ns > 0 && k < seg[1]) next = load_tile_constraint(t.cons, k - t.first);
    // The tile's particle indices too (a plan array): the first kTilePrefetch of each thread's
    // before the wait, so that after it the particles' loads are the only round trip.
    int gs[kTilePrefetch];
#pragma unroll
    for (int j = 0; j < kTilePrefetch; ++j) {
        const int i = static_cast<int>(threadIdx.x) + j * static_cast<int>(blockDim.x);
        gs[j] = i < np ? t.parts[p0 + i] : 0;
    }
    pdl_wait();
    auto take = [&](int i, int g) {
        if (kIntegrate) {
            float4 x = d.x[g], v = d.v[g];
            float4 prev = fold ? d.prev[g] : make_float4(0.0f, 0.0f, 0.0f, 0.0f);
            integrate_at(c, &x, &v, &prev, fold != 0);
            d.v[g] = v;
            d.prev[g] = prev;
            sx[i] = x;
        } else {
            sx[i] = d.x[g];
        }
    };
#pragma unroll
    for (int j = 0; j < kTilePrefetch; ++j) {
        const int i = static_cast<int>(threadIdx.x) + j * static_cast<int>(blockDim.x);
        if (i < np) take(i, gs[j]);
    }
    for (int i = threadIdx.x + kTilePrefetch * blockDim.x; i < np; i += blockDim.x) take(i, t.parts[p0 + i]);
    __syncthreads();
    for (int s = 0; s < ns; ++s) {
        const DistanceConstraint cur = next;
        const int first = k, end = seg[s + 1];
        if (s + 1 < ns) {  // the next color's first constraint, while this one solves
            k = end + static_cast<int>(threadIdx.x);
            if (k < seg[s + 2]) next = load_tile_constraint(t.cons, k - t.first);
        }
        if (first < end) {
            independent_at(c, cur, sx + cur.a, sx + cur.b);
            for (int kk = first + static_cast<int>(blockDim.x); kk < end; kk += blockDim.x) {
                const DistanceConstraint con = load_tile_constraint(t.cons, kk - t.first);
                independent_at(c, con, sx + con.a, sx + con.b);
            }
        }
        __syncthreads();
    }
    for (int i = threadIdx.x; i < np; i += blockDim.x) d.x[t.parts[p0 + i]] = sx[i];
}

// The host side of one tiling: sizes checked, its constraints packed with tile-local particles.
TilingView localise(const PassPlan& plan, const Tiling& t, int np, std::vector<int>& slot,
                    std::vector<TileConstraint>* cons) {
    TilingView v;
    v.tiles = t.num_tiles();
    v.first = t.segment_begin.front();
    cons->assign(static_cast<size_t>(t.segment_begin.back() - v.first), TileConstraint{});
    int threads = 32;
    for (int tile = 0; tile < v.tiles; ++tile) {
        const int p0 = t.particles.offsets[tile], p1 = t.particles.offsets[tile + 1];
        const int segments = t.tile_segments[tile + 1] - t.tile_segments[tile];
        if (p1 - p0 > kMaxTileParticles || segments > kMaxTileSegments)
            throw std::invalid_argument("cuda solver: tile " + std::to_string(tile) + " is too large for a block");
        v.max_particles = std::max(v.max_particles, p1 - p0);
        for (int e = p0; e < p1; ++e) {
            const int q = t.particles.entries[e];
            if (q < 0 || q >= np) throw std::invalid_argument("cuda solver: tile particle out of range");
            slot[q] = e - p0;
        }
        for (int s = t.tile_segments[tile]; s < t.tile_segments[tile + 1]; ++s) {
            threads = std::max(threads, t.segment_begin[s + 1] - t.segment_begin[s]);
            for (int i = t.segment_begin[s]; i < t.segment_begin[s + 1]; ++i) {
                const DistanceConstraint& c = plan.constraints[i];
                if (slot[c.a] < 0 || slot[c.b] < 0)
                    throw std::invalid_argument("cuda solver: a tiled constraint reaches outside its tile");
                const uint32_t bits = static_cast<uint32_t>(slot[c.a]) | static_cast<uint32_t>(slot[c.b]) << 12 |
                                      static_cast<uint32_t>(c.type) << 24;
                uint32_t rest = 0;
                std::memcpy(&rest, &c.rest, sizeof rest);
                (*cons)[i - v.first] = make_uint2(bits, rest);
            }
        }
        for (int e = p0; e < p1; ++e) slot[t.particles.entries[e]] = -1;
    }
    // One thread per constraint of the largest color (a warp at least, a block at most).
    v.threads = std::min(1024, (threads + 31) / 32 * 32);
    return v;
}

}  // namespace

void CudaTilings::load(const PassPlan& plan, int np) {
    tilings_.clear();
    covers_all_.clear();
    std::vector<int> slot(static_cast<size_t>(np), -1);
    std::vector<TileConstraint> cons;
    size_t most_bytes = 0;
    for (const Tiling& t : plan.tilings) {
        if (t.num_segments() < 1 || t.segment_begin.front() < 0 ||
            t.segment_begin.back() > static_cast<int>(plan.constraints.size()))
            throw std::invalid_argument("cuda solver: a tiling outside the plan");
        Arrays a;
        a.view = localise(plan, t, np, slot, &cons);
        a.cons.upload(cons);
        a.tile_segments.upload(t.tile_segments);
        a.segment_begin.upload(t.segment_begin);
        a.part_offsets.upload(t.particles.offsets);
        a.parts.upload(t.particles.entries);
        a.view.tile_segments = a.tile_segments.get();
        a.view.segment_begin = a.segment_begin.get();
        a.view.part_offsets = a.part_offsets.get();
        a.view.parts = a.parts.get();
        a.view.cons = a.cons.get();
        most_bytes = std::max(most_bytes, sizeof(float4) * static_cast<size_t>(a.view.max_particles));
        tilings_.push_back(std::move(a));
        covers_all_.push_back(t.covers_all);
    }
    // Above 48 KiB a kernel's dynamic shared memory must be asked for.
    const int bytes = static_cast<int>(most_bytes);
    CUDA_CHECK(cudaFuncSetAttribute(k_tiled<true>, cudaFuncAttributeMaxDynamicSharedMemorySize, bytes));
    CUDA_CHECK(cudaFuncSetAttribute(k_tiled<false>, cudaFuncAttributeMaxDynamicSharedMemorySize, bytes));
}

void CudaTilings::enqueue(int t, const DeviceView& d, const SubstepConsts& c, bool integrate, bool fold,
                          cudaStream_t stream, bool pdl) const {
    const TilingView& v = tilings_[t].view;
    if (v.tiles == 0) return;
    const size_t smem = sizeof(float4) * static_cast<size_t>(v.max_particles);
    if (integrate)
        launch_kernel(k_tiled<true>, v.tiles, v.threads, smem, pdl, stream, "k_tiled<integrate>", d, c, v, fold ? 1 : 0);
    else
        launch_kernel(k_tiled<false>, v.tiles, v.threads, smem, pdl, stream, "k_tiled", d, c, v, 0);
}

}  // namespace cuda
}  // namespace drape
