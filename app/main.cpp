// drape: cloth simulation with Jacobi, graph-coloring and hybrid XPBD solvers.
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "drape/out_of_memory.h"
#include "drape/printable.h"

namespace {

// Long enough for any message of drape's own; what CLI11 echoes of the arguments is cut there.
constexpr size_t kMaxMessageChars = 300;

// What every message line starts with: "drape run" when the first argument names a command,
// as the commands' own messages do, else "drape".
std::string message_prefix(const CLI::App& app, int argc, char** argv) {
    if (argc < 2) return "drape";
    for (const CLI::App* sub : app.get_subcommands({}))
        if (sub->get_name() == argv[1]) return "drape " + sub->get_name();
    return "drape";
}

// Runs a command (the parse runs the chosen command's callback) and turns what it throws into
// one line and an exit code: out of memory 3 (no fault of the input), anything else 2.
template <class F>
int guarded(const std::string& prefix, F&& command) {
    try {
        return command();
    } catch (const std::bad_alloc& e) {
        std::cerr << prefix << ": " << drape::out_of_memory_line(e) << "\n";
        return drape::kExitOutOfMemory;
    } catch (const std::exception& e) {
        std::cerr << prefix << ": " << drape::printable(e.what(), kMaxMessageChars) << "\n";
        return drape::kExitBadInput;
    }
}

}  // namespace

int main(int argc, char** argv) {
    int exit_code = 0;
    CLI::App app{"drape: XPBD cloth with Jacobi, graph-coloring and hybrid solvers (serial, OpenMP, CUDA)"};
    app.require_subcommand(0, 1);
    drape::register_run_command(app, exit_code);
    drape::register_bench_command(app, exit_code);
    drape::register_view_command(app, exit_code);
    drape::register_shot_command(app, exit_code);
    drape::register_params_command(app, exit_code);
    const std::string version = drape::version_text();
    app.set_version_flag("--version", version);
    for (CLI::App* sub : app.get_subcommands({})) sub->set_version_flag("--version", version);
    const std::string prefix = message_prefix(app, argc, argv);
    return guarded(prefix, [&]() {
        try {
            app.parse(argc, argv);
        } catch (const CLI::CallForHelp& e) {
            return app.exit(e);
        } catch (const CLI::CallForAllHelp& e) {
            return app.exit(e);
        } catch (const CLI::CallForVersion& e) {
            return app.exit(e);
        } catch (const CLI::ParseError& e) {
            std::cerr << prefix << ": " << drape::printable(e.what(), kMaxMessageChars) << " (see " << prefix
                      << " --help)\n";
            return drape::kExitBadInput;
        }
        return app.get_subcommands().empty() ? drape::run_default_command(exit_code) : exit_code;
    });
}
