// The scene options every command shares (run, bench, view, shot), so their names and meanings
// agree everywhere, and the one parser that turns them into the solver's SceneDesc.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "drape/result.h"
#include "drape/scene.h"
#include "drape/tunables.h"

namespace drape {

/// What the user asked for on the command line. The defaults are the solver's (SceneDesc).
struct SceneOptions {
    std::string backend = SolveSetup().backend;       ///< "auto" or a backend_names() entry
    std::string mode = to_string(SolveSetup().mode);  ///< a solve_modes() name
    std::string grid;                                 ///< "N" or "NXxNY"; empty = the command's default
    double spacing = GridSpec().spacing;              ///< grid cell size (m)
    std::string mesh;                                 ///< OBJ file instead of a grid
    std::string pins = "none";                        ///< none | corners
    int frames = 0;                                   ///< frames to simulate (command-specific default)
    int substeps = SimParams().substeps;              ///< substeps per frame
    double dt = SimParams().frame_dt;                 ///< frame step (s)
    int threads = SolverOptions().threads;            ///< omp threads, 0 = all cores
    double jacobi_scale = SimParams().jacobi_scale;   ///< s
    double hybrid_fraction = SolveSetup().hybrid_fraction;  ///< hybrid threshold, [0, 1]
    bool no_sphere = !SimParams().sphere;             ///< drop the sphere

    /// True when --spacing is the default (as the float the grid gets).
    bool default_spacing() const { return static_cast<float>(spacing) == GridSpec().spacing; }
};

/// "" for "auto" and every backend_names() entry, else the one-line error naming the choices.
std::string check_backend_option(const std::string& name);

/// "" for every solve_modes() name, else the one-line error naming the choices.
std::string check_mode_option(const std::string& name);

/// Adds the shared options to a (sub)command.
void add_scene_options(CLI::App* cmd, SceneOptions& opts);

/// Parses "N" or "NXxNY"; fails with a message for junk, sizes < 1 or above the particle limit.
Result<GridSpec> parse_grid(const std::string& text, int default_n);

/// The scene the options describe, every value checked: fails with one line naming the option
/// (the caller prints it and exits 2); what it echoes of the values is quoted and cut short.
/// `default_grid` is used when --grid and --mesh are absent.
/// Builds nothing: build_cloth(scene) reads a mesh, create_simulation starts the solver.
Result<SceneDesc> scene_from_options(const SceneOptions& opts, int default_grid);

}  // namespace drape
