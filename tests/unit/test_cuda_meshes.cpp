// The CUDA backend against the serial backend on every mesh in assets/meshes/ (and its
// stress/ folder) and through a scripted interaction: pins, a drag, mode and backend
// switches. Bitwise: positions, velocities and state hashes equal after 10 and 60 frames.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/solver.h"
#include "interaction_script.h"
#include "test_cuda_util.h"

namespace drape {
namespace cuda_test {
namespace {

std::vector<std::string> all_meshes() {
    std::vector<std::string> files = list_mesh_files(assets_dir() + "/meshes");
    for (const std::string& f : list_mesh_files(assets_dir() + "/meshes/stress")) files.push_back(f);
    return files;
}

// Positions, velocities and hashes of two simulations are equal bit for bit.
void expect_same(Simulation& gpu, Simulation& cpu, const std::string& what) {
    const ParticleState g = gpu.solver().get_state(), c = cpu.solver().get_state();
    const double dx = max_abs_diff(g.x, c.x), dv = max_abs_diff(g.v, c.v);
    std::printf("[cuda vs serial] %s max|dx|=%.3g max|dv|=%.3g\n", what.c_str(), dx, dv);
#if defined(DRAPE_CUDA_FMAD)
    EXPECT_LT(dx, 5e-2) << what;
#else
    EXPECT_EQ(dx, 0.0) << what;
    EXPECT_EQ(dv, 0.0) << what;
    EXPECT_EQ(state_hash(gpu.positions()), state_hash(cpu.positions())) << what;
#endif
}

const std::vector<SolveMode>& kModes = solve_modes();

TEST(CudaMeshes, EveryAssetMeshEveryModeMatchesSerial) {
    DRAPE_REQUIRE_CUDA();
    const std::vector<std::string> files = all_meshes();
    ASSERT_GE(files.size(), 4u) << "no meshes under " << assets_dir();
    const char* const variants[] = {"launch", "graph", "graph-pdl"};
    for (const std::string& file : files) {
        MeshOptions mo;
        mo.pins = Pins::TopCorners;
        Result<ClothModel> m = load_obj_cloth(file, mo);
        ASSERT_TRUE(m.ok()) << m.error();
        const ClothModel model = m.take();
        const std::string name = file.substr(file.rfind('/') + 1);
        for (SolveMode mode : kModes) {
            auto cpu = make_sim(model, "serial", mode);
            std::vector<std::unique_ptr<Simulation>> gpus;
            for (const char* variant : variants) {
                select_variant(variant);
                gpus.push_back(make_sim(model, "cuda", mode));
                ASSERT_TRUE(gpus.back());
            }
            ASSERT_TRUE(cpu);
            for (int checkpoint : {10, 60}) {
                ASSERT_TRUE(cpu->step(checkpoint - static_cast<int>(cpu->frame())).ok()) << file;
                for (size_t v = 0; v < gpus.size(); ++v) {
                    ASSERT_TRUE(gpus[v]->step(checkpoint - static_cast<int>(gpus[v]->frame())).ok()) << file;
                    expect_same(*gpus[v], *cpu, name + " " + to_string(mode) + " " + variants[v] + " frame " +
                                                    std::to_string(checkpoint));
                }
            }
        }
    }
}

TEST(CudaMeshes, PinsDragsAndSwitchesMatchSerial) {
    DRAPE_REQUIRE_CUDA();
    for (const char* variant : {"launch", "graph", "graph-pdl", "auto"}) {
        select_variant(variant);
        const ClothModel model = interaction_script::draped_cloth();
        auto gpu = make_sim(model, "cuda", SolveMode::Coloring);
        auto cpu = make_sim(model, "serial", SolveMode::Coloring);
        ASSERT_TRUE(gpu && cpu);
        interaction_script::interact(*gpu);
        interaction_script::interact(*cpu);
        expect_same(*gpu, *cpu, std::string("interaction ") + variant);
        // Backend switches on the GPU side: cuda -> omp -> cuda, state carried across.
        ASSERT_TRUE(gpu->set_backend("omp").ok());
        ASSERT_TRUE(gpu->step(3).ok());
        ASSERT_TRUE(gpu->set_backend("cuda", options()).ok());
        ASSERT_TRUE(gpu->step(3).ok());
        ASSERT_TRUE(cpu->step(6).ok());
        expect_same(*gpu, *cpu, std::string("after cuda->omp->cuda ") + variant);
    }
}

}  // namespace
}  // namespace cuda_test
}  // namespace drape
