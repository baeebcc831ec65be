// The tiled mode through the public Simulation, as the CLI runs it: serial and omp at 1, 2
// and 4 threads give the same bits after 10 and 60 frames on a grid and on every mesh of
// assets/meshes/ and assets/meshes/stress/, with a pin, a drag, self-collision and a collider
// under the cloth. Tiles of a tiled pass share no particle, so how the threads split them
// must not show in the result.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "drape/collision.h"
#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/plan.h"
#include "drape/scene.h"
#include "drape/simulation.h"
#include "test_helpers.h"

namespace drape {
namespace {

// Every OBJ cloth the tests must hold for (assets/meshes/ and its stress/ folder), sorted.
std::vector<std::string> asset_meshes() {
    std::vector<std::string> out;
    for (const char* dir : {"/meshes", "/meshes/stress"})
        for (const auto& e : std::filesystem::directory_iterator(std::string(DRAPE_ASSETS_DIR) + dir))
            if (e.path().extension() == ".obj") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

// Self-collision on and a capsule across the cloth 0.15 m under its middle: the cloth lands
// on it within the 60 frames.
SimParams contact_params(const ClothModel& m) {
    Vec3 lo = m.positions.front(), hi = lo;
    for (const Vec3& x : m.positions) {
        lo = Vec3{std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
        hi = Vec3{std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    }
    const Vec3 mid = 0.5f * (lo + hi);
    const float half = 0.5f * (hi.x - lo.x);
    SimParams p;
    p.self_collision = true;
    p.colliders = {capsule_collider(Vec3{mid.x - half, lo.y - 0.15f, mid.z}, Vec3{mid.x + half, lo.y - 0.15f, mid.z},
                                    0.05f)};
    return p;
}

struct Hashes {
    uint64_t at10 = 0, at60 = 0;
    bool finite = true;
};

// 60 frames: a pinned first particle, the middle one dragged up and sideways over frames
// 3..8 and let go; the hashes after frames 10 and 60.
Hashes drive(const ClothModel& m, const std::string& backend, int threads) {
    SolverOptions o;
    o.threads = threads;
    auto r = Simulation::create(m, contact_params(m), backend, SolveMode::Tiled, o);
    EXPECT_TRUE(r.ok()) << r.error();
    if (!r.ok()) return {};
    Simulation& sim = *r.value();
    EXPECT_EQ(check_plan(sim.model(), sim.plan()), "");
    sim.set_pinned(0, true);
    const int held = m.num_particles() / 2;
    Hashes h;
    for (int f = 1; f <= 60; ++f) {
        if (f == 3) {
            EXPECT_TRUE(sim.grab_particle(held));
        }
        if (f >= 3 && f <= 8) sim.drag_to(sim.positions()[held] + Vec3{0.01f, 0.02f, 0.0f});
        if (f == 9) sim.release();
        EXPECT_TRUE(sim.step(1).ok()) << backend << " " << threads << " frame " << f;
        if (f == 10) h.at10 = state_hash(sim.positions());
    }
    const std::vector<Vec3> x = sim.positions();
    h.at60 = state_hash(x);
    for (const Vec3& p : x) h.finite = h.finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    return h;
}

void expect_same_bits_everywhere(const ClothModel& m) {
    const PassPlan plan = make_plan(m, color_constraints(m), SolveMode::Tiled, 0.0f);
    ASSERT_TRUE(std::any_of(plan.passes.begin(), plan.passes.end(), [](const Pass& p) { return p.tiled(); }));
    const Hashes serial = drive(m, "serial", 1);
    EXPECT_TRUE(serial.finite);
    EXPECT_NE(serial.at10, state_hash(m.positions));  // it moved
    for (int threads : {1, 2, 4}) {
        const Hashes omp = drive(m, "omp", threads);
        EXPECT_EQ(omp.at10, serial.at10) << "omp " << threads << " threads, frame 10";
        EXPECT_EQ(omp.at60, serial.at60) << "omp " << threads << " threads, frame 60";
    }
}

TEST(TiledBackends, GridWithContactsSameBitsAt10And60Frames) {
    // 45 x 33 cells: tiles of 16 leave partial tiles on two sides.
    expect_same_bits_everywhere(test::grid(45, 33, 2.05f));
}

class TiledMeshes : public ::testing::TestWithParam<std::string> {};

TEST_P(TiledMeshes, SameBitsAt10And60Frames) {
    auto m = load_obj_cloth(GetParam(), MeshOptions{});
    ASSERT_TRUE(m.ok()) << m.error();
    expect_same_bits_everywhere(m.value());
}

INSTANTIATE_TEST_SUITE_P(EveryAssetMesh, TiledMeshes, ::testing::ValuesIn(asset_meshes()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                             std::string n = std::filesystem::path(i.param).stem().string();
                             std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(c); }, '_');
                             return n;
                         });

}  // namespace
}  // namespace drape
