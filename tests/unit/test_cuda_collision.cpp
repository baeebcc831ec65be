// Self-collision and colliders on the CUDA backend against the serial backend: bitwise-equal
// positions, velocities and normals in every way of issuing a frame (the contact kernels are
// plain launches between the programmatic ones of graph-pdl), with the switch toggled mid-run
// (the graph is captured again), and with lists that overflow. Skips without a device.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "collision_scenes.h"
#include "drape/collider_io.h"
#include "drape/metrics.h"
#include "test_cuda_util.h"

namespace drape {
namespace cuda_test {
namespace {

const char* const kVariants[] = {"launch", "graph", "graph-pdl", "auto"};

// A soft pile with every kind of collider: a tilted box, a capsule, a sphere and the table.
SimParams contact_params() {
    SimParams p = scenes::pile_params(true);
    p.colliders.push_back(box_collider(Vec3{0.1f, 0.1f, 0.0f}, Vec3{0.2f, 0.1f, 0.3f}, Vec3{10.0f, 30.0f, 0.0f}));
    p.colliders.push_back(capsule_collider(Vec3{-0.4f, 0.05f, -0.3f}, Vec3{-0.1f, 0.05f, 0.3f}, 0.05f));
    p.colliders.push_back(sphere_collider(Vec3{0.35f, 0.0f, 0.2f}, 0.15f));
    ColliderMeshOptions o;
    o.scale = 0.5f;
    auto table = load_obj_collider(assets_dir() + "/colliders/table.obj", o);
    EXPECT_TRUE(table.ok()) << table.error();
    if (table.ok())
        p.colliders.push_back(mesh_collider(std::make_shared<const ColliderMesh>(table.take()), Vec3{0.0f, 0.0f, 0.3f}));
    return p;
}

bool bitwise_equal(Simulation& a, Simulation& b) {
    const ParticleState sa = a.solver().get_state(), sb = b.solver().get_state();
    std::vector<Vec3> na, nb;
    a.solver().get_normals(na);
    b.solver().get_normals(nb);
    const double dx = max_abs_diff(sa.x, sb.x), dv = max_abs_diff(sa.v, sb.v), dn = max_abs_diff(na, nb);
    std::printf("[cuda vs serial, contacts] frame=%lld max|dx|=%.3g max|dv|=%.3g max|dn|=%.3g\n", a.frame(), dx, dv,
                dn);
    return state_hash(sa.x) == state_hash(sb.x) && state_hash(sa.v) == state_hash(sb.v) &&
           state_hash(na) == state_hash(nb);
}

class CudaContactVariants : public testing::TestWithParam<const char*> {};

TEST_P(CudaContactVariants, MatchesSerialBitwise) {
    DRAPE_REQUIRE_CUDA();
    select_variant(GetParam());
    const ClothModel model = scenes::standing_cloth(20, 0.05f, 0.05f);
    const SimParams p = contact_params();
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Tiled}) {
        auto gpu = make_sim(model, "cuda", mode, p);
        auto cpu = make_sim(model, "serial", mode, p);
        ASSERT_TRUE(gpu && cpu);
        // graph-pdl runs as the plain graph before sm_90; auto picks one of the two graphs here.
        const std::string v = GetParam();
        const std::string expect = v == "auto" || v == "graph-pdl" ? "(graph" : "(" + v + ")";
        EXPECT_NE(gpu->solver().info().device.find(expect), std::string::npos) << gpu->solver().info().device;
        for (int checkpoint : {10, 40}) {
            ASSERT_TRUE(gpu->step(checkpoint - static_cast<int>(gpu->frame())).ok());
            ASSERT_TRUE(cpu->step(checkpoint - static_cast<int>(cpu->frame())).ok());
            EXPECT_TRUE(bitwise_equal(*gpu, *cpu)) << GetParam() << " " << to_string(mode) << " frame " << checkpoint;
        }
    }
}

std::string variant_name(const testing::TestParamInfo<const char*>& p) {
    std::string s = p.param;
    for (char& c : s)
        if (c == '-') c = '_';
    return s;
}

INSTANTIATE_TEST_SUITE_P(Variants, CudaContactVariants, testing::ValuesIn(kVariants), variant_name);

class CudaContactsSwitch : public testing::TestWithParam<const char*> {};

TEST_P(CudaContactsSwitch, TogglingMidRunStaysEqual) {
    DRAPE_REQUIRE_CUDA();
    select_variant(GetParam());
    const ClothModel model = scenes::standing_cloth(16, 0.06f, 0.05f);
    SimParams p = scenes::pile_params(false);
    auto gpu = make_sim(model, "cuda", SolveMode::Coloring, p);
    auto cpu = make_sim(model, "serial", SolveMode::Coloring, p);
    ASSERT_TRUE(gpu && cpu);
    for (bool on : {true, false, true}) {
        p.self_collision = on;
        ASSERT_TRUE(gpu->set_params(p).ok());
        ASSERT_TRUE(cpu->set_params(p).ok());
        ASSERT_TRUE(gpu->step(15).ok());
        ASSERT_TRUE(cpu->step(15).ok());
        EXPECT_TRUE(bitwise_equal(*gpu, *cpu)) << GetParam() << ", self-collision " << on;
    }
}

INSTANTIATE_TEST_SUITE_P(Variants, CudaContactsSwitch, testing::Values("launch", "graph", "graph-pdl"), variant_name);

// A folded start (flat rest shape, start positions of their own) and a copied cloth: the
// device starts from the same positions and keeps the same rest shape as serial.
TEST_P(CudaContactsSwitch, FoldedAndCopiedClothsMatchSerial) {
    DRAPE_REQUIRE_CUDA();
    select_variant(GetParam());
    SceneDesc d = scenes::folded_scene(true, 24);
    d.copies.count = 2;
    Result<ClothModel> model = build_cloth(d);
    ASSERT_TRUE(model.ok()) << model.error();
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Tiled}) {
        auto gpu = make_sim(model.value(), "cuda", mode, d.params);
        auto cpu = make_sim(model.value(), "serial", mode, d.params);
        ASSERT_TRUE(gpu && cpu);
        EXPECT_TRUE(bitwise_equal(*gpu, *cpu)) << "start";
        ASSERT_TRUE(gpu->step(40).ok());
        ASSERT_TRUE(cpu->step(40).ok());
        EXPECT_TRUE(bitwise_equal(*gpu, *cpu)) << GetParam() << " " << to_string(mode);
        gpu->reset();
        cpu->reset();
        EXPECT_TRUE(bitwise_equal(*gpu, *cpu)) << "after reset";
    }
}

