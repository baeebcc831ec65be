#include <gtest/gtest.h>

#include <cmath>

#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/scene_desc.h"
#include "drape/simulation.h"
#include "drape/tunables.h"
#include "test_helpers.h"

namespace drape {

// A small version of the seed scene: 40x40 cells at 0.01 m fall onto the sphere's top.
constexpr int kN = 40;
constexpr int kFrames = 90;

struct Draped {
    std::vector<Vec3> x;
    StretchError err;
    PositionStats stats;
};

static Draped drape_small(const std::string& backend, SolveMode mode) {
    auto s = test::sim(test::grid(kN, kN), backend, mode);
    Status st = s->step(kFrames);
    EXPECT_TRUE(st.ok()) << st.error;
    Draped d;
    d.x = s->positions();
    d.err = stretch_error(s->model(), d.x);
    d.stats = position_stats(d.x, s->params());
    return d;
}

TEST(Solver, EveryModeDrapesOverTheSphere) {
    for (SolveMode mode : test::kAllModes) {
        Draped d = drape_small("omp", mode);
        SCOPED_TRACE(to_string(mode));
        EXPECT_TRUE(d.stats.finite);
        EXPECT_LT(d.stats.max_sphere_depth, 0.5 * 0.01);  // never deeper than half the spacing
        EXPECT_GE(d.stats.min_y, 0.0);                     // never below the ground
        // Resting on the sphere's top (y = 2.0 at the pole), not fallen past it.
        EXPECT_GT(d.stats.mean_y, 1.85);
        EXPECT_LT(d.stats.mean_y, 2.05);
        EXPECT_LT(d.err.mean, 0.02);
        EXPECT_LT(d.err.max, 0.2);
    }
}

// Auto (the scenes' default mode) is hybrid on the CPU backends, at creation and when switched to.
TEST(Solver, AutoModeIsHybridOnTheCpu) {
    for (const char* backend : {"serial", "omp"}) {
        auto sim = Simulation::create(test::grid(6, 6), SimParams{}, backend, SolveMode::Auto);
        ASSERT_TRUE(sim.ok()) << sim.error();
        EXPECT_EQ(sim.value()->mode(), SolveMode::Hybrid) << backend;
        sim.value()->set_mode(SolveMode::Tiled);
        sim.value()->set_mode(SolveMode::Auto);
        EXPECT_EQ(sim.value()->mode(), SolveMode::Hybrid) << backend;
    }
    EXPECT_EQ(SceneDesc().solve.mode, SolveMode::Auto);
}

TEST(Solver, ColoringConvergesAtLeastAsWellAsJacobi) {
    const Draped jacobi = drape_small("omp", SolveMode::Jacobi);
    const Draped coloring = drape_small("omp", SolveMode::Coloring);
    const Draped hybrid = drape_small("omp", SolveMode::Hybrid);
    const Draped seed = drape_small("omp", SolveMode::SeedSplit);
    EXPECT_LE(coloring.err.mean, jacobi.err.mean);
    EXPECT_LE(hybrid.err.mean, seed.err.mean);  // hybrid's default never loses to the seed split
}

TEST(Solver, FreeFallFollowsGravity) {
    SimParams p;
    p.sphere = false;
    p.ground = false;
    for (const char* backend : {"serial", "omp"}) {
        auto s = test::sim(test::grid(3, 3), backend, SolveMode::Coloring, 0, p);
        ASSERT_TRUE(s->step(30).ok());  // half a second, 900 substeps
        // The same recurrence in plain floats: the step must be exactly the seed's update.
        const float dt = p.frame_dt / p.substeps;
        float y = 2.2f, v = 0.0f;
        for (int k = 0; k < 900; ++k) {
            const float prev = y;
            v += -10.0f * dt;
            y += v * dt;
            v = (y - prev) * (1.0f / dt);
        }
        // And close to the exact semi-implicit Euler drop g dt^2 n(n+1)/2; float32 positions
        // near 2 m lose digits in x - p, which is what separates the two.
        const double n = 900, drop = 10.0 * dt * dt * n * (n + 1) / 2.0;
        EXPECT_NEAR(y, 2.2 - drop, 0.01 * drop);
        for (const Vec3& x : s->positions()) EXPECT_EQ(x.y, y) << backend;
    }
}

TEST(Solver, DegenerateConstraintsGiveNoNaN) {
    ClothModel m = test::grid(2, 2);
    // Two particles on top of each other with a zero rest length, and a constraint between
    // two pinned particles (w_a + w_b = 0).
    m.positions[1] = m.positions[0];
    m.constraints.push_back({0, 1, 0.0f, ConstraintType::Stretch});
    m.inv_mass[7] = m.inv_mass[8] = 0.0f;
    m.constraints.push_back({7, 8, 0.5f, ConstraintType::Stretch});
    for (SolveMode mode : test::kAllModes) {
        for (const char* b : {"serial", "omp"}) {
            auto s = test::sim(m, b, mode);
            Status st = s->step(20);
            EXPECT_TRUE(st.ok()) << st.error;
            EXPECT_TRUE(position_stats(s->positions(), s->params()).finite);
        }
    }
}

TEST(Solver, FiniteMeansEveryComponentFinite) {
    auto s = test::sim(test::grid(2, 2), "omp", SolveMode::Coloring);
    s->solver().set_particle(1, Vec3{3e38f, 3e38f, 0.0f}, 0.0f);  // huge but finite
    EXPECT_TRUE(s->solver().finite());
    s->solver().set_particle(1, Vec3{0.0f, INFINITY, 0.0f}, 0.0f);
    EXPECT_FALSE(s->solver().finite());
}

TEST(Solver, NonFiniteStateStopsNamingTheFrame) {
    auto s = test::sim(test::grid(4, 4), "serial", SolveMode::Coloring);
    ASSERT_TRUE(s->step(3).ok());
    s->solver().set_particle(5, Vec3{NAN, 1.0f, 0.0f}, 1.0f);
    Status st = s->step(5);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error.find("frame 4"), std::string::npos) << st.error;
}

