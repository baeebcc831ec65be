// Each command registers itself on the root CLI11 app. Commands return their exit code
// through `exit_code`: 0 ok, 1 simulation failure (e.g. non-finite), 2 bad input or setup,
// 3 out of memory (main turns a std::bad_alloc from anywhere into it).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace drape {

/// Exit code for bad input or setup (README).
constexpr int kExitBadInput = 2;
/// Exit code when memory runs out: the same input may run on a bigger machine (README).
constexpr int kExitOutOfMemory = 3;

/// `drape run`: simulate the scene headless, print a report (JSON with --json).
void register_run_command(CLI::App& root, int& exit_code);
/// `drape bench`: one JSON line per backend x mode x size.
void register_bench_command(CLI::App& root, int& exit_code);
/// `drape view`: the OpenGL viewer (a stub that explains itself in builds without it).
void register_view_command(CLI::App& root, int& exit_code);
/// `drape shot`: render off-screen through OSMesa (a stub in builds without the viewer).
void register_shot_command(CLI::App& root, int& exit_code);
/// `drape params`: the parameter table (--markdown: the README's).
void register_params_command(CLI::App& root, int& exit_code);
/// "drape 0.1.0 (CUDA backend: built; viewer: built)": what --version prints on every command.
std::string version_text();
/// What `drape` with no subcommand does: the viewer where built, else an explanation.
int run_default_command(int& exit_code);

}  // namespace drape
