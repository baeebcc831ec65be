// drape: cloth simulation with Jacobi, graph-coloring and hybrid XPBD solvers.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
    int exit_code = 0;
    CLI::App app{"drape: XPBD cloth with Jacobi, graph-coloring and hybrid solvers (serial, OpenMP, CUDA)"};
    app.require_subcommand(0, 1);
    drape::register_run_command(app, exit_code);
    drape::register_bench_command(app, exit_code);
    drape::register_view_command(app, exit_code);
    drape::register_shot_command(app, exit_code);
    const std::string version = drape::version_text();
    app.set_version_flag("--version", version);
    for (CLI::App* sub : app.get_subcommands({})) sub->set_version_flag("--version", version);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "drape: " << e.what() << " (see drape --help)\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "drape: error: " << e.what() << "\n";
        return 2;
    }
    if (app.get_subcommands().empty()) {
        try {
            return drape::run_default_command(exit_code);
        } catch (const std::exception& e) {
            std::cerr << "drape: error: " << e.what() << "\n";
            return 2;
        }
    }
    return exit_code;
}
