// The scene options every command shares (run, bench, view, shot), so their names and meanings
// agree everywhere, and the one parser that turns them into the solver's SceneDesc.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "drape/result.h"
#include "drape/scene.h"
#include "drape/tunables.h"

namespace drape {

/// What the user asked for on the command line.
struct SceneOptions {
    std::string backend = "auto";  ///< "auto" or a backend_names() entry
    std::string mode = "hybrid";   ///< a solve_modes() name
    std::string grid;              ///< "N" or "NXxNY"; empty = the command's default
    double spacing = 0.01;         ///< grid cell size (m)
    std::string mesh;              ///< OBJ file instead of a grid
    std::string pins = "none";     ///< none | corners
    int frames = 0;                ///< frames to simulate (command-specific default)
    int substeps = 30;             ///< substeps per frame
    double dt = 1.0 / 60.0;        ///< frame step (s)
    int threads = 0;               ///< omp threads, 0 = all cores
    double jacobi_scale = 0.2;     ///< s
    double hybrid_fraction = kDefaultHybridFraction;  ///< hybrid threshold, [0, 1]
    bool no_sphere = false;        ///< drop the sphere

    /// True when --spacing was left at its default.
    bool default_spacing() const { return spacing == SceneOptions().spacing; }
};

/// "" for "auto" and every backend_names() entry, else the one-line error naming the choices.
std::string check_backend_option(const std::string& name);

/// Adds the shared options to a (sub)command.
void add_scene_options(CLI::App* cmd, SceneOptions& opts);

/// Parses "N" or "NXxNY"; fails with a message for junk, sizes < 1 or above the particle limit.
Result<GridSpec> parse_grid(const std::string& text, int default_n);

/// The scene the options describe, every value checked: fails with one line naming the option
/// (the caller prints it and exits 2). `default_grid` is used when --grid and --mesh are absent.
/// Builds nothing: build_cloth(scene) reads a mesh, create_simulation starts the solver.
Result<SceneDesc> scene_from_options(const SceneOptions& opts, int default_grid);

}  // namespace drape
