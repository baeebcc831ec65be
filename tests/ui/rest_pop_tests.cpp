// Nothing the user does to a resting cloth from the panels throws it up (issue 20): a box added
// under a cloth that lies at rest, touching it, lifts the part over it onto its top at a bounded
// speed (common/depenetration.h) and no higher; self-collision switched on over a cloth whose
// layers lie through each other parts them at that speed, and no higher.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drape/collision.h"
#include "drape/tunables.h"
#include "layered_cloths.h"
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
        double com_y = 0.0, top = -1e30, speed = 0.0, kinetic = 0.0;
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
            out.kinetic += 0.5 * static_cast<double>(dot(s.v[i], s.v[i])) / s.inv_mass[i];
        }
        out.com_y /= mass;
        return out;
    }

    // Running `frames` frames (lockstep: one simulated frame a drawn frame), the highest centre
    // of mass and particle over them, and the last frame's shape.
    struct After {
        double peak_com = -1e30, peak_top = -1e30, peak_speed = 0.0, peak_kinetic = 0.0;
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
            a.peak_speed = std::max(a.peak_speed, s.speed);
            a.peak_kinetic = std::max(a.peak_kinetic, s.kinetic);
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

// Two 1.2 m cloths (24x24 cells of 5 cm) draped on the sphere through each other (the second
// 2.7 cm off the first and 4 mm above it, self-collision off, ContactEnergy's scene in
// tests/unit/test_contact_energy.cpp), then the Contacts panel's checkbox switches
// self-collision on. Their rest shapes lie 5 m apart, so every pair of the two is one that
// self-collision keeps apart. Each pair pushed apart by its whole overlap in one substep threw
// the layers (12.9 m/s, the kinetic energy 0.3 J -> 14 kJ); parted at kMaxDepenetrationSpeed,
// one cloth climbs onto the other: the centre of mass rises no more than lifting half the mass
// by the contact distance (2 radii) needs, and kPopMargin, and every particle (mass 1) gains at
// most about the bound's speed (the kinetic energy and the fastest particle bounded as in
// ContactEnergy). Measured (serial): the centre of mass +1.8 cm, 0.3 J -> 30 J, 1.6 m/s at most
// (the climbing layer buckles up to 11 cm above the old top); with the layers parted in one
// substep instead: +1.9 m, 274 kJ, 53 m/s.
TEST_F(RestPop, SelfCollisionSwitchedOnOverInterpenetratingLayersPartsThemWithoutAPop) {
    SceneDesc d;
    d.grid.nx = d.grid.ny = 24;
    d.grid.spacing = 0.05f;
    d.solve.mode = SolveMode::Hybrid;
    d.solve.backend = "serial";
    ClothModel m = build_cloth(d).take();
    const int n = m.num_particles();
    add_layer_through(m);
    if (HasFatalFailure()) return;
    open_model(d, std::move(m), 240, true);
    const Shape rest = shape();
    ASSERT_FALSE(sim().params().self_collision);
    const ClothModel& model = sim().model();
    const float radius = effective_collision_radius(model, sim().params().collision_radius);
    const long long close_before = count_close_pairs(model, sim().state().x, radius, 2.0f * radius);
    ASSERT_GT(close_before, 100) << "the layers do not lie through each other";
    click("self-collision");
    ASSERT_TRUE(sim().params().self_collision) << "the checkbox did not switch self-collision on";
    const After a = run(120);
    const long long close_after = count_close_pairs(model, sim().state().x, radius, 2.0f * radius);
    std::printf("self: rest com %.4f top %.4f ke %.4f; close pairs %lld -> %lld; after: peak com %.4f top %.4f ke "
                "%.4f speed %.4f\n",
                rest.com_y, rest.top, rest.kinetic, close_before, close_after, a.peak_com, a.peak_top, a.peak_kinetic,
                a.peak_speed);
    EXPECT_LT(close_after, close_before / 2) << "self-collision did not part the layers";
    EXPECT_LE(a.peak_com, rest.com_y + radius + kPopMargin) << "the cloth rose more than parting the layers needs";
    const double v = kMaxDepenetrationSpeed, mass = 2.0 * n;
    EXPECT_LT(a.peak_kinetic, rest.kinetic + 2.0 * 0.5 * mass * v * v) << "self-collision threw the layers";
    EXPECT_LT(a.peak_speed, 10.0 * v) << "self-collision threw a particle";
}

}  // namespace
}  // namespace drape
