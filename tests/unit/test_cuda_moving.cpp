// Moving colliders and attachments on the CUDA backend against serial (keyed, attached, moved
// by hand): the per-substep poses come from the host (uploaded once a frame), so positions,
// velocities and normals are bitwise the serial backend's in every way of issuing a frame.
// Skips without a device.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "drape/metrics.h"
#include "drape/scene.h"
#include "moving_scenes.h"
#include "test_cuda_util.h"

namespace drape {
namespace cuda_test {
namespace {

bool same_bits(Simulation& a, Simulation& b) {
    const ParticleState sa = a.solver().get_state(), sb = b.solver().get_state();
    std::vector<Vec3> na, nb;
    a.solver().get_normals(na);
    b.solver().get_normals(nb);
    std::printf("[cuda vs serial, moving] frame=%lld max|dx|=%.3g max|dv|=%.3g\n", a.frame(),
                max_abs_diff(sa.x, sb.x), max_abs_diff(sa.v, sb.v));
    return state_hash(sa.x) == state_hash(sb.x) && state_hash(sa.v) == state_hash(sb.v) &&
           sa.inv_mass == sb.inv_mass && state_hash(na) == state_hash(nb);
}

class CudaMovingVariants : public testing::TestWithParam<const char*> {};

TEST_P(CudaMovingVariants, MatchesSerialBitwise) {
    DRAPE_REQUIRE_CUDA();
    select_variant(GetParam());
    const ClothModel model = moving_scenes::flat_cloth(14, 0.045f, 0.62f);
    const SimParams p = moving_scenes::mixed_params();
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Tiled, SolveMode::Jacobi}) {
        auto gpu = make_sim(model, "cuda", mode, p);
        auto cpu = make_sim(model, "serial", mode, p);
        ASSERT_TRUE(gpu && cpu);
        EXPECT_TRUE(same_bits(*gpu, *cpu)) << "start";
        for (int checkpoint : {1, 10, 40}) {
            ASSERT_TRUE(gpu->step(checkpoint - static_cast<int>(gpu->frame())).ok());
            ASSERT_TRUE(cpu->step(checkpoint - static_cast<int>(cpu->frame())).ok());
            EXPECT_TRUE(same_bits(*gpu, *cpu)) << GetParam() << " " << to_string(mode) << " frame " << checkpoint;
        }
        gpu->solver().step(20);  // several frames in one call: the device's clock moves on too
        cpu->solver().step(20);
        EXPECT_TRUE(same_bits(*gpu, *cpu)) << GetParam() << " " << to_string(mode) << " 20 frames in one step";
    }
}

TEST_P(CudaMovingVariants, LiftedClothMatchesSerial) {
    DRAPE_REQUIRE_CUDA();
    select_variant(GetParam());
    const ClothModel model = moving_scenes::flat_cloth(12, 0.05f, 1.0f);
    auto gpu = make_sim(model, "cuda", SolveMode::Coloring, moving_scenes::lift_params());
    auto cpu = make_sim(model, "serial", SolveMode::Coloring, moving_scenes::lift_params());
    ASSERT_TRUE(gpu && cpu);
    ASSERT_TRUE(gpu->step(70).ok());
    ASSERT_TRUE(cpu->step(70).ok());
    EXPECT_TRUE(same_bits(*gpu, *cpu)) << GetParam();
}

// A collider moved by hand (Simulation::move_collider: a two-key motion a frame, as the viewer's
// position field makes it) under the box scene's resting cloth, turned round on the way: the
// same bits as serial (the CPU side, test_collider_carry.cpp, checks serial against omp).
TEST_P(CudaMovingVariants, AColliderCarriedByHandMatchesSerial) {
    DRAPE_REQUIRE_CUDA();
    select_variant(GetParam());
    std::unique_ptr<Simulation> sims[2];
    const char* backends[2] = {"cuda", "serial"};
    for (int k = 0; k < 2; ++k) {
        SceneDesc d = moving_scenes::box_rest_scene(backends[k]);
        d.solve.options = options();
        auto cloth = build_cloth(d);
        ASSERT_TRUE(cloth.ok()) << cloth.error();
        auto sim = create_simulation(d, cloth.take());
        ASSERT_TRUE(sim.ok()) << sim.error();
        sims[k] = sim.take();
    }
    for (auto& s : sims) ASSERT_TRUE(s->step(60).ok());
    EXPECT_TRUE(same_bits(*sims[0], *sims[1])) << GetParam() << " at rest";
    for (auto& s : sims) {
        ASSERT_TRUE(s->move_collider(0, Vec3{0.2f, 0.55f, 0.0f}));
        ASSERT_TRUE(s->step(7).ok());
        ASSERT_TRUE(s->move_collider(0, Vec3{-0.1f, 0.5f, 0.05f}));
        ASSERT_TRUE(s->step(40).ok());
    }
    EXPECT_TRUE(same_bits(*sims[0], *sims[1])) << GetParam() << " carried";
    EXPECT_EQ(sims[0]->params().colliders[0].center.x, -0.1f);
}

std::string variant_name(const testing::TestParamInfo<const char*>& p) {
    std::string s = p.param;
    for (char& c : s)
        if (c == '-') c = '_';
    return s;
}

INSTANTIATE_TEST_SUITE_P(Variants, CudaMovingVariants, testing::Values("launch", "graph", "graph-pdl"), variant_name);

}  // namespace
}  // namespace cuda_test
}  // namespace drape
