// UI tests: the viewer's own panels, rendered off-screen (OSMesa) and clicked through
// io.MousePos / io.MouseDown[0] alone (no platform backend), at the widget rectangles the
// panels record (Panels::widget_rects), and its keys pressed through the platform's input.
// Each click or key must change the Simulation or the view as in the window; where it changes
// the picture the frame afterwards is compared with a golden image. Goldens are only written
// by scripts/regen_goldens.sh (DRAPE_UI_WRITE_GOLDENS=1).
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "drape/metrics.h"
#include "drape/scene_file.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "image_compare.h"
#include "offscreen_viewer.h"
#include "platform/osmesa_platform.h"
#include "render/camera.h"
#include "drape/export.h"
#include "render/renderer.h"
#include "render/scene_meshes.h"
#include "viewer/replay.h"
#include "viewer/viewer_app.h"

namespace drape {
namespace {

constexpr int kWidth = kOffscreenWidth, kHeight = kOffscreenHeight;  // the window's default size
constexpr int kStartFrame = 30;               // cloth mid-fall: modes differ visibly from here

class UiTest : public OffscreenViewer {
protected:
    // The shot goldens' scene: a 4 m cloth of 40x40 cells over the 1 m sphere, Jacobi, serial.
    static SceneDesc default_scene() {
        SceneDesc d;
        d.grid.nx = d.grid.ny = 40;
        d.grid.spacing = 0.1f;
        d.solve.mode = SolveMode::Jacobi;
        d.solve.backend = "serial";
        return d;
    }

    void SetUp() override { open(default_scene(), kStartFrame); }

