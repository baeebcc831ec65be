// Scene and solver options shared by every command (run, bench, view, shot), so their
// names and meanings agree everywhere.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "drape/params.h"
#include "drape/plan.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "drape/tunables.h"

namespace drape {

/// What the user asked for on the command line.
struct SceneOptions {
    std::string backend = "auto";  ///< auto | serial | omp | cuda
    std::string mode = "hybrid";   ///< jacobi | coloring | hybrid | seed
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
};

/// Adds the shared options to a (sub)command. `frames_default` documents the command's default.
void add_scene_options(CLI::App* cmd, SceneOptions& opts, bool with_frames = true);

/// Parses "N" or "NXxNY"; fails with a message for junk, sizes < 1 or above the particle limit.
Result<GridSpec> parse_grid(const std::string& text, int default_n);

/// The scene the options describe (grid or mesh, pins, parameters), validated.
struct SceneSetup {
    ClothModel model;              ///< the cloth
    SimParams params;              ///< its parameters
    SolveMode mode = SolveMode::Hybrid;  ///< requested mode
    std::string backend;           ///< resolved backend name (auto resolved)
    std::string backend_note;      ///< why auto picked what it picked (or "")
    std::vector<std::string> warnings;  ///< mesh warnings
};
/// Builds the scene; `default_grid` is used when --grid and --mesh are absent.
/// Fails with one clear line (the caller prints it and exits 2).
Result<SceneSetup> build_scene(const SceneOptions& opts, int default_grid);

/// Creates the simulation for a scene; if auto picked cuda and it fails, falls back to omp
/// and appends the reason to `note`. An explicitly requested backend that fails is an error.
Result<std::unique_ptr<Simulation>> make_simulation(SceneSetup& setup, const SceneOptions& opts,
                                                    std::string* note);

}  // namespace drape
