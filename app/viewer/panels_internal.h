// Internal to the panels: the Stats panel lives in its own file.
#pragma once

#include "viewer/panels.h"

namespace drape {

/// Draws the Stats panel (read-only: it asks for nothing).
void stats_panel(const Simulation& sim, const Stats& stats, const UiState& ui);

}  // namespace drape
