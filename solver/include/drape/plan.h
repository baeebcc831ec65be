// The solve mode is data: an ordering of the constraints plus a list of passes over
// contiguous ranges of that order, each independent (parallel Gauss-Seidel), dependent
// (Jacobi) or tiled (Gauss-Seidel inside tiles of the rest shape that share no particle).
#pragma once

#include <string>
#include <vector>

#include "drape/coloring.h"
#include "drape/model.h"
#include "drape/result.h"
#include "drape/tunables.h"

namespace drape {

/// How the constraints are split into passes.
/// In every mode a constraint at a particle with more than kMaxGaussSeidelValence constraints
/// (a hub, tunables.h) is solved in the mode's Jacobi pass, never colored.
enum class SolveMode {
    Jacobi,     ///< one dependent pass with all constraints
    Coloring,   ///< one independent pass per color (bending, shear, then stretch colors); hubs: Jacobi first
    Hybrid,     ///< the small-color tail as one Jacobi pass, then the big colors as independent passes
    SeedSplit,  ///< the seed demo's split: stretch colored, shear + bending one Jacobi pass
    /// Coloring's Gauss-Seidel reordered into tiles of the rest shape: one tiled pass for the
    /// constraints inside a tile, one on a tiling shifted by half a tile for those crossing its
    /// borders (and the stretch inside its tiles), one for the clusters inside neither; each
    /// tile solves its part of the coloring's classes in coloring's order; hubs: Jacobi first
    /// (src/tiling.h).
    Tiled,
    /// Not a mode of its own: the one a simulation takes from its backend when it is made
    /// (resolve_mode). No plan has it.
    Auto,
};
/// Every mode, in the order commands and panels list them (Auto, which stands for one of them,
/// is not listed).
const std::vector<SolveMode>& solve_modes();
/// "jacobi", "coloring", "hybrid", "seed", "tiled", "auto": the name commands take.
const char* to_string(SolveMode m);
/// "Jacobi", "Coloring", "Hybrid", "Seed split", "Tiled", "Auto": the name panels show.
const char* mode_label(SolveMode m);
/// The names a mode is given by: every mode's, then "auto".
const std::vector<std::string>& mode_names();
/// The mode names, for messages: "jacobi, coloring, hybrid, seed, tiled or auto".
std::string mode_choices();
/// Parses a mode name ("auto" included); fails with the list of valid names.
Result<SolveMode> parse_mode(const std::string& name);
/// The mode `mode` stands for on the backend named `backend` ("serial", "omp", "cuda"): itself,
/// except Auto: `tiled` on cuda, where it is the fastest mode (1.7x hybrid's frame rate at
/// 500x500, 2.1x at 2000x2000 on an H100, docs/BENCHMARKS.md "Tiled mode / On the GPU"), and
/// `hybrid` on the CPU backends, where hybrid is as fast or faster on quiet cores (tiled takes
/// 0.98-1.29x its time); both drape within a few % of each other's stretch error.
SolveMode resolve_mode(SolveMode mode, const std::string& backend);

/// How a tiled pass is cut: tiles that share no particle, each a run of the pass's
/// constraints grouped by the tile's own colors. A segment is one color of one tile: no two of
/// its constraints share a particle, and the segments of a tile run in order. Tiles may run in
/// any order, or at once, and give the same bits.
struct Tiling {
    std::vector<int32_t> tile_segments;  ///< per tile + 1: its first segment (tile t has
                                         ///< segments [tile_segments[t], tile_segments[t+1]))
    std::vector<int32_t> segment_begin;  ///< per segment + 1: its first plan-order constraint
    /// Per tile: its particles, ascending. Every particle its constraints touch is one of them;
    /// no particle belongs to two tiles.
    Csr particles;
    /// Every particle of the cloth is in exactly one tile, so an executor may integrate each
    /// tile's particles just before solving it (the first tiling).
    bool covers_all = false;

    /// Number of tiles.
    int num_tiles() const { return tile_segments.empty() ? 0 : static_cast<int>(tile_segments.size()) - 1; }
    /// Number of segments (tile colors) over all tiles.
    int num_segments() const { return segment_begin.empty() ? 0 : static_cast<int>(segment_begin.size()) - 1; }
    /// First plan-order constraint of tile t.
    int tile_begin(int t) const { return segment_begin[tile_segments[t]]; }
    /// One past the last plan-order constraint of tile t.
    int tile_end(int t) const { return segment_begin[tile_segments[t + 1]]; }
};

/// One pass over plan-order constraints [begin, end).
struct Pass {
    int begin = 0;             ///< first constraint (plan order)
    int end = 0;               ///< one past the last
    bool independent = true;   ///< no two constraints share a particle (Gauss-Seidel), else Jacobi or tiled
    int color = -1;            ///< source color for independent passes (for display), -1 otherwise
    int adjacency = -1;        ///< Jacobi passes: index into PassPlan::adjacency
    int tiling = -1;           ///< tiled passes: index into PassPlan::tilings

    /// Number of constraints.
    int size() const { return end - begin; }
    /// A tiled pass (neither independent nor Jacobi).
    bool tiled() const { return tiling >= 0; }
    /// A Jacobi (dependent) pass.
    bool jacobi() const { return !independent && tiling < 0; }
};

/// The constraints, reordered so every pass is a contiguous range, and the passes in solve order.
struct PassPlan {
    SolveMode mode = SolveMode::Coloring;   ///< what produced it
    float hybrid_fraction = 0.0f;           ///< threshold used (hybrid only)
    int num_colors = 0;                     ///< colors of the coloring used
    std::vector<int> order;                 ///< plan position -> model constraint index
    std::vector<DistanceConstraint> constraints;  ///< model constraints in plan order
    std::vector<Pass> passes;               ///< in solve order
    /// Per Jacobi pass: for every particle, its incident constraints of that pass as entries
    /// 2*plan_position + side (side 0 = particle is a, 1 = b), ascending. Gathering over these
    /// in order makes the Jacobi sum independent of thread count and scheduling.
    std::vector<Csr> adjacency;
    std::vector<Tiling> tilings;            ///< per tiled pass, in pass order
    int tile_size = 0;                      ///< particles along a tile's side (tiled only)
    std::vector<int> pass_of;               ///< plan position -> pass index (for pass-colored views)
};

/// Builds the plan for a mode. `coloring` must color all constraints (used by coloring, hybrid
/// and tiled; std::invalid_argument otherwise); SeedSplit colors the stretch constraints on its own.
/// `tile_size` (tiled only): particles along a tile's side, in [kMinTileSize, kMaxTileSize]
/// (std::invalid_argument otherwise).
PassPlan make_plan(const ClothModel& model, const Coloring& coloring, SolveMode mode,
                   float hybrid_fraction, int tile_size = kDefaultTileSize);

/// "" when every constraint is in exactly one pass, independent passes are valid colors and
/// tiled passes valid tilings (tiles share no particle, each holds its constraints' particles,
/// each of its colors shares none; a tiling that covers all covers every particle once).
std::string check_plan(const ClothModel& model, const PassPlan& plan);

/// Per plan position: the tile of its tiled pass and the tile's color it is in (-1, -1 outside
/// tiled passes), for views that paint the decomposition.
void tile_colors(const PassPlan& plan, std::vector<int>* tile, std::vector<int>* color);

}  // namespace drape
