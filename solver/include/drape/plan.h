// The solve mode is data: an ordering of the constraints plus a list of passes over
// contiguous ranges of that order, each independent (parallel Gauss-Seidel) or dependent (Jacobi).
#pragma once

#include <string>
#include <vector>

#include "drape/coloring.h"
#include "drape/model.h"
#include "drape/result.h"

namespace drape {

/// How the constraints are split into passes.
/// In every mode a constraint at a particle with more than kMaxGaussSeidelValence constraints
/// (a hub, tunables.h) is solved in the mode's Jacobi pass, never colored.
enum class SolveMode {
    Jacobi,     ///< one dependent pass with all constraints
    Coloring,   ///< one independent pass per color (bending, shear, then stretch colors); hubs: Jacobi first
    Hybrid,     ///< the small-color tail as one Jacobi pass, then the big colors as independent passes
    SeedSplit,  ///< the seed demo's split: stretch colored, shear + bending one Jacobi pass
};
/// Every mode, in the order commands and panels list them.
const std::vector<SolveMode>& solve_modes();
/// "jacobi", "coloring", "hybrid", "seed": the name commands take.
const char* to_string(SolveMode m);
/// "Jacobi", "Coloring", "Hybrid", "Seed split": the name panels show.
const char* mode_label(SolveMode m);
/// The mode names, for messages: "jacobi, coloring, hybrid or seed".
std::string mode_choices();
/// Parses a mode name; fails with the list of valid names.
Result<SolveMode> parse_mode(const std::string& name);

/// One pass over plan-order constraints [begin, end).
struct Pass {
    int begin = 0;             ///< first constraint (plan order)
    int end = 0;               ///< one past the last
    bool independent = true;   ///< no two constraints share a particle (Gauss-Seidel), else Jacobi
    int color = -1;            ///< source color for independent passes (for display), -1 for Jacobi
    int adjacency = -1;        ///< Jacobi passes: index into PassPlan::adjacency

    /// Number of constraints.
    int size() const { return end - begin; }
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
    std::vector<int> pass_of;               ///< plan position -> pass index (for pass-colored views)
};

/// Builds the plan for a mode. `coloring` must color all constraints (used by coloring and
/// hybrid; std::invalid_argument otherwise); SeedSplit colors the stretch constraints on its own.
PassPlan make_plan(const ClothModel& model, const Coloring& coloring, SolveMode mode,
                   float hybrid_fraction);

/// "" when every constraint is in exactly one pass and independent passes are valid colors.
std::string check_plan(const ClothModel& model, const PassPlan& plan);

}  // namespace drape
