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

// A particle's state: through L1 in a kernel of its own pass (no other block writes it while
// the kernel runs), from L2 in the chained kernel (another multiprocessor wrote it there).
template <bool kCoherent>
__device__ __forceinline__ float4 load_state(const float4* p) {
    if (kCoherent) return __ldcg(p);
    return *p;
}

// One tile: positions to shared memory (integrated first with `integrate`), the tile's
// classes in order, positions back. `wait()` stands between what never changes (the plan
// arrays, the first constraints) and the particles.
template <bool kCoherent, class Wait>
__device__ __forceinline__ void solve_tile(const DeviceView& d, const SubstepConsts& c, const TilingView& t, int tile,
                                           bool integrate, bool fold, Wait wait) {
    extern __shared__ float4 sx[];
    __shared__ int32_t seg[kMaxTileSegments + 1];
    const int s0 = t.tile_segments[tile], ns = t.tile_segments[tile + 1] - s0;
    for (int i = threadIdx.x; i <= ns; i += blockDim.x) seg[i] = t.segment_begin[s0 + i];
    const int p0 = t.part_offsets[tile], np = t.part_offsets[tile + 1] - p0;
    __syncthreads();
    // The first color's constraint, loaded before the wait: constraints never change.
    int k = seg[0] + static_cast<int>(threadIdx.x);
    DistanceConstraint next{};
    if (ns > 0 && k < seg[1]) next = load_tile_constraint(t.cons, k - t.first);
    wait();
    for (int i = threadIdx.x; i < np; i += blockDim.x) {
        const int g = t.parts[p0 + i];
        if (integrate) {
            float4 x = load_state<kCoherent>(d.x + g), v = load_state<kCoherent>(d.v + g);
            float4 prev = fold ? load_state<kCoherent>(d.prev + g) : make_float4(0.0f, 0.0f, 0.0f, 0.0f);
            integrate_at(c, &x, &v, &prev, fold);
            d.v[g] = v;
            d.prev[g] = prev;
            sx[i] = x;
        } else {
            sx[i] = load_state<kCoherent>(d.x + g);
        }
    }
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

// One tile per block, after the previous kernel of the stream (PDL).
template <bool kIntegrate>
__global__ void k_tiled(DeviceView d, SubstepConsts c, TilingView t, int fold) {
    pdl_launch_dependents();
    solve_tile<false>(d, c, t, blockIdx.x, kIntegrate, fold != 0, [] { pdl_wait(); });
}

__device__ __forceinline__ int load_acquire(const int32_t* p) {
    int v;
    asm volatile("ld.acquire.gpu.global.s32 %0, [%1];" : "=r"(v) : "l"(p) : "memory");
    return v;
}

__device__ __forceinline__ unsigned long long global_ns() {
    unsigned long long t;
    asm volatile("mov.u64 %0, %%globaltimer;" : "=l"(t));
    return t;
}

// Longest a chained tile waits for another before the kernel traps (a launch error, not a hang).
constexpr unsigned long long kChainWaitLimitNs = 10000000000ull;

__device__ __forceinline__ void store_release(int32_t* p, int v) {
    asm volatile("st.release.gpu.global.s32 [%0], %1;" ::"l"(p), "r"(v) : "memory");
}

// The chained run (common/tile_chain.h): a block takes the next tile of the run in order
// (a ticket, so that every tile it waits for belongs to a block already running: no
// deadlock whatever order the hardware starts blocks in), waits until the tiles that last
// wrote its particles are done, solves its tile and marks it done (periods completed).
__global__ void k_chained(DeviceView d, SubstepConsts c, ChainView ch, int fold_first, int fold_later) {
    __shared__ int ticket;
    if (threadIdx.x == 0) ticket = atomicAdd(ch.counters, 1);
    __syncthreads();
    const int period = ticket / ch.period_blocks, r = ticket % ch.period_blocks;
    int q = 0;
    while (r >= ch.blocks[q + 1]) ++q;
    const int table = period == 0 ? 0 : 1;
    int32_t* done = ch.counters + 1;
    auto wait = [&] {
        const int32_t* entries = ch.wait_entries[table];
        for (int w = ch.wait_offsets[table][r] + threadIdx.x; w < ch.wait_offsets[table][r + 1]; w += blockDim.x) {
            const TileWait tw = unpack_wait(entries[w]);
            const int j = period * ch.passes + q - tw.back;  // the waited pass in the run (>= 0)
            const int32_t* flag = done + ch.blocks[j % ch.passes] + tw.tile;
            const unsigned long long since = global_ns();
            while (load_acquire(flag) <= j / ch.passes) {
                __nanosleep(32);
                // A tile waits microseconds; seconds mean a broken chain: fail, never hang.
                if (global_ns() - since > kChainWaitLimitNs) __trap();
            }
        }
        __syncthreads();
    };
    const bool fold = period == 0 ? fold_first != 0 : fold_later != 0;
    solve_tile<true>(d, c, ch.pass[q], r - ch.blocks[q], ch.integrate != 0 && q == 0, fold, wait);
    __syncthreads();  // the block's positions written, then marked at the device's scope
    if (threadIdx.x == 0) {
        __threadfence();
        store_release(done + r, period + 1);
    }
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
    CUDA_CHECK(cudaFuncSetAttribute(k_chained, cudaFuncAttributeMaxDynamicSharedMemorySize, bytes));
    load_chain(plan, np);
}

// The plan's first run of consecutive tiled passes, when it has two to kMaxChainPasses.
void CudaTilings::load_chain(const PassPlan& plan, int np) {
    chain_tilings_.clear();
    chain_ = ChainView{};
    std::vector<int> run;
    for (const Pass& p : plan.passes) {
        if (p.tiled()) run.push_back(p.tiling);
        if (!p.tiled() && !run.empty()) break;
    }
    if (run.size() < 2 || run.size() > static_cast<size_t>(kMaxChainPasses)) return;
    const TileChain chain = make_tile_chain(plan, run, np);
    for (int k = 0; k < 2; ++k) {
        wait_offsets_[k].upload(chain.waits[k].offsets);
        wait_entries_[k].upload(chain.waits[k].entries.empty() ? std::vector<int32_t>{0} : chain.waits[k].entries);
        chain_.wait_offsets[k] = wait_offsets_[k].get();
        chain_.wait_entries[k] = wait_entries_[k].get();
    }
    chain_.passes = chain.passes();
    chain_.period_blocks = chain.period_blocks();
    for (int q = 0; q <= chain_.passes; ++q) chain_.blocks[q] = chain.blocks[q];
    for (int q = 0; q < chain_.passes; ++q) {
        const TilingView& v = tilings_[run[q]].view;
        chain_.pass[q] = v;
        // The first pass's shape: it holds most constraints (a larger color of a later pass
        // loops); a block as wide as the widest pass halves the blocks resident.
        if (q == 0) chain_.threads = v.threads;
        chain_.smem = std::max(chain_.smem, sizeof(float4) * static_cast<size_t>(v.max_particles));
    }
    counters_.resize(static_cast<size_t>(chain_.period_blocks) + 1);
    chain_.counters = counters_.get();
    chain_tilings_ = run;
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

void CudaTilings::enqueue_chain(const DeviceView& d, const SubstepConsts& c, int periods, bool integrate,
                                bool fold_first, bool fold_later, cudaStream_t stream) const {
    if (chain_tilings_.empty() || periods <= 0 || chain_.period_blocks == 0) return;
    CUDA_CHECK(cudaMemsetAsync(counters_.get(), 0, sizeof(int32_t) * counters_.size(), stream));
    ChainView ch = chain_;
    ch.integrate = integrate ? 1 : 0;
    const long long blocks = static_cast<long long>(periods) * ch.period_blocks;
    if (blocks > 0x7fffffffLL) throw std::invalid_argument("cuda solver: a chained run of too many tiles");
    launch_kernel(k_chained, static_cast<int>(blocks), ch.threads, ch.smem, false, stream, "k_chained", d, c, ch,
                  fold_first ? 1 : 0, fold_later ? 1 : 0);
}

}  // namespace cuda
}  // namespace drape
