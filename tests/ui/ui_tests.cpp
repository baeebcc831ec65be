// UI tests: the viewer's own panels, rendered off-screen (OSMesa) and clicked through
// io.MousePos / io.MouseDown[0] alone (no platform backend), at the widget rectangles the
// panels record (Panels::widget_rects). Each click must change the
// Simulation as in the window; the frame afterwards is compared with a golden image.
// Goldens are only written by scripts/regen_goldens.sh (DRAPE_UI_WRITE_GOLDENS=1).
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "drape/scene.h"
#include "drape/simulation.h"
#include "image_compare.h"
#include "platform/osmesa_platform.h"
#include "render/camera.h"
#include "viewer/viewer_app.h"

namespace drape {
namespace {

constexpr int kWidth = 1280, kHeight = 720;  // the window's default size
constexpr int kStartFrame = 30;               // cloth mid-fall: modes differ visibly from here

class UiTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto p = OsmesaPlatform::create(kWidth, kHeight);
        ASSERT_TRUE(p.ok()) << p.error();
        platform_ = p.take();
        GridSpec g;
        g.nx = g.ny = 40;
        g.spacing = 0.1f;  // as the shot goldens: a 4 m cloth over the 1 m sphere
        auto model = build_grid(g);
        ASSERT_TRUE(model.ok()) << model.error();
        auto sim = Simulation::create(model.take(), SimParams(), "serial", SolveMode::Jacobi);
        ASSERT_TRUE(sim.ok()) << sim.error();
        ASSERT_TRUE(sim.value()->step(kStartFrame).ok());
        ViewerConfig cfg;
        cfg.lockstep = true;
        cfg.reproducible = true;
        cfg.scene.grid = g;
        app_ = std::make_unique<ViewerApp>(*platform_, sim.take(), cfg);
        Status s = app_->init();
        ASSERT_TRUE(s.ok()) << s.error;
        app_->ui().paused = true;
        park_mouse();
        for (int i = 0; i < 3; ++i) frame();  // windows appear, then settle their size
    }

    void TearDown() override { app_.reset(); }

    Simulation& sim() { return app_->simulation(); }

    // One frame, read back into last_ (what expect_golden compares).
    void frame() {
        ASSERT_TRUE(app_->frame(&last_));
        ASSERT_EQ(app_->error(), "");
    }
    // Off every panel and off the cloth: hovers nothing, clicks nothing.
    void park_mouse() { platform_->set_mouse(-100.0f, -100.0f, false); }

    // Screen rect of a panel widget by the stable name the panels record it under.
    ImRect panel_widget(const std::string& name) {
        const auto& rects = app_->panels().widget_rects();
        auto it = rects.find(name);
        if (it == rects.end()) {
            ADD_FAILURE() << "the panels recorded no widget '" << name << "'";
            return ImRect();
        }
        const auto& r = it->second;  // x, y, w, h
        return ImRect(r[0], r[1], r[0] + r[2], r[1] + r[3]);
    }

    // Screen rect of item `label` of an open popup (a combo's list, which the panels do not
    // record). Found through imgui_internal.h: ImGui records the rect of the nav-focused item
    // whenever that item is submitted, so focusing its ID and drawing one frame gives it.
    ImRect popup_item(ImGuiWindow* popup, const char* label) {
        const ImGuiID id = ImHashStr(label, 0, popup->ID);  // the ID ImGui gives it there
        ImGui::SetFocusID(id, popup);
        frame();
        ImGuiContext& g = *ImGui::GetCurrentContext();
        if (g.NavId != id || !g.NavIdIsAlive) {
            ADD_FAILURE() << "no item '" << label << "' in popup '" << popup->Name << "'";
            return ImRect();
        }
        return ImGui::WindowRectRelToAbs(popup, popup->NavRectRel[ImGuiNavLayer_Main]);
    }

    // A press and release over the rect's centre, one frame each, as a user's click.
    void click_at(const ImRect& r) {
        if (r.GetWidth() <= 0.0f) return;
        const ImVec2 c = r.GetCenter();
        platform_->set_mouse(c.x, c.y, false);  // hover first, as a real pointer arrives
        frame();
        platform_->set_mouse(c.x, c.y, true);
        frame();
        platform_->set_mouse(c.x, c.y, false);
        frame();  // the release: the panel returns its action, the app applies it
        park_mouse();
        frame();  // the panels now show the new state
    }
    void click(const std::string& name) { click_at(panel_widget(name)); }

