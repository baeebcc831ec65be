// The CUDA backend against the serial backend, in every mode and every way of issuing a
// frame: bitwise-equal positions, velocities and normals (the build uses --fmad=false, so the
// GPU does the same float operations as the CPU), and bitwise-equal runs run to run.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "drape/metrics.h"
#include "drape/solver.h"
#include "test_cuda_util.h"

namespace drape {
namespace cuda_test {

bool have_device(std::string* why) {
    auto r = create_solver("cuda");
    if (!r.ok()) {
        *why = r.error();
        return false;
    }
    return true;
}

namespace {

const std::vector<SolveMode>& kModes = solve_modes();
const char* const kVariants[] = {"launch", "graph", "graph-pdl", "auto"};

using Combo = std::tuple<SolveMode, const char*>;

std::string combo_name(const testing::TestParamInfo<Combo>& info) {
    std::string s = std::string(to_string(std::get<0>(info.param))) + "_" + std::get<1>(info.param);
    for (char& c : s)
        if (c == '-') c = '_';
    return s;
}

class CudaModes : public testing::TestWithParam<Combo> {};

// Largest difference of positions, velocities and normals between two simulations.
struct Diff {
    double x = 0.0, v = 0.0, n = 0.0;
};
Diff compare(Simulation& a, Simulation& b) {
    ParticleState sa = a.solver().get_state(), sb = b.solver().get_state();
    std::vector<Vec3> na, nb;
    a.solver().get_normals(na);
    b.solver().get_normals(nb);
    Diff d;
    d.x = max_abs_diff(sa.x, sb.x);
    d.v = max_abs_diff(sa.v, sb.v);
    d.n = max_abs_diff(na, nb);
    return d;
}

TEST_P(CudaModes, MatchesSerialAfter10And60Frames) {
    DRAPE_REQUIRE_CUDA();
    const auto [mode, variant] = GetParam();
    select_variant(variant);
    const ClothModel model = contact_scene(24);
    auto gpu = make_sim(model, "cuda", mode);
    auto cpu = make_sim(model, "serial", mode);
    ASSERT_TRUE(gpu && cpu);
    for (int checkpoint : {10, 60}) {
        ASSERT_TRUE(gpu->step(checkpoint - static_cast<int>(gpu->frame())).ok());
        ASSERT_TRUE(cpu->step(checkpoint - static_cast<int>(cpu->frame())).ok());
        const Diff d = compare(*gpu, *cpu);
        std::printf("[cuda vs serial] mode=%s variant=%s frames=%d max|dx|=%.3g max|dv|=%.3g max|dn|=%.3g\n",
                    to_string(mode), variant, checkpoint, d.x, d.v, d.n);
#if defined(DRAPE_CUDA_FMAD)
        // With contraction on, rounding differs per operation; contact amplifies it.
        EXPECT_LT(d.x, checkpoint <= 10 ? 1e-3 : 5e-2) << "frame " << checkpoint;
#else
        EXPECT_EQ(d.x, 0.0) << "positions differ from serial at frame " << checkpoint;
        EXPECT_EQ(d.v, 0.0) << "velocities differ from serial at frame " << checkpoint;
        EXPECT_EQ(d.n, 0.0) << "normals differ from serial at frame " << checkpoint;
        EXPECT_EQ(state_hash(gpu->positions()), state_hash(cpu->positions()));
#endif
    }
    // The cloth has fallen past the sphere's top (2.0 m) and drapes over it.
    const PositionStats ps = position_stats(gpu->positions(), gpu->params());
    EXPECT_LT(ps.min_y, 1.9);
}

TEST_P(CudaModes, BitwiseIdenticalRunToRun) {
    DRAPE_REQUIRE_CUDA();
    const auto [mode, variant] = GetParam();
    select_variant(variant);
    const ClothModel model = contact_scene(40, Pins::TopCorners);
    auto a = make_sim(model, "cuda", mode);
    auto b = make_sim(model, "cuda", mode);
    ASSERT_TRUE(a && b);
    ASSERT_TRUE(a->step(45).ok());
    ASSERT_TRUE(b->step(45).ok());
    const uint64_t ha = state_hash(a->positions());
    EXPECT_EQ(ha, state_hash(b->positions()));
    const Diff d = compare(*a, *b);
    EXPECT_EQ(d.v, 0.0);
    EXPECT_EQ(d.n, 0.0);
    // A reset replays the same bits.
    a->reset();
    ASSERT_TRUE(a->step(45).ok());
    EXPECT_EQ(ha, state_hash(a->positions()));
}

INSTANTIATE_TEST_SUITE_P(AllModesAllVariants, CudaModes,
                         testing::Combine(testing::ValuesIn(kModes), testing::ValuesIn(kVariants)), combo_name);

// Switching mode mid-run keeps the state and gives what the serial backend gives.
TEST(CudaSolver, ModeSwitchMidRunMatchesSerial) {
    DRAPE_REQUIRE_CUDA();
    select_variant("auto");
    const ClothModel model = contact_scene(20, Pins::TopCorners);
    auto gpu = make_sim(model, "cuda", SolveMode::Coloring);
    auto cpu = make_sim(model, "serial", SolveMode::Coloring);
    ASSERT_TRUE(gpu && cpu);
    for (SolveMode m : {SolveMode::Jacobi, SolveMode::Tiled, SolveMode::SeedSplit, SolveMode::Hybrid}) {
        ASSERT_TRUE(gpu->step(4).ok());
        ASSERT_TRUE(cpu->step(4).ok());
        gpu->set_mode(m);
        cpu->set_mode(m);
    }
    ASSERT_TRUE(gpu->step(4).ok());
    ASSERT_TRUE(cpu->step(4).ok());
#if !defined(DRAPE_CUDA_FMAD)
    EXPECT_EQ(state_hash(gpu->positions()), state_hash(cpu->positions()));
#endif
    EXPECT_LT(max_abs_diff(gpu->positions(), cpu->positions()), 1e-3);
}

// Moving the state between backends (serial -> cuda -> serial) loses nothing.
TEST(CudaSolver, BackendSwitchMovesState) {
    DRAPE_REQUIRE_CUDA();
    select_variant("graph");
    const ClothModel model = contact_scene(16);
    auto moved = make_sim(model, "serial", SolveMode::Hybrid);
    auto ref = make_sim(model, "serial", SolveMode::Hybrid);
    ASSERT_TRUE(moved && ref);
    ASSERT_TRUE(moved->step(5).ok());
    ASSERT_TRUE(ref->step(5).ok());
    ASSERT_TRUE(moved->set_backend("cuda", options()).ok());
    EXPECT_EQ(moved->solver().info().name, "cuda");
    ASSERT_TRUE(moved->step(5).ok());
    ASSERT_TRUE(moved->set_backend("serial").ok());
    ASSERT_TRUE(moved->step(5).ok());
    ASSERT_TRUE(ref->step(10).ok());
#if !defined(DRAPE_CUDA_FMAD)
    EXPECT_EQ(state_hash(moved->positions()), state_hash(ref->positions()));
#endif
    EXPECT_LT(max_abs_diff(moved->positions(), ref->positions()), 1e-3);
}

// Cloths whose passes span many blocks (tens of thousands of constraints a color).
TEST(CudaSolver, LargerClothsMatchSerial) {
    DRAPE_REQUIRE_CUDA();
    for (int n : {120, 200}) {
        const ClothModel model = contact_scene(n);
        for (SolveMode mode : {SolveMode::SeedSplit, SolveMode::Hybrid}) {
            auto cpu = make_sim(model, "serial", mode);
            ASSERT_TRUE(cpu);
            ASSERT_TRUE(cpu->step(2).ok());
            for (const char* variant : {"launch", "graph", "graph-pdl"}) {
                select_variant(variant);
                auto gpu = make_sim(model, "cuda", mode);
                ASSERT_TRUE(gpu);
                ASSERT_TRUE(gpu->step(2).ok());
#if !defined(DRAPE_CUDA_FMAD)
                EXPECT_EQ(state_hash(gpu->positions()), state_hash(cpu->positions())) << n << " " << variant;
#endif
                EXPECT_LT(max_abs_diff(gpu->positions(), cpu->positions()), 1e-4) << n << " " << variant;
            }
        }
    }
}

// Tiled passes of every tile size, on a grid (tiles of one block up to 64 x 64 particles) and
// on a mesh with a dense patch (cells split to fit): the fused integration and the shifted
// tiling give serial's bits in every variant.
TEST(CudaSolver, TiledMatchesSerialForEveryTileSize) {
    DRAPE_REQUIRE_CUDA();
    ClothModel dense = contact_scene(90, Pins::TopCorners);
    for (Vec3& x : dense.positions)  // a corner squeezed: its cells hold too many particles
        if (x.x < 0.0f && x.z < 0.0f) x = Vec3{0.25f * x.x, x.y, 0.25f * x.z};
    const ClothModel grid = contact_scene(130, Pins::TopCorners);
    for (const ClothModel* model : {static_cast<const ClothModel*>(&dense), &grid}) {
        const ClothModel& m = *model;
        for (int tile : {kMinTileSize, 7, 16, 33, kMaxTileSize}) {
            auto cpu = make_sim(m, "serial", SolveMode::Tiled, SimParams{}, tile);
            ASSERT_TRUE(cpu);
            ASSERT_TRUE(cpu->step(10).ok());
            for (const char* variant : {"launch", "graph", "graph-pdl"}) {
                select_variant(variant);
                auto gpu = make_sim(m, "cuda", SolveMode::Tiled, SimParams{}, tile);
                ASSERT_TRUE(gpu);
                ASSERT_TRUE(gpu->step(10).ok());
                const std::string what = m.name + " tile " + std::to_string(tile) + " " + variant;
#if !defined(DRAPE_CUDA_FMAD)
                EXPECT_EQ(state_hash(gpu->positions()), state_hash(cpu->positions())) << what;
                EXPECT_EQ(state_hash(gpu->state().v), state_hash(cpu->state().v)) << what;
#endif
                EXPECT_LT(max_abs_diff(gpu->positions(), cpu->positions()), 1e-4) << what;
            }
        }
    }
}

}  // namespace
}  // namespace cuda_test
}  // namespace drape

