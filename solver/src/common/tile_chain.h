// A run of tiled passes as one schedule of tiles with waits (the CUDA "chained" variant,
// cuda/cuda_tiled.h). Instead of a kernel boundary between two tiled passes, where every tile
// of the second waits for every tile of the first, each tile waits only for the tiles that
// last touched its particles: the same order of updates of every particle as the passes one
// after the other, so the same bits, with no grid-wide wait anywhere in a frame of tiled
// substeps. A tile of a later substep may then start while a far part of the cloth is still
// in the substep before.
//
// Tiles write back every particle they hold (Tiling::particles), so "last touched" is "last
// written"; waiting on the last writer of each particle orders every earlier reader and writer
// of it too (each of them waited on the one before).
#pragma once

#include <cstdint>
#include <vector>

#include "drape/math.h"
#include "drape/model.h"
#include "drape/plan.h"

namespace drape {

/// A wait: the tile `tile` of the pass `back` passes earlier in the run.
struct TileWait {
    int back = 0;  ///< passes back, 1 .. passes of a period
    int tile = 0;  ///< tile of that pass's tiling
};

/// The waits of a run of tiled passes: one period of passes (a substep's consecutive tiled
/// passes), repeated. A block of a period is a tile of one of its passes, the passes' tiles
/// one after the other.
struct TileChain {
    std::vector<int> tilings;     ///< per pass of a period: its tiling (PassPlan::tilings)
    std::vector<int32_t> blocks;  ///< per pass + 1: its first block in a period
    /// Per block, its waits: [0] in the first period (within that period only: what came
    /// before the run is done when it starts), [1] in any later period (waits reach back into
    /// the period before). Entries are pack_wait values.
    Csr waits[2];

    /// Passes in a period.
    int passes() const { return static_cast<int>(tilings.size()); }
    /// Blocks (tiles) in a period.
    int period_blocks() const { return blocks.empty() ? 0 : blocks.back(); }
};

/// Bits of a packed TileWait's tile (below 2^24 tiles in a tiling).
constexpr int kTileWaitTileBits = 24;

/// A TileWait in one int32: back << kTileWaitTileBits | tile.
DRAPE_HD int32_t pack_wait(TileWait w) { return static_cast<int32_t>(w.back) << kTileWaitTileBits | w.tile; }
/// The TileWait of pack_wait.
DRAPE_HD TileWait unpack_wait(int32_t v) {
    TileWait w;
    w.back = v >> kTileWaitTileBits;
    w.tile = v & ((1 << kTileWaitTileBits) - 1);
    return w;
}

/// The waits of the passes over `tilings` (indices into plan.tilings, in order) for a cloth of
/// `np` particles. Throws std::invalid_argument for an empty run, a tiling index or particle
/// out of range, or a tiling of 2^24 tiles or more.
TileChain make_tile_chain(const PassPlan& plan, const std::vector<int>& tilings, int np);

}  // namespace drape
