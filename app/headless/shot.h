// Rendering one frame of a Simulation off-screen through the viewer's own frame loop
// (ViewerApp in lockstep mode on an OsmesaPlatform): what `drape shot` runs.
#pragma once

#include <memory>

#include "drape/simulation.h"
#include "image.h"
#include "osmesa_platform.h"
#include "render/viewer_app.h"

namespace drape {

/// What the shot shows besides the scene.
struct ShotView {
    bool ui = false;           ///< draw the ImGui panels
    bool wireframe = false;    ///< cloth as wireframe
    bool pass_colors = false;  ///< cloth painted by solver pass
};

/// Number of frames rendered (without stepping) before the one read back: ImGui hides
/// windows that fit their contents on the frame they appear and settles their size on the
/// next, so the third frame is the first with the final layout.
constexpr int kSettleFrames = 3;

/// Renders the simulation's current state (paused: nothing is stepped) into the platform's
/// buffer and reads the last frame back. Fails with one line when the renderer cannot start.
Result<Image> render_shot(std::unique_ptr<Simulation> sim, OsmesaPlatform& platform,
                          const ShotView& view, const ViewerConfig& config);

}  // namespace drape
