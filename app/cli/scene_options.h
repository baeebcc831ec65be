// The scene options every command shares (run, bench, view, shot), so their names and meanings
// agree everywhere, and the one parser that turns them (over a scene file, if given) into the
// solver's SceneDesc.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "drape/param_table.h"
#include "drape/result.h"
#include "drape/scene.h"
#include "drape/tunables.h"

namespace drape {

/// SimParams' compliance per constraint type, as a list.
inline std::vector<float> default_compliance() {
    const SimParams p;
    return std::vector<float>(p.compliance, p.compliance + kNumConstraintTypes);
}

/// The value of one table parameter's option (param_table.h) while CLI11 parses: the field its
/// kind reads into. Starts at the SceneDesc's default.
struct ParamOption {
    const ParamSpec* spec = nullptr;  ///< the table entry
    double number = 0.0;              ///< a float parameter
    int whole = 0;                    ///< an int parameter
    bool flag = false;                ///< --flag / --no-flag given
    std::string on_off;               ///< --flag on|off
    std::vector<float> vec;           ///< X,Y,Z
};

/// One ParamOption per table entry with a ParamCli::Value, Flag, NoFlag or OnOff option.
std::vector<ParamOption> param_options();

/// What the user asked for on the command line. The defaults are the solver's (SceneDesc).
/// The table's options (param_table.h) are in `params`; the rest have their own syntax.
struct SceneOptions {
    std::string scene_file;                           ///< --scene: a scene file the options override
    std::string backend = SolveSetup().backend;       ///< "auto" or a backend_names() entry
    std::string mode = to_string(SolveSetup().mode);  ///< a solve_modes() name or "auto"
    std::string grid;                                 ///< "N" or "NXxNY"; empty = the command's default
    std::string mesh;                                 ///< OBJ file instead of a grid
    std::string pins = "none";                        ///< none | corners
    std::vector<std::string> pin_list;                ///< --pin I,J,...: particle indices (decimal)
    int frames = 0;                                   ///< frames to simulate (command-specific default)
    int threads = SolverOptions().threads;            ///< omp threads, 0 = all cores
    std::string cuda_variant = to_string(SolverOptions().cuda_variant);  ///< how cuda issues a frame
    std::vector<float> compliance = default_compliance();  ///< m/N per ConstraintType
    std::optional<double> collision_radius;           ///< particle radius (m); absent: from the cloth
    std::vector<std::string> colliders;               ///< OBJ collider meshes, at their file's coordinates
    std::vector<std::vector<float>> boxes;            ///< box colliders: CX,CY,CZ,HX,HY,HZ[,RX,RY,RZ]
    std::vector<std::vector<float>> capsules;         ///< capsule colliders: AX,AY,AZ,BX,BY,BZ,R
    // --collider, --box and --capsule add to a scene file's colliders; the rest replace its values.
    std::vector<ParamOption> params = param_options();  ///< --spacing, --substeps, --friction, ...

    /// The table option `flag` ("--substeps"); it must be one (else throws std::logic_error).
    const ParamOption& param(const std::string& flag) const;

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

/// Adds the table's options (param_table.h: --spacing, --friction, --wind, ...) to a
/// (sub)command, with the table's help, range and default (param_options.cpp).
void add_param_options(CLI::App* cmd, SceneOptions& opts);
/// "" or the one line for a badly shaped table option (--wind wants 3 numbers).
std::string check_param_options(const SceneOptions& opts);
/// The given table options as settings; an air option also turns the air on.
void add_param_settings(const SceneOptions& opts, std::vector<SceneSetting>& out);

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
