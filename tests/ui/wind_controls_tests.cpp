// The Solver panel's wind controls, clicked off-screen: the speed slider blows a hanging cloth
// downwind, the heading slider turns where it goes, and moving the controls adds no energy but
// what the wind itself does: with the air still, touching them changes no bit of the run, and
// a run blown and then stopped through them is bitwise the one given the same parameters
// directly, its energy falling once the wind stops. The arrow in the scene shows the wind.
#include <imgui.h>

#include "drape/metrics.h"
#include "offscreen_viewer.h"

namespace drape {
namespace {

class WindControls : public OffscreenViewer {
protected:
    // A 1.2 x 0.8 m flag hanging from the two corners of its edge of least z in still air, settled.
    static SceneDesc flag_scene() {
        SceneDesc d;
        d.grid.nx = 24;
        d.grid.ny = 16;
        d.grid.spacing = 0.05f;
        d.pins = Pins::TopCorners;
        d.params.sphere = false;
        d.params.substeps = 20;
        d.params.air.on = true;  // still air: drag only
        d.solve.mode = SolveMode::Coloring;
        d.solve.backend = "serial";
        return d;
    }

    // Simulates `frames` frames through the viewer, as its Step button does, then draws one.
    void run(int frames) {
        ASSERT_TRUE(app_->simulate(frames).ok());
        frame();
    }

    Vec3 centroid() {
        const std::vector<Vec3> x = app_->simulation().positions();
        Vec3 c{};
        for (const Vec3& p : x) c = c + p;
        return c * (1.0f / static_cast<float>(x.size()));
    }

    // Kinetic plus gravitational energy of the free particles (model mass units, J per kg).
    double energy() {
        const Simulation& sim = app_->simulation();
        const ParticleState s = sim.state();
        const Vec3 g = sim.params().gravity;
        double e = 0.0;
        for (size_t i = 0; i < s.x.size(); ++i) {
            if (!(s.inv_mass[i] > 0.0f)) continue;
            const double m = 1.0 / s.inv_mass[i];
            e += m * (0.5 * dot(s.v[i], s.v[i]) - dot(g, s.x[i]));
        }
        return e;
    }
};

TEST_F(WindControls, TheSpeedSliderBlowsTheClothDownwindAndTheHeadingTurnsIt) {
    open(flag_scene(), 240, true);
    EXPECT_EQ(app_->panels().widget_rects().count("wind"), 0u) << "the air's rows start closed";
    click("air rows");
    const Vec3 before = centroid();
    click_slider("wind", 0.3f);  // about 9 m/s, along +z (heading 0)
    const Vec3 w = app_->simulation().params().air.wind;
    EXPECT_GT(w.z, 5.0f);
    EXPECT_NEAR(w.x, 0.0f, 1e-6f);
    EXPECT_TRUE(app_->simulation().params().air.on);
    run(90);
    const Vec3 blown = centroid();
    EXPECT_GT(blown.z - before.z, 0.10f) << "a 9 m/s wind along +z should blow the flag downwind";
    // The flag hangs across z: turned to 180 degrees the wind blows along -z, face-on again.
    click_slider("wind heading", 0.5f);
    const Vec3 w2 = app_->simulation().params().air.wind;
    EXPECT_NEAR(length(w2), length(w), 0.05f) << "turning the wind keeps its speed";
    EXPECT_LT(w2.z, -0.9f * length(w2));
    run(90);
    EXPECT_LT(centroid().z - before.z, -0.10f) << "turned to -z, the wind should blow the flag the other way";
}

// In still air nothing the controls do but the wind moves the cloth: the heading and the gusts
// (of no wind) leave the run bitwise as it was, untouched.
TEST_F(WindControls, TouchingTheControlsInStillAirChangesNothing) {
    open(flag_scene(), 120, true);
    click("air rows");
    click_slider("wind heading", 0.6f);
    click_slider("gusts", 0.8f);
    EXPECT_FLOAT_EQ(length(app_->simulation().params().air.wind), 0.0f);
    EXPECT_GT(app_->simulation().params().air.gust, 0.5f);
    run(60);
    const uint64_t touched = state_hash(app_->simulation().positions());
    open(flag_scene(), 120, true);
    run(60);
    EXPECT_EQ(touched, state_hash(app_->simulation().positions()));
}

// Blown about, then the wind stopped with the slider: the run is bitwise the one that sets the
// same parameters straight on the simulation at the same frames (the controls add nothing of
// their own: no velocity, no move), and once the wind stops the cloth's energy (kinetic plus
// gravitational) falls. Not checked block by block: a cloth stretched by the wind gives back the
// stretch as motion for a few frames.
TEST_F(WindControls, StoppingTheWindAddsNoEnergyOfItsOwn) {
    open(flag_scene(), 120, true);
    click("air rows");
    click_slider("wind", 0.5f);
    click_slider("gusts", 1.0f);
    const SimParams blowing = app_->simulation().params();
    ASSERT_GT(length(blowing.air.wind), 10.0f);
    run(60);
    click_slider("wind", 0.0f);
    const SimParams still = app_->simulation().params();
    ASSERT_FLOAT_EQ(length(still.air.wind), 0.0f);
    const double at_stop = energy();
    run(120);
    EXPECT_LT(energy(), at_stop) << "the cloth gained energy after the wind stopped";
    const uint64_t clicked = state_hash(app_->simulation().positions());

    open(flag_scene(), 120, true);
    ASSERT_TRUE(app_->simulation().set_params(blowing).ok());
    run(60);
    ASSERT_TRUE(app_->simulation().set_params(still).ok());
    run(120);
    EXPECT_EQ(clicked, state_hash(app_->simulation().positions()));
}

// The arrow: drawn in its colour while the wind blows, gone in still air.
TEST_F(WindControls, TheArrowShowsTheWind) {
    open(flag_scene(), 60, false);
    const long long still = pixels_near(last_, kWindColor, 40);
    SimParams p = app_->simulation().params();
    p.air.wind = Vec3{0.0f, 0.0f, 8.0f};
    ASSERT_TRUE(app_->simulation().set_params(p).ok());
    frame();
    dump("wind_arrow");
    EXPECT_GT(pixels_near(last_, kWindColor, 40), still + 200) << "no wind arrow";
}

}  // namespace
}  // namespace drape
