// The viewer's mouse and keyboard handling in a real GLFW window (ctest runs this under
// xvfb-run): the camera ray grabs the cloth, drags it and lets go; presses over a panel never
// reach the cloth (ImGui's WantCaptureMouse); camera controls; the shortcut keys.
// Input is scripted through feed_imgui_input, exactly as an off-screen platform feeds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "drape/pick.h"
#include "drape/scene.h"
#include "platform/glfw_platform.h"
#include "viewer/viewer_app.h"

namespace drape {
namespace {

/// One window for all tests: each open is a chance to race another Xvfb user for the display.
GlfwPlatform* shared_window() {
    static std::unique_ptr<GlfwPlatform> window;
    if (!window) {
        auto real = GlfwPlatform::create(1280, 720, "drape viewer test", false);
        EXPECT_TRUE(real.ok()) << real.error() << " (run under xvfb-run)";
        if (real) window = real.take();
    }
    return window.get();
}

/// The shared GLFW window, with input from the test instead of X.
class ScriptedPlatform : public Platform {
public:
    /// Sizes are known from the start (ViewerApp::init lays out the panels before any poll).
    explicit ScriptedPlatform(GlfwPlatform* real) : real_(real) { poll(); }
    const char* name() const override { return "scripted"; }
    GlGetProcAddress gl_loader() const override { return real_->gl_loader(); }
    bool init_imgui() override { return true; }  // no GLFW backend: input is ours
    void shutdown_imgui() override {}
    bool poll() override {
        real_->poll();
        const InputState& r = real_->input();
        in_ = script;
        in_.window_w = r.window_w;
        in_.window_h = r.window_h;
        in_.fb_w = r.fb_w;
        in_.fb_h = r.fb_h;
        script.keys_pressed.clear();
        script.wheel = 0.0f;
        return true;
    }
    const InputState& input() const override { return in_; }
    void new_imgui_frame() override { feed_imgui_input(in_, 1.0f / 60.0f); }
    void present() override { real_->present(); }
    double time() const override { return frames_ / 60.0; }

    InputState script;  ///< what the next poll() delivers
    int frames_ = 0;    ///< advanced by the test per frame (deterministic time)

private:
    GlfwPlatform* real_;
    InputState in_;
};

struct Viewer {
    std::unique_ptr<ScriptedPlatform> platform;
    std::unique_ptr<ViewerApp> app;

