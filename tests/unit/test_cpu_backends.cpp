// The CPU backends (the stage list on one thread or a team) against the reference oracle's
// plain loops (tests/oracle/reference_solver.h), bit for bit: every mode,
// every SIMD target (serial), thread counts 1..3 and the automatic count (omp), pins, drags
// and set_state between steps (the folded velocity must not outlive them), a mesh whose
// hybrid plan has a Jacobi tail and a fan whose tiny colors run on one thread. And the
// thread governor's choices on scripted frame times.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cpu/cpu_kernels.h"
#include "cpu/thread_governor.h"
#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/scene.h"
#include "drape/solver.h"
#include "drape/tunables.h"
#include "oracle/reference_solver.h"
#include "cpu/thread_governor.h"
#include "cpu_test_util.h"
#include "test_helpers.h"

namespace drape {
namespace {

using test::same_bits;

struct Run {
    ParticleState state;
    std::vector<Vec3> normals;
};

// 12 frames, a drag of particle 0 and a pin of the last one, 12 more in one step() call,
// a set_state (x and v shifted), 6 more.
Run drive(const ClothModel& model, SolveMode mode, std::unique_ptr<Solver> s) {
    const PassPlan plan = make_plan(model, color_constraints(model), mode, kDefaultHybridFraction);
    s->load(model, plan, SimParams{});
    for (int f = 0; f < 12; ++f) s->step(1);
    ParticleState mid = s->get_state();
    s->set_particle(0, mid.x[0] + Vec3{0.05f, 0.02f, 0.0f}, 0.0f);
    s->set_particle(model.num_particles() - 1, mid.x.back(), 0.0f);
    s->step(12);
    ParticleState st = s->get_state();
    for (Vec3& x : st.x) x.y += 0.001f;
    for (Vec3& v : st.v) v.x -= 0.1f;
    s->set_state(st);
    s->step(6);
    Run r{s->get_state(), {}};
    s->get_normals(r.normals);
    return r;
}

void expect_same(const Run& a, const Run& b, const std::string& what) {
    EXPECT_TRUE(same_bits(a.state.x, b.state.x)) << what << ": positions";
    EXPECT_TRUE(same_bits(a.state.v, b.state.v)) << what << ": velocities";
    EXPECT_TRUE(same_bits(a.normals, b.normals)) << what << ": normals";
}

SolverOptions threads(int n) {
    SolverOptions o;
    o.threads = n;
    return o;
}

Run drive(const ClothModel& model, SolveMode mode, const std::string& backend, const SolverOptions& options) {
    auto solver = create_solver(backend, options);
    EXPECT_TRUE(solver.ok()) << solver.error();
    return drive(model, mode, solver.take());
}

void check_all_paths(const ClothModel& model, SolveMode mode) {
    SCOPED_TRACE(std::string(to_string(mode)) + " on " + model.name);
    const Run ref = drive(model, mode, make_reference_solver());
    EXPECT_FALSE(same_bits(ref.state.x, model.positions));  // it moved
    for (int64_t t : cpu::simd_targets_here()) {
        cpu::force_simd_target(t);
        expect_same(drive(model, mode, "serial", {}), ref, "serial kernels, " + cpu::simd_target());
    }
    cpu::force_simd_target(0);
    for (int n : {1, 2, 3}) expect_same(drive(model, mode, "omp", threads(n)), ref, "omp " + std::to_string(n));
    expect_same(drive(model, mode, "omp", {}), ref, "omp automatic");
}

// The forces stage: the air (the wind changing frame to frame, lift on) and the drag's
// attachment, on for 8 frames between frames without it.
Run drive_forces(const ClothModel& model, SolveMode mode, std::unique_ptr<Solver> s, bool air) {
    const PassPlan plan = make_plan(model, color_constraints(model), mode, kDefaultHybridFraction);
    SimParams p;
    p.air.on = air;
    p.air.wind = Vec3{3.0f, 0.5f, 1.0f};
    p.air.gust = 0.5f;
    p.air.lift = 0.8f;
    s->load(model, plan, p);
    FrameInputs in;
    for (int f = 0; f < 20; ++f) {
        in.wind = wind_at(p.air, f / 60.0);
        if (f == 6) {
            in.attached = 5;
            in.target = s->get_state().x[5] + Vec3{0.2f, 0.3f, 0.0f};
            in.anchor = in.target;  // pulled at the target at once
        }
        if (f == 14) in.attached = -1;
        s->set_inputs(in);
        s->step(1);
    }
    Run r{s->get_state(), {}};
    s->get_normals(r.normals);
    return r;
}

Run drive_forces(const ClothModel& model, SolveMode mode, const std::string& backend, const SolverOptions& options) {
    auto solver = create_solver(backend, options);
    EXPECT_TRUE(solver.ok()) << solver.error();
    return drive_forces(model, mode, solver.take(), true);
}

TEST(CpuBackends, AirAndDragSameBits) {
    const ClothModel model = test::grid(37, 23, 2.05f);
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Jacobi, SolveMode::Coloring}) {
        SCOPED_TRACE(to_string(mode));
        const drape::Run ref = drive_forces(model, mode, make_reference_solver(), true);
        const drape::Run still = drive_forces(model, mode, make_reference_solver(), false);
        EXPECT_FALSE(same_bits(ref.state.x, still.state.x));  // the air moved it
        for (int64_t t : cpu::simd_targets_here()) {
            cpu::force_simd_target(t);
            expect_same(drive_forces(model, mode, "serial", {}), ref, "serial kernels, " + cpu::simd_target());
        }
        cpu::force_simd_target(0);
        for (int n : {1, 2, 3}) expect_same(drive_forces(model, mode, "omp", threads(n)), ref, "omp " + std::to_string(n));
        expect_same(drive_forces(model, mode, "omp", {}), ref, "omp automatic");
    }
}

