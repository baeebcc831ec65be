// Tearing (solver/src/tearing.h): a stretch constraint strained past SimParams::tear_strain
// splits the cloth there at the frame's end; the solver is reloaded with the new topology.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include "drape/metrics.h"
#include "common/host_cloth.h"
#include "common/tethers.h"
#include "drape/mesh.h"
#include "drape/scene_file.h"
#include "hanging_sheet.h"
#include "tearing.h"
#include "test_helpers.h"

namespace drape {
namespace {

// Triangle edges used by one triangle only: the cloth's border, longer where it is torn open.
int border_edges(const ClothModel& m) {
    std::map<std::pair<int, int>, int> uses;
    for (const Triangle& t : m.triangles)
        for (int j = 0; j < 3; ++j) ++uses[std::minmax(t.v[j], t.v[(j + 1) % 3])];
    return static_cast<int>(std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second == 1; }));
}

// Mass of the free particles (kg) and the number of pinned ones.
std::pair<double, int> mass_and_pins(const std::vector<float>& inv_mass) {
    double mass = 0.0;
    int pins = 0;
    for (float w : inv_mass) {
        if (w > 0.0f) mass += 1.0 / w;
        else ++pins;
    }
    return {mass, pins};
}

bool has(const ClothModel& m, int a, int b, ConstraintType t) {
    return std::any_of(m.constraints.begin(), m.constraints.end(), [&](const DistanceConstraint& c) {
        return c.type == t && ((c.a == a && c.b == b) || (c.a == b && c.b == a));
    });
}

// The 2x2 grid (particles 0..8, row by row) with particle 5, right of the centre 4, pulled
// 50 % away along x: 4 splits across x, its right half's triangles taking the copy 9.
TEST(TearCloth, SplitsTheCentreAcrossThePull) {
    const ClothModel m = test::grid(2, 2);
    std::vector<Vec3> x = m.positions;
    x[5].x += 0.5f * 0.01f;  // the default spacing is 1 cm: 50 % strain, past 0.3
    const TearResult r = tear_cloth(m, x, 0.3f);
    ASSERT_EQ(r.splits, 1);
    ASSERT_EQ(r.model.num_particles(), 10);
    EXPECT_EQ(r.source[9], 4);
    EXPECT_EQ(r.copies[4], 2);
    EXPECT_EQ(r.model.inv_mass[4], 2.0f * m.inv_mass[4]);
    EXPECT_EQ(r.model.inv_mass[9], 2.0f * m.inv_mass[4]);
    EXPECT_EQ(r.model.positions[9].x, m.positions[4].x);
    // The left half's triangles keep 4, the right half's (those at 2 or 5) have 9 instead.
    auto at = [](const Triangle& t, int p) { return std::count(t.v, t.v + 3, p) > 0; };
    for (size_t k = 0; k < m.triangles.size(); ++k) {
        const Triangle &old = m.triangles[k], &now = r.model.triangles[k];
        const bool right = at(old, 2) || at(old, 5);
        EXPECT_EQ(at(now, 4), at(old, 4) && !right) << k;
        EXPECT_EQ(at(now, 9), at(old, 4) && right) << k;
    }
    EXPECT_EQ(border_edges(r.model), border_edges(m) + 4);  // a diamond hole 1-4-7-9
    // The pulled constraint now holds the copy; the edges on the tear are on both sides.
    EXPECT_TRUE(has(r.model, 9, 5, ConstraintType::Stretch));
    EXPECT_FALSE(has(r.model, 4, 5, ConstraintType::Stretch));
    EXPECT_TRUE(has(r.model, 1, 4, ConstraintType::Stretch) && has(r.model, 1, 9, ConstraintType::Stretch));
    EXPECT_TRUE(has(r.model, 4, 7, ConstraintType::Stretch) && has(r.model, 9, 7, ConstraintType::Stretch));
    EXPECT_EQ(r.model.count(ConstraintType::Stretch), m.count(ConstraintType::Stretch) + 2);
    // The bending across the tear (3-4-5) goes; the one along it (1-4-7) stays, once.
    EXPECT_FALSE(has(r.model, 3, 5, ConstraintType::Bending));
    EXPECT_TRUE(has(r.model, 1, 7, ConstraintType::Bending));
    // Shear beside the tear stays on its own side: 4-8 crosses it, 9-8 does not.
    EXPECT_TRUE(has(r.model, 9, 8, ConstraintType::Shear));
    EXPECT_FALSE(has(r.model, 4, 8, ConstraintType::Shear));
    EXPECT_TRUE(has(r.model, 0, 4, ConstraintType::Shear));
    EXPECT_TRUE(validate_model(r.model).empty());
    // The coloring carried across: still a coloring, the seam's second copies colored anew.
    const Coloring carried = carry_coloring(color_constraints(m), r);
    ASSERT_GT(carried.num_colors, 0);
    EXPECT_EQ(check_coloring(r.model, carried), "");
}

