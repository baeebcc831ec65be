// An alternative constraint coloring measured against the solver's greedy one (the mesh tests
// and bench/mesh_coloring_study.cpp; docs/BENCHMARKS.md, ## Meshes). Not part of the product.
#pragma once

#include <vector>

#include "drape/coloring.h"
#include "drape/model.h"

namespace drape {

/// Edge coloring by Misra-Gries: particles are vertices, constraints edges, so a simple graph
/// (no repeated particle pair) gets at most max_valence + 1 colors (Vizing), where first-fit
/// greedy can need up to 2 max_valence - 1. Colors are numbered by decreasing size; repeated
/// pairs, if any, take first-fit colors above. Constraints not in `ids` get -1.
Coloring vizing_color(const ClothModel& model, const std::vector<int>& ids);

}  // namespace drape
