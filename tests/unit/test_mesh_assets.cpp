// The committed mesh assets: they load cleanly, color validly, and every mode drapes them
// onto the sphere without NaN or penetration, bit-for-bit the same on any thread count.
#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <utility>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drape/coloring.h"
#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/plan.h"
#include "drape/simulation.h"
#include "mesh_test_util.h"

namespace drape {
namespace {

std::vector<std::string> assets() { return list_mesh_files(drape_test::asset_dir()); }

ClothModel load_asset(const std::string& path, std::vector<std::string>* warnings = nullptr) {
    Result<ClothModel> r = load_obj_cloth(path, MeshOptions{}, warnings);
    EXPECT_TRUE(r.ok()) << r.error();
    return r.ok() ? r.take() : ClothModel{};
}

TEST(MeshAssets, AtLeastTheThreeKindsExist) {
    const std::vector<std::string> files = assets();
    ASSERT_GE(files.size(), 3u) << "assets in " << drape_test::asset_dir();
    for (const char* name : {"square_jitter.obj", "disc.obj", "flag_strip.obj"}) {
        bool found = false;
        for (const std::string& f : files) found |= f.size() >= std::string(name).size() &&
                                                    f.compare(f.size() - std::string(name).size(), std::string::npos, name) == 0;
        EXPECT_TRUE(found) << name;
    }
}

TEST(MeshAssets, LoadWithoutWarningsAndWithinSize) {
    for (const std::string& path : assets()) {
        std::vector<std::string> warnings;
        const ClothModel m = load_asset(path, &warnings);
        EXPECT_TRUE(warnings.empty()) << path << ": " << (warnings.empty() ? "" : warnings[0]);
        EXPECT_GE(m.num_particles(), 1000) << path;
        EXPECT_LE(m.num_particles(), 20000) << path;
        EXPECT_EQ(validate_model(m), "") << path;
        // No particle pair is constrained twice (the constraint graph is simple).
        std::set<std::pair<int, int>> pairs;
        for (const DistanceConstraint& c : m.constraints) pairs.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
        EXPECT_EQ(pairs.size(), m.constraints.size()) << path;
        // Euler characteristic of a disc-like patch: V - E + F = 1.
        EXPECT_EQ(m.num_particles() - m.count(ConstraintType::Stretch) + static_cast<int>(m.triangles.size()), 1)
            << path;
    }
}

TEST(MeshAssets, ColoringIsValidOnEveryAsset) {
    for (const std::string& path : assets()) {
        const ClothModel m = load_asset(path);
        const Coloring c = color_constraints(m);
        EXPECT_EQ(check_coloring(m, c), "") << path;
        EXPECT_GE(c.num_colors, max_valence(m)) << path;  // a particle's constraints all differ
        ASSERT_EQ(c.color.size(), m.constraints.size()) << path;
        for (int col : c.color) {
            EXPECT_GE(col, 0);
            EXPECT_LT(col, c.num_colors);
        }
        // The seed's plain greedy order is valid too.
        std::vector<int> ids(m.constraints.size());
        for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
        EXPECT_EQ(check_coloring(m, greedy_color(m, ids)), "") << path;
    }
}

// Deepest particle below the sphere surface, and closest approach to it.
struct SphereContact {
    double depth = 0.0;     // > 0: inside the sphere
    double nearest = 1e9;   // distance from the surface of the closest particle
};
SphereContact contact(const std::vector<Vec3>& x, const SimParams& p) {
    SphereContact c;
    for (const Vec3& q : x) {
        const double d = length(q - p.sphere_center) - p.sphere_radius;
        c.depth = std::max(c.depth, -d);
        c.nearest = std::min(c.nearest, std::fabs(d));
    }
    return c;
}

// The serial backend here (the omp one is checked against it bit for bit below and in the
// core tests); it is also the one a loaded 2-core machine runs fastest.
class MeshDrape : public ::testing::TestWithParam<SolveMode> {};

TEST_P(MeshDrape, EveryAssetDrapesOntoTheSphere) {
    const SimParams params;
    for (const std::string& path : assets()) {
        Result<std::unique_ptr<Simulation>> sim = Simulation::create(load_asset(path), params, "serial", GetParam());
        ASSERT_TRUE(sim.ok()) << sim.error();
        EXPECT_EQ(check_plan(sim.value()->model(), sim.value()->plan()), "") << path;
        // 30 frames = 0.5 s: the cloth falls the 0.2 m to the sphere's top and wraps over it.
        const Status st = sim.value()->step(30);
        ASSERT_TRUE(st.ok()) << path << ": " << st.error;
        const std::vector<Vec3> x = sim.value()->positions();
        const PositionStats ps = position_stats(x, params);
        EXPECT_TRUE(ps.finite) << path;
        EXPECT_LE(ps.max_sphere_depth, 0.0) << path;
        const SphereContact c = contact(x, params);
        EXPECT_LE(c.depth, 0.0) << path;
        EXPECT_LT(c.nearest, 0.01) << path << ": never reached the sphere";
        EXPECT_LT(ps.mean_y, MeshOptions{}.height) << path << ": did not fall";
    }
}

INSTANTIATE_TEST_SUITE_P(AllModes, MeshDrape,
                         ::testing::ValuesIn(solve_modes()),
                         [](const ::testing::TestParamInfo<SolveMode>& p) {
                             return std::string(to_string(p.param));
                         });

TEST(MeshDeterminism, SameStateOnAnyThreadCount) {
    const std::string path = drape_test::asset_dir() + "/flag_strip.obj";
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Jacobi}) {
        std::vector<uint64_t> hashes;
        for (int threads : {1, 2, 4}) {
            SolverOptions opt;
            opt.threads = threads;
            auto sim = Simulation::create(load_asset(path), SimParams{}, "omp", mode, opt);
            ASSERT_TRUE(sim.ok()) << sim.error();
            ASSERT_TRUE(sim.value()->step(12).ok());  // past first contact at ~frame 11
            hashes.push_back(state_hash(sim.value()->positions()));
        }
        EXPECT_EQ(hashes[0], hashes[1]) << to_string(mode);
        EXPECT_EQ(hashes[0], hashes[2]) << to_string(mode);
        // The serial backend (used by the drape tests above) gives the same bits.
        auto serial = Simulation::create(load_asset(path), SimParams{}, "serial", mode);
        ASSERT_TRUE(serial.ok()) << serial.error();
        ASSERT_TRUE(serial.value()->step(12).ok());
        EXPECT_EQ(state_hash(serial.value()->positions()), hashes[0]) << to_string(mode);
        // And the run is not trivially static: it moved away from the start.
        auto start = Simulation::create(load_asset(path), SimParams{}, "serial", mode);
        ASSERT_TRUE(start.ok());
        EXPECT_NE(state_hash(start.value()->positions()), hashes[0]);
    }
}

