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
    Listed,      ///< the particles of SceneDesc::pin_list (scene files: a list, --pin I,J,...)
};

/// "none", "corners" (the names scene files and --pins use) or "list".
const char* to_string(Pins pins);
/// Pins by name ("none" or "corners"); fails naming the choices.
Result<Pins> parse_pins(const std::string& name);

/// Builds a grid cloth centred on the origin. Counts: particles (nx+1)(ny+1);
/// stretch nx(ny+1)+(nx+1)ny; shear 2nx ny; bending (nx+1)(ny-1)+(ny+1)(nx-1).
/// Fails (with a message) for sizes < 1 or above kMaxParticles; out of memory throws
/// OutOfMemory naming the size.
Result<ClothModel> build_grid(const GridSpec& spec);

/// Sets inverse mass 0 on the chosen particles (grid corners, or for meshes the highest vertices).
/// Pins::Listed pins nothing here: build_cloth pins the list once the cloth and its copies are built.
void apply_pins(ClothModel& model, Pins pins);

/// The particles pinned (inverse mass 0) in `inv_mass`, ascending: what a scene's pin_list holds
/// for a cloth pinned by hand.
std::vector<int> pinned_particles(const std::vector<float>& inv_mass);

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

/// How a scene is solved: the solve mode, its hybrid threshold and the backend.
struct SolveSetup {
    SolveMode mode = SolveMode::Hybrid;                ///< jacobi, coloring, hybrid, seed or tiled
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

/// "" when the scene can be built and run, else one line saying which value is wrong and why:
/// the backend's name, the grid's size (particle limit), spacing ([kMinGridSpacing,
/// kMaxGridSpacing]) and height, the mesh width, the pin list (indices >= 0, each once, and for
/// a grid below its particle count; a mesh's count is known when build_cloth reads it), the hybrid threshold, the thread count, the
/// frame step (at most kMaxFrameDt), the fold and copies ranges and everything validate_params
/// checks, except that a mesh collider with a mesh_file not read yet (load_colliders) has only
/// its placement and scale checked. Every command-line option and scene-file key is checked
/// here, so they agree.
std::string validate_scene(const SceneDesc& scene);

/// Cells per side of the default cloth without CUDA: the lecture's 5 m cloth at a resolution
/// two CPU cores simulate in real time (docs/BENCHMARKS.md, "Viewer").
constexpr int kCpuDefaultGrid = 100;
/// Cells per side of the default cloth where CUDA runs: the lecture's scene.
constexpr int kCudaDefaultGrid = 500;

/// The cloth a scene gets when neither its scene file nor an option names one: the lecture's
/// 500x500 cells of 1 cm where `backend` ("auto": auto_backend()) is cuda, else kCpuDefaultGrid
/// cells over the same 5 m. `note` (optional) says which, for the user.
GridSpec default_grid(const std::string& backend, std::string* note = nullptr);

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

/// The cloth of a scene: the grid, or the mesh read from mesh_path, with its pins, folded and
/// copied as asked. Mesh repairs go to `warnings`. Fails with one line (bad grid size,
/// unreadable or unusable mesh, folds that do not fit, a pin beyond the cloth's particles); out of memory throws OutOfMemory
/// naming the grid's size, the file or the copies. Defined in drape_io (it reads files).
Result<ClothModel> build_cloth(const SceneDesc& scene, std::vector<std::string>* warnings = nullptr);

/// Reads every mesh collider of the scene that has a file (Collider::mesh_file) but no mesh
/// yet, so the scene can be built again without reading it twice. Repairs go to `warnings`.
/// Fails with one line naming the collider and the file; out of memory throws OutOfMemory naming
/// the file. Defined in drape_io.
Status load_colliders(SceneDesc& scene, std::vector<std::string>* warnings = nullptr);

/// The simulation of a scene on `cloth` (from build_cloth). Backend "auto" becomes
/// auto_backend(); if that picked cuda and it fails to start, it falls back to omp. `note`
/// gets why the backend is the one it is ("" when asked for by name). An explicitly named
/// backend that fails is an error.
Result<std::unique_ptr<Simulation>> create_simulation(const SceneDesc& scene, ClothModel cloth,
                                                      std::string* note = nullptr);

}  // namespace drape
