// Tiled passes on the GPU (plan.h, Tiling): one block per tile. The block copies its tile's
// positions into shared memory (integrating them first in a first tiling that holds every
// particle), solves the tile's colors one after the other with a __syncthreads between them,
// and writes the positions back: one kernel for what the colored modes do in one kernel per
// color, with every particle read and written once. Tiles share no particle, so blocks never
// race, and each constraint does the serial backend's float operations (cuda_ops.cuh), so the
// result is the serial backend's bit for bit.
#pragma once

#include <vector>

#include "cuda/cuda_kernels.h"
#include "cuda/cuda_util.h"
#include "drape/plan.h"

namespace drape {
namespace cuda {

/// Colors of one tile the kernel holds the boundaries of (shared memory): first-fit gives
/// fewer than 64 per constraint type (tiling.h), so at most 3 x 64.
constexpr int kMaxTileSegments = 3 * 64;

/// A tiled pass's constraint in 8 bytes: x = a | b << 12 | type << 24, with a and b places in
/// the tile's particle list (below kMaxTileParticles = 4096), y = the rest length's bits. Half
/// the 16 bytes a constraint takes elsewhere: a tiled pass reads every constraint once and its
/// particles from shared memory, so the constraints are most of what it moves.
using TileConstraint = uint2;

/// Device pointers of one tiling and its launch shape.
struct TilingView {
    const int32_t* tile_segments = nullptr;  ///< per tile + 1: first segment
    const int32_t* segment_begin = nullptr;  ///< per segment + 1: first plan-order constraint
    const int32_t* part_offsets = nullptr;   ///< per tile + 1: first entry of parts
    const int32_t* parts = nullptr;          ///< the tiles' particles
    const TileConstraint* cons = nullptr;    ///< the pass's constraints, from its first
    int first = 0;                           ///< plan position of cons[0]
    int tiles = 0;                           ///< blocks
    int threads = 0;                         ///< threads per block: the largest color, rounded up
    int max_particles = 0;                   ///< largest tile (its positions in shared memory)
};

/// The plan's tilings on the device.
class CudaTilings {
public:
    /// Uploads the tilings of `plan` (np particles) and their passes' constraints as
    /// TileConstraint. Throws std::invalid_argument for a tiling the kernel cannot run (a tile
    /// over kMaxTileParticles particles or kMaxTileSegments classes, a constraint outside its
    /// tile).
    void load(const PassPlan& plan, int np);
    /// True when tiling `t` holds every particle (its pass may integrate).
    bool covers_all(int t) const { return covers_all_[t]; }
    /// Enqueues tiling `t`'s pass; with `integrate` its tiles integrate their particles first
    /// (folding the previous substep's velocity when `fold`).
    void enqueue(int t, const DeviceView& d, const SubstepConsts& c, bool integrate, bool fold, cudaStream_t stream,
                 bool pdl) const;

private:
    struct Arrays {
        DeviceBuffer<int32_t> tile_segments, segment_begin, part_offsets, parts;
        DeviceBuffer<TileConstraint> cons;
        TilingView view;
    };
    std::vector<Arrays> tilings_;
    std::vector<bool> covers_all_;
};

}  // namespace cuda
}  // namespace drape
