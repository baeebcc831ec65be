// Procedural meshes of the scene (sphere) and the pass colours: no GL here.
#pragma once

#include <vector>

#include "drape/plan.h"
#include "render/renderer.h"

namespace drape {

/// Unit sphere at the origin: `verts` gets x y z nx ny nz per vertex, `indices` triangles.
void make_unit_sphere(int slices, int stacks, std::vector<float>& verts,
                      std::vector<unsigned>& indices);

/// For a grid cloth made by build_grid (recognised by its name "grid NXxNY", counts and
/// triangle layout) and more than `budget` triangles: a coarser surface over every k-th grid
/// vertex, k the smallest stride that fits the budget, with the same winding. Empty for any
/// other model or when it fits. `stride` gets k (1 when empty).
std::vector<Triangle> coarse_grid_triangles(const ClothModel& model, size_t budget, int* stride);

/// One entry per pass view line: the two particles and the line's colour.
struct PassLine {
    int a = 0;      ///< first particle
    int b = 0;      ///< second particle
    float rgb[3] = {1.0f, 1.0f, 1.0f};  ///< pass colour
};
/// Lines for the pass view: every constraint of `type` (-1 = all) in pass `index` (-1 = all)
/// coloured by its pass, or in a tiled pass by its tile and the tile's color.
std::vector<PassLine> pass_lines(const PassPlan& plan, int type, int index);

}  // namespace drape
