// UI tests: the viewer's own panels, rendered off-screen (OSMesa) and clicked through
// io.MousePos / io.MouseDown[0] alone (no platform backend). Each click must change the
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
#include "image.h"
#include "osmesa_platform.h"
#include "render/viewer_app.h"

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

    void frame() {
        ASSERT_TRUE(app_->frame());
        ASSERT_EQ(app_->error(), "");
    }
    // Off every panel and off the cloth: hovers nothing, clicks nothing.
    void park_mouse() { platform_->set_mouse(-100.0f, -100.0f, false); }

    // Screen rect of the widget `label` submitted at the top of ImGui window `window`. Found
    // through the nav system: ImGui records the rect of the nav-focused item whenever that
    // item is submitted, so focusing its ID and drawing one frame gives the rect.
    ImRect find_widget(const char* window, const char* label) {
        ImGuiWindow* w = ImGui::FindWindowByName(window);
        if (!w) {
            ADD_FAILURE() << "no ImGui window '" << window << "'";
            return ImRect();
        }
        const ImGuiID id = ImHashStr(label, 0, w->ID);  // the ID ImGui gives it in that window
        ImGui::SetFocusID(id, w);
        frame();
        ImGuiContext& g = *ImGui::GetCurrentContext();
        if (g.NavId != id || !g.NavIdIsAlive) {
            ADD_FAILURE() << "no widget '" << label << "' in window '" << window << "'";
            return ImRect();
        }
        return ImGui::WindowRectRelToAbs(w, w->NavRectRel[ImGuiNavLayer_Main]);
    }

    // A press and release over the widget's centre, one frame each, as a user's click.
    void click(const char* window, const char* label) {
        const ImRect r = find_widget(window, label);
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

    // Opens the combo `combo` in `window` and clicks its item `item`.
    void choose(const char* window, const char* combo, const char* item) {
        click(window, combo);
        ImGuiContext& g = *ImGui::GetCurrentContext();
        if (g.OpenPopupStack.Size == 0 || !g.OpenPopupStack.back().Window) {
            ADD_FAILURE() << "combo '" << combo << "' did not open";
            return;
        }
        click(g.OpenPopupStack.back().Window->Name, item);
    }

    // Compares the current frame with tests/ui/golden/NAME.png; on failure writes the actual
    // and diff images under the build's ui/ folder and prints their paths.
    void expect_golden(const std::string& name) {
        const Image img = platform_->read_pixels();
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

    std::unique_ptr<OsmesaPlatform> platform_;
    std::unique_ptr<ViewerApp> app_;
};

TEST_F(UiTest, ModeButtonsSwitchTheSolveMode) {
    ASSERT_EQ(sim().mode(), SolveMode::Jacobi);
    click("Solver", "Coloring (c)");
    EXPECT_EQ(sim().mode(), SolveMode::Coloring);
    for (const Pass& p : sim().plan().passes) EXPECT_TRUE(p.independent);
    EXPECT_EQ(sim().frame(), kStartFrame);  // paused: clicking never steps
    expect_golden("ui_g40s10_serial_coloring_f030_clicked");

    click("Solver", "Hybrid (h)");
    EXPECT_EQ(sim().mode(), SolveMode::Hybrid);
    click("Solver", "Jacobi (j)");
    EXPECT_EQ(sim().mode(), SolveMode::Jacobi);
    ASSERT_EQ(sim().plan().passes.size(), 1u);
    EXPECT_FALSE(sim().plan().passes[0].independent);
}

TEST_F(UiTest, BackendSelectorMovesTheStateToOmp) {
    ASSERT_EQ(sim().solver().info().name, "serial");
    const std::vector<Vec3> before = sim().positions();
    choose("Solver", "backend", "omp");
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
    click("Solver", "Step (space)");
    EXPECT_EQ(sim().frame(), kStartFrame + 1);
    EXPECT_TRUE(app_->ui().paused);

    click("Solver", "Resume (p)###pause");
    EXPECT_FALSE(app_->ui().paused);
    const long long running = sim().frame();
    EXPECT_GT(running, kStartFrame + 1);  // lockstep: one frame per rendered frame
    frame();
    EXPECT_EQ(sim().frame(), running + 1);

    click("Solver", "Pause (p)###pause");
    EXPECT_TRUE(app_->ui().paused);
    const long long paused_at = sim().frame();
    frame();
    frame();
    EXPECT_EQ(sim().frame(), paused_at);

    click("Solver", "Reset (r)");
    EXPECT_EQ(sim().frame(), 0);
    const std::vector<Vec3> x = sim().positions();
    const std::vector<Vec3>& x0 = sim().model().positions;
    ASSERT_EQ(x.size(), x0.size());
    for (size_t i = 0; i < x.size(); ++i)
        ASSERT_TRUE(x[i].x == x0[i].x && x[i].y == x0[i].y && x[i].z == x0[i].z) << "particle " << i;
    EXPECT_TRUE(app_->ui().paused);
    expect_golden("ui_g40s10_serial_jacobi_f000_reset");
}

}  // namespace
}  // namespace drape