    // Opens the combo recorded as `combo` and clicks its item `item`.
    void choose(const std::string& combo, const char* item) {
        click(combo);
        ImGuiContext& g = *ImGui::GetCurrentContext();
        if (g.OpenPopupStack.Size == 0 || !g.OpenPopupStack.back().Window) {
            ADD_FAILURE() << "combo '" << combo << "' did not open";
            return;
        }
        click_at(popup_item(g.OpenPopupStack.back().Window, item));
    }

    // Compares the current frame with tests/ui/golden/NAME.png; on failure writes the actual
    // and diff images under the build's ui/ folder and prints their paths.
    void expect_golden(const std::string& name) {
        const Image& img = last_;
        const std::string golden = std::string(DRAPE_UI_GOLDEN_DIR) + "/" + name + ".png";
        const char* regen = std::getenv("DRAPE_UI_WRITE_GOLDENS");
        if (regen && std::string(regen) == "1") {
            Status s = write_png_atomic(golden, img);
            ASSERT_TRUE(s.ok()) << s.error;
            std::printf("wrote golden %s\n", golden.c_str());
            return;
        }
        auto expected = read_png(golden);
        ASSERT_TRUE(expected.ok()) << expected.error()
                                   << " (scripts/regen_goldens.sh makes it, deliberately)";
        const CompareResult r = compare_images(expected.value(), img, golden_tolerance());
        if (r.pass) return;
        std::filesystem::create_directories(DRAPE_UI_OUT_DIR);
        const std::string actual = std::string(DRAPE_UI_OUT_DIR) + "/" + name + ".actual.png";
        const std::string diff = std::string(DRAPE_UI_OUT_DIR) + "/" + name + ".diff.png";
        write_png_atomic(actual, img);
        if (r.same_size) write_png_atomic(diff, r.diff);
        ADD_FAILURE() << name << ": " << r.differing << " of " << r.total
                      << " pixels differ (max channel diff " << r.max_channel_diff << ")\n"
                      << "golden: " << golden << "\nactual: " << actual << "\ndiff:   " << diff;
    }

    // Window pixel (origin top-left) where particle `i` is drawn, through the view's camera.
    ImVec2 screen_of(int i) {
        const Vec3 x = sim().positions()[i];
        const Camera& cam = app_->ui().view.camera;
        const Mat4 pv = cam.projection(float(kWidth) / float(kHeight)) * cam.view();
        float clip[4];
        for (int r = 0; r < 4; ++r)
            clip[r] = pv.m[0 * 4 + r] * x.x + pv.m[1 * 4 + r] * x.y + pv.m[2 * 4 + r] * x.z + pv.m[3 * 4 + r];
        return ImVec2((clip[0] / clip[3] + 1.0f) * 0.5f * kWidth, (1.0f - clip[1] / clip[3]) * 0.5f * kHeight);
    }

    std::unique_ptr<OsmesaPlatform> platform_;
    std::unique_ptr<ViewerApp> app_;
    Image last_;
};

TEST_F(UiTest, ModeButtonsSwitchTheSolveMode) {
    ASSERT_EQ(sim().mode(), SolveMode::Jacobi);
    click("Coloring");
    EXPECT_EQ(sim().mode(), SolveMode::Coloring);
    for (const Pass& p : sim().plan().passes) EXPECT_TRUE(p.independent);
    EXPECT_EQ(sim().frame(), kStartFrame);  // paused: clicking never steps
    expect_golden("ui_g40s10_serial_coloring_f030_clicked");

    click("Hybrid");
    EXPECT_EQ(sim().mode(), SolveMode::Hybrid);
    click("Jacobi");
    EXPECT_EQ(sim().mode(), SolveMode::Jacobi);
    ASSERT_EQ(sim().plan().passes.size(), 1u);
    EXPECT_FALSE(sim().plan().passes[0].independent);
}

