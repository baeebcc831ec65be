// Tiles of the rest shape for the tiled mode (plan.h). The particles are split by the cells of
// a square grid laid over the rest positions, projected on the rest shape's two widest axes;
// on a grid cloth a cell is a square of tile_size x tile_size particles. A constraint whose two
// particles lie in one cell is inside that tile. A second grid of cells, shifted by half a cell
// along both axes, takes the constraints that cross the first grid's cell borders; only those
// crossing a border of both (where a border of one meets a border of the other, and constraints
// longer than half a cell) are left over; they form small clusters, which a third tiling
// takes, cluster by cluster. Within a tile every particle sees its updates in the colored
// mode's order (class by class of its coloring): a tile's segments are the levels of that
// order, each constraint as early as the constraints before it at its particles allow.
#pragma once

#include <string>
#include <vector>

#include "drape/model.h"
#include "drape/plan.h"

namespace drape {

/// The constraints of a tiled plan, split between three tilings and the rest.
struct TileSplit {
    /// The first tiling (every particle in one tile: covers_all), the shifted one and the
    /// clusters of what is inside neither (connected components packed into tiles); the last
    /// two list in each tile the particles its constraints touch. Their segment_begin count
    /// from 0, the start of the pass that will hold them.
    Tiling tiling[3];
    std::vector<int> order[3];  ///< model constraint indices of each tiling, in its order
    std::vector<int> rest;      ///< in none (clusters too large for a tile), ascending
};

/// Splits `ids` (model constraint indices, ascending; none at a hub, kMaxGaussSeidelValence)
/// into tiles of `tile_size` particles along a side (kMaxTileParticles at most in one tile).
/// `rank`: per model constraint, the place of its coloring class in the colored mode's solve
/// order; a tile's segments are its constraints of one class each, in that order.
TileSplit split_into_tiles(const ClothModel& model, const std::vector<int>& ids, const std::vector<int>& rank,
                           int tile_size);

/// check_plan's part for the tiled pass plan.passes[pass]: "" when its tiling is well formed
/// and valid (see check_plan), else a message naming the first fault.
std::string check_tiling(const ClothModel& model, const PassPlan& plan, int pass);

}  // namespace drape
