// The rest of the Solver interface on the CUDA backend: state in and out, pins and drags,
// the finite check, device-side vertex output, stage times and errors. The first test also
// runs without a GPU: the factory must refuse cleanly with a message.
#include <gtest/gtest.h>

#include <cuda_runtime.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "drape/metrics.h"
#include "drape/solver.h"
#include "test_cuda_util.h"

namespace drape {
namespace cuda_test {
namespace {

TEST(CudaFactory, NoDeviceGivesClearErrorOrSolver) {
    auto r = create_solver("cuda");
    std::string why;
    if (!have_device(&why)) {
        ASSERT_FALSE(r.ok());
        EXPECT_NE(r.error().find("cuda"), std::string::npos) << r.error();
        EXPECT_FALSE(r.error().empty());
        std::string reason;
        EXPECT_EQ(auto_backend(&reason), "omp");
        EXPECT_FALSE(reason.empty());
        return;
    }
    ASSERT_TRUE(r.ok()) << r.error();
    BackendInfo info = r.value()->info();
    EXPECT_EQ(info.name, "cuda");
    EXPECT_FALSE(info.device.empty());
    EXPECT_GT(info.threads, 0);
}

TEST(CudaFactory, BadDeviceOrdinalIsAnError) {
    DRAPE_REQUIRE_CUDA();
    SolverOptions o;
    o.device = 1000;
    auto r = create_solver("cuda", o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("1000"), std::string::npos) << r.error();
}

// SolverOptions::cuda_variant reaches the solver: info() names the variant in use.
TEST(CudaFactory, VariantOptionIsUsed) {
    DRAPE_REQUIRE_CUDA();
    for (CudaVariant v : {CudaVariant::Launch, CudaVariant::Graph}) {
        SolverOptions o;
        o.cuda_variant = v;
        auto r = create_solver("cuda", o);
        ASSERT_TRUE(r.ok()) << r.error();
        const std::string device = r.value()->info().device;
        EXPECT_NE(device.find(std::string("(") + to_string(v) + ")"), std::string::npos) << device;
    }
}

// The default mode on the GPU is the tiled one (resolve_mode); a named mode is kept.
TEST(CudaFactory, AutoModeIsTiledOnCuda) {
    DRAPE_REQUIRE_CUDA();
    for (SolveMode asked : {SolveMode::Auto, SolveMode::Hybrid}) {
        auto sim = Simulation::create(contact_scene(20), SimParams{}, "cuda", asked, options());
        ASSERT_TRUE(sim.ok()) << sim.error();
        EXPECT_EQ(sim.value()->mode(), asked == SolveMode::Auto ? SolveMode::Tiled : SolveMode::Hybrid);
        sim.value()->set_mode(SolveMode::Auto);
        EXPECT_EQ(sim.value()->mode(), SolveMode::Tiled);
    }
}

TEST(CudaSolverApi, StateRoundTripAndSizeCheck) {
    DRAPE_REQUIRE_CUDA();
    select_variant("auto");
    const ClothModel model = contact_scene(12);
    auto sim = make_sim(model, "cuda", SolveMode::Hybrid);
    ASSERT_TRUE(sim);
    Solver& s = sim->solver();
    ParticleState st = s.get_state();
    ASSERT_EQ(st.x.size(), model.positions.size());
    EXPECT_EQ(max_abs_diff(st.x, model.positions), 0.0);
    EXPECT_EQ(st.inv_mass, model.inv_mass);
    for (size_t i = 0; i < st.x.size(); ++i) {
        st.x[i].y += 0.001f * static_cast<float>(i % 7);
        st.v[i] = Vec3{0.1f, -0.2f * static_cast<float>(i % 3), 0.3f};
        st.inv_mass[i] = (i % 5 == 0) ? 0.0f : 2.0f;
    }
    s.set_state(st);
    ParticleState back = s.get_state();
    EXPECT_EQ(max_abs_diff(back.x, st.x), 0.0);
    EXPECT_EQ(max_abs_diff(back.v, st.v), 0.0);
    EXPECT_EQ(back.inv_mass, st.inv_mass);
    std::vector<Vec3> x;
    s.get_positions(x);
    EXPECT_EQ(max_abs_diff(x, st.x), 0.0);

    ParticleState wrong = st;
    wrong.x.pop_back();
    EXPECT_THROW(s.set_state(wrong), std::invalid_argument);
    EXPECT_THROW(s.set_particle(-1, Vec3{}, 0.0f), std::out_of_range);
    EXPECT_THROW(s.set_particle(static_cast<int>(st.x.size()), Vec3{}, 0.0f), std::out_of_range);
}

TEST(CudaSolverApi, PinnedAndDraggedParticlesHoldTheirPlace) {
    DRAPE_REQUIRE_CUDA();
    select_variant("graph");
    const ClothModel model = contact_scene(16);
    auto sim = make_sim(model, "cuda", SolveMode::Coloring);
    ASSERT_TRUE(sim);
    auto ref = make_sim(model, "serial", SolveMode::Coloring);
    ASSERT_TRUE(ref);
    const int pinned = 5;
    // Held a little above where it starts: a hand that moves a particle metres in one frame
    // flings the cloth (the same on every backend), which is not what this test is about.
    const Vec3 target = model.positions[7] + Vec3{0.02f, 0.05f, 0.0f};
    for (Simulation* s : {sim.get(), ref.get()}) {
        s->set_pinned(pinned, true);
        s->solver().set_particle(7, target, 0.0f);
        ASSERT_TRUE(s->step(20).ok());
    }
    EXPECT_EQ(state_hash(sim->positions()), state_hash(ref->positions()));
    const std::vector<Vec3> x = sim->positions();
    EXPECT_EQ(x[pinned].x, model.positions[pinned].x);
    EXPECT_EQ(x[pinned].y, model.positions[pinned].y);
    EXPECT_EQ(x[pinned].z, model.positions[pinned].z);
    EXPECT_EQ(x[7].x, target.x);
    EXPECT_EQ(x[7].y, target.y);
    EXPECT_EQ(x[7].z, target.z);
    EXPECT_EQ(sim->solver().get_state().v[7].y, 0.0f);
    // Free particles fell.
    EXPECT_LT(x[100].y, model.positions[100].y - 0.1f);
}

TEST(CudaSolverApi, FiniteSeesNaNAndInfinity) {
    DRAPE_REQUIRE_CUDA();
    select_variant("auto");
    const ClothModel model = contact_scene(10);
    auto sim = make_sim(model, "cuda", SolveMode::Hybrid);
    ASSERT_TRUE(sim);
    Solver& s = sim->solver();
    EXPECT_TRUE(s.finite());
    const ParticleState good = s.get_state();
    ParticleState bad = good;
    bad.v.back().z = std::numeric_limits<float>::quiet_NaN();
    s.set_state(bad);
    EXPECT_FALSE(s.finite());
    bad = good;
    bad.x[3].x = std::numeric_limits<float>::infinity();
    s.set_state(bad);
    EXPECT_FALSE(s.finite());
    s.set_state(good);
    EXPECT_TRUE(s.finite());
}

TEST(CudaSolverApi, WriteVerticesToDeviceInterleavesPositionsAndNormals) {
    DRAPE_REQUIRE_CUDA();
    select_variant("auto");
    const ClothModel model = contact_scene(14);
    auto sim = make_sim(model, "cuda", SolveMode::Hybrid);
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->step(15).ok());
    const size_t n = model.positions.size();
    float* dev = nullptr;
    ASSERT_EQ(cudaMalloc(reinterpret_cast<void**>(&dev), n * 6 * sizeof(float)), cudaSuccess);
    ASSERT_EQ(cudaMemset(dev, 0xFF, n * 6 * sizeof(float)), cudaSuccess);  // NaN poison
    EXPECT_FALSE(sim->solver().write_vertices_to_device(nullptr));
    ASSERT_TRUE(sim->solver().write_vertices_to_device(dev));
    std::vector<float> host(n * 6);
    ASSERT_EQ(cudaMemcpy(host.data(), dev, host.size() * sizeof(float), cudaMemcpyDeviceToHost), cudaSuccess);
    ASSERT_EQ(cudaFree(dev), cudaSuccess);
    std::vector<Vec3> x, nrm;
    sim->solver().get_positions(x);
    sim->solver().get_normals(nrm);
    for (size_t i = 0; i < n; ++i) {
        ASSERT_EQ(host[6 * i + 0], x[i].x) << i;
        ASSERT_EQ(host[6 * i + 1], x[i].y) << i;
        ASSERT_EQ(host[6 * i + 2], x[i].z) << i;
        ASSERT_EQ(host[6 * i + 3], nrm[i].x) << i;
        ASSERT_EQ(host[6 * i + 4], nrm[i].y) << i;
        ASSERT_EQ(host[6 * i + 5], nrm[i].z) << i;
        const double len = std::sqrt(double(nrm[i].x) * nrm[i].x + double(nrm[i].y) * nrm[i].y +
                                     double(nrm[i].z) * nrm[i].z);
        ASSERT_NEAR(len, 1.0, 1e-5) << i;
    }
}

TEST(CudaSolverApi, StageTimesSayWhetherFused) {
    DRAPE_REQUIRE_CUDA();
    const ClothModel model = contact_scene(10);
    for (const char* v : {"launch", "graph", "graph-pdl"}) {
        select_variant(v);
        auto sim = make_sim(model, "cuda", SolveMode::SeedSplit);
        ASSERT_TRUE(sim);
        ASSERT_TRUE(sim->step(2).ok());
        const StageTimes t = sim->solver().stage_times();
        const bool launch = std::string(v) == "launch";
        EXPECT_EQ(t.fused, !launch) << v;
        double sum = 0.0;
        for (double ms : t.ms) {
            EXPECT_GE(ms, 0.0) << v;
            sum += ms;
        }
        EXPECT_GT(sum, 0.0) << v;  // the GPU did run something, and it was measured
        if (launch) {
            EXPECT_GT(t.ms[static_cast<int>(Stage::SolveJacobi)], 0.0);   // seed split has a Jacobi pass
            EXPECT_GT(t.ms[static_cast<int>(Stage::SolveColored)], 0.0);  // and colored stretch passes
            EXPECT_GT(t.ms[static_cast<int>(Stage::Integrate)], 0.0);
            EXPECT_GT(t.ms[static_cast<int>(Stage::Normals)], 0.0);
            // Folded into the next integrate, except the frame's last, a stage of its own.
            EXPECT_GT(t.ms[static_cast<int>(Stage::Velocity)], 0.0);
        } else {
            // A graph is timed as a whole, reported under the first stage.
            for (int k = 1; k < static_cast<int>(Stage::Count); ++k) EXPECT_EQ(t.ms[k], 0.0) << v << " " << k;
        }
    }
}

TEST(CudaSolverApi, ParamsChangeTakesEffect) {
    DRAPE_REQUIRE_CUDA();
    select_variant("graph");
    const ClothModel model = contact_scene(10);
    SimParams p;
    p.sphere = false;
    p.ground = false;
    auto sim = make_sim(model, "cuda", SolveMode::Hybrid, p);
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->step(1).ok());
    const double y1 = position_stats(sim->positions(), p).mean_y;
    p.gravity = Vec3{0.0f, 10.0f, 0.0f};  // upward now: the captured graph must be rebuilt
    ASSERT_TRUE(sim->set_params(p).ok());
    ASSERT_TRUE(sim->step(6).ok());
    EXPECT_GT(position_stats(sim->positions(), p).mean_y, y1);
}

}  // namespace
}  // namespace cuda_test
}  // namespace drape