TEST(CpuBackends, GridEveryModeEveryPathSameBits) {
    // 37 x 23 cells: row lengths and pass sizes that fill no vector evenly.
    const ClothModel model = test::grid(37, 23, 2.05f);  // reaches the sphere within the run
    for (SolveMode mode : test::kAllModes) check_all_paths(model, mode);
}

TEST(CpuBackends, MeshWithJacobiTailSameBits) {
    auto m = load_obj_cloth(std::string(DRAPE_ASSETS_DIR) + "/meshes/square_jitter.obj", MeshOptions{});
    ASSERT_TRUE(m.ok()) << m.error();
    const PassPlan plan = make_plan(m.value(), color_constraints(m.value()), SolveMode::Hybrid, kDefaultHybridFraction);
    ASSERT_FALSE(plan.passes.front().independent);  // the hybrid tail is there to be tested
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Jacobi, SolveMode::Tiled}) check_all_paths(m.value(), mode);
}

TEST(CpuBackends, TiledAloneAndAfterHubsSameBits) {
    // A cloth of one small tile: its tiled pass runs on one thread alone.
    const ClothModel small = test::grid(9, 7, 2.05f);
    const PassPlan plan = make_plan(small, color_constraints(small), SolveMode::Tiled, 0.0f);
    ASSERT_TRUE(plan.passes.front().tiled());
    ASSERT_LT(plan.passes.front().size(), kSerialPassMax);
    check_all_paths(small, SolveMode::Tiled);
    // Hubs: the Jacobi pass comes first.
    auto m = load_obj_cloth(std::string(DRAPE_ASSETS_DIR) + "/meshes/stress/hub1000.obj", MeshOptions{});
    ASSERT_TRUE(m.ok()) << m.error();
    const PassPlan hubs = make_plan(m.value(), color_constraints(m.value()), SolveMode::Tiled, 0.0f);
    ASSERT_TRUE(hubs.passes.front().jacobi());
    ASSERT_TRUE(hubs.passes.at(1).tiled());
    check_all_paths(m.value(), SolveMode::Tiled);
}

TEST(CpuBackends, FanWithTinyColorsSameBits) {
    auto m = load_obj_cloth(std::string(DRAPE_ASSETS_DIR) + "/meshes/stress/fan_disc.obj", MeshOptions{});
    ASSERT_TRUE(m.ok()) << m.error();
    const PassPlan plan = make_plan(m.value(), color_constraints(m.value()), SolveMode::Coloring, 0.0f);
    int small = 0;
    for (const Pass& p : plan.passes) small += p.size() < kSerialPassMax;
    ASSERT_GT(small, 10);  // runs of passes that one thread solves alone
    for (SolveMode mode : {SolveMode::Coloring, SolveMode::Hybrid, SolveMode::SeedSplit, SolveMode::Tiled})
        check_all_paths(m.value(), mode);
}