namespace drape {
namespace cuda_test {
namespace {

// The forces stage on the GPU: gusty wind with lift and a drag held for 20 frames then let go,
// every variant (the attachment's coming and going recaptures the graph), against serial.
TEST(CudaSolver, AirAndDragMatchSerial) {
    DRAPE_REQUIRE_CUDA();
    for (const char* variant : {"launch", "graph", "graph-pdl"}) {
        SCOPED_TRACE(variant);
        select_variant(variant);
        const ClothModel model = contact_scene(24);
        SimParams p;
        p.air.on = true;
        p.air.wind = Vec3{4.0f, 0.0f, 1.0f};
        p.air.gust = 0.6f;
        SolverOptions o = options();
        auto gpu = Simulation::create(model, p, "cuda", SolveMode::Hybrid, o);
        auto cpu = Simulation::create(model, p, "serial", SolveMode::Hybrid);
        ASSERT_TRUE(gpu.ok() && cpu.ok());
        for (Simulation* s : {gpu.value().get(), cpu.value().get()}) {
            ASSERT_TRUE(s->step(10).ok());
            ASSERT_TRUE(s->grab_particle(7));
            s->drag_to(s->positions()[7] + Vec3{0.1f, 0.4f, 0.0f});
            ASSERT_TRUE(s->step(20).ok());
            s->release();
            ASSERT_TRUE(s->step(10).ok());
        }
#if !defined(DRAPE_CUDA_FMAD)
        EXPECT_EQ(state_hash(gpu.value()->positions()), state_hash(cpu.value()->positions()));
#endif
        EXPECT_LT(max_abs_diff(gpu.value()->positions(), cpu.value()->positions()), 1e-3);
    }
}

}  // namespace
}  // namespace cuda_test
}  // namespace drape

