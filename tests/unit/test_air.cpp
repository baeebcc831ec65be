// The air (SimParams::air, docs/DESIGN.md "Wind and air"): a falling sheet reaches the
// analytic terminal speed, wind carries a free cloth downwind, gusts are seeded, the wind flag
// flutters, and bad values are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drape/metrics.h"
#include "drape/scene_file.h"
#include "test_helpers.h"

namespace drape {
namespace {

Vec3 mean_of(const std::vector<Vec3>& a) {
    double s[3] = {0, 0, 0};
    for (const Vec3& v : a) s[0] += v.x, s[1] += v.y, s[2] += v.z;
    const double n = static_cast<double>(a.size());
    return Vec3{static_cast<float>(s[0] / n), static_cast<float>(s[1] / n), static_cast<float>(s[2] / n)};
}

// A grid whose particle masses follow the area they stand for (a third of each of their
// triangles'), mean 1, as meshes have: every particle of a flat sheet then feels the same
// acceleration. (With a grid's equal masses the rim, with half the area, falls ahead and the
// sheet cups: 2.42 m/s instead of 1.83.)
ClothModel area_weighted_sheet(int n, float spacing, float height) {
    GridSpec g;
    g.nx = g.ny = n;
    g.spacing = spacing;
    g.height = height;
    ClothModel m = build_grid(g).take();
    std::vector<double> share(m.positions.size(), 0.0);
    double total = 0.0;
    for (const Triangle& t : m.triangles) {
        const Vec3 a = m.positions[t.v[0]], b = m.positions[t.v[1]], c = m.positions[t.v[2]];
        const double area = 0.5 * static_cast<double>(length(cross(b - a, c - a)));
        for (int k = 0; k < 3; ++k) share[t.v[k]] += area / 3.0;
        total += area;
    }
    for (size_t i = 0; i < share.size(); ++i)
        m.inv_mass[i] = static_cast<float>(total / (share[i] * static_cast<double>(share.size())));
    return m;
}

// A 1 m square sheet, flat, falling in still air with nothing below it: its weight rho_c A g
// meets the drag 1/2 rho C_d A v^2 at v_t = sqrt(2 rho_c g / (rho C_d)) (1.83 m/s at the
// defaults). The mean velocity over the particles (mass-weighted would be the same for a flat
// sheet falling as one) after 2 s, within 1 %. It starts at 1 m and falls to about -2.4 m:
// the air's move in a substep (a dt^2, 3 um here) must stay well above the float spacing of
// the positions, which it is not at 50 m (there the sheet fell at 1.44 m/s, rounding eating
// the drag).
TEST(Air, AFallingSheetReachesTheTerminalSpeed) {
    for (const char* backend : {"serial", "omp"}) {
        SimParams p;
        p.sphere = false;
        p.ground = false;
        p.air.on = true;
        auto s = test::sim(area_weighted_sheet(20, 0.05f, 1.0f), backend, SolveMode::Hybrid, 0, p);
        ASSERT_TRUE(s->step(120).ok());
        const double vt = std::sqrt(2.0 * p.air.cloth_density * 10.0 / (p.air.density * p.air.drag));
        const double v = -mean_of(s->solver().get_state().v).y;
        std::printf("%s: terminal speed %.4f m/s, analytic %.4f\n", backend, v, vt);
        EXPECT_NEAR(v, vt, 0.01 * vt) << backend;
        // Without air it would be falling at g t = 20 m/s by now.
        p.air.on = false;
        auto vacuum = test::sim(area_weighted_sheet(20, 0.05f, 1.0f), backend, SolveMode::Hybrid, 0, p);
        ASSERT_TRUE(vacuum->step(120).ok());
        EXPECT_GT(-mean_of(vacuum->solver().get_state().v).y, 19.0);
    }
}

// A cloth lying on the ground with the sphere removed: wind along +x or -z moves it that way.
TEST(Air, WindCarriesAFreeClothDownwind) {
    for (Vec3 wind : {Vec3{6.0f, 0.0f, 0.0f}, Vec3{0.0f, 0.0f, -6.0f}}) {
        SimParams p;
        p.sphere = false;
        p.air.on = true;
        p.air.wind = wind;
        GridSpec g;
        g.nx = g.ny = 20;
        g.spacing = 0.05f;
        g.height = 0.5f;
        auto s = test::sim(build_grid(g).take(), "omp", SolveMode::Hybrid, 0, p);
        const Vec3 start = mean_of(s->positions());
        ASSERT_TRUE(s->step(60).ok());
        const Vec3 moved = mean_of(s->positions()) - start;
        const Vec3 dir = wind * (1.0f / length(wind));
        EXPECT_GT(dot(moved, dir), 0.1f);  // carried at least 10 cm downwind in 1 s
        EXPECT_LT(std::fabs(dot(moved, Vec3{dir.z, 0.0f, -dir.x})), 0.02f);  // and not sideways
    }
}

TEST(Air, GustsAreSeededAndBounded) {
    AirParams a;
    a.wind = Vec3{5.0f, 0.0f, 0.0f};
    a.gust = 0.4f;
    double lo = 1e9, hi = -1e9;
    bool differs = false;
    for (int f = 0; f < 600; ++f) {
        const double t = f / 60.0;
        const Vec3 w = wind_at(a, t);
        lo = std::min(lo, static_cast<double>(w.x));
        hi = std::max(hi, static_cast<double>(w.x));
        EXPECT_EQ(w.y, 0.0f);
        const Vec3 again = wind_at(a, t);
        EXPECT_EQ(w.x, again.x);  // the same seed and time: the same bits
        AirParams other = a;
        other.seed = 2;
        differs = differs || wind_at(other, t).x != w.x;
    }
    EXPECT_TRUE(differs);
    EXPECT_GE(lo, 5.0 * (1.0 - 0.4) - 1e-4);
    EXPECT_LE(hi, 5.0 * (1.0 + 0.4) + 1e-4);
    EXPECT_GT(hi - lo, 0.5 * 5.0 * 0.4);  // it does gust: over 10 s the speed spans most of the range
    a.gust = 0.0f;
    EXPECT_EQ(wind_at(a, 3.0).x, 5.0f);
}

// assets/scenes/wind_flag.json: after 2 s the flag stands out downwind (+z) of where it hangs
// without air, and its free corner keeps moving up and down by more than 5 cm.
TEST(Air, TheWindFlagFlutters) {
    Result<SceneDesc> r = load_scene_file(std::string(DRAPE_ASSETS_DIR) + "/scenes/wind_flag.json");
    ASSERT_TRUE(r.ok()) << r.error();
    float still_z = 0.0f;
    for (bool air : {false, true}) {
        SceneDesc d = r.value();
        d.params.air.on = air;
        d.solve.backend = "omp";
        Result<ClothModel> cloth = build_cloth(d);
        ASSERT_TRUE(cloth.ok()) << cloth.error();
        auto sim = create_simulation(d, cloth.take());
        ASSERT_TRUE(sim.ok()) << sim.error();
        Simulation& s = *sim.value();
        ASSERT_TRUE(s.step(120).ok());
        const int corner = s.model().num_particles() - 1;  // a free corner, far from the pins
        float lo = 1e9f, hi = -1e9f, z = 0.0f;
        for (int f = 0; f < 180; ++f) {
            ASSERT_TRUE(s.step(1).ok());
            const std::vector<Vec3> x = s.positions();
            lo = std::min(lo, x[corner].y);
            hi = std::max(hi, x[corner].y);
            z += mean_of(x).z / 180.0f;
        }
        std::printf("air %d: free corner's height range %.3f m, mean z %.3f m\n", air, hi - lo, z);
        if (!air) {
            still_z = z;  // it hangs below its pinned edge (z = -0.5)
        } else {
            EXPECT_GT(z, still_z + 0.3f);  // blown out downwind
            EXPECT_GT(hi - lo, 0.05f);     // and fluttering
        }
    }
}

TEST(Air, BadValuesAreRefused) {
    SimParams p;
    EXPECT_EQ(validate_params(p), "");
    p.air.wind = Vec3{NAN, 0.0f, 0.0f};
    EXPECT_NE(validate_params(p).find("wind"), std::string::npos);
    p.air.wind = Vec3{1000.0f, 0.0f, 0.0f};
    EXPECT_NE(validate_params(p).find("wind"), std::string::npos);
    p.air = AirParams{};
    p.air.gust = 1.5f;
    EXPECT_NE(validate_params(p).find("gust"), std::string::npos);
    p.air = AirParams{};
    p.air.cloth_density = 0.0f;
    EXPECT_NE(validate_params(p).find("cloth density"), std::string::npos);
    p.air = AirParams{};
    p.air.seed = -1;
    EXPECT_NE(validate_params(p).find("seed"), std::string::npos);
    p.air = AirParams{};
    p.drag_compliance = -1.0f;
    EXPECT_NE(validate_params(p).find("drag compliance"), std::string::npos);
}

}  // namespace
}  // namespace drape
