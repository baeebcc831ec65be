#include "cli/view_choice.h"

namespace drape {

void add_view_choice(CLI::App* cmd, ViewChoice& choice) {
    cmd->add_option("--view", choice.view,
                    "how the cloth is drawn: shaded, wireframe, passes (by solver pass) or strain (each triangle "
                    "by its stretch, with a legend)")
        ->check(CLI::IsMember({"shaded", "wireframe", "passes", "strain"}))
        ->capture_default_str();
    cmd->add_option("--strain-range", choice.strain_range_pct,
                    "the strain view's range in %: the stretch drawn red (and above)")
        ->check(CLI::Range(100.0 * kMinStrainRange, 100.0 * kMaxStrainRange))
        ->capture_default_str();
}

void apply_view_choice(const ViewChoice& choice, ViewToggles& t) {
    t.wireframe |= choice.view == "wireframe";
    t.pass_view |= choice.view == "passes";
    t.strain = choice.view == "strain";
    t.strain_range = choice.strain_range_pct / 100.0f;
}

}  // namespace drape
