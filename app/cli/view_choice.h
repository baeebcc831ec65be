// How the cloth is drawn, chosen on the command line of `drape view` and `drape shot`:
// --view (shaded, wireframe, passes, strain) and the strain view's --strain-range.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "render/strain_view.h"

namespace drape {

/// The options' values.
struct ViewChoice {
    std::string view = "shaded";                           ///< shaded, wireframe, passes or strain
    float strain_range_pct = 100.0f * kDefaultStrainRange;  ///< the strain view's range (%)
};

/// Adds --view and --strain-range to `cmd`.
void add_view_choice(CLI::App* cmd, ViewChoice& choice);

/// The view toggles the choice sets, on top of what --wireframe and --pass-view set.
struct ViewToggles {
    bool wireframe = false;    ///< cloth as wireframe
    bool pass_view = false;    ///< cloth painted by solver pass
    bool strain = false;       ///< cloth painted by strain
    float strain_range = kDefaultStrainRange;  ///< the strain view's range (fraction)
};
/// Applies `choice` to `t`.
void apply_view_choice(const ViewChoice& choice, ViewToggles& t);

}  // namespace drape