// The air's kg per unit of model mass stays what it was: the split particle's copies share
// its mass, so the cloth weighs the same (counting particles after the tear made it lighter).
TEST(TearCloth, TheAirSeesTheClothWeighWhatItWeighed) {
    const ClothModel m = test::grid(4, 4);
    std::vector<Vec3> x = m.positions;
    x[12].x += 0.5f * 0.01f;
    const TearResult r = tear_cloth(m, x, 0.3f);
    ASSERT_GT(r.splits, 0);
    ASSERT_GT(r.model.num_particles(), m.num_particles());
    EXPECT_EQ(r.model.mass_units(), m.num_particles());
    const auto loaded = [](const ClothModel& model) {
        SimParams p;
        p.air.on = true;
        HostCloth c;
        c.load(model, make_plan(model, color_constraints(model), SolveMode::Coloring, kDefaultHybridFraction), p);
        return c.air.move_scale;
    };
    EXPECT_EQ(loaded(r.model), loaded(m));
}

TEST(TearCloth, NothingBelowTheThresholdOrWhenOff) {
    const ClothModel m = test::grid(4, 4);
    std::vector<Vec3> x = m.positions;
    x[12].x += 0.2f * 0.01f;  // 20 %
    EXPECT_EQ(tear_cloth(m, x, 0.3f).splits, 0);
    EXPECT_EQ(tear_cloth(m, x, 0.0f).splits, 0);
    EXPECT_GT(tear_cloth(m, x, 0.1f).splits, 0);
}

// A 1.2 m sheet hanging from its two corners under gravity (hanging_sheet.h): the corners pull
// past 2 % as it swings down and tear off.
SimParams hanging_params() { return hanging_sheet::params(); }

std::unique_ptr<Simulation> hanging(const std::string& backend, SolveMode mode, int threads,
                                    SimParams p = hanging_params()) {
    return test::sim(hanging_sheet::cloth(), backend, mode, threads, p);
}

constexpr int kFrames = hanging_sheet::kFrames;

TEST(Tearing, AHangingSheetTearsKeepingItsMass) {
    auto s = hanging("serial", SolveMode::Hybrid, 1);
    const ClothModel before = s->model();
    const auto [mass, pins] = mass_and_pins(s->inv_masses());
    ASSERT_TRUE(s->step(kFrames).ok());
    EXPECT_GT(s->torn_particles(), 0);
    EXPECT_GT(s->topology_version(), 0);
    EXPECT_GT(s->model().num_particles(), before.num_particles());
    EXPECT_GT(border_edges(s->model()), border_edges(before));
    EXPECT_GT(cloth_pieces(s->model()), 1) << "the corners tear off";
    const auto [mass_after, pins_after] = mass_and_pins(s->inv_masses());
    EXPECT_NEAR(mass_after, mass, 1e-5 * mass);
    EXPECT_GE(pins_after, pins);  // a split pin stays pinned in every copy
    EXPECT_TRUE(check_plan(s->model(), s->plan()).empty());
    EXPECT_EQ(check_coloring(s->model(), s->coloring()), "");
    EXPECT_EQ(s->model().triangles.size(), before.triangles.size());
}

// Applying a tear keeps every particle's bits; each copy has the position and velocity of one
// of the old particles; mass and momentum are kept.
TEST(Tearing, ATearKeepsTheStateBitwise) {
    auto s = hanging("omp", SolveMode::Hybrid, 2);
    while (!s->tear_pending() && s->frame() < kFrames) ASSERT_TRUE(s->step(1).ok());
    ASSERT_TRUE(s->tear_pending());
    const ParticleState before = s->state();
    const TearResult again = tear_cloth(s->model(), before.x, s->params().tear_strain);
    ASSERT_TRUE(s->apply_tear().ok());
    EXPECT_FALSE(s->tear_pending());
    const ParticleState after = s->solver().get_state();
    ASSERT_EQ(after.x.size(), again.source.size());
    auto same = [](Vec3 a, Vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    double p0[3] = {0, 0, 0}, p1[3] = {0, 0, 0};
    for (size_t i = 0; i < after.x.size(); ++i) {
        const int from = again.source[i];
        EXPECT_TRUE(same(after.x[i], before.x[from]) && same(after.v[i], before.v[from])) << i;
        EXPECT_EQ(after.inv_mass[i], before.inv_mass[from] * static_cast<float>(again.copies[from])) << i;
        if (after.inv_mass[i] > 0.0f) {
            p1[0] += after.v[i].x / after.inv_mass[i], p1[1] += after.v[i].y / after.inv_mass[i],
                p1[2] += after.v[i].z / after.inv_mass[i];
        }
    }
    for (size_t i = 0; i < before.x.size(); ++i)
        if (before.inv_mass[i] > 0.0f) {
            p0[0] += before.v[i].x / before.inv_mass[i], p0[1] += before.v[i].y / before.inv_mass[i],
                p0[2] += before.v[i].z / before.inv_mass[i];
        }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p1[k], p0[k], 1e-5 * (1.0 + std::fabs(p0[k])));
}

