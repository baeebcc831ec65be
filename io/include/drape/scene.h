// Building scenes (drape_io): checking a SceneDesc (drape/scene_desc.h, the solver's), applying
// settings to it, building its cloth (a grid, or an OBJ mesh read here), reading its mesh
// colliders and starting its simulation.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "drape/model.h"
#include "drape/result.h"
#include "drape/scene_desc.h"
#include "drape/simulation.h"

namespace drape {

/// Pins by name ("none" or "corners"); fails naming the choices.
Result<Pins> parse_pins(const std::string& name);

/// The particles pinned (inverse mass 0) in `inv_mass`, ascending: what a scene's pin_list holds
/// for a cloth pinned by hand.
std::vector<int> pinned_particles(const std::vector<float>& inv_mass);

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
/// naming the grid's size, the file or the copies.
Result<ClothModel> build_cloth(const SceneDesc& scene, std::vector<std::string>* warnings = nullptr);

/// Reads every mesh collider of the scene that has a file (Collider::mesh_file) but no mesh
/// yet, so the scene can be built again without reading it twice. Repairs go to `warnings`.
/// Fails with one line naming the collider and the file; out of memory throws OutOfMemory naming
/// the file.
Status load_colliders(SceneDesc& scene, std::vector<std::string>* warnings = nullptr);

/// The simulation of a scene on `cloth` (from build_cloth). Backend "auto" becomes
/// auto_backend(); if that picked cuda and it fails to start, it falls back to omp. `note`
/// gets why the backend is the one it is ("" when asked for by name). An explicitly named
/// backend that fails is an error.
Result<std::unique_ptr<Simulation>> create_simulation(const SceneDesc& scene, ClothModel cloth,
                                                      std::string* note = nullptr);

}  // namespace drape
