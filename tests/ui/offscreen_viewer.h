// The UI tests' one fixture: a paused, lockstep viewer on the off-screen platform (OSMesa):
// open a scene, draw frames, click the panels' widgets by the names they record
// (Panels::widget_rects), press keys. ui_tests.cpp's UiTest, the strain view's, the wind
// controls' and the collider carry's tests build on it.
#pragma once

#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

#include "drape/scene.h"
#include "drape/simulation.h"
#include "platform/osmesa_platform.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "viewer/viewer_app.h"

namespace drape {

/// Pixels within `tol` (0..255, per channel) of colour `c`.
inline long long pixels_near(const Image& img, Rgb c, int tol = 6) {
    const int want[3] = {static_cast<int>(std::lround(c.r * 255.0f)), static_cast<int>(std::lround(c.g * 255.0f)),
                         static_cast<int>(std::lround(c.b * 255.0f))};
    long long n = 0;
    for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
        bool near = true;
        for (int k = 0; k < 3; ++k) near &= std::abs(static_cast<int>(img.rgba[i + k]) - want[k]) <= tol;
        n += near ? 1 : 0;
    }
    return n;
}

/// The viewer's window size.
constexpr int kOffscreenWidth = 1280, kOffscreenHeight = 720;

/// The fixture.
class OffscreenViewer : public ::testing::Test {
protected:
    /// A paused, lockstep viewer on `scene` after `frames` frames, reproducible (no machine
    /// names or wall clock in the picture) unless asked.
    void open(const SceneDesc& scene, int frames, bool show_ui = true, bool reproducible = true) {
        auto cloth = build_cloth(scene);
        ASSERT_TRUE(cloth.ok()) << cloth.error();
        open_model(scene, cloth.take(), frames, show_ui, reproducible);
    }

    /// The same on a cloth built by the test (a start shape no scene describes).
    void open_model(const SceneDesc& scene, ClothModel cloth, int frames, bool show_ui = true,
                    bool reproducible = true) {
        app_.reset();
        platform_.reset();
        auto p = OsmesaPlatform::create(kOffscreenWidth, kOffscreenHeight);
        ASSERT_TRUE(p.ok()) << p.error();
        platform_ = p.take();
        auto sim = create_simulation(scene, std::move(cloth));
        ASSERT_TRUE(sim.ok()) << sim.error();
        ASSERT_TRUE(sim.value()->step(frames).ok());
        ViewerConfig cfg;
        cfg.lockstep = true;
        cfg.reproducible = reproducible;
        cfg.scene = scene;
        cfg.show_ui = show_ui;
        app_ = std::make_unique<ViewerApp>(*platform_, sim.take(), cfg);
        Status s = app_->init();
        ASSERT_TRUE(s.ok()) << s.error;
        app_->ui().paused = true;
        park_mouse();
        for (int i = 0; i < 3; ++i) frame();  // windows appear, then settle their size
    }

    void TearDown() override {
        app_.reset();
        platform_.reset();
    }

    /// The viewer's simulation.
    Simulation& sim() { return app_->simulation(); }

    /// Off every panel and off the cloth: hovers nothing, clicks nothing.
    void park_mouse() { platform_->set_mouse(-100.0f, -100.0f, false); }

    /// One frame, read back into last_.
    void frame() {
        ASSERT_TRUE(app_->frame(&last_));
        ASSERT_EQ(app_->error(), "");
    }

    /// The rectangle (x, y, w, h) the panels recorded for `name`; a failure when none.
    std::array<float, 4> widget(const std::string& name) {
        const auto& rects = app_->panels().widget_rects();
        auto it = rects.find(name);
        if (it == rects.end()) {
            ADD_FAILURE() << "the panels recorded no widget '" << name << "'";
            return {-100.0f, -100.0f, 0.0f, 0.0f};
        }
        return it->second;
    }

    /// A click at the centre of widget `name`.
    void click(const std::string& name) {
        const auto r = widget(name);
        click_at(r[0] + 0.5f * r[2], r[1] + 0.5f * r[3]);
    }

    /// A click on slider `name` at `share` (0..1) of its frame, a few pixels in from its ends. The
    /// recorded rectangle holds the label right of the frame, unless the label is hidden ("##").
    void click_slider(const std::string& name, float share) {
        const auto r = widget(name);
        const float label = labelled_slider(name)
                                ? ImGui::CalcTextSize(name.c_str()).x + ImGui::GetStyle().ItemInnerSpacing.x
                                : 0.0f;
        const float w = r[2] - label;
        click_at(r[0] + 3.0f + share * (w - 6.0f), r[1] + 0.5f * r[3]);
    }
    /// Whether the panels draw slider `name` with its label shown (the legends' are hidden).
    static bool labelled_slider(const std::string& name) { return name != "strain range"; }

    /// Writes the last frame to $DRAPE_TEST_DUMP/NAME.png when that is set (to look at it).
    void dump(const std::string& name) {
        const char* dir = std::getenv("DRAPE_TEST_DUMP");
        if (dir) write_png_atomic(std::string(dir) + "/" + name + ".png", last_);
    }

    /// A press and release at window pixel (x, y), one frame each, as a user's click.
    void click_at(float x, float y) {
        platform_->set_mouse(x, y, false);
        frame();
        platform_->set_mouse(x, y, true);
        frame();
        platform_->set_mouse(x, y, false);
        frame();  // the release: the panel returns its action, the app applies it
        park_mouse();
        frame();  // the panels now show the new state
    }

    /// Screen rect of item `label` of an open popup (a combo's list, which the panels do not
    /// record). Found through imgui_internal.h: ImGui records the rect of the nav-focused item
    /// whenever that item is submitted, so focusing its ID and drawing one frame gives it.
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

    /// A click over the rect's centre.
    void click_at(const ImRect& r) {
        if (r.GetWidth() <= 0.0f) return;
        click_at(r.GetCenter().x, r.GetCenter().y);
    }

    /// Opens the combo recorded as `combo` and clicks its item `item`.
    void choose(const std::string& combo, const char* item) {
        click(combo);
        ImGuiContext& g = *ImGui::GetCurrentContext();
        if (g.OpenPopupStack.Size == 0 || !g.OpenPopupStack.back().Window) {
            ADD_FAILURE() << "combo '" << combo << "' did not open";
            return;
        }
        click_at(popup_item(g.OpenPopupStack.back().Window, item));
    }

    /// Window pixel (origin top-left) where world point x is drawn, through the view's camera.
    ImVec2 project(Vec3 x) {
        const Camera& cam = app_->ui().view.camera;
        const Mat4 pv = cam.projection(float(kOffscreenWidth) / float(kOffscreenHeight)) * cam.view();
        float clip[4];
        for (int r = 0; r < 4; ++r)
            clip[r] = pv.m[0 * 4 + r] * x.x + pv.m[1 * 4 + r] * x.y + pv.m[2 * 4 + r] * x.z + pv.m[3 * 4 + r];
        return ImVec2((clip[0] / clip[3] + 1.0f) * 0.5f * kOffscreenWidth,
                      (1.0f - clip[1] / clip[3]) * 0.5f * kOffscreenHeight);
    }

    /// A key press, one frame.
    void press(char key) {
        platform_->press_key(key);
        frame();
    }

    std::unique_ptr<OsmesaPlatform> platform_;  ///< the off-screen context
    std::unique_ptr<ViewerApp> app_;            ///< the viewer
    Image last_;                                ///< the last frame drawn
};

}  // namespace drape
