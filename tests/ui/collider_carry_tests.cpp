// A collider moved by its position field in the Contacts tab while the viewer runs carries the
// cloth resting on it by friction (Simulation::move_collider): the box follows the field at
// most kMaxColliderDragSpeed, however hard the mouse is jerked, the cloth's centre of mass
// goes where the box goes, and no particle rises above where the cloth rested (the energy
// rule: the drag gives the cloth the box's motion, nothing more). Particles attached to a
// collider in the viewer (its "attach touching" button, Alt+click) go where it goes and are
// saved with the scene.
#include <algorithm>
#include <filesystem>

#include "drape/collider_motion.h"
#include "drape/scene_file.h"
#include "drape/tunables.h"
#include "moving_scenes.h"
#include "offscreen_viewer.h"

namespace drape {
namespace {

class ColliderCarry : public OffscreenViewer {
protected:
    static SceneDesc box_scene() { return moving_scenes::box_rest_scene(); }

    Vec3 centre_of_mass() {
        const std::vector<Vec3> x = sim().positions();
        Vec3 c{};
        for (const Vec3& p : x) c = c + p;
        return c * (1.0f / static_cast<float>(x.size()));
    }

    float highest() {
        float y = -1e30f;
        for (const Vec3& p : sim().positions()) y = std::max(y, p.y);
        return y;
    }

    // The same cloth hung over a 4 cm rail (a capsule along x, 0.6 m up): a towel on a rail.
    static SceneDesc rail_scene() {
        SceneDesc d = box_scene();
        d.params.colliders = {capsule_collider(Vec3{-0.35f, 0.6f, 0.0f}, Vec3{0.35f, 0.6f, 0.0f}, 0.02f)};
        return d;
    }

    Vec3 collider_centre() { return collider_center(sim().params().colliders[0]); }

    float box_x() { return sim().params().colliders[0].center.x; }