TEST(Tearing, StaysFiniteInEveryModeAndBackend) {
    for (const char* backend : {"serial", "omp"})
        for (SolveMode mode : test::kAllModes) {
            SCOPED_TRACE(std::string(backend) + " " + to_string(mode));
            auto s = hanging(backend, mode, 2);
            ASSERT_TRUE(s->step(kFrames).ok());
            EXPECT_GT(s->torn_particles(), 0);
            EXPECT_TRUE(s->solver().finite());
            EXPECT_TRUE(check_plan(s->model(), s->plan()).empty());
        }
}

TEST(Tearing, SerialEqualsOmpThroughATear) {
    for (SolveMode mode : {SolveMode::Coloring, SolveMode::Jacobi, SolveMode::Tiled}) {
        SCOPED_TRACE(to_string(mode));
        auto ref = hanging("serial", mode, 1);
        ASSERT_TRUE(ref->step(kFrames).ok());
        ASSERT_GT(ref->torn_particles(), 0);
        for (int threads : {1, 2, 4}) {
            auto s = hanging("omp", mode, threads);
            ASSERT_TRUE(s->step(kFrames).ok());
            EXPECT_EQ(s->torn_particles(), ref->torn_particles());
            EXPECT_EQ(state_hash(s->positions()), state_hash(ref->positions())) << threads << " threads";
        }
    }
}

// A threshold never reached tears nothing and reloads nothing: the bits of a run without tearing.
TEST(Tearing, AThresholdNeverReachedGivesTheBitsOfNoTearing) {
    SimParams off = hanging_params(), far = hanging_params();
    off.tear_strain = 0.0f;
    far.tear_strain = kMaxTearStrain;
    auto a = hanging("omp", SolveMode::Hybrid, 2, off), b = hanging("omp", SolveMode::Hybrid, 2, far);
    ASSERT_TRUE(a->step(kFrames).ok());
    ASSERT_TRUE(b->step(kFrames).ok());
    EXPECT_EQ(b->torn_particles(), 0);
    EXPECT_EQ(b->topology_version(), 0);
    EXPECT_EQ(state_hash(a->positions()), state_hash(b->positions()));
}

TEST(Tearing, ResetGivesTheWholeClothBack) {
    auto s = hanging("serial", SolveMode::Coloring, 1);
    const ClothModel before = s->model();
    ASSERT_TRUE(s->step(kFrames).ok());
    ASSERT_GT(s->model().num_particles(), before.num_particles());
    const int version = s->topology_version();
    s->reset();
    EXPECT_EQ(s->model().num_particles(), before.num_particles());
    EXPECT_EQ(s->model().num_constraints(), before.num_constraints());
    EXPECT_EQ(s->torn_particles(), 0);
    EXPECT_GT(s->topology_version(), version);
    EXPECT_EQ(state_hash(s->positions()), state_hash(before.positions));
    // And it tears the same way again.
    auto fresh = hanging("serial", SolveMode::Coloring, 1);
    ASSERT_TRUE(s->step(kFrames).ok());
    ASSERT_TRUE(fresh->step(kFrames).ok());
    EXPECT_EQ(state_hash(s->positions()), state_hash(fresh->positions()));
}

// Pulling a free sheet apart by two held particles: the one held keeps its index and its hold.
TEST(Tearing, ADraggedParticleStaysHeldThroughATear) {
    SimParams p = hanging_params();
    p.gravity = Vec3{0.0f, 0.0f, 0.0f};
    auto s = hanging("serial", SolveMode::Hybrid, 1, p);
    const int held = 12;  // middle of the pinned edge's row
    ASSERT_TRUE(s->grab_particle(held));
    const Vec3 start = s->positions()[held];
    for (int f = 0; f < 60; ++f) {
        s->drag_to(start + Vec3{0.0f, 0.0f, -0.02f * f});
        ASSERT_TRUE(s->step(1).ok());
    }
    EXPECT_GT(s->torn_particles(), 0);
    EXPECT_EQ(s->grabbed(), held);
    EXPECT_LT(length(s->positions()[held] - s->drag_target()), 0.2f);
}

