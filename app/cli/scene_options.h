// The scene options every command shares (run, bench, view, shot), so their names and meanings
// agree everywhere, and the one parser that turns them (over a scene file, if given) into the
// solver's SceneDesc.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "drape/result.h"
#include "drape/scene.h"
#include "drape/tunables.h"

namespace drape {

/// SimParams' compliance per constraint type, as a list.
inline std::vector<float> default_compliance() {
    const SimParams p;
    return std::vector<float>(p.compliance, p.compliance + kNumConstraintTypes);
}

/// What the user asked for on the command line. The defaults are the solver's (SceneDesc).
struct SceneOptions {
    std::string scene_file;                           ///< --scene: a scene file the options override
    std::string backend = SolveSetup().backend;       ///< "auto" or a backend_names() entry
    std::string mode = to_string(SolveSetup().mode);  ///< a solve_modes() name
    std::string grid;                                 ///< "N" or "NXxNY"; empty = the command's default
    double spacing = GridSpec().spacing;              ///< grid cell size (m)
    std::string mesh;                                 ///< OBJ file instead of a grid
    std::string pins = "none";                        ///< none | corners
    std::vector<std::string> pin_list;                ///< --pin I,J,...: particle indices (decimal)
    int frames = 0;                                   ///< frames to simulate (command-specific default)
    int substeps = SimParams().substeps;              ///< substeps per frame
    double dt = SimParams().frame_dt;                 ///< frame step (s)
    int threads = SolverOptions().threads;            ///< omp threads, 0 = all cores
    std::string cuda_variant = to_string(SolverOptions().cuda_variant);  ///< how cuda issues a frame
    double jacobi_scale = SimParams().jacobi_scale;   ///< Jacobi relaxation omega
    double hybrid_fraction = SolveSetup().hybrid_fraction;  ///< hybrid threshold, [0, 1]
    int tile_size = SolveSetup().tile_size;           ///< tiled: particles along a tile's side
    bool no_sphere = !SimParams().sphere;             ///< drop the sphere
    std::string tethers = SimParams().tethers ? "on" : "off";  ///< --tethers on|off
    std::vector<float> compliance = default_compliance();  ///< m/N per ConstraintType
    double friction = SimParams().friction;           ///< contact friction, [0, 1]
    double tear = 0.0;                                ///< tear strain (SimParams::tear_strain), 0 = off
    double thickness = SimParams().thickness;         ///< contact thickness (m)
    bool self_collision = SimParams().self_collision;  ///< keep the cloth from passing through itself
    std::optional<double> collision_radius;           ///< particle radius (m); absent: from the cloth
    std::vector<std::string> colliders;               ///< OBJ collider meshes, at their file's coordinates
    std::vector<std::vector<float>> boxes;            ///< box colliders: CX,CY,CZ,HX,HY,HZ[,RX,RY,RZ]
    std::vector<std::vector<float>> capsules;         ///< capsule colliders: AX,AY,AZ,BX,BY,BZ,R
    // --collider, --box and --capsule add to a scene file's colliders; the rest replace its values.
    int folds = FoldSpec().folds;                     ///< folded start: folds (0 = flat)
    double fold_gap = FoldSpec().gap;                 ///< folded start: distance between layers (m)
    int copies = CopySpec().count;                    ///< cloths in the scene
    std::vector<float> copy_offset = {CopySpec().offset.x, CopySpec().offset.y, CopySpec().offset.z};  ///< m
    double copy_turn = CopySpec().turn_deg;           ///< degrees about the vertical per copy
    // The air (air_options.cpp): any of these given turns it on.
    std::vector<float> wind = {0.0f, 0.0f, 0.0f};     ///< --wind: mean air velocity X,Y,Z (m/s)
    double gust = AirParams().gust;                   ///< --gust: strength in [0, 1]
    double gust_period = AirParams().gust_period;     ///< --gust-period (s)
    int gust_seed = AirParams().seed;                 ///< --gust-seed
    double air_drag = AirParams().drag;               ///< --air-drag: C_d
    double air_lift = AirParams().lift;               ///< --air-lift: C_l
    double cloth_density = AirParams().cloth_density;  ///< --cloth-density (kg/m^2)
    bool air = false;                                 ///< --air: on without other air options

    /// The command the options were added to (add_scene_options): it says which were given.
    const CLI::App* command = nullptr;
    /// Options set by the caller rather than typed (bench sets --grid, --backend, --mode).
    std::set<std::string> also_given;
    /// True when option `name` ("--dt") was given: only given options override a scene file.
    bool given(const std::string& name) const;
};

/// "" for "auto" and every backend_names() entry, else the one-line error naming the choices.
std::string check_backend_option(const std::string& name);

/// "" for every solve_modes() name, else the one-line error naming the choices.
std::string check_mode_option(const std::string& name);

/// Adds the shared options to a (sub)command.
void add_scene_options(CLI::App* cmd, SceneOptions& opts);

/// Adds the air options (--air, --wind, --gust, ...) to a (sub)command (air_options.cpp).
void add_air_options(CLI::App* cmd, SceneOptions& opts);
/// "" or the one line for a badly shaped air option (--wind wants 3 numbers).
std::string check_air_options(const SceneOptions& opts);
/// The given air options as settings: each turns the air on and sets its value.
void add_air_settings(const SceneOptions& opts, std::vector<SceneSetting>& out);

/// Parses "N" or "NXxNY"; fails with a message for junk, sizes < 1 or above the particle limit.
Result<GridSpec> parse_grid(const std::string& text, int default_n);

/// `default_grid` for scene_from_options: the same backend-aware default scene as the viewer's:
/// the lecture's 500x500 cells of 1 cm where the backend is cuda, else kCpuDefaultGrid cells
/// over the same 5 m.
constexpr int kBackendAwareGrid = 0;

/// The scene the options describe: the scene file's (--scene) if given, with every given
/// option overriding it, every value checked (validate_scene). Fails with one line naming the
/// option or key (the caller prints it and exits 2); what it echoes of the values is quoted and
/// cut short. When neither the options nor the file name a cloth, the cloth is `default_grid`
/// cells of 1 cm (or kBackendAwareGrid) and `default_note` (optional) says which. Builds
/// nothing: build_cloth(scene) reads a mesh, load_colliders(scene) the collider meshes,
/// create_simulation starts the solver.
Result<SceneDesc> scene_from_options(const SceneOptions& opts, int default_grid, std::string* default_note = nullptr);

}  // namespace drape
