// The drag on the CUDA backend against serial: the attachment, the anchor's speed and the drag's
// dashpot (a sum over every particle: one block per chunk of kDashpotChunk, the chunks in order
// by one thread, common/dashpot_math.h) give serial's bits every frame, in every way of issuing a
// frame. Skips without a device.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "drape/metrics.h"
#include "test_cuda_util.h"

namespace drape {
namespace cuda_test {
namespace {

class CudaDragVariants : public testing::TestWithParam<const char*> {};

// A 53x41 cloth (9 chunks, the last partial) over the sphere, grabbed and lifted 1.5 m with a
// sideways pull, held while it bounces, let go: every frame the same positions and velocities.
TEST_P(CudaDragVariants, ADampedDragMatchesSerialBitwise) {
    DRAPE_REQUIRE_CUDA();
    select_variant(GetParam());
    GridSpec g;
    g.nx = 53;
    g.ny = 41;
    g.spacing = 0.05f;
    Result<ClothModel> built = build_grid(g);
    ASSERT_TRUE(built.ok()) << built.error();
    const ClothModel model = built.take();
    for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Jacobi}) {
        auto gpu = make_sim(model, "cuda", mode);
        auto cpu = make_sim(model, "serial", mode);
        ASSERT_TRUE(gpu && cpu);
        ASSERT_GT(cpu->params().drag_damping, 0.0f);  // the default: the dashpot runs
        ASSERT_TRUE(gpu->step(30).ok());
        ASSERT_TRUE(cpu->step(30).ok());
        const int held = 1000;
        ASSERT_TRUE(gpu->grab_particle(held) && cpu->grab_particle(held));
        const Vec3 start = cpu->positions()[held];
        for (int f = 1; f <= 90; ++f) {
            const Vec3 to = start + Vec3{f < 30 ? 0.01f * f : 0.3f, f < 60 ? 0.025f * f : 1.5f, 0.0f};
            gpu->drag_to(to);
            cpu->drag_to(to);
            if (f == 80) {
                gpu->release();
                cpu->release();
            }
            ASSERT_TRUE(gpu->step(1).ok());
            ASSERT_TRUE(cpu->step(1).ok());
            const ParticleState a = gpu->state(), b = cpu->state();
            ASSERT_EQ(state_hash(a.x), state_hash(b.x))
                << GetParam() << " " << to_string(mode) << " frame " << f << ": max|dx| " << max_abs_diff(a.x, b.x);
            ASSERT_EQ(state_hash(a.v), state_hash(b.v)) << GetParam() << " " << to_string(mode) << " frame " << f;
        }
    }
}

std::string variant_name(const testing::TestParamInfo<const char*>& p) {
    std::string s = p.param;
    for (char& c : s)
        if (c == '-') c = '_';
    return s;
}

INSTANTIATE_TEST_SUITE_P(Variants, CudaDragVariants, testing::Values("launch", "graph", "graph-pdl"), variant_name);

}  // namespace
}  // namespace cuda_test
}  // namespace drape
