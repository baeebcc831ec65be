// Nothing the user does to a resting cloth from the panels throws it up (issue 20): a box added
// under a cloth that lies at rest, touching it, lifts the part over it onto its top at a bounded
// speed (common/depenetration.h) and no higher.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drape/collision.h"
#include "offscreen_viewer.h"

namespace drape {
namespace {

// How far (m) the centre of mass and the highest particle may rise above where the change puts
// them: 5 mm, a tenth of a cell. A pop of the whole penetration resolved in one substep leaves at
// tens of m/s (ContactEnergy in tests/unit/test_contact_energy.cpp) and rises metres.
constexpr double kPopMargin = 0.005;
// "At rest" before the change: no particle faster than 1 cm/s.
constexpr double kRestSpeed = 0.01;

class RestPop : public OffscreenViewer {
protected:
    // Mass-weighted mean height of the free particles, the highest particle, the fastest.
    struct Shape {
        double com_y = 0.0, top = -1e30, speed = 0.0;
    };
    Shape shape() {
        const ParticleState s = sim().state();
        Shape out;
        double mass = 0.0;
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (!(s.inv_mass[i] > 0.0f)) continue;
            out.com_y += s.x[i].y / s.inv_mass[i];
            mass += 1.0 / s.inv_mass[i];
            out.top = std::max(out.top, static_cast<double>(s.x[i].y));
            out.speed = std::max(out.speed, static_cast<double>(length(s.v[i])));
        }
        out.com_y /= mass;
        return out;
    }

    // Running `frames` frames (lockstep: one simulated frame a drawn frame), the highest centre
    // of mass and particle over them, and the last frame's shape.
    struct After {
        double peak_com = -1e30, peak_top = -1e30;
        Shape last;
    };
    After run(int frames) {
        if (app_->ui().paused) click("Pause");
        After a;
        for (int i = 0; i < frames; ++i) {
            frame();
            const Shape s = shape();
            a.peak_com = std::max(a.peak_com, s.com_y);
            a.peak_top = std::max(a.peak_top, s.top);
            a.last = s;
        }
        click("Pause");
        return a;
    }

    // A 1 m cloth (20x20 cells of 5 cm) dropped 2 cm onto a 1.4 m wide box whose top is 2 cm below
    // the panel's new box's (0.5 m, standing on the ground: its top at 0.5 m), no sphere, serial.
    static SceneDesc shelf_scene() {
        SceneDesc d;
        d.grid.nx = d.grid.ny = 20;
        d.grid.spacing = 0.05f;
        d.grid.height = kShelfTop + 0.02f;
        d.params.sphere = false;
        d.params.colliders = {box_collider(Vec3{0.0f, 0.5f * kShelfTop, 0.0f}, Vec3{0.7f, 0.5f * kShelfTop, 0.7f})};
        d.solve.mode = SolveMode::Hybrid;
        d.solve.backend = "serial";
        return d;
    }
    static constexpr float kShelfTop = 0.48f;
};

// The cloth lies at rest on the shelf; "Add collider" puts the panel's box under its centre, 2 cm
// up through the cloth's middle. Pushed out in one substep (allowed_depth always 0), those
// particles threw the cloth: a particle 2.49 m up, the centre of mass 2.16 m. Lifted at the
// bounded speed, they come to rest on the new box's top (the highest particle 0.503 m, the centre
// of mass 0.4877 m at most, 0.4876 m settled): no particle rises above it by more than kPopMargin,
// the centre of mass never above where it settles by more.
TEST_F(RestPop, ABoxAddedUnderARestingClothLiftsItOntoTheBoxWithoutAPop) {
    open(shelf_scene(), 240, true);
    const Shape rest = shape();
    ASSERT_LT(rest.speed, kRestSpeed) << "the cloth is not at rest on the shelf";
    ASSERT_NEAR(rest.top, kShelfTop, 0.005) << "the cloth lies on the shelf";
    choose("new collider", "box");
    click("Add collider");
    ASSERT_EQ(sim().params().colliders.size(), 2u) << app_->stats().error;
    const Collider& box = sim().params().colliders[1];
    const double box_top = box.center.y + box.half_extents.y;
    ASSERT_GT(box_top, rest.top + 0.01) << "the new box must reach up through the cloth";
    const After a = run(120);
    std::printf("box: rest com %.4f top %.4f speed %.4f; box top %.3f; after: peak com %.4f top %.4f, last com %.4f "
                "speed %.4f\n",
                rest.com_y, rest.top, rest.speed, box_top, a.peak_com, a.peak_top, a.last.com_y, a.last.speed);
    const double on_top = box_top + sim().params().thickness;
    EXPECT_GT(a.last.top, on_top - 0.002) << "the box did not lift the cloth over it";
    EXPECT_LE(a.peak_top, on_top + kPopMargin) << "a particle popped above the new box";
    EXPECT_LE(a.peak_com, a.last.com_y + kPopMargin) << "the cloth rose above where it settles";
    EXPECT_LT(a.last.speed, 0.1) << "the cloth did not settle on the boxes";
}

}  // namespace
}  // namespace drape
