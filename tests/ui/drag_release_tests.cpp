// A drag never throws the cloth (issue 20), dragged off-screen as a user does: a hard drag with
// the mouse and letting go, after which the cloth's centre of mass never rises above the highest
// the drag took it.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "offscreen_viewer.h"

namespace drape {
namespace {

class DragRelease : public OffscreenViewer {
protected:
    // The issue's scene: a 3 m cloth of 60x60 cells of 5 cm over the sphere, serial, hybrid.
    static SceneDesc issue_scene() {
        SceneDesc d;
        d.grid.nx = d.grid.ny = 60;
        d.grid.spacing = 0.05f;
        d.solve.mode = SolveMode::Hybrid;
        d.solve.backend = "serial";
        return d;
    }

    // Mass-weighted mean height of the free particles (m).
    double com_y() {
        const ParticleState s = sim().state();
        double y = 0.0, mass = 0.0;
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (!(s.inv_mass[i] > 0.0f)) continue;
            y += s.x[i].y / s.inv_mass[i];
            mass += 1.0 / s.inv_mass[i];
        }
        return y / mass;
    }

    // Running, one simulated frame per drawn frame (lockstep).
    void run(int frames) {
        app_->ui().paused = false;
        for (int i = 0; i < frames; ++i) frame();
    }
};

// The issue's drag, done hard: the cloth on the sphere is grabbed on top, the mouse thrown
// 150 px up in two frames (the target 0.67 m up) and held there 1.5 s, then let go. The held
// particle follows at most twice the drag's speed (a spring's overshoot; here 1.0 m/s), and after
// release the cloth never rises above where the drag took it (1.484 m after, 1.494 m at most while
// dragged). The drag without a speed passes here too (1.35 m/s: the whole cloth hangs from this
// particle); tests/unit/test_drag.cpp's DragSpeed tests are the ones that fail without it.
TEST_F(DragRelease, ADragDoneHardAndLetGoNeverThrowsTheClothAboveWhereItWasTaken) {
    open(issue_scene(), 300, false);
    const int top = 30 * 61 + 30;  // the middle particle, on top of the sphere
    const ImVec2 p = project(sim().positions()[top]);
    platform_->set_mouse(p.x, p.y, false);
    frame();
    platform_->set_mouse(p.x, p.y, true);
    frame();
    const int held = sim().grabbed();
    ASSERT_GE(held, 0) << "the press on the cloth grabbed nothing";
    const float y0 = sim().positions()[held].y;
    app_->ui().paused = false;
    double highest = com_y(), fastest = 0.0;
    for (int k = 1; k <= 90; ++k) {
        platform_->set_mouse(p.x, p.y - 75.0f * static_cast<float>(std::min(k, 2)), true);
        frame();
        highest = std::max(highest, com_y());
        fastest = std::max(fastest, static_cast<double>(length(sim().state().v[held])));
    }
    const float lifted = sim().drag_target().y - y0;
    EXPECT_GT(lifted, 0.3f) << "the drag was not hard: the target is only " << lifted << " m above where it was";
    EXPECT_LT(fastest, 2.0 * sim().params().drag_speed) << "the held particle was yanked";  // a spring's overshoot at most
    platform_->set_mouse(p.x, p.y - 150.0f, false);
    frame();
    ASSERT_EQ(sim().grabbed(), -1);
    double after = com_y();
    for (int i = 0; i < 120; ++i) {
        frame();
        after = std::max(after, com_y());
    }
    std::printf("lifted %.3f m, held particle at most %.2f m/s; centre of mass: highest while dragged %.4f m, "
                "after release %.4f m\n", lifted, fastest, highest, after);
    EXPECT_LE(after, highest) << "the cloth rose " << after - highest << " m above where the drag took it";
}

}  // namespace
}  // namespace drape