TEST(CudaContactLists, OverflowingListsMatchSerial) {
    DRAPE_REQUIRE_CUDA();
    select_variant("graph");
    ClothModel m;
    std::vector<Vec3> crowd;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.05f, 0.05f);
    for (int i = 0; i < 1000; ++i) {
        m.positions.push_back(Vec3{static_cast<float>(i % 40), 1.0f, static_cast<float>(i / 40)});
        m.inv_mass.push_back(1.0f);
        crowd.push_back(Vec3{u(rng), 1.0f + u(rng), u(rng)});
    }
    SimParams p = scenes::pile_params(true);
    p.collision_radius = 0.01f;
    p.gravity = Vec3{};
    auto gpu = make_sim(m, "cuda", SolveMode::Jacobi, p);
    auto cpu = make_sim(m, "serial", SolveMode::Jacobi, p);
    ASSERT_TRUE(gpu && cpu);
    for (Simulation* s : {gpu.get(), cpu.get()})
        s->solver().set_state(ParticleState{crowd, std::vector<Vec3>(crowd.size()), m.inv_mass, {}});
    ASSERT_TRUE(gpu->step(5).ok());
    ASSERT_TRUE(cpu->step(5).ok());
    EXPECT_TRUE(bitwise_equal(*gpu, *cpu));
}

// The integrate's collider loop on the GPU (SubstepConsts::integrate_colliders): the scene's
// sphere and ground, a second sphere and a plane resolved before the solve, and a sphere after
// it, on the kernels that integrate (plain, and tiled with the integrate in its tiles).
TEST(CudaContactLists, BeforeSolveCollidersMatchSerial) {
    DRAPE_REQUIRE_CUDA();
    select_variant("graph");
    SimParams p;
    p.sphere_center = Vec3{0.45f, 0.35f, 0.0f};
    p.colliders.push_back(sphere_collider(Vec3{-0.4f, 0.2f, 0.1f}, 0.2f));
    p.colliders.back().resolve = ColliderResolve::BeforeSolve;
    p.colliders.push_back(plane_collider(0.1f, ColliderResolve::BeforeSolve));
    p.colliders.push_back(sphere_collider(Vec3{0.0f, 0.5f, -0.4f}, 0.15f));
    const ClothModel m = contact_scene(30);
    for (SolveMode mode : {SolveMode::Coloring, SolveMode::Tiled}) {
        auto gpu = make_sim(m, "cuda", mode, p);
        auto cpu = make_sim(m, "serial", mode, p);
        ASSERT_TRUE(gpu && cpu);
        ASSERT_TRUE(gpu->step(60).ok());
        ASSERT_TRUE(cpu->step(60).ok());
        EXPECT_TRUE(bitwise_equal(*gpu, *cpu)) << to_string(mode);
    }
}

}  // namespace
}  // namespace cuda_test
}  // namespace drape