    // Screen rect of a panel widget by the stable name the panels record it under.
    ImRect panel_widget(const std::string& name) {
        const auto r = widget(name);  // x, y, w, h
        return ImRect(r[0], r[1], r[0] + r[2], r[1] + r[3]);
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
    ImVec2 screen_of(int i) { return project(sim().positions()[i]); }

    // A press and release at window pixel p with Ctrl held, as a user's Ctrl+click.
    void ctrl_click_at(ImVec2 p) {
        platform_->set_modifiers(false, true);
        platform_->set_mouse(p.x, p.y, false);
        frame();
        platform_->set_mouse(p.x, p.y, true);
        frame();
        platform_->set_mouse(p.x, p.y, false);
        frame();
        platform_->set_modifiers(false, false);
        park_mouse();
        frame();
    }

    // The part of the window the panels leave free, in pixels.
    ImRect free_pixels() {
        const ViewRect f = free_area(kWidth, kHeight, app_->ui().show_panels);
        return ImRect(f.x0 * kWidth, f.y0 * kHeight, f.x1 * kWidth, f.y1 * kHeight);
    }

    // Every particle of the cloth, and the sphere's top and sides, project into the free area.
    void expect_scene_in_view(const char* what) {
        const ImRect area = free_pixels();
        const std::vector<Vec3> x = sim().positions();
        int outside = 0;
        for (const Vec3& p : x)
            if (!area.Contains(project(p))) ++outside;
        EXPECT_EQ(outside, 0) << what << ": " << outside << " of " << x.size() << " particles outside the free area";
        const SimParams& prm = sim().params();
        if (!prm.sphere) return;
        const float r = prm.sphere_radius;
        for (Vec3 d : {Vec3{0, r, 0}, Vec3{r, 0, 0}, Vec3{-r, 0, 0}, Vec3{0, 0, r}, Vec3{0, 0, -r}})
            EXPECT_TRUE(area.Contains(project(prm.sphere_center + d))) << what << ": the sphere is cut off";
    }

    // Pixels of the cloth's front or back colour in the last frame.
    long long cloth_pixels() {
        const float front[3] = {kClothFront.r, kClothFront.g, kClothFront.b};
        const float back[3] = {kClothBack.r, kClothBack.g, kClothBack.b};
        return image_stats(last_, front).near_color + image_stats(last_, back).near_color;
    }

    // Every recorded widget, label included, lies inside the window it belongs to.
    void expect_no_widget_cut_off() {
        const char* windows[] = {"Solver", "Scene", "Stats", "Contacts and files", "Timeline", "Passes",
                                 "Keys and mouse", "Quit drape?", "Run a slow preset?"};
        for (const auto& [name, r] : app_->panels().widget_rects()) {
            const ImRect item(r[0], r[1], r[0] + r[2], r[1] + r[3]);
            const ImGuiWindow* home = nullptr;
            for (const char* w : windows) {
                ImGuiWindow* win = ImGui::FindWindowByName(w);
                if (win && win->Active && win->Rect().Contains(item.GetCenter())) home = win;
            }
            ASSERT_NE(home, nullptr) << "widget '" << name << "' is in no panel";
            EXPECT_LE(item.Max.x, home->InnerClipRect.Max.x + 0.5f)
                << "widget '" << name << "' is cut off at the right of panel '" << home->Name << "'";
        }
    }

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
    click("Tiled");
    EXPECT_EQ(sim().mode(), SolveMode::Tiled);
    EXPECT_TRUE(std::any_of(sim().plan().passes.begin(), sim().plan().passes.end(),
                            [](const Pass& p) { return p.tiled(); }));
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
    // Paused: the drag's target moved up with the mouse; the attachment pulls once frames run.
    EXPECT_GT(sim().drag_target().y, y0 + 0.1f);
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

TEST_F(UiTest, StartResetAndFFrameTheClothAndTheSphere) {
    expect_scene_in_view("start");
    Camera& cam = app_->ui().view.camera;
    cam.distance *= 0.25f;  // too close, from the side: most of the cloth is out of view
    cam.yaw += 1.0f;
    frame();
    press('f');
    expect_scene_in_view("f");
    EXPECT_GT(cam.yaw, 1.5f) << "f keeps the direction looked from";
    expect_golden("ui_g40s10_serial_jacobi_f030_framed");
    cam.distance = 60.0f;
    frame();
    click("Reset");
    expect_scene_in_view("reset");
}

// A right drag far upwards orbits down to the ground and no further: the eye stays above the
// ground plane; `f` then frames from a good height again, not along the floor.
TEST_F(UiTest, TheCameraStaysAboveTheGroundAndFRestoresAGoodView) {
    const ImRect area = free_pixels();
    const ImVec2 c = area.GetCenter();
    platform_->set_mouse(c.x, c.y, false);
    frame();
    platform_->set_mouse(c.x, c.y, false, true);
    frame();
    for (int k = 1; k <= 10; ++k) {  // 500 px up: 3 radians of pitch asked for
        platform_->set_mouse(c.x, c.y - 50.0f * k, false, true);
        frame();
        ASSERT_GT(app_->ui().view.camera.eye().y, 0.0f) << "the eye went under the ground after " << 50 * k << " px";
    }
    platform_->set_mouse(c.x, c.y - 500.0f, false);
    frame();
    park_mouse();
    Camera& cam = app_->ui().view.camera;
    EXPECT_LT(cam.pitch, 0.1f) << "the drag should have reached the ground";
    cam.zoom(-20.0f);  // farther away along the same low angle: still above the ground
    EXPECT_GT(cam.eye().y, 0.0f);
    press('f');
    EXPECT_GE(cam.pitch, kGoodMinPitch) << "f kept the view along the ground";
    EXPECT_GT(cam.eye().y, 0.0f);
    expect_scene_in_view("f after the drag");
}

TEST_F(UiTest, APinnedClothAndAMeshOnTheSphereAreInView) {
    SceneDesc pinned = default_scene();
    pinned.pins = Pins::TopCorners;
    open(pinned, 120);  // hanging from its two corners
    expect_scene_in_view("pinned cloth");
    expect_golden("ui_g40s10_serial_jacobi_pins_f120");

    SceneDesc mesh = default_scene();
    mesh.mesh_path = std::string(DRAPE_UI_ASSET_DIR) + "/meshes/disc.obj";
    open(mesh, 120);  // draped over the sphere
    expect_scene_in_view("mesh on the sphere");
    // Not hidden behind the sphere: from the eye, most particles are in front of it.
    const Vec3 eye = app_->ui().view.camera.eye();
    const SimParams& prm = sim().params();
    int hidden = 0;
    const std::vector<Vec3> x = sim().positions();
    for (const Vec3& p : x) {
        const Vec3 d = p - eye, m = eye - prm.sphere_center;
        const float a = dot(d, d), b = 2.0f * dot(m, d), c = dot(m, m) - prm.sphere_radius * prm.sphere_radius;
        const float disc = b * b - 4.0f * a * c;
        if (disc > 0.0f && (-b - std::sqrt(disc)) / (2.0f * a) < 0.99f) ++hidden;  // the sphere comes first
    }
    EXPECT_LT(hidden, static_cast<int>(x.size()) / 2) << hidden << " of " << x.size() << " particles behind the sphere";
}

TEST_F(UiTest, AClothLyingOnTheGroundStaysVisible) {
    SceneDesc flat = default_scene();
    flat.params.sphere = false;
    open(flat, 120);
    for (const Vec3& p : sim().positions()) ASSERT_LT(p.y, 0.01f) << "the cloth should lie on the ground";
    // Before the ground's depth offset the checkerboard won the depth test everywhere.
    EXPECT_GT(cloth_pixels(), kWidth * kHeight / 20);
}

TEST_F(UiTest, TabHidesAndShowsThePanelsAndEscQuits) {
    press(kKeyTab);
    EXPECT_FALSE(app_->ui().show_panels);
    EXPECT_TRUE(app_->panels().widget_rects().empty());
    expect_golden("ui_g40s10_serial_jacobi_f030_no_ui");
    press(kKeyTab);
    EXPECT_TRUE(app_->ui().show_panels);
    EXPECT_TRUE(app_->panels().widget_rects().count("Pause"));
    platform_->press_key(kKeyEscape);
    EXPECT_FALSE(app_->frame(&last_)) << "Esc should end the frame loop";
}

// Esc with a list open closes the list and nothing else; only from the plain view does it quit.
TEST_F(UiTest, EscClosesAnOpenListBeforeItQuits) {
    click("backend");
    ImGuiContext& g = *ImGui::GetCurrentContext();
    ASSERT_GT(g.OpenPopupStack.Size, 0) << "the backend list did not open";
    platform_->press_key(kKeyEscape);
    ASSERT_TRUE(app_->frame(&last_)) << "Esc with the backend list open quit the viewer";
    frame();
    EXPECT_EQ(g.OpenPopupStack.Size, 0) << "Esc left the list open";
    EXPECT_EQ(sim().solver().info().name, "serial");  // nothing chosen
    platform_->press_key(kKeyEscape);
    EXPECT_FALSE(app_->frame(&last_)) << "Esc in the plain view should quit";
}

// With frames on the timeline that were not exported, Esc asks; Esc again keeps the viewer, the
// dialog's Quit ends it. After an export, Esc quits at once.
TEST_F(UiTest, EscAsksBeforeItDropsFramesNotExported) {
    click("Step");
    click("Step");
    ASSERT_EQ(app_->stats().replay_frames, 3);
    press(kKeyEscape);
    ASSERT_TRUE(app_->ui().quit_dialog_open) << "no question before the frames are lost";
    press(kKeyEscape);  // "keep running"
    EXPECT_FALSE(app_->ui().quit_dialog_open);
    press(kKeyEscape);
    ASSERT_TRUE(app_->ui().quit_dialog_open);
    frame();  // the dialog has its size: its buttons are where they are drawn
    const ImRect quit = panel_widget("Quit");
    platform_->set_mouse(quit.GetCenter().x, quit.GetCenter().y, false);
    frame();
    platform_->set_mouse(quit.GetCenter().x, quit.GetCenter().y, true);
    frame();
    platform_->set_mouse(quit.GetCenter().x, quit.GetCenter().y, false);
    EXPECT_FALSE(app_->frame(&last_)) << "the dialog's Quit should end the viewer";

    SetUp();  // a new viewer: step, export, then Esc quits without asking
    click("Step");
    const std::string base = std::string(DRAPE_UI_OUT_DIR) + "/esc_export";
    std::filesystem::remove_all(base);
    app_->ui().export_path = base;
    click("Files tab");
    click("Export OBJ");
    ASSERT_EQ(app_->ui().file_status.rfind("exported", 0), 0u) << app_->ui().file_status;
    platform_->press_key(kKeyEscape);
    EXPECT_FALSE(app_->frame(&last_)) << "the frames were exported: Esc should quit at once";
}

TEST_F(UiTest, StartsWithThePanelsHiddenWhenAsked) {
    open(default_scene(), kStartFrame, false);  // drape view --no-ui
    EXPECT_FALSE(app_->ui().show_panels);
    EXPECT_TRUE(app_->panels().widget_rects().empty());
    expect_scene_in_view("no panels");
}

TEST_F(UiTest, NoLabelIsCutOff) {
    expect_no_widget_cut_off();
    click("paint by pass");  // the pass type filter and the legend
    expect_no_widget_cut_off();
    open(default_scene(), kStartFrame, true, false);  // this machine's CPU name, as a user sees it
    expect_no_widget_cut_off();
}

TEST_F(UiTest, ScenePanelSetsTheCellSizeAndShowsTheClothInMetres) {
    const ImRect cell = panel_widget("cell");
    const float before = app_->ui().next_grid.spacing;
    // Three quarters along the logarithmic 2 mm..20 cm slider: about 6 cm cells.
    const float label = ImGui::CalcTextSize("cell").x + ImGui::GetStyle().ItemInnerSpacing.x;  // right of the slider
    const float x = cell.Min.x + 0.75f * (cell.GetWidth() - label);
    click_at(ImRect(x - 2.0f, cell.Min.y, x + 2.0f, cell.Max.y));
    const float spacing = app_->ui().next_grid.spacing;
    EXPECT_LT(spacing, before * 0.8f);
    EXPECT_GT(spacing, before * 0.3f);
    EXPECT_EQ(sim().model().name, "grid 40x40");  // nothing rebuilt until asked
    click("Build grid");
    EXPECT_EQ(sim().frame(), 0);
    EXPECT_EQ(app_->ui().scene.grid.spacing, spacing);
    float lo = 1e30f, hi = -1e30f;
    for (const Vec3& p : sim().model().positions) {
        lo = std::min(lo, p.x);
        hi = std::max(hi, p.x);
    }
    EXPECT_NEAR(hi - lo, 40.0f * spacing, 1e-5f);
    EXPECT_NEAR(app_->stats().cloth_size.x, 40.0f * spacing, 1e-5f);  // what the panel shows
    expect_golden("ui_g40_serial_jacobi_f000_small_cells");
}

TEST_F(UiTest, PassViewExplainsItselfAndShowsOnePassAtATime) {
    SceneDesc hybrid = default_scene();
    hybrid.solve.mode = SolveMode::Hybrid;
    hybrid.solve.hybrid_fraction = 0.082f;  // as the shot goldens: a Jacobi tail, then 7 colors
    open(hybrid, 60);
    const std::vector<Pass>& passes = sim().plan().passes;
    ASSERT_GE(passes.size(), 3u);
    ASSERT_FALSE(passes[0].independent) << "the Jacobi tail solves first";
    click("paint by pass");
    ASSERT_TRUE(app_->ui().view.pass_view);
    ImGuiWindow* legend = ImGui::FindWindowByName("Passes");
    ASSERT_TRUE(legend && legend->Active) << "no legend with the pass view";
    // The strip's first cell: the Jacobi tail alone.
    const ImRect strip = panel_widget("pass strip");
    const float cell = strip.GetWidth() / static_cast<float>(passes.size());
    click_at(ImRect(strip.Min.x, strip.Min.y, strip.Min.x + cell, strip.Max.y));
    EXPECT_EQ(app_->ui().view.pass_index, 0);
    expect_golden("ui_g40s10_serial_hybrid082_f060_jacobi_tail");
    // The slider's right end: the last pass alone; its left end: every pass again.
    const ImRect slider = panel_widget("pass");
    click_at(ImRect(slider.Max.x - 6.0f, slider.Min.y, slider.Max.x - 2.0f, slider.Max.y));
    EXPECT_EQ(app_->ui().view.pass_index, static_cast<int>(passes.size()) - 1);
    click_at(ImRect(slider.Min.x + 2.0f, slider.Min.y, slider.Min.x + 6.0f, slider.Max.y));
    EXPECT_EQ(app_->ui().view.pass_index, -1);
    EXPECT_EQ(sim().frame(), 60);  // paused throughout
}

TEST_F(UiTest, ScenePanelShowsTheMeshThatRuns) {
    const UiState& ui = app_->ui();
    ASSERT_FALSE(ui.meshes.empty());
    const std::string chosen = ui.meshes[ui.mesh_choice];
    click("Load mesh");
    EXPECT_EQ(ui.scene.mesh_path, chosen);
    EXPECT_EQ(sim().model().name, std::filesystem::path(chosen).filename().string());
    EXPECT_EQ(sim().frame(), 0);
    expect_scene_in_view("loaded mesh");
    expect_golden("ui_disc_serial_jacobi_f000_loaded");
}

TEST_F(UiTest, CtrlClickPinsAndUnpinsAnyParticle) {
    const int centre = 20 * 41 + 20;
    ctrl_click_at(screen_of(centre));
    const std::vector<float>& w = sim().inv_masses();
    const int pinned = static_cast<int>(std::find(w.begin(), w.end(), 0.0f) - w.begin());
    ASSERT_LT(pinned, static_cast<int>(w.size())) << "the Ctrl+click pinned nothing";
    EXPECT_EQ(std::count(w.begin(), w.end(), 0.0f), 1);
    EXPECT_EQ(app_->ui().view.pins.size(), 1u);  // its marker
    const Vec3 at = sim().positions()[pinned];
    EXPECT_EQ(sim().frame(), kStartFrame);  // a click, not a drag: it did not move
    click("Pause");
    for (int i = 0; i < 10; ++i) frame();
    click("Pause");
    const Vec3 now = sim().positions()[pinned];
    EXPECT_TRUE(now.x == at.x && now.y == at.y && now.z == at.z) << "the pinned particle moved";
    expect_golden("ui_g40s10_serial_jacobi_pinned");
    ctrl_click_at(screen_of(pinned));
    EXPECT_GT(sim().inv_masses()[pinned], 0.0f);
    EXPECT_TRUE(app_->ui().view.pins.empty());
}

// Pins made by hand are part of the scene: `r` keeps them (at their start positions), Save scene
// writes them as a list, and the list opens as the same pins.
TEST_F(UiTest, PinsMadeByHandSurviveResetAndAreSaved) {
    SceneDesc corners = default_scene();
    corners.pins = Pins::TopCorners;
    open(corners, kStartFrame);
    const std::vector<int> built = pinned_particles(sim().inv_masses());
    ASSERT_EQ(built.size(), 2u);
    const int centre = 20 * 41 + 20;
    ctrl_click_at(screen_of(centre));
    std::vector<int> want = built;
    want.push_back(centre);
    std::sort(want.begin(), want.end());
    ASSERT_EQ(pinned_particles(sim().inv_masses()), want) << "the Ctrl+click pinned another particle";
    press('r');
    EXPECT_EQ(sim().frame(), 0);
    EXPECT_EQ(pinned_particles(sim().inv_masses()), want) << "r dropped the pin made by hand";
    EXPECT_EQ(app_->ui().view.pins.size(), 3u);
    const Vec3 start = sim().model().positions[centre], now = sim().positions()[centre];
    EXPECT_TRUE(now.x == start.x && now.y == start.y && now.z == start.z) << "the pin is not at its start";

    const std::string path = std::string(DRAPE_UI_OUT_DIR) + "/pinned_scene.json";
    std::filesystem::create_directories(DRAPE_UI_OUT_DIR);
    app_->ui().scene_path = path;
    click("Files tab");
    click("Save scene");
    ASSERT_EQ(app_->ui().file_status, "saved " + path);
    auto saved = load_scene_file(path);
    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(saved.value().pins, Pins::Listed);
    EXPECT_EQ(saved.value().pin_list, want);
    auto cloth = build_cloth(saved.value());
    ASSERT_TRUE(cloth.ok()) << cloth.error();
    EXPECT_EQ(pinned_particles(cloth.value().inv_mass), want);

    ctrl_click_at(screen_of(centre));  // unpinned again: the scene's own pins, saved by name
    click("Save scene");
    auto again = load_scene_file(path);
    ASSERT_TRUE(again.ok()) << again.error();
    EXPECT_EQ(again.value().pins, Pins::TopCorners);
}

TEST_F(UiTest, ADragLetGoWithCtrlStaysPinnedWhereItWasReleased) {
    const ImVec2 p = screen_of(20 * 41 + 20);
    platform_->set_mouse(p.x, p.y, false);
    frame();
    platform_->set_mouse(p.x, p.y, true);
    frame();
    const int held = sim().grabbed();
    ASSERT_GE(held, 0);
    for (int k = 1; k <= 4; ++k) {
        platform_->set_mouse(p.x, p.y - 10.0f * k, true);
        frame();
    }
    platform_->set_modifiers(false, true);
    platform_->set_mouse(p.x, p.y - 40.0f, false);
    frame();
    platform_->set_modifiers(false, false);
    park_mouse();
    EXPECT_EQ(sim().grabbed(), -1);
    EXPECT_EQ(sim().inv_masses()[held], 0.0f);
    const Vec3 at = sim().positions()[held];
    click("Pause");
    for (int i = 0; i < 10; ++i) frame();
    const Vec3 now = sim().positions()[held];
    EXPECT_TRUE(now.x == at.x && now.y == at.y && now.z == at.z) << "the released particle moved";
    click("Pause");
    EXPECT_EQ(app_->ui().view.pins.size(), 1u);
    expect_golden("ui_g40s10_serial_jacobi_drag_pinned");
}

TEST_F(UiTest, TimelineScrubsBackAndPlayContinuesFromTheFrameShown) {
    std::map<long long, std::vector<Vec3>> seen;
    click("play");
    for (int i = 0; i < 30; ++i) {
        frame();
        seen[sim().frame()] = sim().positions();
    }
    click("play");
    const Stats& st = app_->stats();
    const long long last = sim().frame();
    EXPECT_EQ(st.replay_first, kStartFrame);  // the handed-over frame, then every one simulated
    EXPECT_EQ(st.replay_frames, last - kStartFrame + 1);
    EXPECT_GT(st.replay_mb, 0.0);
    EXPECT_LE(st.replay_frames, st.replay_capacity);
    click("timeline");  // the slider's middle
    const long long shown = sim().frame();
    EXPECT_GT(shown, kStartFrame);
    EXPECT_LT(shown, last);
    EXPECT_TRUE(app_->ui().paused);
    ASSERT_TRUE(seen.count(shown));
    EXPECT_EQ(state_hash(sim().positions()), state_hash(seen[shown]));
    expect_golden("ui_g40s10_serial_jacobi_scrubbed");
    // Play from there: the frames that follow are the ones first simulated after it.
    click("play");
    int compared = 0;
    for (int i = 0; i < 5; ++i) {
        frame();
        if (!seen.count(sim().frame())) continue;
        EXPECT_EQ(state_hash(sim().positions()), state_hash(seen[sim().frame()])) << "frame " << sim().frame();
        ++compared;
    }
    EXPECT_GE(compared, 3);
    EXPECT_EQ(st.replay_first, kStartFrame);
    EXPECT_EQ(st.replay_frames, sim().frame() - kStartFrame + 1);  // the branch after `shown` replaced
}

// Replay plays the kept frames back as they were simulated, without simulating (nothing kept is
// added or dropped); from an earlier frame the timeline says that continuing drops the later
// frames, and after continuing, which it dropped.
TEST_F(UiTest, TheTimelinePlaysTheKeptFramesBackWithoutSimulating) {
    std::map<long long, std::vector<Vec3>> seen;
    click("play");
    for (int i = 0; i < 20; ++i) {
        frame();
        seen[sim().frame()] = sim().positions();
    }
    click("play");
    const Stats& st = app_->stats();
    const UiState& ui = app_->ui();
    const long long last = sim().frame();
    const int kept = st.replay_frames;
    click("timeline");  // the slider's middle
    const long long shown = sim().frame();
    ASSERT_LT(shown, last - 5);
    const std::string drops = "drops frames " + std::to_string(shown + 1) + "-" + std::to_string(last);
    EXPECT_NE(timeline_text(st, ui).find(drops), std::string::npos) << timeline_text(st, ui);
    click("replay");
    ASSERT_TRUE(ui.playing_back);
    int compared = 0;
    for (int guard = 0; ui.playing_back && guard < 100; ++guard) {
        frame();
        if (!seen.count(sim().frame())) continue;  // simulated during a click: not seen by the test
        EXPECT_EQ(state_hash(sim().positions()), state_hash(seen[sim().frame()])) << "frame " << sim().frame();
        ++compared;
    }
    EXPECT_FALSE(ui.playing_back) << "the playback should stop at the newest frame";
    EXPECT_EQ(sim().frame(), last);
    EXPECT_EQ(st.replay_frames, kept) << "playing back changed what the timeline keeps";
    EXPECT_TRUE(ui.paused);
    EXPECT_GE(compared, static_cast<int>(last - shown) - 6);
    // Continue from an earlier frame: it simulates from there and says what it dropped.
    click("timeline");
    ASSERT_EQ(sim().frame(), shown);
    click("play");
    EXPECT_FALSE(ui.paused);
    EXPECT_NE(st.timeline_note.find("frames " + std::to_string(shown + 1) + "-" + std::to_string(last) + " dropped"),
              std::string::npos)
        << st.timeline_note;
    click("play");
    EXPECT_LT(st.replay_frames, kept);
}

// The Files panel: an example scene opens with everything it sets; the running scene saves to a
// file that reads back as what runs; the timeline exports through drape run's exporter.
TEST_F(UiTest, FilesPanelOpensAnExampleScene) {
    UiState& ui = app_->ui();
    const auto it = std::find_if(ui.scenes.begin(), ui.scenes.end(),
                                 [](const std::string& p) { return p.find("flag.json") != std::string::npos; });
    ASSERT_NE(it, ui.scenes.end()) << "assets/scenes/flag.json not listed";
    click("Files tab");
    choose("scene file", "flag.json");
    EXPECT_EQ(ui.scenes[ui.scene_choice], *it);
    click("Open scene");
    EXPECT_EQ(ui.file_status, "opened flag.json");
    auto want = load_scene_file(*it);
    ASSERT_TRUE(want.ok()) << want.error();
    const SceneDesc& w = want.value();
    EXPECT_EQ(sim().model().num_particles(), (w.grid.nx + 1) * (w.grid.ny + 1));
    EXPECT_EQ(sim().params().gravity.x, w.params.gravity.x);
    EXPECT_EQ(sim().params().sphere, w.params.sphere);
    EXPECT_EQ(sim().params().substeps, w.params.substeps);
    EXPECT_EQ(sim().params().compliance[2], w.params.compliance[2]);
    EXPECT_EQ(sim().mode(), resolve_mode(w.solve.mode, sim().solver().info().name));  // auto: the backend's
    EXPECT_EQ(ui.view.pins.size(), 2u);  // the two corners
    EXPECT_EQ(ui.scene_path, "flag.json");  // Save scene writes a copy, not over the example
    EXPECT_EQ(ui.next_grid.nx, w.grid.nx);  // the Scene panel's fields show the opened grid
    EXPECT_EQ(ui.next_grid.spacing, w.grid.spacing);
    expect_scene_in_view("opened flag");
    // The file asks for backend auto, whose note names this machine's CUDA: serial, for the golden.
    choose("backend", "serial");
    expect_golden("ui_flag_serial_f000_opened");
}

TEST_F(UiTest, FilesPanelSavesTheRunningScene) {
    const std::string path = std::string(DRAPE_UI_OUT_DIR) + "/saved_scene.json";
    std::filesystem::create_directories(DRAPE_UI_OUT_DIR);
    std::filesystem::remove(path);
    click("Coloring");
    click("pins top corners");
    app_->ui().scene_path = path;  // typed into the field
    click("Files tab");
    click("Save scene");
    EXPECT_EQ(app_->ui().file_status, "saved " + path);
    auto saved = load_scene_file(path);
    ASSERT_TRUE(saved.ok()) << saved.error();
    const SceneDesc& s = saved.value();
    EXPECT_EQ(s.solve.mode, SolveMode::Coloring);
    EXPECT_EQ(s.pins, Pins::TopCorners);
    EXPECT_EQ(s.grid.nx, 40);
    EXPECT_EQ(s.grid.spacing, 0.1f);
    EXPECT_EQ(s.solve.backend, "serial");
    EXPECT_EQ(s.params.substeps, sim().params().substeps);
    // The saved scene, run as drape run would, starts from the state the viewer started from.
    auto cloth = build_cloth(s);
    ASSERT_TRUE(cloth.ok()) << cloth.error();
    EXPECT_EQ(state_hash(cloth.value().positions), state_hash(sim().model().positions));
}

TEST_F(UiTest, FilesPanelExportsTheTimeline) {
    click("Step");
    click("Step");  // the timeline keeps frames 30, 31, 32
    ASSERT_EQ(app_->stats().replay_frames, 3);
    const std::string base = std::string(DRAPE_UI_OUT_DIR) + "/timeline";
    std::filesystem::remove_all(base);
    std::filesystem::remove(base + ".usda");
    app_->ui().export_path = base;
    click("Files tab");
    click("Export OBJ");
    EXPECT_EQ(app_->ui().file_status, "exported frames 30-32 to " + base + "/");
    for (int f = 30; f <= 32; ++f) EXPECT_TRUE(std::filesystem::exists(base + "/" + obj_frame_name(f))) << f;
    frame();  // a long status wraps: the panel settles its new height before the next click
    click("Export USD");
    EXPECT_EQ(app_->ui().file_status, "exported frames 30-32 to " + base + ".usda");
    std::ifstream in(base + ".usda");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.rfind("#usda 1.0", 0), 0u);
    EXPECT_NE(text.find("startTimeCode = 30"), std::string::npos);
    EXPECT_NE(text.find("endTimeCode = 32"), std::string::npos);
    // A target that cannot be written says so in the panel, and nothing runs differently.
    app_->ui().export_path = base + "/cloth_0030.obj/x";
    frame();
    click("Export OBJ");
    EXPECT_NE(app_->ui().file_status.find("is not a folder"), std::string::npos) << app_->ui().file_status;
}

TEST_F(UiTest, HeadlessPanelsShowNoWallClockNumbers) {
    click("Step");
    const Stats& st = app_->stats();
    EXPECT_TRUE(st.headless);
    EXPECT_EQ(st.sim_ms, 0.0);
    EXPECT_EQ(st.stages.total_ms, 0.0);
    EXPECT_TRUE(st.sim_ms_history.empty());
}

TEST_F(UiTest, ContactsPanelSwitchesSelfCollision) {
    ASSERT_FALSE(sim().params().self_collision);
    click("self-collision");
    EXPECT_TRUE(sim().params().self_collision);
    click("Step");
    EXPECT_EQ(sim().frame(), kStartFrame + 1);
    EXPECT_GT(sim().solver().stage_times().ms[static_cast<int>(Stage::Collision)], 0.0) << "no contact stage ran";
    click("self-collision");
    EXPECT_FALSE(sim().params().self_collision);
    click("Step");
    EXPECT_EQ(sim().solver().stage_times().ms[static_cast<int>(Stage::Collision)], 0.0);
}

TEST_F(UiTest, TheStatsPanelTimesTheContactStage) {
    SceneDesc scene = default_scene();
    scene.params.self_collision = true;
    open(scene, 0, true, false);  // wall-clock numbers shown
    click("Pause");
    for (int i = 0; i < 5; ++i) frame();
    click("Pause");
    EXPECT_GT(app_->stats().stages.ms[static_cast<int>(Stage::Collision)], 0.0) << "the panel shows no contact time";
}

// A window drawing at 16 frames/s over a solver far faster than real time: the simulation keeps
// real time, and the panel does not say "slower than real time" (that is for a solver that cannot).
TEST_F(UiTest, ASlowWindowOverAFastSolverKeepsRealTime) {
    app_.reset();
    platform_.reset();
    auto p = OsmesaPlatform::create(kWidth, kHeight);
    ASSERT_TRUE(p.ok()) << p.error();
    platform_ = p.take();
    platform_->set_frame_rate(16.0);
    SceneDesc small = default_scene();
    small.grid.nx = small.grid.ny = 10;  // 121 particles: well under a millisecond a frame
    auto cloth = build_cloth(small);
    ASSERT_TRUE(cloth.ok()) << cloth.error();
    auto made = create_simulation(small, cloth.take());
    ASSERT_TRUE(made.ok()) << made.error();
    ViewerConfig cfg;
    cfg.scene = small;  // real time: the worker thread, the wall clock's numbers
    app_ = std::make_unique<ViewerApp>(*platform_, made.take(), cfg);
    Status s = app_->init();
    ASSERT_TRUE(s.ok()) << s.error;
    park_mouse();
    for (int i = 0; i < 48; ++i) {  // 3 s of the window's clock
        ASSERT_TRUE(app_->frame());
        app_->simulation();  // waits for the batch: the worker is never a drawn frame behind here
    }
    const Stats& st = app_->stats();
    EXPECT_GT(st.sim_fps, 54.0) << "drawing at 16 fps held the simulation below real time";
    EXPECT_FALSE(st.slower_than_real_time);
    EXPECT_FALSE(st.solver_limited) << st.sim_ms << " ms/frame";
    EXPECT_GE(sim().frame(), 150);
}

TEST_F(UiTest, ContactsPanelAddsMovesAndRemovesColliders) {
    SceneDesc flat = default_scene();
    flat.grid.spacing = 0.03f;  // a 1.2 m cloth, small next to the colliders
    flat.params.sphere = false;
    open(flat, 0);
    choose("new collider", "box");
    click("Add collider");
    ASSERT_EQ(sim().params().colliders.size(), 1u);
    const Collider box = sim().params().colliders[0];
    EXPECT_EQ(box.type, ColliderType::Box);
    EXPECT_EQ(box.center.y, box.half_extents.y) << "a new collider stands on the ground";
    EXPECT_NEAR(box.center.x, 0.0f, 1e-4f) << "... under the cloth";
    // Drag the x field 40 px to the right: 0.01 m a pixel.
    frame();  // the panel grew by a row: one more frame and its widgets are where they are drawn
    const ImRect at = panel_widget("collider 1");
    const ImVec2 p(at.Min.x + at.GetWidth() / 6.0f, at.GetCenter().y);
    platform_->set_mouse(p.x, p.y, false);
    frame();
    platform_->set_mouse(p.x, p.y, true);
    frame();
    for (int k = 1; k <= 4; ++k) {
        platform_->set_mouse(p.x + 10.0f * k, p.y, true);
        frame();
    }
    platform_->set_mouse(p.x + 40.0f, p.y, false);
    frame();
    park_mouse();
    frame();
    const Collider moved = sim().params().colliders[0];
    EXPECT_NEAR(moved.center.x, box.center.x + 0.4f, 0.05f);
    EXPECT_EQ(moved.center.y, box.center.y);
    choose("new collider", "capsule");
    click("Add collider");
    frame();
    ASSERT_EQ(sim().params().colliders.size(), 2u);
    EXPECT_EQ(sim().params().colliders[1].type, ColliderType::Capsule);
    click("Pause");
    for (int i = 0; i < 60; ++i) frame();  // the cloth falls onto both
    click("Pause");
    for (const Vec3& x : sim().positions())
        for (const Collider& c : sim().params().colliders) ASSERT_GE(collider_distance(c, x), 0.0f) << "inside";
    press('f');  // framed: the cloth and both colliders
    expect_scene_in_view("colliders");
    expect_golden("ui_g30_serial_jacobi_f060_box_capsule");
    choose("new collider", "table.obj");
    click("Add collider");
    frame();
    ASSERT_EQ(sim().params().colliders.size(), 3u);
    ASSERT_TRUE(sim().params().colliders[2].mesh) << app_->stats().error;
    EXPECT_EQ(sim().params().colliders[2].mesh->name, "table.obj");
    click("remove 1");
    frame();
    ASSERT_EQ(sim().params().colliders.size(), 2u);
    EXPECT_EQ(sim().params().colliders[0].type, ColliderType::Capsule);
    click("remove 1");
    frame();
    click("remove 1");
    EXPECT_TRUE(sim().params().colliders.empty());
    expect_no_widget_cut_off();
}

// Contacts and Files are tabs of one window under the Stats panel: each tab shows its own
// widgets only, and however many colliders there are, the window never covers the Stats panel
// (here as tall as in a live window: fps, stage times and plots shown).
TEST_F(UiTest, ContactsAndFilesTabsShareTheRightColumnBelowTheStats) {
    open(default_scene(), kStartFrame, true, false);
    const auto& rects = app_->panels().widget_rects();
    EXPECT_TRUE(rects.count("Add collider")) << "Contacts is the tab shown first";
    EXPECT_FALSE(rects.count("Open scene"));
    click("Files tab");
    EXPECT_TRUE(rects.count("Open scene"));
    EXPECT_FALSE(rects.count("Add collider"));
    click("Contacts tab");
    ASSERT_TRUE(rects.count("Add collider"));
    for (int k = 0; k < 4; ++k) {
        click("Add collider");
        frame();  // the window grows by a row
    }
    ASSERT_EQ(sim().params().colliders.size(), 4u);
    const ImGuiWindow* stats = ImGui::FindWindowByName("Stats");
    const ImGuiWindow* tabs = ImGui::FindWindowByName("Contacts and files");
    ASSERT_TRUE(stats && tabs);
    EXPECT_GE(tabs->Rect().Min.y, stats->Rect().Max.y) << "the tabs cover the Stats panel";
    EXPECT_LE(tabs->Rect().Max.y, kHeight - PanelLayout::kMargin + 0.5f);
    // However many colliders, the tab bar stays in view: the rows scroll below it.
    for (int k = 0; k < 6; ++k) {
        click("Add collider");
        frame();
    }
    frame();
    EXPECT_EQ(tabs->Scroll.y, 0.0f) << "the window scrolled its tab bar away";
    const ImRect tab = panel_widget("Contacts tab");
    EXPECT_GE(tab.Min.y, tabs->Rect().Min.y) << "the tab bar is above its window";
    EXPECT_GE(tabs->Rect().Min.y, stats->Rect().Max.y) << "the tabs cover the Stats panel";
    click("Files tab");
    EXPECT_TRUE(rects.count("Open scene")) << "the Files tab did not open";
}

// F1 and ? show the help of keys and mouse; F1 again, its Close button or Esc (before quitting)
// hide it.
TEST_F(UiTest, F1AndQuestionMarkShowTheHelpOfKeysAndMouse) {
    press(kKeyF1);
    ASSERT_TRUE(app_->ui().show_help);
    ImGuiWindow* help = ImGui::FindWindowByName("Keys and mouse");
    ASSERT_TRUE(help && help->Active) << "no help window";
    frame();  // an auto-sized window shows from its second frame (the first measures it)
    expect_golden("ui_g40s10_serial_jacobi_f030_help");
    press(kKeyF1);
    EXPECT_FALSE(app_->ui().show_help);
    press('?');
    EXPECT_TRUE(app_->ui().show_help);
    platform_->press_key(kKeyEscape);
    ASSERT_TRUE(app_->frame(&last_)) << "Esc with the help shown should close it, not quit";
    EXPECT_FALSE(app_->ui().show_help);
    click("Help");
    EXPECT_TRUE(app_->ui().show_help);
    frame();
    click("Close help");
    EXPECT_FALSE(app_->ui().show_help);
}

// The presets: one that keeps real time here runs at once (the grid fields follow it); one that
// is slower than real time says what it costs and runs only when asked to; the scene-file
// presets open their files.
TEST_F(UiTest, PresetsSayWhatTheyCostBeforeASlowOneRuns) {
    UiState& ui = app_->ui();
    click("small fast");
    EXPECT_EQ(sim().model().name, "grid 40x40");
    EXPECT_EQ(ui.scene.grid.spacing, 0.05f);
    ASSERT_EQ(ui.presets.size(), 5u);
    const Preset& lecture = ui.presets[0];
    ASSERT_EQ(lecture.name, "lecture 500x500");
    const double ms = estimate_frame_ms(lecture.scene, sim(), app_->stats());
    EXPECT_GT(ms, 100.0) << "the lecture's 500x500 on one CPU core is far slower than real time";
    EXPECT_LT(estimate_frame_ms(ui.presets[1].scene, sim(), app_->stats()), ms / 10.0);
    click("lecture 500x500");
    ASSERT_EQ(ui.preset_asked, 0) << "a slow preset ran without asking";
    EXPECT_EQ(sim().model().name, "grid 40x40");
    frame();
    click("Cancel preset");
    EXPECT_EQ(ui.preset_asked, -1);
    EXPECT_EQ(sim().model().name, "grid 40x40");
    click("flag");
    EXPECT_EQ(ui.file_status, "opened flag.json");
    EXPECT_EQ(sim().model().num_particles(), 61 * 41);
    EXPECT_EQ(ui.next_grid.nx, 60);
}

// A preset's grid shows in the grid fields (they kept what was typed before).
TEST_F(UiTest, TheGridFieldsFollowAPreset) {
    UiState& ui = app_->ui();
    ui.next_grid.nx = 7;  // typed into the grid fields, never built
    click("small fast");
    EXPECT_EQ(sim().model().name, "grid 40x40");
    EXPECT_EQ(ui.next_grid.nx, 40) << "the grid fields did not follow the preset";
    EXPECT_EQ(ui.next_grid.ny, 40);
    EXPECT_EQ(ui.next_grid.spacing, 0.05f);
}

// The panels draw while the worker thread may be stepping, so Add collider only queues the
// collider; it is put under the cloth when the action is applied, with the solver idle (reading
// the positions in the panel was a data race). Seen in lockstep through an `r` in the same frame
// as the click: the reset is applied first, so the collider stands under the cloth as reset, not
// where the panel saw it.
TEST_F(UiTest, AddColliderPlacesItUnderTheClothWhenTheActionIsApplied) {
    SceneDesc windy = default_scene();
    windy.grid.spacing = 0.03f;
    windy.params.sphere = false;
    windy.params.gravity = Vec3{6.0f, -10.0f, 0.0f};  // the cloth drifts along +x as it falls
    open(windy, 40);
    Box drifted;
    for (const Vec3& x : sim().positions()) drifted.add(x);
    ASSERT_GT((drifted.lo.x + drifted.hi.x) * 0.5f, 0.5f) << "the cloth did not drift: the test shows nothing";
    choose("new collider", "box");
    const ImVec2 c = panel_widget("Add collider").GetCenter();
    platform_->set_mouse(c.x, c.y, false);
    frame();
    platform_->set_mouse(c.x, c.y, true);
    frame();
    platform_->set_mouse(c.x, c.y, false);
    platform_->press_key('r');  // queued before the panel's action
    ImGui::CaptureKeyboardFromApp(false);  // the button held since the last frame would keep r from the viewer
    frame();
    park_mouse();
    frame();
    ASSERT_EQ(sim().frame(), 0);
    ASSERT_EQ(sim().params().colliders.size(), 1u);
    EXPECT_NEAR(sim().params().colliders[0].center.x, 0.0f, 1e-4f) << "placed under the cloth the panel saw";
}

// The colliders are resized and turned, not only moved: the chosen one's size and turn fields.
TEST_F(UiTest, CollidersAreResizedAndTurned) {
    SceneDesc flat = default_scene();
    flat.params.sphere = false;
    open(flat, 0);
    choose("new collider", "box");
    click("Add collider");
    frame();
    ASSERT_EQ(sim().params().colliders.size(), 1u);
    const Collider box = sim().params().colliders[0];
    auto drag = [&](const std::string& name, int component, int of, float px) {
        const ImRect f = panel_widget(name);
        const ImVec2 p(f.Min.x + f.GetWidth() * (2.0f * component + 1.0f) / (2.0f * of), f.GetCenter().y);
        platform_->set_mouse(p.x, p.y, false);
        frame();
        platform_->set_mouse(p.x, p.y, true);
        frame();
        for (int k = 1; k <= 4; ++k) {
            platform_->set_mouse(p.x + px * k / 4.0f, p.y, true);
            frame();
        }
        platform_->set_mouse(p.x + px, p.y, false);
        frame();
        park_mouse();
        frame();
    };
    drag("collider size", 0, 3, 40.0f);  // 0.005 m a pixel
    const Collider wider = sim().params().colliders[0];
    EXPECT_NEAR(wider.half_extents.x, box.half_extents.x + 0.2f, 0.03f);
    EXPECT_EQ(wider.half_extents.y, box.half_extents.y);
    drag("collider turn", 1, 3, 60.0f);  // 0.5 degrees a pixel, about y
    const Collider turned = sim().params().colliders[0];
    EXPECT_NEAR(turned.rotation_deg.y, 30.0f, 4.0f);
    EXPECT_EQ(turned.rotation_deg.x, 0.0f);
    EXPECT_EQ(turned.center.x, box.center.x);

    choose("new collider", "capsule");
    click("Add collider");
    frame();
    ASSERT_EQ(sim().params().colliders.size(), 2u);
    const Collider cap = sim().params().colliders[1];
    drag("collider turn", 0, 2, 60.0f);  // the newest is shown: yaw by about 30 degrees
    const Collider yawed = sim().params().colliders[1];
    const Vec3 mid = (cap.a + cap.b) * 0.5f, mid2 = (yawed.a + yawed.b) * 0.5f;
    EXPECT_NEAR(length(yawed.b - yawed.a), length(cap.b - cap.a), 1e-4f) << "turning changed the length";
    EXPECT_NEAR(length(mid2 - mid), 0.0f, 1e-4f) << "turning moved the capsule";
    const Vec3 d0 = cap.b - cap.a, d1 = yawed.b - yawed.a;
    const float cosine = dot(d0, d1) / (length(d0) * length(d1));
    EXPECT_NEAR(std::acos(std::clamp(cosine, -1.0f, 1.0f)) * 180.0f / 3.14159265f, 30.0f, 4.0f);
    click("choose 1");  // the box again
    EXPECT_EQ(app_->ui().collider_chosen, 0);
    expect_no_widget_cut_off();
}

// The pass view of a tiled pass: one hue per tile (neighbouring tiles differ), the tile's
// colors as brightness inside it; lines of one tile and color share their colour.
TEST(PassLines, ATiledPassIsPaintedByTileAndTileColor) {
    GridSpec g;
    g.nx = g.ny = 31;
    const ClothModel m = build_grid(g).take();
    const PassPlan plan = make_plan(m, color_constraints(m), SolveMode::Tiled, 0.0f, 8);
    std::vector<int> tile, color;
    tile_colors(plan, &tile, &color);
    int pass = 0;
    while (!plan.passes[pass].tiled()) ++pass;
    const std::vector<PassLine> lines = pass_lines(plan, -1, pass);
    ASSERT_EQ(static_cast<int>(lines.size()), plan.passes[pass].size());
    std::map<std::pair<int, int>, Rgb> seen;  // (tile, color) -> its line colour
    for (int k = plan.passes[pass].begin; k < plan.passes[pass].end; ++k) {
        const PassLine& l = lines[k - plan.passes[pass].begin];
        ASSERT_EQ(l.a, plan.constraints[k].a);
        const Rgb want = tile_line_color(tile[k], color[k]);
        EXPECT_EQ(l.rgb[0], want.r);
        EXPECT_EQ(l.rgb[1], want.g);
        EXPECT_EQ(l.rgb[2], want.b);
        seen[{tile[k], color[k]}] = want;
    }
    auto hue_differs = [](Rgb a, Rgb b) {  // brightness aside: the channels' proportions
        const float sa = a.r + a.g + a.b, sb = b.r + b.g + b.b;
        return std::fabs(a.r / sa - b.r / sb) + std::fabs(a.g / sa - b.g / sb) + std::fabs(a.b / sa - b.b / sb) > 0.05f;
    };
    for (int t = 0; t + 1 < plan.tilings[plan.passes[pass].tiling].num_tiles(); ++t)
        EXPECT_TRUE(hue_differs(tile_line_color(t, 0), tile_line_color(t + 1, 0))) << "tiles " << t << ", " << t + 1;
    EXPECT_FALSE(hue_differs(tile_line_color(3, 0), tile_line_color(3, 1)));  // one tile: one hue
    EXPECT_NE(tile_line_color(3, 0).r + tile_line_color(3, 0).g, tile_line_color(3, 1).r + tile_line_color(3, 1).g);
    EXPECT_GT(seen.size(), 4u);
}

TEST(Replay, KeepsTheNewestFramesWithinItsBoundsAndDropsAScrubbedAwayBranch) {
    ParticleState s;
    s.x.resize(10);
    s.v.resize(10);
    s.inv_mass.assign(10, 1.0f);
    Replay r;
    for (int f = 0; f < kReplayMaxFrames + 50; ++f) {
        s.x[0].x = static_cast<float>(f);
        r.record(f, s);
    }
    EXPECT_EQ(r.size(), kReplayMaxFrames);
    EXPECT_EQ(r.first(), 50);
    EXPECT_EQ(r.last(), kReplayMaxFrames + 49);
    ASSERT_NE(r.find(60), nullptr);
    EXPECT_EQ(r.find(60)->x[0].x, 60.0f);
    EXPECT_EQ(r.find(49), nullptr);
    r.record(100, s);  // continued from frame 99: the frames after it are another branch
    EXPECT_EQ(r.last(), 100);
    EXPECT_EQ(r.size(), 51);
    // A large cloth keeps fewer frames: the memory bound holds.
    const int big = 1 << 20;
    ParticleState b;
    b.x.resize(big);
    b.v.resize(big);
    b.inv_mass.assign(big, 1.0f);
    Replay rb;
    for (int f = 0; f < 20; ++f) rb.record(f, b);
    EXPECT_EQ(rb.size(), Replay::capacity(big));
    EXPECT_LT(rb.size(), 20);
    EXPECT_LE(rb.bytes(), kReplayMaxBytes);
}

}  // namespace
}  // namespace drape