TEST(Solver, JacobiStaysFiniteAtAHighValenceVertex) {
    // 48 spokes meet at the fan's centre: 96 constraints at one particle. With the seed's
    // global s alone the summed corrections overshoot and the run turns NaN near frame 14.
    Result<ClothModel> m = load_obj_cloth(DRAPE_ASSETS_DIR "/meshes/stress/fan_disc.obj", MeshOptions{});
    ASSERT_TRUE(m.ok()) << m.error();
    ASSERT_GE(max_valence(m.value()), 96);
    auto s = test::sim(m.take(), "omp", SolveMode::Jacobi);
    Status st = s->step(120);
    EXPECT_TRUE(st.ok()) << st.error;
    EXPECT_LT(stretch_error(s->model(), s->positions()).mean, 0.1);
}

TEST(Solver, ComplianceSoftensConstraints) {
    SimParams stiff, soft;
    soft.compliance[static_cast<int>(ConstraintType::Stretch)] = 1e-4f;
    auto a = test::sim(test::grid(kN, kN), "omp", SolveMode::Coloring, 0, stiff);
    auto b = test::sim(test::grid(kN, kN), "omp", SolveMode::Coloring, 0, soft);
    ASSERT_TRUE(a->step(60).ok());
    ASSERT_TRUE(b->step(60).ok());
    EXPECT_GT(stretch_error(b->model(), b->positions()).mean, 2 * stretch_error(a->model(), a->positions()).mean);
}

TEST(Solver, FactoryRefusesUnknownAndUnusableBackends) {
    EXPECT_FALSE(create_solver("metal").ok());
    EXPECT_NE(create_solver("metal").error().find("unknown backend"), std::string::npos);
    EXPECT_TRUE(create_solver("serial").ok());
    EXPECT_TRUE(create_solver("omp").ok());
    std::string why;
    if (auto_backend(&why) != "cuda") {
        auto r = create_solver("cuda");
        ASSERT_FALSE(r.ok());
        EXPECT_FALSE(r.error().empty());
        EXPECT_FALSE(why.empty());
    }
}

TEST(Solver, CudaVariantNamesRoundTrip) {
    ASSERT_EQ(cuda_variant_names().size(), 4u);
    for (const std::string& name : cuda_variant_names()) {
        const Result<CudaVariant> v = parse_cuda_variant(name);
        ASSERT_TRUE(v.ok()) << v.error();
        EXPECT_EQ(to_string(v.value()), name);
    }
    EXPECT_EQ(parse_cuda_variant("graph-pdl").value(), CudaVariant::GraphPdl);
    const Result<CudaVariant> bad = parse_cuda_variant("warp-speed");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().find("warp-speed"), std::string::npos) << bad.error();
    EXPECT_NE(bad.error().find("graph-pdl"), std::string::npos) << bad.error();  // names the choices
    // The CPU backends take the option and ignore it.
    SolverOptions o;
    o.cuda_variant = CudaVariant::Launch;
    EXPECT_TRUE(create_solver("omp", o).ok());
}

}  // namespace drape