// stress/fan_disc: 48 spokes meet at one vertex carrying 96 constraints. Coloring needs at
// least 96 colors there, and the passes that solve colors one at a time stay stable. (The
// plain Jacobi sum, s = 0.2 times 96 corrections, diverges on it: docs/BENCHMARKS.md.)
TEST(MeshStress, FanDiscColorsAndDrapesInColoredModes) {
    const std::string path = drape_test::asset_dir() + "/stress/fan_disc.obj";
    std::vector<std::string> warnings;
    ClothModel m = load_asset(path, &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(max_valence(m), 96);
    const Coloring c = color_constraints(m);
    EXPECT_EQ(check_coloring(m, c), "");
    EXPECT_GE(c.num_colors, 96);
    const SimParams params;
    for (SolveMode mode : {SolveMode::Coloring, SolveMode::Hybrid, SolveMode::SeedSplit}) {
        auto sim = Simulation::create(m, params, "serial", mode);
        ASSERT_TRUE(sim.ok()) << sim.error();
        const Status st = sim.value()->step(30);
        ASSERT_TRUE(st.ok()) << to_string(mode) << ": " << st.error;
        const SphereContact sc = contact(sim.value()->positions(), params);
        EXPECT_LE(sc.depth, 0.0) << to_string(mode);
        EXPECT_LT(sc.nearest, 0.01) << to_string(mode);
    }
}

TEST(MeshDeterminism, PinnedFlagHangs) {
    MeshOptions opt;
    opt.pins = Pins::TopCorners;
    Result<ClothModel> m = load_obj_cloth(drape_test::asset_dir() + "/flag_strip.obj", opt);
    ASSERT_TRUE(m.ok()) << m.error();
    SimParams params;
    params.sphere = false;
    auto sim = Simulation::create(m.take(), params, "serial", SolveMode::Hybrid);
    ASSERT_TRUE(sim.ok()) << sim.error();
    ASSERT_TRUE(sim.value()->step(30).ok());
    const std::vector<Vec3> x = sim.value()->positions();
    const ClothModel& model = sim.value()->model();
    int pinned = 0;
    for (int i = 0; i < model.num_particles(); ++i)
        if (model.inv_mass[i] == 0.0f) {
            ++pinned;
            EXPECT_EQ(x[i].y, model.positions[i].y);  // pins do not move
        }
    EXPECT_EQ(pinned, 2);
    const PositionStats ps = position_stats(x, params);
    EXPECT_LT(ps.min_y, MeshOptions{}.height - 0.3) << "the free end should swing down";
}

}  // namespace
}  // namespace drape
