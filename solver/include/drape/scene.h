// Scene builders: the seed's grid cloth and the default scene description.
#pragma once

#include "drape/model.h"
#include "drape/params.h"
#include "drape/result.h"

namespace drape {

/// How to build a rectangular grid cloth lying flat (in the x-z plane) at a height.
struct GridSpec {
    int nx = 500;             ///< cells along x
    int ny = 500;             ///< cells along z
    float spacing = 0.01f;    ///< cell size (m)
    float height = 2.2f;      ///< y of the cloth (m)
    bool stretch = true;      ///< edges along both axes
    bool shear = true;        ///< both diagonals of each cell
    bool bending = true;      ///< across two cells along both axes
};

/// Which particles start pinned.
enum class Pins {
    None,        ///< the cloth falls freely (the seed's scene)
    TopCorners,  ///< the two corners of the edge with the smallest z
};

/// Builds a grid cloth centred on the origin. Counts: particles (nx+1)(ny+1);
/// stretch nx(ny+1)+(nx+1)ny; shear 2nx ny; bending (nx+1)(ny-1)+(ny+1)(nx-1).
/// Fails (with a message) for sizes < 1 or above kMaxParticles.
Result<ClothModel> build_grid(const GridSpec& spec);

/// Sets inverse mass 0 on the chosen particles (grid corners, or for meshes the highest vertices).
void apply_pins(ClothModel& model, Pins pins);

}  // namespace drape
