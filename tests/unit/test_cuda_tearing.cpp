// Tearing on the CUDA backend against serial: the same tears at the same frames and the same
// bits through them (the cuda backend takes a torn cloth by a full reload, the CPU backends
// repair theirs in place: both must end where a fresh load would). Skips without a device.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "drape/metrics.h"
#include "hanging_sheet.h"
#include "test_cuda_util.h"

namespace drape {
namespace cuda_test {
namespace {

// Every mode's executor, with the tethers off (the corners tear off their pins) and on (they
// are repaired, or built anew on the GPU, at each tear).
TEST(CudaTearing, EqualsSerialThroughTearsInEveryModeWithAndWithoutTethers) {
    DRAPE_REQUIRE_CUDA();
    for (bool tethers : {false, true})
        for (SolveMode mode : {SolveMode::Hybrid, SolveMode::Tiled, SolveMode::Jacobi}) {
            SCOPED_TRACE(std::string(to_string(mode)) + (tethers ? " tethers" : ""));
            SimParams p = hanging_sheet::params();
            p.tethers = tethers;
            auto cpu = make_sim(hanging_sheet::cloth(), "serial", mode, p);
            auto gpu = make_sim(hanging_sheet::cloth(), "cuda", mode, p);
            ASSERT_TRUE(cpu && gpu);
            for (int f = 0; f < hanging_sheet::kFrames; f += 20) {
                ASSERT_TRUE(cpu->step(20).ok());
                ASSERT_TRUE(gpu->step(20).ok());
                ASSERT_EQ(gpu->torn_particles(), cpu->torn_particles()) << "frame " << f + 20;
                ASSERT_EQ(gpu->model().num_particles(), cpu->model().num_particles());
                const ParticleState c = cpu->solver().get_state(), g = gpu->solver().get_state();
                std::printf("[cuda vs serial, tearing] %s frame %d: %lld torn, max|dx|=%.3g\n", to_string(mode),
                            f + 20, cpu->torn_particles(), max_abs_diff(g.x, c.x));
                EXPECT_EQ(state_hash(g.x), state_hash(c.x)) << "frame " << f + 20;
                EXPECT_EQ(state_hash(g.v), state_hash(c.v)) << "frame " << f + 20;
            }
            EXPECT_GT(cpu->torn_particles(), 0);
        }
}

}  // namespace
}  // namespace cuda_test
}  // namespace drape