TEST(Tearing, BadThresholdsAreRefused) {
    SimParams p;
    for (float bad : {-0.1f, NAN, kMaxTearStrain * 2.0f}) {
        p.tear_strain = bad;
        EXPECT_FALSE(validate_params(p).empty()) << bad;
    }
}

// assets/scenes/torn_curtain.json tears open over the sphere: more pieces, a longer border.
TEST(Tearing, TheTornCurtainSceneTears) {
    Result<SceneDesc> scene = load_scene_file(std::string(DRAPE_ASSETS_DIR) + "/scenes/torn_curtain.json");
    ASSERT_TRUE(scene.ok()) << scene.error();
    scene.value().solve.backend = "omp";
    Result<ClothModel> cloth = build_cloth(scene.value());
    ASSERT_TRUE(cloth.ok()) << cloth.error();
    const ClothModel before = cloth.value();
    auto sim = create_simulation(scene.value(), cloth.take());
    ASSERT_TRUE(sim.ok()) << sim.error();
    ASSERT_TRUE(sim.value()->step(90).ok());
    EXPECT_GT(sim.value()->torn_particles(), 0);
    EXPECT_GT(cloth_pieces(sim.value()->model()), 1);
    EXPECT_GT(border_edges(sim.value()->model()), border_edges(before));
}

}  // namespace
}  // namespace drape