namespace drape {
namespace cuda_test {
namespace {

// Tethers on the GPU: a cloth hanging from two corners, a pin added in the middle at frame 12
// (the tethers rebuilt on the host and uploaded, the graph captured again) and removed at 24,
// every mode and variant, against serial; a checkpoint restored keeps the pins it had.
TEST(CudaSolver, TethersMatchSerial) {
    DRAPE_REQUIRE_CUDA();
    SimParams p;
    p.sphere = false;
    p.ground = false;
    p.tethers = true;
    const ClothModel model = contact_scene(24, Pins::TopCorners);
    const int extra = 12 * 25 + 12;
    for (const char* variant : {"launch", "graph", "graph-pdl"}) {
        select_variant(variant);
        for (SolveMode mode : solve_modes()) {
            const std::string what = std::string(variant) + " " + to_string(mode);
            auto gpu = make_sim(model, "cuda", mode, p);
            auto cpu = make_sim(model, "serial", mode, p);
            ASSERT_TRUE(gpu && cpu);
            for (Simulation* s : {gpu.get(), cpu.get()}) {
                ASSERT_TRUE(s->step(12).ok());
                s->set_pinned(extra, true);
                ASSERT_TRUE(s->step(12).ok());
                Solver& solver = s->solver();  // on the solver alone from here: its checkpoint
                solver.save_checkpoint();
                solver.set_particle(extra, solver.get_state().x[extra], 1.0f);
                solver.step(3);
                solver.restore_checkpoint();  // pinned again, as at the checkpoint
                solver.step(6);
            }
            const ParticleState g = gpu->solver().get_state(), c = cpu->solver().get_state();
#if !defined(DRAPE_CUDA_FMAD)
            EXPECT_EQ(state_hash(g.x), state_hash(c.x)) << what;
            EXPECT_EQ(state_hash(g.v), state_hash(c.v)) << what;
#endif
            EXPECT_LT(max_abs_diff(g.x, c.x), 1e-4) << what;
            EXPECT_LT(pin_stretch_max(model, g.x, g.inv_mass), 0.02) << what;
        }
    }
}

}  // namespace
}  // namespace cuda_test
}  // namespace drape
