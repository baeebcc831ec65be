// Nothing diverges: every mode on every CPU backend drapes each hostile-but-valid stress mesh
// (assets/meshes/stress/, scripts/gen_hostile_meshes.py) for 300 frames; a held particle may
// jump metres; every accepted Jacobi scale and substep count works; a frame that still turns
// non-finite is undone and named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/plan.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "drape/tunables.h"
#include "oracle/reference_solver.h"

namespace drape {
namespace {

const std::vector<SolveMode>& kModes = solve_modes();  // a new mode is stress-tested as it lands

ClothModel stress_mesh(const std::string& name) {
    Result<ClothModel> m = load_obj_cloth(std::string(DRAPE_STRESS_DIR) + "/" + name + ".obj", MeshOptions{});
    EXPECT_TRUE(m.ok()) << name << ": " << m.error();
    return m.ok() ? m.take() : ClothModel{};
}

std::unique_ptr<Simulation> make_sim(const ClothModel& m, const std::string& backend, SolveMode mode,
                                     SimParams p = SimParams{}) {
    SolverOptions o;
    o.threads = 2;
    auto r = Simulation::create(m, p, backend, mode, o);
    EXPECT_TRUE(r.ok()) << r.error();
    return r.ok() ? r.take() : nullptr;
}

// The state is one a cloth can be in: finite, outside the sphere and above the ground (the
// collision thickness is the tolerance), and near the scene (a blown-up solve flies off).
void expect_in_scene(const std::vector<Vec3>& x, const SimParams& p, const std::string& what) {
    const PositionStats st = position_stats(x, p);
    EXPECT_TRUE(st.finite) << what;
    EXPECT_LE(st.max_sphere_depth, p.thickness) << what;
    EXPECT_GE(st.min_y, -p.thickness) << what;
    for (const Vec3& q : x) {
        ASSERT_LT(std::fabs(q.x) + std::fabs(q.z), 4.0f) << what;
        ASSERT_LT(q.y, 3.0f) << what;
    }
}

class StressMesh : public ::testing::TestWithParam<const char*> {};

// 300 frames (5 s: the fall, the contact that broke the seed's Jacobi, and the settling).
// The serial backend's vector kernels and omp agree bitwise all along, and with the plain
// reference oracle (tests/oracle/reference_solver.h) over the first 60 frames (through the contact).
TEST_P(StressMesh, EveryModeOnEveryCpuBackendDrapesIt) {
    const ClothModel m = stress_mesh(GetParam());
    ASSERT_GT(m.num_particles(), 0);
    for (SolveMode mode : kModes) {
        const std::string what = std::string(GetParam()) + " " + to_string(mode);
        const uint64_t reference = state_hash(reference_positions(m, SimParams{}, mode, 60));
        uint64_t at60[2] = {0, 0}, at300[2] = {0, 0};
        for (int b = 0; b < 2; ++b) {
            const std::string backend = b == 0 ? "serial" : "omp";
            auto sim = make_sim(m, backend, mode);
            ASSERT_TRUE(sim);
            Status st = sim->step(60);
            ASSERT_TRUE(st.ok()) << what << " " << backend << ": " << st.error;
            at60[b] = state_hash(sim->positions());
            st = sim->step(240);
            ASSERT_TRUE(st.ok()) << what << " " << backend << ": " << st.error;
            const std::vector<Vec3> x = sim->positions();
            expect_in_scene(x, sim->params(), what + " " + backend);
            at300[b] = state_hash(x);
            if (b == 0) {
                const StretchError e = stretch_error(m, x);
                std::printf("[ stretch  ] %-12s %-8s mean %.3e max %.3e\n", GetParam(), to_string(mode), e.mean, e.max);
                RecordProperty(std::string("stretch_mean_") + to_string(mode), std::to_string(e.mean));
            }
        }
        EXPECT_EQ(at60[0], reference) << what << ": kernels differ from the reference";
        EXPECT_EQ(at60[0], at60[1]) << what << ": omp differs from serial";
        EXPECT_EQ(at300[0], at300[1]) << what << ": omp differs from serial";
    }
}

const char* const kStress[] = {"zipped_disc", "slivers", "needle_fan", "hub1000", "mixed_scales", "bowtie_fans"};
INSTANTIATE_TEST_SUITE_P(Hostile, StressMesh, ::testing::ValuesIn(kStress));

// The meshes are as hostile as they claim (so the test above tests something).
TEST(StressMeshes, AreHostile) {
    auto min_rest = [](const ClothModel& m) {
        float r = 1e9f;
        for (const DistanceConstraint& c : m.constraints) r = std::fmin(r, c.rest);
        return r;
    };
    auto max_rest = [](const ClothModel& m) {
        float r = 0.0f;
        for (const DistanceConstraint& c : m.constraints)
            if (c.type == ConstraintType::Stretch) r = std::fmax(r, c.rest);
        return r;
    };
    EXPECT_GE(max_valence(stress_mesh("hub1000")), 1000);
    EXPECT_GE(max_valence(stress_mesh("bowtie_fans")), 96);
    EXPECT_LT(min_rest(stress_mesh("slivers")), 2e-5f);      // 10 um sliver strips
    EXPECT_LT(min_rest(stress_mesh("zipped_disc")), 1e-4f);  // points microns apart on a ring
    EXPECT_GT(max_rest(stress_mesh("needle_fan")), 1.0f);    // edges longer than the 1 m cloth
    const ClothModel mixed = stress_mesh("mixed_scales");
    EXPECT_LT(min_rest(mixed), 1.5e-3f);
    EXPECT_GT(max_rest(mixed), 0.4f);
    std::vector<std::string> warnings;
    ASSERT_TRUE(load_obj_cloth(std::string(DRAPE_STRESS_DIR) + "/zipped_disc.obj", MeshOptions{}, &warnings).ok());
    ASSERT_EQ(warnings.size(), 1u);  // its five non-manifold fin triangles
    EXPECT_NE(warnings[0].find("5 triangles skipped"), std::string::npos) << warnings[0];
}

// Constraints at a particle of valence above kMaxGaussSeidelValence are never colored: in
// every mode they are in the Jacobi pass; everything else is planned as before (a grid's
// coloring plan has no Jacobi pass at all).
TEST(Plans, HubConstraintsAreSolvedByJacobi) {
    for (const char* name : {"hub1000", "bowtie_fans", "needle_fan"}) {
        const ClothModel m = stress_mesh(name);
        std::vector<int> valence(m.positions.size(), 0);
        for (const DistanceConstraint& c : m.constraints) {
            ++valence[c.a];
            ++valence[c.b];
        }
        const Coloring coloring = color_constraints(m);
        for (SolveMode mode : {SolveMode::Coloring, SolveMode::Hybrid, SolveMode::SeedSplit}) {
            const PassPlan plan = make_plan(m, coloring, mode, kDefaultHybridFraction);
            ASSERT_EQ(check_plan(m, plan), "");
            int hubs = 0;
            for (size_t k = 0; k < plan.constraints.size(); ++k) {
                const DistanceConstraint& c = plan.constraints[k];
                const bool hub = valence[c.a] > kMaxGaussSeidelValence || valence[c.b] > kMaxGaussSeidelValence;
                hubs += hub;
                if (hub) {
                    EXPECT_FALSE(plan.passes[plan.pass_of[k]].independent) << name << " " << to_string(mode);
                }
            }
            EXPECT_GT(hubs, 0) << name;
        }
    }
    GridSpec g;
    g.nx = g.ny = 10;
    const ClothModel grid = build_grid(g).take();
    for (const Pass& pass : make_plan(grid, color_constraints(grid), SolveMode::Coloring, 0.0f).passes)
        EXPECT_TRUE(pass.independent);
}

// A 1 m cloth (20 x 20 cells of 5 cm) draped for 30 frames, one particle grabbed and moved
// `jump` metres sideways in one frame (at most to the scene's edge, 2.7 m from the centre),
// held there 30 frames (pulled by the drag's attachment), released for 30. The seed's Jacobi turned NaN within 4 frames of a
// 1.4 m jump.
void drag_jump(const std::string& backend, SolveMode mode, float jump) {
    GridSpec g;
    g.nx = g.ny = 20;
    g.spacing = 0.05f;
    Result<ClothModel> m = build_grid(g);
    ASSERT_TRUE(m.ok());
    auto sim = make_sim(m.value(), backend, mode);
    ASSERT_TRUE(sim);
    const std::string what = backend + " " + to_string(mode) + " jump " + std::to_string(jump);
    ASSERT_TRUE(sim->step(30).ok()) << what;
    Ray r{sim->positions()[220] + Vec3{0.0f, 1.0f, 0.0f}, Vec3{0.0f, -1.0f, 0.0f}};  // the centre
    ASSERT_TRUE(sim->grab(r)) << what;
    const int held = sim->grabbed();
    const Vec3 from = sim->positions()[held];
    r.origin.x += jump;
    sim->drag(r);  // bounded to the scene (Simulation::drag): 100 m lands at its edge
    const Vec3 target = sim->drag_target();
    EXPECT_GE(target.x - from.x, 0.99f * std::fmin(jump, 2.0f)) << what;
    for (int f = 0; f < 30; ++f) {
        const Status st = sim->step(1);
        ASSERT_TRUE(st.ok()) << what << ": " << st.error;
    }
    // The drag is a compliant attachment (the drag stage), not a teleport: the held particle
    // is pulled towards the target, with the cloth behind it.
    const Vec3 at = sim->positions()[held];
    EXPECT_LT(length(at - target), length(from - target)) << what;
    sim->release();
    for (int f = 0; f < 30; ++f) {
        const Status st = sim->step(1);
        ASSERT_TRUE(st.ok()) << what << ": " << st.error;
    }
    EXPECT_TRUE(position_stats(sim->positions(), sim->params()).finite) << what;
}

TEST(Drag, AHeldParticleMayJumpMetresInEveryMode) {
    for (const char* backend : {"serial", "omp"})
        for (SolveMode mode : kModes)
            for (float jump : {1.4f, 5.0f, 100.0f}) drag_jump(backend, mode, jump);
}

// The seed's scale was accepted in (0, 1] but diverged from 0.3 up (`drape run --grid 100
// --mode jacobi --jacobi-scale 0.3`: NaN at frame 16). Every value accepted now drapes a
// grid through its contact with the sphere and the zipped disc (ends and middle of the range).
TEST(Params, EveryAcceptedJacobiScaleDrapes) {
    GridSpec g;
    g.nx = g.ny = 60;
    g.spacing = 0.0167f;
    const ClothModel grid = build_grid(g).take();
    const ClothModel disc = stress_mesh("zipped_disc");
    for (float s : {0.05f, 0.6f, kMaxJacobiScale}) {
        SimParams p;
        p.jacobi_scale = s;
        ASSERT_EQ(validate_params(p), "") << s;
        for (const ClothModel* m : {&grid, &disc}) {
            auto sim = make_sim(*m, "omp", SolveMode::Jacobi, p);
            ASSERT_TRUE(sim);
            const Status st = sim->step(m == &grid ? 40 : 120);
            ASSERT_TRUE(st.ok()) << "scale " << s << ": " << st.error;
            expect_in_scene(sim->positions(), p, "scale " + std::to_string(s));
        }
    }
}

TEST(Params, RangesAreWhatWorks) {
    SimParams p;
    p.jacobi_scale = kMaxJacobiScale;
    EXPECT_EQ(validate_params(p), "");
    p.jacobi_scale = std::nextafter(kMaxJacobiScale, 2.0f);
    EXPECT_NE(validate_params(p), "");
    p.jacobi_scale = 0.0f;
    EXPECT_NE(validate_params(p), "");
    p = SimParams{};
    p.substeps = static_cast<int>(p.frame_dt / kMinSubstepDt);  // the most at 60 frames/s
    EXPECT_EQ(validate_params(p), "");
    ++p.substeps;
    EXPECT_NE(validate_params(p), "");
    p = SimParams{};
    p.frame_dt = std::nextafter(kMaxFrameDt, 2.0f);
    EXPECT_NE(validate_params(p), "");
    p = SimParams{};
    p.sphere_radius = 2.0f * kMaxSceneExtent;  // the cloth inside it: NaN in the first frame before
    EXPECT_NE(validate_params(p), "");
    p = SimParams{};
    p.thickness = 2.0f * kMaxSceneExtent;
    EXPECT_NE(validate_params(p), "");
    p = SimParams{};
    p.gravity.y = -2.0f * kMaxGravity;
    EXPECT_NE(validate_params(p), "");
}

// The extremes the validation accepts for the scene still drape without NaN.
TEST(Params, SceneExtremesThatAreAcceptedWork) {
    GridSpec g;
    g.nx = g.ny = 10;
    g.spacing = 0.1f;
    for (int k = 0; k < 3; ++k) {
        SimParams p;
        if (k == 0) p.sphere_radius = kMaxSceneExtent;  // the cloth starts inside it
        if (k == 1) p.thickness = kMaxSceneExtent;
        if (k == 2) p.gravity = Vec3{kMaxGravity, -kMaxGravity, kMaxGravity};
        ASSERT_EQ(validate_params(p), "") << k;
        for (SolveMode mode : kModes) {
            auto sim = make_sim(build_grid(g).take(), "serial", mode, p);
            ASSERT_TRUE(sim);
            const Status st = sim->step(30);
            EXPECT_TRUE(st.ok()) << k << " " << to_string(mode) << ": " << st.error;
        }
    }
}

// At the shortest accepted substep a cloth at rest still starts to fall (below that, float32
// rounds g dt^2 away and it hangs in the air for ever).
TEST(Params, TheShortestAcceptedSubstepStillFalls) {
    GridSpec g;
    g.nx = g.ny = 4;
    SimParams p;
    p.sphere = false;
    p.substeps = static_cast<int>(p.frame_dt / kMinSubstepDt);
    ASSERT_EQ(validate_params(p), "");
    auto sim = make_sim(build_grid(g).take(), "serial", SolveMode::Coloring, p);
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->step(10).ok());
    for (const Vec3& x : sim->positions()) EXPECT_LT(x.y, g.height - 0.01f);
}

// A frame that turns non-finite anyway (here: a particle set to 3e38 m from outside, finite
// until the step squares it) is undone; the error names the frame, the mode and the backend,
// and what the caller then shows is finite.
TEST(Divergence, TheNonFiniteFrameIsUndoneAndNamed) {
    for (const char* backend : {"serial", "omp"}) {
        GridSpec g;
        g.nx = g.ny = 6;
        auto sim = make_sim(build_grid(g).take(), backend, SolveMode::Hybrid);
        ASSERT_TRUE(sim);
        ASSERT_TRUE(sim->step(5).ok());
        sim->solver().set_particle(3, Vec3{3e38f, 2.0f, 0.0f}, 1.0f);
        const std::vector<Vec3> before = sim->positions();
        const Status st = sim->step(3);
        ASSERT_FALSE(st.ok());
        EXPECT_NE(st.error.find("frame 6"), std::string::npos) << st.error;
        EXPECT_NE(st.error.find("mode hybrid"), std::string::npos) << st.error;
        EXPECT_NE(st.error.find(std::string("backend ") + backend), std::string::npos) << st.error;
        EXPECT_EQ(sim->frame(), 5);
        EXPECT_EQ(state_hash(sim->positions()), state_hash(before));  // the state before the frame
        EXPECT_TRUE(sim->solver().finite());
        std::vector<Vec3> n;
        sim->solver().get_normals(n);
        EXPECT_TRUE(position_stats(n, SimParams{}).finite);
        sim->reset();
        EXPECT_TRUE(sim->step(2).ok());
    }
}

}  // namespace
}  // namespace drape
