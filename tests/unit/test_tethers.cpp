// Long-range attachments (solver/src/common/tethers.h): the geodesic rest distances, the
// unilateral projection, the stretch bound at the pins on the flag and a hanging grid, the
// same bits on serial, omp 1/2/4 and the oracle in every mode, a rebuild whenever the pins
// change, and no snap when tethers are switched on under a stretched cloth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/stage_plan.h"
#include "common/tethers.h"
#include "drape/coloring.h"
#include "drape/metrics.h"
#include "drape/plan.h"
#include "drape/scene.h"
#include "drape/scene_file.h"
#include "drape/simulation.h"
#include "oracle/reference_solver.h"
#include "cpu_test_util.h"
#include "test_helpers.h"

namespace drape {
namespace {

DistanceConstraint edge(int a, int b, float rest) {
    DistanceConstraint c;
    c.a = a;
    c.b = b;
    c.rest = rest;
    return c;
}

// What a run leaves.
struct HangRun {
    ParticleState state;
    std::vector<Vec3> normals;
};

using test::same_bits;

// A grid hanging from its two corners at the edge of smallest z, no sphere, for `frames`.
SimParams hanging_params(bool tethers) {
    SimParams p;
    p.sphere = false;
    p.ground = false;
    p.substeps = 10;
    p.tethers = tethers;
    return p;
}

ClothModel hanging_grid(int nx, int ny) {
    ClothModel m = test::grid(nx, ny, 2.0f);
    apply_pins(m, Pins::TopCorners);
    return m;
}

std::vector<float> masses(const Simulation& s) { return s.solver().get_state().inv_mass; }

TEST(Tethers, RestDistanceIsGeodesicOverTheConstraintGraph) {
    // A U: 0-1-2-3-4 along three sides of a unit square, pinned at 0. Particle 4 is 1 m from
    // the pin in a straight line but 3 m along the cloth: the tether is 3 m.
    std::vector<DistanceConstraint> cons = {edge(0, 1, 1.0f), edge(1, 2, 1.0f), edge(2, 3, 1.0f), edge(3, 4, 1.0f)};
    std::vector<float> w = {0.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};  // 5: no constraint, unreachable
    const Tethers t = build_tethers(6, cons, w);
    EXPECT_EQ(t.count, 4);
    EXPECT_EQ(t.pin, (std::vector<int32_t>{-1, 0, 0, 0, 0, -1}));
    EXPECT_EQ(t.rest, (std::vector<float>{0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 0.0f}));
    EXPECT_EQ(t.reach, t.rest);
    // A shortcut (a bending-like constraint 0-2 of 1.5 m) shortens the paths that use it.
    cons.push_back(edge(2, 0, 1.5f));
    EXPECT_EQ(build_tethers(6, cons, w).rest, (std::vector<float>{0.0f, 1.0f, 1.5f, 2.5f, 3.5f, 0.0f}));
}

TEST(Tethers, NearestPinWithTiesToTheSmallerIndexWhateverTheConstraintOrder) {
    // A chain 0..4 pinned at both ends: 2 is as far from either, so it takes pin 0; 3 takes 4.
    std::vector<DistanceConstraint> cons = {edge(0, 1, 1.0f), edge(1, 2, 1.0f), edge(2, 3, 1.0f), edge(3, 4, 1.0f)};
    const std::vector<float> w = {0.0f, 1.0f, 1.0f, 1.0f, 0.0f};
    const Tethers t = build_tethers(5, cons, w);
    EXPECT_EQ(t.pin, (std::vector<int32_t>{-1, 0, 0, 4, -1}));
    EXPECT_EQ(t.rest, (std::vector<float>{0.0f, 1.0f, 2.0f, 1.0f, 0.0f}));
    std::reverse(cons.begin(), cons.end());
    std::swap(cons[0].a, cons[0].b);
    const Tethers r = build_tethers(5, cons, w);
    EXPECT_EQ(r.pin, t.pin);
    EXPECT_EQ(r.rest, t.rest);
    EXPECT_EQ(build_tethers(5, cons, std::vector<float>(5, 1.0f)).count, 0);  // no pins, no tethers
}

TEST(Tethers, AParticleWithinItsReachIsUntouched) {
    const Vec3 pin{0.1f, 2.0f, -0.3f};
    const Vec3 x{0.4f, 1.3f, 0.2f};
    const float d = length(x - pin);
    float reach = d * 1.0001f;
    const Vec3 y = tether_position(x, pin, reach, reach);
    EXPECT_EQ(y.x, x.x);
    EXPECT_EQ(y.y, x.y);
    EXPECT_EQ(y.z, x.z);
    EXPECT_EQ(reach, d * 1.0001f);
    // Beyond it: onto the sphere of that radius, along the line to the pin.
    float short_reach = 0.5f * d;
    const Vec3 z = tether_position(x, pin, short_reach, short_reach);
    EXPECT_NEAR(length(z - pin), 0.5f * d, 1e-6f);
    EXPECT_NEAR(length(cross(z - pin, x - pin)), 0.0f, 1e-6f);
    // A reach above rest tightens to the particle's distance, and never below rest.
    float slack = 2.0f * d;
    tether_position(x, pin, 0.5f * d, slack);
    EXPECT_EQ(slack, d);
    float loose = 2.0f * d;
    tether_position(x, pin, 1.5f * d, loose);
    EXPECT_EQ(loose, 1.5f * d);
}

TEST(Tethers, StageAfterThePassesBeforeTheContactsOnlyWhenTethered) {
    Pass p;
    p.begin = 0;
    p.end = 4000;
    p.independent = true;
    StageOptions o;
    o.contacts = true;
    const SimParams params;
    auto kinds = [&](const StageOptions& opt) {
        std::vector<StageKind> k;
        for (const StageOp& op : make_stage_plan({p}, params, opt).substep) k.push_back(op.kind);
        return k;
    };
    EXPECT_EQ(kinds(o), (std::vector<StageKind>{StageKind::Integrate, StageKind::Colored, StageKind::Contacts}));
    o.tethered = true;
    EXPECT_EQ(kinds(o), (std::vector<StageKind>{StageKind::Integrate, StageKind::Colored, StageKind::Tether,
                                                StageKind::Contacts}));
}

// The issue's measure: the flag scene's largest stretch at its pins after 3 s, with and without.
double flag_pin_stretch(bool tethers, double* overall) {
    Result<SceneDesc> scene = load_scene_file(std::string(DRAPE_ASSETS_DIR) + "/scenes/flag.json");
    EXPECT_TRUE(scene.ok()) << scene.error();
    SceneDesc d = scene.take();
    d.params.tethers = tethers;
    Result<ClothModel> cloth = build_cloth(d);
    EXPECT_TRUE(cloth.ok()) << cloth.error();
    auto sim = test::sim(cloth.take(), "omp", d.solve.mode, 0, d.params);
    double worst = 0.0;
    *overall = 0.0;
    for (int f = 0; f < 180; ++f) {
        EXPECT_TRUE(sim->step(1).ok());
        worst = std::max(worst, pin_stretch_max(sim->model(), sim->positions(), masses(*sim)));
        *overall = std::max(*overall, stretch_error(sim->model(), sim->positions()).max);
    }
    return worst;
}

TEST(Tethers, FlagStretchAtThePinsStaysUnderTwoPercentWithTethersOnly) {
    double overall_on = 0.0, overall_off = 0.0;
    const double on = flag_pin_stretch(true, &overall_on);
    const double off = flag_pin_stretch(false, &overall_off);
    EXPECT_LT(on, 0.02);
    EXPECT_GT(off, 0.05);  // without them the pins' edges stretch (the issue: up to 24 %)
    EXPECT_LT(overall_on, overall_off);
}

// A run on `s`: 40 frames hanging, a pin added at frame 15, taken away and brought back by a
// checkpoint (frames 20 to 26), removed at frame 30.
HangRun drive(const ClothModel& model, SolveMode mode, std::unique_ptr<Solver> s, bool tethers) {
    const PassPlan plan = make_plan(model, color_constraints(model), mode, kDefaultHybridFraction);
    s->load(model, plan, hanging_params(tethers));
    const int extra = model.num_particles() / 2 + 3;
    for (int f = 0; f < 40; ++f) {
        if (f == 15) s->set_particle(extra, s->get_state().x[extra], 0.0f);
        if (f == 20) s->save_checkpoint();
        if (f == 23) s->set_particle(extra, s->get_state().x[extra], 1.0f);
        if (f == 26) s->restore_checkpoint();  // the pin of frame 20 back
        if (f == 30) s->set_particle(extra, s->get_state().x[extra], 1.0f);
        s->step(1);
    }
    HangRun r{s->get_state(), {}};
    s->get_normals(r.normals);
    return r;
}

HangRun drive(const ClothModel& model, SolveMode mode, const std::string& backend, int threads, bool tethers = true) {
    SolverOptions o;
    o.threads = threads;
    auto solver = create_solver(backend, o);
    EXPECT_TRUE(solver.ok()) << solver.error();
    return drive(model, mode, solver.take(), tethers);
}

TEST(Tethers, SerialOmpAndTheOracleGiveTheSameBitsInEveryMode) {
    const ClothModel model = hanging_grid(29, 17);
    for (SolveMode mode : test::kAllModes) {
        SCOPED_TRACE(to_string(mode));
        const HangRun ref = drive(model, mode, make_reference_solver(), true);
        EXPECT_FALSE(same_bits(ref.state.x, drive(model, mode, make_reference_solver(), false).state.x));
        const HangRun serial = drive(model, mode, "serial", 1);
        EXPECT_TRUE(same_bits(serial.state.x, ref.state.x)) << "serial";
        EXPECT_TRUE(same_bits(serial.state.v, ref.state.v)) << "serial velocities";
        EXPECT_TRUE(same_bits(serial.normals, ref.normals)) << "serial normals";
        for (int n : {1, 2, 4}) {
            const HangRun omp = drive(model, mode, "omp", n);
            EXPECT_TRUE(same_bits(omp.state.x, ref.state.x)) << "omp " << n;
            EXPECT_TRUE(same_bits(omp.state.v, ref.state.v)) << "omp " << n << " velocities";
        }
        EXPECT_TRUE(same_bits(drive(model, mode, "omp", 0).state.x, ref.state.x)) << "omp automatic";
    }
}

// A tear keeps tethers only where every torn particle is a pin exactly where its source was
// one and the pins are those the tethers were built for; else they are built anew.
TEST(Tethers, TheyOutlastATearOnlyWithTheirPins) {
    const std::vector<float> built = {0.0f, 1.0f, 1.0f, 0.0f};
    const std::vector<int> source = {0, 1, 2, 3, 0, 2};  // particles 0 and 2 split once each
    EXPECT_TRUE(tethers_outlast_tear(built, built, {0.0f, 2.0f, 2.0f, 0.0f, 0.0f, 2.0f}, source));
    // A pin set or cleared since they were built.
    EXPECT_FALSE(tethers_outlast_tear(built, {0.0f, 0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 2.0f, 0.0f, 0.0f, 2.0f}, source));
    // A pin's copy that is not a pin, a free particle's copy that is one.
    EXPECT_FALSE(tethers_outlast_tear(built, built, {0.0f, 2.0f, 2.0f, 0.0f, 1.0f, 2.0f}, source));
    EXPECT_FALSE(tethers_outlast_tear(built, built, {0.0f, 2.0f, 2.0f, 0.0f, 0.0f, 0.0f}, source));
    // Sizes or sources that do not belong together.
    EXPECT_FALSE(tethers_outlast_tear(built, built, {0.0f, 2.0f, 2.0f, 0.0f}, source));
    EXPECT_FALSE(tethers_outlast_tear(built, built, {0.0f, 2.0f}, {0, 4}));
    EXPECT_FALSE(tethers_outlast_tear(built, built, {0.0f, 2.0f}, {0, -1}));
}

TEST(Tethers, RepinningRebuildsThem) {
    // Pinned mid-run, a particle becomes a pin for its neighbours at once: the run equals one
    // that loads the same state with that pin from the start (tethers built fresh); kept, the
    // old tethers (to the corners only) would give other bits.
    const ClothModel model = hanging_grid(20, 14);
    const PassPlan plan = make_plan(model, color_constraints(model), SolveMode::Hybrid, kDefaultHybridFraction);
    const int extra = 7 * 21 + 10;  // the middle of the cloth
    auto live = create_solver("serial").take();
    live->load(model, plan, hanging_params(true));
    live->step(20);
    ParticleState st = live->get_state();
    live->set_particle(extra, st.x[extra], 0.0f);
    st = live->get_state();
    auto fresh = create_solver("serial").take();
    fresh->load(model, plan, hanging_params(true));
    fresh->set_state(st);
    live->step(20);
    fresh->step(20);
    EXPECT_TRUE(same_bits(live->get_state().x, fresh->get_state().x));
    // The new pin changed the cloth's tethers: particles near it keep within their rest
    // distance of it (once the reach taken at pinning has tightened), which the old tethers
    // to the corners alone would not hold.
    Tethers t = build_tethers(model.num_particles(), model.constraints, live->get_state().inv_mass);
    int to_extra = 0;
    for (int i = 0; i < model.num_particles(); ++i) to_extra += t.pin[i] == extra ? 1 : 0;
    EXPECT_GT(to_extra, model.num_particles() / 4);
    // Unpinned again: the stage goes when no pin is left, and the run is the run without tethers.
    auto bare = create_solver("serial").take();
    bare->load(model, plan, hanging_params(false));
    bare->set_state(live->get_state());
    std::vector<float> w = live->get_state().inv_mass;
    for (int i = 0; i < model.num_particles(); ++i)
        if (w[i] == 0.0f) {
            live->set_particle(i, live->get_state().x[i], 1.0f);
            bare->set_particle(i, bare->get_state().x[i], 1.0f);
        }
    live->step(5);
    bare->step(5);
    EXPECT_TRUE(same_bits(live->get_state().x, bare->get_state().x));
}

TEST(Tethers, SwitchedOnUnderAStretchedClothTheyDoNotSnapIt) {
    // The cloth hangs stretched at its pins; tethers switched on then must not pull it in by
    // more than it comes back by itself: in the frame after the switch no particle moves more
    // than in the same frame without tethers (a snap onto the rest lengths moved them 1.5x as
    // far), and the speeds stay those of the cloth without them.
    const ClothModel model = hanging_grid(30, 20);
    auto sim = test::sim(model, "serial", SolveMode::Hybrid, 1, hanging_params(false));
    auto off = test::sim(model, "serial", SolveMode::Hybrid, 1, hanging_params(false));
    ASSERT_TRUE(sim->step(60).ok());
    ASSERT_TRUE(off->step(60).ok());
    const double stretched = pin_stretch_max(sim->model(), sim->positions(), masses(*sim));
    ASSERT_GT(stretched, 0.05);
    auto moved = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
        double top = 0.0;
        for (size_t i = 0; i < a.size(); ++i) top = std::max(top, static_cast<double>(length(a[i] - b[i])));
        return top;
    };
    auto speed = [](const Simulation& s) {
        double top = 0.0;
        for (const Vec3& v : s.solver().get_state().v) top = std::max(top, static_cast<double>(length(v)));
        return top;
    };
    SimParams p = sim->params();
    p.tethers = true;
    ASSERT_TRUE(sim->set_params(p).ok());
    const std::vector<Vec3> before = sim->positions();
    ASSERT_TRUE(sim->step(1).ok());
    ASSERT_TRUE(off->step(1).ok());
    const double move_on = moved(sim->positions(), before), move_off = moved(off->positions(), before);
    double top_on = speed(*sim), top_off = speed(*off);
    for (int f = 0; f < 30; ++f) {
        ASSERT_TRUE(sim->step(1).ok());
        ASSERT_TRUE(off->step(1).ok());
        top_on = std::max(top_on, speed(*sim));
        top_off = std::max(top_off, speed(*off));
    }
    EXPECT_LE(move_on, 1.05 * move_off);
    EXPECT_LE(top_on, 1.05 * top_off);
    // And they do take over: the stretch at the pins comes down.
    EXPECT_LT(pin_stretch_max(sim->model(), sim->positions(), masses(*sim)), 0.5 * stretched);
}

TEST(Tethers, SceneKeyReadsAndABadValueIsRefused) {
    Result<SceneDesc> on = parse_scene_file(R"({"solve": {"tethers": false}})");
    ASSERT_TRUE(on.ok()) << on.error();
    EXPECT_FALSE(on.value().params.tethers);
    EXPECT_TRUE(SimParams().tethers);
    Result<SceneDesc> bad = parse_scene_file(R"({"solve": {"tethers": "sometimes"}})");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().find("solve.tethers"), std::string::npos) << bad.error();
}

}  // namespace
}  // namespace drape