TEST_F(UiTest, BackendSelectorMovesTheStateToOmp) {
    ASSERT_EQ(sim().solver().info().name, "serial");
    const std::vector<Vec3> before = sim().positions();
    choose("backend", "omp");
    ASSERT_EQ(sim().solver().info().name, "omp");
    const std::vector<Vec3> after = sim().positions();
    ASSERT_EQ(after.size(), before.size());
    for (size_t i = 0; i < before.size(); ++i)  // the state moved across, bit for bit
        ASSERT_TRUE(after[i].x == before[i].x && after[i].y == before[i].y && after[i].z == before[i].z)
            << "particle " << i;
    EXPECT_EQ(sim().mode(), SolveMode::Jacobi);
    expect_golden("ui_g40s10_omp_jacobi_f030_chosen");
}

TEST_F(UiTest, PauseStepResumeAndReset) {
    ASSERT_TRUE(app_->ui().paused);
    click("Step");
    EXPECT_EQ(sim().frame(), kStartFrame + 1);
    EXPECT_TRUE(app_->ui().paused);

    click("Pause");
    EXPECT_FALSE(app_->ui().paused);
    const long long running = sim().frame();
    EXPECT_GT(running, kStartFrame + 1);  // lockstep: one frame per rendered frame
    frame();
    EXPECT_EQ(sim().frame(), running + 1);

    click("Pause");
    EXPECT_TRUE(app_->ui().paused);
    const long long paused_at = sim().frame();
    frame();
    frame();
    EXPECT_EQ(sim().frame(), paused_at);

    click("Reset");
    EXPECT_EQ(sim().frame(), 0);
    const std::vector<Vec3> x = sim().positions();
    const std::vector<Vec3>& x0 = sim().model().positions;
    ASSERT_EQ(x.size(), x0.size());
    for (size_t i = 0; i < x.size(); ++i)
        ASSERT_TRUE(x[i].x == x0[i].x && x[i].y == x0[i].y && x[i].z == x0[i].z) << "particle " << i;
    EXPECT_TRUE(app_->ui().paused);
    expect_golden("ui_g40s10_serial_jacobi_f000_reset");
}

TEST_F(UiTest, LeftDragOnTheClothGrabsAndMovesIt) {
    const int centre = 20 * 41 + 20;  // middle particle of the 41x41 grid
    const ImVec2 p = screen_of(centre);
    const float y0 = sim().positions()[centre].y;
    platform_->set_mouse(p.x, p.y, false);
    frame();
    ASSERT_FALSE(ImGui::GetIO().WantCaptureMouse) << "the cloth's centre is under a panel";
    platform_->set_mouse(p.x, p.y, true);
    frame();
    const int held = sim().grabbed();
    ASSERT_GE(held, 0) << "the press on the cloth grabbed nothing";
    for (int k = 1; k <= 4; ++k) {  // drag 80 px upwards
        platform_->set_mouse(p.x, p.y - 20.0f * k, true);
        frame();
    }
    EXPECT_GT(sim().positions()[held].y, y0 + 0.1f);  // paused: only the drag moved it
    expect_golden("ui_g40s10_serial_jacobi_f030_dragged");
    platform_->set_mouse(p.x, p.y - 80.0f, false);
    frame();
    EXPECT_EQ(sim().grabbed(), -1);
}

TEST_F(UiTest, PressOnAPanelNeverReachesTheCloth) {
    const int centre = 20 * 41 + 20;
    const ImVec2 p = screen_of(centre);
    ImGui::SetWindowPos("Solver", ImVec2(p.x - 100.0f, p.y - 100.0f));  // the panel over the cloth
    frame();
    const Camera before = app_->ui().view.camera;
    platform_->set_mouse(p.x, p.y, false);
    frame();
    ASSERT_TRUE(ImGui::GetIO().WantCaptureMouse);
    platform_->set_mouse(p.x, p.y, true);
    frame();
    platform_->set_mouse(p.x + 30.0f, p.y - 30.0f, true);
    frame();
    EXPECT_EQ(sim().grabbed(), -1);
    EXPECT_EQ(app_->ui().view.camera.yaw, before.yaw);  // no orbit either
    EXPECT_EQ(app_->ui().view.camera.pitch, before.pitch);
    platform_->set_mouse(p.x + 30.0f, p.y - 30.0f, false);
    frame();
}

}  // namespace
}  // namespace drape
