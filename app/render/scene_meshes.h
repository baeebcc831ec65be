// Procedural meshes of the scene (sphere) and the pass colours: no GL here.
#pragma once

#include <vector>

#include "drape/plan.h"
#include "render/renderer.h"

namespace drape {

/// Unit sphere at the origin: `verts` gets x y z nx ny nz per vertex, `indices` triangles.
void make_unit_sphere(int slices, int stacks, std::vector<float>& verts,
                      std::vector<unsigned>& indices);

/// One entry per pass view line: the two particles and the line's colour.
struct PassLine {
    int a = 0;      ///< first particle
    int b = 0;      ///< second particle
    float rgb[3] = {1.0f, 1.0f, 1.0f};  ///< pass colour
};
/// Lines for the pass view: every constraint of `type` (-1 = all) coloured by its pass.
std::vector<PassLine> pass_lines(const PassPlan& plan, int type);

}  // namespace drape
