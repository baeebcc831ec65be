// Greedy graph coloring of constraints: sets in which no two constraints share a particle.
#pragma once

#include <string>
#include <vector>

#include "drape/model.h"

namespace drape {

/// Color per constraint (index into the model's constraint list) and the color count.
struct Coloring {
    std::vector<int> color;  ///< color of each constraint, 0..num_colors-1
    int num_colors = 0;      ///< number of sets
    std::string order;       ///< which constraint order produced it ("natural", "recolor-2", ...)

    /// Size of each color (constraints per set).
    std::vector<int> sizes() const;
};

/// The seed's greedy algorithm over `ids` (constraint indices, in the order given): each set takes
/// every remaining constraint whose particles are not yet in the set. Implemented as first-fit
/// (each constraint takes the lowest color free at both its particles), which yields exactly the
/// same sets. Every particle counts as movable, so pinning and dragging never invalidate it.
/// Constraints not in `ids` get color -1.
Coloring greedy_color(const ClothModel& model, const std::vector<int>& ids);

/// Best coloring found: natural order, then iterated-greedy rounds (tunables.h); keeps fewer
/// colors, then the smaller tail (constraints outside the max-valence largest colors).
Coloring color_constraints(const ClothModel& model, const std::vector<int>& ids);
/// color_constraints over all constraints.
Coloring color_constraints(const ClothModel& model);

/// "" when no two constraints of one color share a particle, else a message naming the clash.
std::string check_coloring(const ClothModel& model, const Coloring& coloring);

/// Constraints outside the `keep` largest colors (the long tail hybrid merges).
long long tail_size(const Coloring& coloring, int keep);

}  // namespace drape
