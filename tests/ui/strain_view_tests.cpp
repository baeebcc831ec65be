// The strain view, rendered off-screen (OSMesa) through the viewer's own frame loop: each
// triangle's colour is the scale's (render/strain_view.h) at its stretch, measured in the
// geometry shader from the positions in the cloth's vertex buffer and the drawn triangles' rest
// lengths; the Solver panel's checkbox, the `s` key and the legend's range slider.
#include <imgui.h>
#include <imgui_internal.h>

#include "offscreen_viewer.h"
#include "render/strain_view.h"

namespace drape {
namespace {

class StrainView : public OffscreenViewer {
protected:
    // A flat cloth of nx x nx cells, 2 m wide, at the grid's height, nothing else in the scene.
    static SceneDesc flat_scene(int nx) {
        SceneDesc d;
        d.grid.nx = d.grid.ny = nx;
        d.grid.spacing = 2.0f / static_cast<float>(nx);
        d.params.sphere = false;
        d.solve.mode = SolveMode::Coloring;
        d.solve.backend = "serial";
        return d;
    }

    // The cloth moved to its rest shape, stretched by 1 + `e` along x (all of it, or only its
    // left half: rest x < 0), still; then drawn.
    void stretch(float e, bool left_half_only) {
        Simulation& sim = app_->simulation();
        ParticleState s = sim.state();
        const std::vector<Vec3>& rest = sim.model().positions;
        for (size_t i = 0; i < rest.size(); ++i) {
            s.x[i] = rest[i];
            if (!left_half_only || rest[i].x < 0.0f) s.x[i].x = rest[i].x * (1.0f + e);
            s.v[i] = Vec3{};
        }
        ASSERT_TRUE(sim.restore(s, sim.frame()).ok());
        frame();
        frame();
    }
};

TEST(StrainScale, IsLinearBetweenItsStopsAndClamped) {
    const Rgb lo = strain_color(0.0f), hi = strain_color(1.0f), mid = strain_color(0.5f);
    EXPECT_FLOAT_EQ(lo.b, kStrainStopRgb[0][2]);
    EXPECT_FLOAT_EQ(hi.r, kStrainStopRgb[kStrainStops - 1][0]);
    EXPECT_FLOAT_EQ(mid.g, kStrainStopRgb[2][1]);  // 5 stops: the middle one at 0.5
    const Rgb q = strain_color(0.125f);            // halfway between stops 0 and 1
    EXPECT_NEAR(q.g, 0.5f * (kStrainStopRgb[0][1] + kStrainStopRgb[1][1]), 1e-6f);
    EXPECT_FLOAT_EQ(strain_color(7.0f).r, hi.r);   // above the range: the top colour
    EXPECT_FLOAT_EQ(strain_color(-1.0f).b, lo.b);
}

TEST(StrainScale, ATrianglesStrainIsItsMostStretchedEdge) {
    const std::vector<Vec3> rest = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<Triangle> tris = {Triangle{{0, 1, 2}}};
    const std::vector<float> l0 = triangle_rest_lengths(rest, tris);
    ASSERT_EQ(l0.size(), 3u);
    EXPECT_FLOAT_EQ(l0[1], std::sqrt(2.0f));
    const std::vector<Vec3> x = {{0, 0, 0}, {1.1f, 0, 0}, {0, 0.97f, 0}};  // +10 % along x, -3 % along y
    EXPECT_NEAR(triangle_strain(x, tris[0], l0.data()), 0.10f, 1e-5f);
}

// A uniform 5 % stretch on a 10 % range paints every triangle the scale's middle (green); at rest
// the cloth is the scale's bottom (dark blue); half stretched, half at rest, it is both.
TEST_F(StrainView, PaintsEachTriangleByItsStretch) {
    open(flat_scene(20), 0, false);
    app_->ui().view.strain_view = true;
    app_->ui().view.strain_range = 0.10f;
    stretch(0.0f, false);
    const Rgb rest = strain_color(0.0f), mid = strain_color(0.5f);
    const long long at_rest = pixels_near(last_, rest);
    EXPECT_GT(at_rest, 20000) << "the cloth at rest should be the scale's bottom colour";
    EXPECT_LT(pixels_near(last_, mid), 500);  // the legend's bar only
    stretch(0.05f, false);
    dump("strain_uniform");
    EXPECT_GT(pixels_near(last_, mid), 20000) << "a 5 % stretch on a 10 % range should be the middle colour";
    EXPECT_LT(pixels_near(last_, rest), at_rest / 50);
    stretch(0.05f, true);
    const long long left = pixels_near(last_, mid), right = pixels_near(last_, rest);
    EXPECT_GT(left, 5000);
    EXPECT_GT(right, 5000);
    // The range halved: the same stretch is at its top.
    app_->ui().view.strain_range = 0.05f;
    frame();
    EXPECT_GT(pixels_near(last_, strain_color(1.0f)), 5000);
    // Off: the shaded cloth, none of the scale's colours.
    app_->ui().view.strain_view = false;
    frame();
    EXPECT_EQ(pixels_near(last_, strain_color(1.0f)), 0);
}

// On software GL a cloth above the triangle budget is drawn over every k-th vertex: the rest
// lengths are those of the triangles drawn, so a uniform stretch still reads as itself.
TEST_F(StrainView, ACoarselyDrawnClothReadsTheSameStretch) {
    open(flat_scene(250), 0, false);
    ASSERT_GT(app_->stats().draw_stride, 1) << "the 250x250 cloth should be drawn coarse on llvmpipe";
    app_->ui().view.strain_view = true;
    app_->ui().view.strain_range = 0.10f;
    stretch(0.05f, false);
    EXPECT_GT(pixels_near(last_, strain_color(0.5f)), 20000);
}

// The Solver panel's checkbox and the `s` key turn the view on and off; its legend's slider sets
// the range; the view costs the simulation nothing (paused throughout).
TEST_F(StrainView, TheCheckboxTheKeyAndTheLegendsSlider) {
    open(flat_scene(20), 0, true);
    click("strain");
    ASSERT_TRUE(app_->ui().view.strain_view);
    ImGuiWindow* legend = ImGui::FindWindowByName("Strain");
    ASSERT_TRUE(legend && legend->Active) << "no legend with the strain view";
    click_slider("strain range", 0.0f);  // the slider's left end: the smallest range
    EXPECT_NEAR(app_->ui().view.strain_range, kMinStrainRange, 1e-4f);
    click_slider("strain range", 1.0f);  // its right end: the largest
    EXPECT_NEAR(app_->ui().view.strain_range, kMaxStrainRange, 1e-3f);
    press('s');
    EXPECT_FALSE(app_->ui().view.strain_view);
    frame();
    EXPECT_EQ(ImGui::FindWindowByName("Strain")->Active, false);
    press('s');
    EXPECT_TRUE(app_->ui().view.strain_view);
    EXPECT_EQ(app_->simulation().frame(), 0);
}

}  // namespace
}  // namespace drape