TEST(CpuBackends, AutomaticThreadsReportAUsableCount) {
    auto s = create_solver("omp", {});
    ASSERT_TRUE(s.ok());
    EXPECT_GE(s.value()->info().threads, 1);
    auto fixed = create_solver("omp", threads(3));
    ASSERT_TRUE(fixed.ok());
    EXPECT_EQ(fixed.value()->info().threads, 3);
}

// The governor on scripted times: `ms(threads)` is what a substep at that count takes. Returns
// the counts probed, frame by frame (0: no probe).
template <class F>
std::vector<int> govern(ThreadGovernor& g, int frames, F ms) {
    std::vector<int> probes;
    for (int f = 0; f < frames; ++f) {
        const ThreadGovernor::Choice c = g.next();
        probes.push_back(c.probe);
        if (c.probe > 0) g.record_probe(c.probe, ms(c.probe));
        else g.record(c.threads, ms(c.threads));
    }
    return probes;
}

TEST(ThreadGovernor, StaysWithAllThreadsWhenTheyAreFastest) {
    ThreadGovernor g(4);
    EXPECT_EQ(g.next().threads, 1);  // starts at one thread
    govern(g, 60, [](int t) { return 10.0 / t; });
    EXPECT_EQ(g.current(), 4);  // up within a second of frames
    const std::vector<int> tried = govern(g, 2000, [](int t) { return 10.0 / t; });
    EXPECT_EQ(g.current(), 4);
    int probes = 0;
    for (int t : tried) probes += t != 0;
    // Losing probes back off to one per kGovernorMaxInterval frames.
    EXPECT_LE(probes, 2000 / kGovernorMaxInterval + 16);
    EXPECT_GT(probes, 0);  // but it keeps looking
}

TEST(ThreadGovernor, DropsToOneThreadOnABusyMachine) {
    ThreadGovernor g(2);
    const std::vector<int> start = govern(g, 60, [](int t) { return t == 2 ? 15.0 : 5.0; });  // busy from the start
    EXPECT_EQ(g.current(), 1);
    int slow = 0;
    for (int t : start) slow += t == 2;
    EXPECT_LE(slow, 4);  // a few losing probes, backing off
    EXPECT_GT(slow, 0);
    govern(g, 3 * kGovernorMaxInterval, [](int t) { return t == 2 ? 3.0 : 5.0; });  // idle: 2 threads win
    EXPECT_EQ(g.current(), 2);
    // Another process takes a core: 2 threads now take 3x as long as 1.
    govern(g, 40, [](int t) { return t == 2 ? 15.0 : 5.0; });
    EXPECT_EQ(g.current(), 1);
    // Load gone: back to 2 within the probe cap.
    govern(g, 3 * kGovernorMaxInterval, [](int t) { return t == 2 ? 3.0 : 5.0; });
    EXPECT_EQ(g.current(), 2);
}

TEST(ThreadGovernor, FindsTheCountBetweenOneAndAll) {
    // 8 cores, one busy: 7 threads is best, all 8 collapse.
    ThreadGovernor g(8);
    govern(g, 400, [](int t) { return t == 8 ? 40.0 : 8.0 / t; });
    EXPECT_EQ(g.current(), 7);
}

TEST(ThreadGovernor, OneNoisyProbeDoesNotSwitch) {
    ThreadGovernor g(2);
    govern(g, 60, [](int t) { return t == 2 ? 4.0 : 8.0; });
    ASSERT_EQ(g.current(), 2);
    int probe = 0;
    // The next 1-thread probe is lucky once (an outlier), then slow as usual.
    govern(g, 200, [&](int t) { return t == 2 ? 4.0 : (probe++ == 0 ? 1.0 : 8.0); });
    EXPECT_EQ(g.current(), 2);
}

TEST(ThreadGovernor, OneCoreNeverProbes) {
    ThreadGovernor g(1);
    for (int t : govern(g, 100, [](int) { return 1.0; })) EXPECT_EQ(t, 0);
    EXPECT_EQ(g.next().threads, 1);
}

}  // namespace
}  // namespace drape
