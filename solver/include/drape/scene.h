// A scene: the cloth (a grid or an OBJ mesh), its pins, the parameters (colliders included) and
// how it is solved, in one description that every command and the viewer build from.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "drape/model.h"
#include "drape/params.h"
#include "drape/plan.h"
#include "drape/result.h"
#include "drape/simulation.h"
#include "drape/solver.h"
#include "drape/tunables.h"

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

/// "none" or "corners" (the names scene files and --pins use).
const char* to_string(Pins pins);
/// Pins by name; fails naming the choices.
Result<Pins> parse_pins(const std::string& name);

/// Builds a grid cloth centred on the origin. Counts: particles (nx+1)(ny+1);
/// stretch nx(ny+1)+(nx+1)ny; shear 2nx ny; bending (nx+1)(ny-1)+(ny+1)(nx-1).
/// Fails (with a message) for sizes < 1 or above kMaxParticles; out of memory throws
/// OutOfMemory naming the size.
Result<ClothModel> build_grid(const GridSpec& spec);

/// Sets inverse mass 0 on the chosen particles (grid corners, or for meshes the highest vertices).
void apply_pins(ClothModel& model, Pins pins);

/// How a scene is solved: the solve mode, its hybrid threshold and the backend.
struct SolveSetup {
    SolveMode mode = SolveMode::Hybrid;                ///< jacobi, coloring, hybrid or seed
    float hybrid_fraction = kDefaultHybridFraction;    ///< hybrid threshold, [0, 1]
    std::string backend = "auto";                      ///< a backend_names() entry, or "auto"
    SolverOptions options;                             ///< threads, device
};

/// Everything a simulation is made from. A new kind of input is one field here: the cloth's
/// source, its pins, the parameters (the colliders live in SimParams, where the solver reads
/// them: today the sphere and the ground) and the solve setup.
struct SceneDesc {
    GridSpec grid;             ///< the cloth when mesh_path is empty; its height places a mesh too
    std::string mesh_path;     ///< an OBJ file instead of the grid
    float mesh_width = 1.0f;   ///< the mesh is scaled to this width (m), see MeshOptions
    Pins pins = Pins::None;    ///< which particles start pinned
    SimParams params;          ///< step, substeps, compliance, colliders
    SolveSetup solve;          ///< mode, hybrid threshold, backend
};

/// "" when the scene can be built and run, else one line saying which value is wrong and why:
/// the backend's name, the grid's size (particle limit), spacing ([kMinGridSpacing,
/// kMaxGridSpacing]) and height, the mesh width, the hybrid threshold, the thread count, the
/// frame step (at most kMaxFrameDt) and everything validate_params checks. Every command-line
/// option and scene-file key is checked here, so they agree.
std::string validate_scene(const SceneDesc& scene);

/// One value given for a scene by a scene-file key or a command-line option: its name (for
/// messages) and how it sets the scene.
struct SceneSetting {
    std::string name;                          ///< e.g. "sphere.radius" or "--dt"
    std::function<void(SceneDesc&)> apply;     ///< sets the value
};

/// Applies the settings in order to `base` and validates the result (validate_scene). A failure
/// names the settings it depends on: those without which the message would change (one for a
/// bad value, both for a bad pair such as substeps and frame step), or the base's own problem.
Result<SceneDesc> apply_settings(const SceneDesc& base, const std::vector<SceneSetting>& settings);

/// The cloth of a scene: the grid, or the mesh read from mesh_path, with its pins. Mesh repairs
/// go to `warnings`. Fails with one line (bad grid size, unreadable or unusable mesh); out of
/// memory throws OutOfMemory naming the grid's size or the file.
/// Defined in drape_io (it reads files).
Result<ClothModel> build_cloth(const SceneDesc& scene, std::vector<std::string>* warnings = nullptr);

/// The simulation of a scene on `cloth` (from build_cloth). Backend "auto" becomes
/// auto_backend(); if that picked cuda and it fails to start, it falls back to omp. `note`
/// gets why the backend is the one it is ("" when asked for by name). An explicitly named
/// backend that fails is an error.
Result<std::unique_ptr<Simulation>> create_simulation(const SceneDesc& scene, ClothModel cloth,
                                                      std::string* note = nullptr);

}  // namespace drape