    // One rendered frame (running in lockstep: one simulated frame), checking as it goes that
    // the box moved no faster than the bound and the cloth rose nowhere.
    void watched_frame(float rest_top) {
        const float before = box_x();
        frame();
        const float step = box_x() - before;
        EXPECT_LE(std::fabs(step), kMaxColliderDragSpeed * sim().params().frame_dt * 1.001f)
            << "frame " << sim().frame() << ": the box jumped " << step << " m";
        EXPECT_LE(highest(), rest_top + 1e-3f) << "frame " << sim().frame() << ": the cloth rose";
    }
};

TEST_F(ColliderCarry, DraggingABoxSidewaysCarriesTheClothRestingOnIt) {
    open(box_scene(), 120, true);  // settled on the box
    const Vec3 com0 = centre_of_mass();
    const float top = highest();
    ASSERT_GT(com0.y, 0.6f) << "the cloth should rest on the box's top";
    ASSERT_NEAR(com0.x, 0.0f, 1e-3f);
    const float x0 = box_x();
    click("Pause");  // running: one frame a rendered frame
    ASSERT_FALSE(app_->ui().paused);

    // A jerk of the x field: 30 px (0.3 m at 1 cm a pixel) in one frame, then let go.
    const auto r = widget("collider 1");
    const float px = r[0] + r[2] / 6.0f, py = r[1] + 0.5f * r[3];
    platform_->set_mouse(px, py, false);
    watched_frame(top);
    platform_->set_mouse(px, py, true);
    watched_frame(top);
    platform_->set_mouse(px + 30.0f, py, true);
    watched_frame(top);
    platform_->set_mouse(px + 30.0f, py, false);
    watched_frame(top);
    park_mouse();
    const float goal = sim().collider_goal(0).x;
    ASSERT_NEAR(goal, x0 + 0.3f, 0.03f) << "the field asks for the box 0.3 m along +x";
    EXPECT_LT(box_x(), x0 + 0.1f) << "the box follows the jerk at a bounded speed, not at once";

    // 0.3 m at 1 m/s is 18 frames; then a second to settle.
    for (int i = 0; i < 80; ++i) watched_frame(top);
    EXPECT_EQ(box_x(), sim().collider_goal(0).x) << "the box arrives where the field asked";
    const float moved = box_x() - x0;
    const Vec3 com = centre_of_mass();
    EXPECT_NEAR(com.x - com0.x, moved, 0.1f * moved) << "the cloth's centre follows the box within 10 %";
    EXPECT_NEAR(com.z, com0.z, 0.01f);
    EXPECT_GT(com.y, 0.6f) << "the cloth is still on the box";
}

// Paused, the field places the box at once: no frame runs, so nothing is carried.
TEST_F(ColliderCarry, PausedTheFieldPlacesTheBoxAtOnce) {
    open(box_scene(), 0, true);
    const float x0 = box_x();
    const auto r = widget("collider 1");
    const float px = r[0] + r[2] / 6.0f, py = r[1] + 0.5f * r[3];
    platform_->set_mouse(px, py, false);
    frame();
    platform_->set_mouse(px, py, true);
    frame();
    platform_->set_mouse(px + 20.0f, py, true);
    frame();
    platform_->set_mouse(px + 20.0f, py, false);
    frame();
    EXPECT_NEAR(box_x(), x0 + 0.2f, 0.03f);
    EXPECT_EQ(sim().frame(), 0);
}

// An Alt+click holds the particle under the pointer; "attach touching" the rest of the cloth
// lying on the rail, where it lies; the rail's y field then lifts it, the held particles exactly
// where their point of the rail has gone; Save scene lists them.
TEST_F(ColliderCarry, AttachedParticlesGoWithTheRailAndAreSaved) {
    open(rail_scene(), 120, true);  // hanging over the rail on both sides
    const std::vector<Vec3> rest = sim().positions();
    const int centre = 12 * 26 + 12;  // the middle particle of the 26x26 grid, on the rail's top
    const ImVec2 c = project(rest[centre]);
    platform_->set_modifiers(false, false, true);  // Alt+click
    click_at(c.x, c.y);
    platform_->set_modifiers(false, false, false);
    const std::vector<int> one = sim().params().colliders[0].attach.particles;
    ASSERT_EQ(one.size(), 1u) << app_->stats().error;  // the one under the pointer (picked on its triangle)
    EXPECT_LT(length(rest[static_cast<size_t>(one[0])] - rest[centre]), 0.1f) << "near the pointer";
    EXPECT_EQ(sim().inv_masses()[static_cast<size_t>(one[0])], 0.0f);
    click("attach touching");
    const ColliderAttach& a = sim().params().colliders[0].attach;
    ASSERT_EQ(a.region, ColliderAttach::Region::Listed) << app_->stats().error;
    const std::vector<int> held = a.particles;
    EXPECT_GE(held.size(), 26u) << "at least the row lying along the rail's top";
    EXPECT_LT(held.size(), rest.size() / 3) << "not the parts hanging clear of it";
    for (int p : held) EXPECT_EQ(sim().inv_masses()[static_cast<size_t>(p)], 0.0f) << "held: no mass";
    const Vec3 rail0 = collider_centre();

    // Up 0.2 m while running (the y field, 20 px), then half a second to settle.
    click("Pause");
    const auto r = widget("collider 1");
    const float px = r[0] + r[2] / 2.0f, py = r[1] + 0.5f * r[3];
    platform_->set_mouse(px, py, false);
    frame();
    platform_->set_mouse(px, py, true);
    frame();
    platform_->set_mouse(px + 20.0f, py, true);
    frame();
    platform_->set_mouse(px + 20.0f, py, false);
    frame();
    park_mouse();
    for (int i = 0; i < 30; ++i) frame();
    click("Pause");
    const Vec3 lift = collider_centre() - rail0;
    ASSERT_NEAR(lift.y, 0.2f, 0.03f);
    EXPECT_EQ(lift.x, 0.0f);
    const std::vector<Vec3> x = sim().positions();
    for (int p : held) {
        const Vec3 want = rest[static_cast<size_t>(p)] + lift;
        ASSERT_NEAR(x[static_cast<size_t>(p)].y, want.y, 1e-4f) << "held particle " << p;
        ASSERT_NEAR(x[static_cast<size_t>(p)].x, want.x, 1e-4f) << "held particle " << p;
    }

    const std::string path = (std::filesystem::temp_directory_path() / "drape_attach_scene.json").string();
    std::filesystem::remove(path);
    app_->ui().scene_path = path;  // typed into the field
    click("Files tab");
    click("Save scene");
    ASSERT_EQ(app_->ui().file_status, "saved " + path);
    auto saved = load_scene_file(path);
    ASSERT_TRUE(saved.ok()) << saved.error();
    ASSERT_EQ(saved.value().params.colliders.size(), 1u);
    const ColliderAttach& s = saved.value().params.colliders[0].attach;
    EXPECT_EQ(s.region, ColliderAttach::Region::Listed);
    EXPECT_EQ(s.particles, sim().params().colliders[0].attach.particles);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace drape
