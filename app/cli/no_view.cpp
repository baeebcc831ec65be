// Stand-ins for `drape view` and plain `drape` in builds without the viewer.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/scene_options.h"

namespace drape {

static const char* kNoViewer =
    "drape was built without the viewer (DRAPE_VIEWER=OFF, e.g. no GLFW found); "
    "use the headless commands: drape run, drape bench";

void register_view_command(CLI::App& root, int& exit_code) {
    auto opts = std::make_shared<SceneOptions>();
    CLI::App* cmd = root.add_subcommand("view", "open the viewer (not in this build)");
    add_scene_options(cmd, *opts);
    cmd->allow_extras();
    cmd->callback([&exit_code]() {
        std::cerr << "drape view: " << kNoViewer << "\n";
        exit_code = 2;
    });
}

int run_default_command(int& exit_code) {
    std::cerr << "drape: " << kNoViewer << "\n";
    exit_code = 2;
    return 2;
}

}  // namespace drape
