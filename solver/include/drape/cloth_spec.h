// How a cloth is made before it is simulated: a flat grid, its pins, an accordion fold of its
// start and copies of it (grid.cpp, cloth_shapes.cpp). A scene (drape/scene_desc.h) names them;
// a mesh cloth is read by drape_io (drape/mesh.h) and folded and copied the same way.
#pragma once

#include "drape/math.h"
#include "drape/model.h"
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
    Listed,      ///< the particles of SceneDesc::pin_list (scene files: a list, --pin I,J,...)
};

/// "none", "corners" (the names scene files and --pins use) or "list".
const char* to_string(Pins pins);

/// Builds a grid cloth centred on the origin. Counts: particles (nx+1)(ny+1);
/// stretch nx(ny+1)+(nx+1)ny; shear 2nx ny; bending (nx+1)(ny-1)+(ny+1)(nx-1).
/// Fails (with a message) for sizes < 1 or above kMaxParticles; out of memory throws
/// OutOfMemory naming the size.
Result<ClothModel> build_grid(const GridSpec& spec);

/// Sets inverse mass 0 on the chosen particles (grid corners, or for meshes the highest vertices).
/// Pins::Listed pins nothing here: build_cloth pins the list once the cloth and its copies are built.
void apply_pins(ClothModel& model, Pins pins);

/// A cloth that starts folded like an accordion along x, from its flat rest shape: the rest
/// lengths and what self-collision counts as close at rest stay those of the flat cloth.
struct FoldSpec {
    int folds = 0;      ///< 0: starts flat; n: n folds, n + 1 layers stacked upward
    float gap = 0.1f;   ///< distance between neighbouring layers (m)
};

/// Sets `model.start` to the cloth folded by `spec` (0 folds: nothing changes). The cloth
/// must lie flat in the x-z plane (as grids and loaded meshes do). Each fold is a half turn of
/// straight pieces as long as the cloth's mean edge, so a grid's stretch and shear constraints
/// keep their rest lengths there; its bending constraints across the fold are the only ones
/// bent. Fails, with a message, for a cloth that is not flat or too narrow for the folds.
Status fold_cloth(ClothModel& model, const FoldSpec& spec);

/// Several copies of the cloth in one scene (two cloths falling on each other).
struct CopySpec {
    int count = 1;                  ///< number of cloths (1: the cloth alone)
    Vec3 offset{0.0f, 0.3f, 0.0f};  ///< from one copy to the next (m)
    float turn_deg = 45.0f;         ///< turn about the vertical from one copy to the next (degrees)
};

/// Appends count - 1 copies of the cloth: copy k moved by k * offset and turned k * turn_deg
/// about the vertical through the cloth's centre (rest and start positions alike, masses and
/// pins copied). Fails above kMaxParticles.
Status copy_cloth(ClothModel& model, const CopySpec& spec);

}  // namespace drape
