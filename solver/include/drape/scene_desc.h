// A scene: the cloth (a grid or an OBJ mesh), its pins, the parameters (colliders included) and
// how it is solved, in one description that every command and the viewer build from. The
// types only: the parameter table (drape/param_table.h) points into them; checking and building
// a scene is drape_io's (drape/scene.h).
#pragma once

#include <string>
#include <vector>

#include "drape/cloth_spec.h"
#include "drape/params.h"
#include "drape/plan.h"
#include "drape/solver.h"
#include "drape/tunables.h"

namespace drape {

/// How a scene is solved: the solve mode, its hybrid threshold and the backend.
struct SolveSetup {
    SolveMode mode = SolveMode::Auto;                  ///< jacobi, coloring, hybrid, seed, tiled or auto
    float hybrid_fraction = kDefaultHybridFraction;    ///< hybrid threshold, [0, 1]
    int tile_size = kDefaultTileSize;                  ///< tiled: particles along a tile's side
    std::string backend = "auto";                      ///< a backend_names() entry, or "auto"
    SolverOptions options;                             ///< threads, device
};

/// Everything a simulation is made from. A new kind of input is one field here: the cloth's
/// source, its pins, how it starts, the parameters (the colliders and the self-collision switch
/// live in SimParams, where the solver reads them) and the solve setup.
struct SceneDesc {
    GridSpec grid;             ///< the cloth when mesh_path is empty; its height places a mesh too
    std::string mesh_path;     ///< an OBJ file instead of the grid
    float mesh_width = 1.0f;   ///< the mesh is scaled to this width (m), see MeshOptions
    Pins pins = Pins::None;    ///< which particles start pinned
    /// With Pins::Listed, the pinned particles: indices of the built cloth (copies included),
    /// each at most once; ignored otherwise.
    std::vector<int> pin_list;
    FoldSpec fold;             ///< folded start (rest shape flat)
    CopySpec copies;           ///< more than one cloth
    SimParams params;          ///< step, substeps, compliance, self-collision, colliders
    SolveSetup solve;          ///< mode, hybrid threshold, backend
};

}  // namespace drape