    void frame() {
        ++platform->frames_;
        ASSERT_TRUE(app->frame());
    }
    void mouse(float x, float y, bool left = false, bool right = false) {
        platform->script.mouse_x = x;
        platform->script.mouse_y = y;
        platform->script.mouse_down[kMouseLeft] = left;
        platform->script.mouse_down[kMouseRight] = right;
    }
};

/// A paused 1 m cloth (20x20 cells of 5 cm) in a 1280x720 window, camera close above it.
Viewer open_viewer(bool lockstep = true) {
    Viewer v;
    GlfwPlatform* real = shared_window();
    if (!real) return v;
    v.platform = std::make_unique<ScriptedPlatform>(real);
    GridSpec g;
    g.nx = g.ny = 20;
    g.spacing = 0.05f;
    auto model = build_grid(g);
    EXPECT_TRUE(model.ok());
    auto sim = Simulation::create(model.take(), SimParams{}, "serial", SolveMode::Hybrid);
    EXPECT_TRUE(sim.ok()) << sim.error();
    ViewerConfig cfg;
    cfg.lockstep = lockstep;
    cfg.scene.grid = g;
    v.app = std::make_unique<ViewerApp>(*v.platform, sim.take(), cfg);
    Status s = v.app->init();
    EXPECT_TRUE(s.ok()) << s.error;
    v.app->ui().paused = true;
    Camera& cam = v.app->ui().view.camera;
    cam.target = Vec3{0.0f, 2.2f, 0.0f};  // the cloth fills the whole window
    cam.distance = 0.5f;
    cam.pitch = 1.2f;
    return v;
}

/// Window pixel of a world point for the viewer's camera.
void project(const Camera& cam, Vec3 p, float& x, float& y) {
    Mat4 vp = cam.projection(1280.0f / 720.0f) * cam.view();
    float c[4];
    for (int r = 0; r < 4; ++r)
        c[r] = vp.m[0 * 4 + r] * p.x + vp.m[1 * 4 + r] * p.y + vp.m[2 * 4 + r] * p.z + vp.m[3 * 4 + r];
    x = (c[0] / c[3] * 0.5f + 0.5f) * 1280.0f;
    y = (0.5f - c[1] / c[3] * 0.5f) * 720.0f;
}

TEST(ViewerInput, LeftDragGrabsMovesAndReleasesTheCloth) {
    Viewer v = open_viewer();
    ASSERT_TRUE(v.app);
    Simulation& sim = v.app->simulation();
    const int centre = 10 * 21 + 10;  // particle (10, 10)
    const Vec3 start = sim.positions()[centre];
    float x = 0, y = 0;
    project(v.app->ui().view.camera, start, x, y);
    v.mouse(x, y);
    v.frame();
    v.mouse(x, y, true);
    v.frame();
    ASSERT_GE(sim.grabbed(), 0) << "press at (" << x << ", " << y << ") did not grab";
    EXPECT_EQ(v.app->ui().view.marked, sim.grabbed());
    const int held = sim.grabbed();
    const Vec3 before = sim.positions()[held];
    for (int i = 1; i <= 4; ++i) {  // drag towards the top of the window: the particle rises
        v.mouse(x, y - 20.0f * static_cast<float>(i), true);
        v.frame();
    }
    // The drag's target (the particle's attachment, the drag stage) sits where the last mouse
    // ray crosses the grab depth.
    const Camera& cam = v.app->ui().view.camera;
    const PickHit hit = pick(sim.model().triangles, std::vector<Vec3>(sim.model().positions), cam.ray(x, y, 1280, 720));
    ASSERT_EQ(hit.particle, held);
    const Vec3 want = ray_point(cam.ray(x, y - 80.0f, 1280, 720), hit.t);
    const Vec3 after = sim.drag_target();
    EXPECT_NEAR(after.x, want.x, 1e-4f);
    EXPECT_NEAR(after.y, want.y, 1e-4f);
    EXPECT_NEAR(after.z, want.z, 1e-4f);
    EXPECT_GT(length(after - before), 0.03f) << "the drag target did not follow the mouse";
    v.mouse(x, y - 80.0f, false);
    v.frame();
    EXPECT_EQ(sim.grabbed(), -1);
    EXPECT_EQ(v.app->ui().view.marked, -1);
}

TEST(ViewerInput, PressOverAPanelNeverReachesTheCloth) {
    Viewer v = open_viewer();
    ASSERT_TRUE(v.app);
    Simulation& sim = v.app->simulation();
    v.frame();  // panels laid out
    const auto& rects = v.app->panels().widget_rects();
    ASSERT_TRUE(rects.count("substeps"));
    // Just right of the Solver panel's left edge, on its "substeps" row but left of the slider.
    const auto r = rects.at("substeps");
    const float px = r[0] - 4.0f, py = r[1] + r[3] * 0.5f;
    v.mouse(px, py);
    v.frame();
    v.mouse(px, py, true);
    v.frame();
    EXPECT_EQ(sim.grabbed(), -1) << "a press on the panel grabbed the cloth";
    v.mouse(px, py, false);
    v.frame();
    // The same press with the panels hidden does grab: the cloth is under that pixel.
    v.app->ui().show_panels = false;
    v.frame();
    v.mouse(px, py, true);
    v.frame();
    EXPECT_GE(sim.grabbed(), 0);
}

TEST(ViewerInput, LeftDragThatMissesTheClothOrbitsUnlessShiftIsHeld) {
    Viewer v = open_viewer();
    ASSERT_TRUE(v.app);
    Camera& cam = v.app->ui().view.camera;
    v.platform->script.keys_pressed.push_back('f');  // the whole scene framed: the top centre is outside it
    v.frame();
    const float yaw = cam.yaw;
    v.mouse(640, 12);
    v.frame();
    v.mouse(640, 12, true);
    v.frame();
    v.mouse(740, 12, true);
    v.frame();
    EXPECT_EQ(v.app->simulation().grabbed(), -1);
    EXPECT_GT(cam.yaw, yaw + 0.1f) << "a left drag on empty space should orbit";
    v.mouse(740, 12);
    v.frame();
    const float yaw2 = cam.yaw;
    v.platform->script.shift = true;  // Shift + left is a grab only: a miss does nothing
    v.mouse(740, 12, true);
    v.frame();
    v.mouse(840, 12, true);
    v.frame();
    EXPECT_EQ(cam.yaw, yaw2);
}

TEST(ViewerInput, RightDragOrbitsAndWheelZooms) {
    Viewer v = open_viewer();
    ASSERT_TRUE(v.app);
    Camera& cam = v.app->ui().view.camera;
    const float yaw = cam.yaw, dist = cam.distance;
    v.mouse(640, 360);
    v.frame();
    v.mouse(640, 360, false, true);
    v.frame();
    v.mouse(740, 360, false, true);
    v.frame();
    EXPECT_GT(cam.yaw, yaw + 0.1f);
    v.mouse(740, 360);
    v.platform->script.wheel = 2.0f;
    v.frame();
    EXPECT_LT(cam.distance, dist * 0.95f);
    EXPECT_EQ(v.app->simulation().grabbed(), -1);
}

TEST(ViewerInput, ShortcutKeys) {
    Viewer v = open_viewer();
    ASSERT_TRUE(v.app);
    Simulation& sim = v.app->simulation();
    v.mouse(640, 360);
    auto key = [&](char k) {
        v.platform->script.keys_pressed.push_back(k);
        v.frame();
    };
    key('j');
    EXPECT_EQ(sim.mode(), SolveMode::Jacobi);
    key('c');
    EXPECT_EQ(sim.mode(), SolveMode::Coloring);
    key('h');
    EXPECT_EQ(sim.mode(), SolveMode::Hybrid);
    const long long f0 = sim.frame();
    key(' ');  // single step while paused
    EXPECT_EQ(sim.frame(), f0 + 1);
    key('w');
    EXPECT_TRUE(v.app->ui().view.wireframe);
    key('p');  // resume: lockstep runs one frame per drawn frame
    EXPECT_FALSE(v.app->ui().paused);
    v.frame();
    EXPECT_GT(sim.frame(), f0 + 1);
    key('r');
    EXPECT_EQ(sim.frame(), 1);  // reset, then this frame's step
    key('p');
    EXPECT_TRUE(v.app->ui().paused);
    Camera& cam = v.app->ui().view.camera;
    cam.distance = 100.0f;
    key('f');  // frames the cloth again: a 1 m cloth is seen from a few metres
    EXPECT_LT(cam.distance, 10.0f);
    key(kKeyTab);
    EXPECT_FALSE(v.app->ui().show_panels);
    key(kKeyTab);
    EXPECT_TRUE(v.app->ui().show_panels);
    // The timeline keeps frames not exported: Esc asks first, Enter then quits.
    v.platform->script.keys_pressed.push_back(kKeyEscape);
    ++v.platform->frames_;
    EXPECT_TRUE(v.app->frame()) << "Esc with frames not exported should ask before it quits";
    EXPECT_TRUE(v.app->ui().quit_dialog_open);
    v.platform->script.keys_pressed.push_back(kKeyEnter);
    ++v.platform->frames_;
    EXPECT_FALSE(v.app->frame()) << "Enter in the quit dialog should end the frame loop";
}

/// Clicks the centre of a named panel widget (press in one frame, release in the next).
void click(Viewer& v, const std::string& name) {
    const auto& rects = v.app->panels().widget_rects();
    ASSERT_TRUE(rects.count(name)) << "no widget '" << name << "'";
    const auto r = rects.at(name);
    const float x = r[0] + std::min(r[2] * 0.5f, 8.0f), y = r[1] + r[3] * 0.5f;
    v.mouse(x, y);
    v.frame();
    v.mouse(x, y, true);
    v.frame();
    v.mouse(x, y, false);
    v.frame();
}

TEST(ViewerInput, ScenePanelRebuildsPinsAndTogglesTheSphere) {
    Viewer v = open_viewer();
    ASSERT_TRUE(v.app);
    v.frame();
    click(v, "small fast");
    EXPECT_EQ(v.app->simulation().model().name, "grid 40x40");
    EXPECT_EQ(v.app->simulation().frame(), 0);
    click(v, "pins top corners");
    const Simulation& sim = v.app->simulation();
    EXPECT_EQ(v.app->ui().scene.pins, Pins::TopCorners);
    int pinned = 0;
    for (float w : sim.model().inv_mass) pinned += w == 0.0f;
    EXPECT_EQ(pinned, 2);
    EXPECT_EQ(sim.model().name, "grid 40x40");  // the rebuild kept the grid
    ASSERT_TRUE(sim.params().sphere);
    click(v, "sphere");
    EXPECT_FALSE(v.app->simulation().params().sphere);
}

TEST(ViewerInput, RealTimeModeStepsOnTheWorkerAndAppliesKeysBetweenBatches) {
    Viewer v = open_viewer(false);
    ASSERT_TRUE(v.app);
    v.app->ui().paused = false;
    v.mouse(640, 360);
    for (int i = 0; i < 30; ++i) v.frame();  // 0.5 s of platform time: ~30 frames owed
    v.platform->script.keys_pressed.push_back('c');
    for (int i = 0; i < 30; ++i) v.frame();
    Simulation& sim = v.app->simulation();  // waits for the worker
    EXPECT_EQ(sim.mode(), SolveMode::Coloring);
    EXPECT_GT(sim.frame(), 0);
    EXPECT_TRUE(v.app->error().empty()) << v.app->error();
}

}  // namespace
}  // namespace drape
