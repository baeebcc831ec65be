// Stand-in for `drape shot` in builds without the off-screen renderer.
#include <iostream>

#include "cli/commands.h"

namespace drape {

void register_shot_command(CLI::App& root, int& exit_code) {
    CLI::App* cmd = root.add_subcommand("shot", "render off-screen with OSMesa (not in this build)");
    cmd->allow_extras();
    cmd->callback([&exit_code]() {
        std::cerr << "drape shot: drape was built without the viewer (DRAPE_VIEWER=OFF); "
                     "use drape run for headless results\n";
        exit_code = 2;
    });
}

}  // namespace drape