namespace drape {
namespace {

// A grid pinned at two corners and a disc mesh pinned at its highest vertices, for the tests of
// the reload after a tear.
ClothModel torn_test_cloth(bool mesh) {
    ClothModel cloth;
    if (mesh) {
        Result<ClothModel> m = load_obj_cloth(std::string(DRAPE_ASSETS_DIR) + "/meshes/stress/zipped_disc.obj", MeshOptions{});
        EXPECT_TRUE(m.ok()) << m.error();
        cloth = m.take();
    } else {
        cloth = test::grid(16, 16);
    }
    apply_pins(cloth, Pins::TopCorners);
    return cloth;
}

void expect_same_tethers(const Tethers& a, const Tethers& b) {
    EXPECT_EQ(a.count, b.count);
    EXPECT_EQ(a.pin, b.pin);
    EXPECT_EQ(a.rest, b.rest);
    EXPECT_EQ(a.reach, b.reach);
    EXPECT_EQ(a.from, b.from);
    EXPECT_EQ(a.dist, b.dist);
    // The graph kept for the next repair: row by row the same (a repaired one's rows may lie
    // anywhere in its arcs).
    ASSERT_EQ(a.graph.begin.size(), b.graph.begin.size());
    ASSERT_EQ(a.graph.end.size(), b.graph.end.size());
    for (size_t i = 0; i < a.graph.begin.size(); ++i) {
        const auto row = [i](const Tethers& t) {
            return std::vector<std::pair<int32_t, float>>(t.graph.edges.begin() + t.graph.begin[i],
                                                          t.graph.edges.begin() + t.graph.end[i]);
        };
        ASSERT_TRUE(row(a) == row(b)) << "row " << i;
    }
}

// Tears in turn at a pin, in the middle and at the border (each a particle pulled 50 % away
// from its neighbour): the tethers repaired tear by tear equal those built on each torn cloth.
TEST(TearCloth, RepairedTethersEqualBuiltOnes) {
    for (bool mesh : {false, true}) {
        SCOPED_TRACE(mesh ? "disc" : "grid");
        ClothModel m = torn_test_cloth(mesh);
        Tethers t = build_tethers(m.num_particles(), m.constraints, m.inv_mass);
        ASSERT_GT(t.count, 0);
        int tears = 0, moved = 0;
        std::vector<int> pulled;
        for (int p = 0; p < m.num_particles(); ++p)
            if (m.inv_mass[p] == 0.0f) pulled.push_back(p);  // the pins first: a corner torn off
        for (int p : {m.num_particles() / 2, m.num_particles() / 3, 1, m.num_particles() - 2}) pulled.push_back(p);
        for (int p : pulled) {
            std::vector<Vec3> x = m.positions;
            const DistanceConstraint* pull = nullptr;
            for (const DistanceConstraint& c : m.constraints)
                if (c.type == ConstraintType::Stretch && (c.a == p || c.b == p)) pull = &c;
            ASSERT_NE(pull, nullptr);
            const int q = pull->a == p ? pull->b : pull->a;
            x[q] = x[q] + (x[q] - x[p]) * 0.5f;
            const TearResult r = tear_cloth(m, x, 0.3f);
            if (r.splits == 0) continue;
            ++tears;
            ASSERT_FALSE(r.changed.empty());
            EXPECT_TRUE(std::is_sorted(r.changed.begin(), r.changed.end()));
            const Tethers built = build_tethers(r.model.num_particles(), r.model.constraints, r.model.inv_mass);
            const Tethers repaired = repair_tethers(t, r.source, r.changed, r.model.constraints, r.model.inv_mass);
            expect_same_tethers(repaired, built);
            for (size_t i = 0; i < built.from.size() && i < t.from.size(); ++i) moved += built.from[i] != t.from[i];
            t = repaired;
            m = r.model;
        }
        EXPECT_GE(tears, 4);
        EXPECT_GT(moved, 0) << "some particle's pin changed: the repair did more than carry";
    }
}

// Tears in turn at the pins and in the middle, as above: the triangles per particle carried
// tear by tear (torn_vertex_triangles, what the CPU backends' reload keeps) equal those built
// on each torn cloth.
TEST(TearCloth, CarriedTrianglesPerParticleEqualBuiltOnes) {
    for (bool mesh : {false, true}) {
        SCOPED_TRACE(mesh ? "disc" : "grid");
        ClothModel m = torn_test_cloth(mesh);
        Csr fans = vertex_triangles(m);
        int tears = 0;
        std::vector<int> pulled;
        for (int p = 0; p < m.num_particles(); ++p)
            if (m.inv_mass[p] == 0.0f) pulled.push_back(p);
        for (int p : {m.num_particles() / 2, m.num_particles() / 3, 1, m.num_particles() - 2}) pulled.push_back(p);
        for (int p : pulled) {
            std::vector<Vec3> x = m.positions;
            for (const DistanceConstraint& c : m.constraints)
                if (c.type == ConstraintType::Stretch && (c.a == p || c.b == p)) {
                    const int q = c.a == p ? c.b : c.a;
                    x[q] = x[q] + (x[q] - x[p]) * 0.5f;  // every neighbour pulled away: more splits
                }
            const TearResult r = tear_cloth(m, x, 0.3f);
            if (r.splits == 0) continue;
            ++tears;
            fans = torn_vertex_triangles(fans, r.model.triangles, r.source);
            const Csr built = vertex_triangles(r.model);
            EXPECT_EQ(fans.offsets, built.offsets) << "tear " << tears;
            EXPECT_EQ(fans.entries, built.entries) << "tear " << tears;
            m = r.model;
        }
        EXPECT_GE(tears, 4);
    }
}

// The CPU backends' reload of a torn cloth (the tethers repaired) against a full one (load,
// set_state, the tethers built at the next step, what Solver's own load_torn does): the same
// bits 20 frames after each of the first three tears of a grid and a mesh, every mode, serial
// and omp. (The run goes on from the repaired solver, so each tear repairs a repaired cloth.)
TEST(Tearing, ARepairedReloadGivesTheBitsOfAFullOne) {
    SimParams p = hanging_params();
    p.tethers = true;
    for (bool mesh : {false, true})
        for (const char* backend : {"serial", "omp"})
            for (SolveMode mode : test::kAllModes) {
                SCOPED_TRACE(std::string(mesh ? "disc " : "grid ") + backend + " " + to_string(mode));
                auto s = test::sim(torn_test_cloth(mesh), backend, mode, 2, p);
                int events = 0;
                while (events < 3 && s->frame() < 200) {
                    if (!s->tear_pending()) {
                        ASSERT_TRUE(s->step(1).ok());
                        continue;
                    }
                    ASSERT_TRUE(s->apply_tear().ok());
                    ++events;
                    Result<std::unique_ptr<Solver>> made = create_solver(backend, SolverOptions{2});
                    ASSERT_TRUE(made.ok());
                    std::unique_ptr<Solver> full = made.take();
                    full->load(s->model(), s->plan(), s->params());
                    full->set_state(s->solver().get_state());
                    s->solver().step(20);
                    full->step(20);
                    const ParticleState a = s->solver().get_state(), b = full->get_state();
                    ASSERT_EQ(a.x.size(), b.x.size());
                    EXPECT_EQ(state_hash(a.x), state_hash(b.x)) << "tear " << events;
                    EXPECT_EQ(state_hash(a.v), state_hash(b.v)) << "tear " << events;
                }
                EXPECT_EQ(events, 3);
            }
}

}  // namespace
}  // namespace drape
