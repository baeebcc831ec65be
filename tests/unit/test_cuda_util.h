// Helpers shared by the CUDA tests: skipping without a device, choosing the solver variant,
// building the scenes the tests compare on.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "drape/scene.h"
#include "drape/simulation.h"

namespace drape {
namespace cuda_test {

/// True when a usable CUDA device exists; `why` gets the factory's reason otherwise.
bool have_device(std::string* why);

/// Skips the current test, with the reason, when no CUDA device can be used.
#define DRAPE_REQUIRE_CUDA()                                                                  \
    do {                                                                                     \
        std::string why_;                                                                    \
        if (!::drape::cuda_test::have_device(&why_))                                          \
            GTEST_SKIP() << "no usable CUDA device, CUDA test skipped: " << why_;             \
    } while (0)

/// The variant that options() carries (select_variant sets it).
inline CudaVariant& selected_variant() {
    static CudaVariant v = CudaVariant::Auto;
    return v;
}

/// Selects how solvers made afterwards through options() and make_sim issue frames: "launch",
/// "graph", "graph-pdl" or "auto".
inline void select_variant(const std::string& name) {
    const Result<CudaVariant> v = parse_cuda_variant(name);
    ASSERT_TRUE(v.ok()) << v.error();
    selected_variant() = v.value();
}

/// Solver options with the selected variant.
inline SolverOptions options() {
    SolverOptions o;
    o.cuda_variant = selected_variant();
    return o;
}

/// A grid cloth falling onto the sphere and the ground: contact on most particles by frame 40.
inline ClothModel contact_scene(int n, Pins pins = Pins::None) {
    GridSpec g;
    g.nx = n;
    g.ny = n;
    g.spacing = 1.6f / static_cast<float>(n);  // wider than the sphere: drapes over it
    g.height = 2.1f;
    Result<ClothModel> m = build_grid(g);
    EXPECT_TRUE(m.ok()) << m.error();
    ClothModel model = m.take();
    apply_pins(model, pins);
    return model;
}

/// The assets folder: DRAPE_ASSETS_DIR in the environment (a GPU host that runs a build made
/// elsewhere), else the source tree this test was built from.
inline std::string assets_dir() {
    const char* env = std::getenv("DRAPE_ASSETS_DIR");
    return env != nullptr && *env != '\0' ? std::string(env) : std::string(DRAPE_TEST_ASSETS_DIR);
}

/// Creates a simulation (with options()) or fails the test (tile_size 0: the default).
inline std::unique_ptr<Simulation> make_sim(const ClothModel& model, const std::string& backend, SolveMode mode,
                                            const SimParams& params = SimParams{}, int tile_size = 0) {
    auto r = Simulation::create(model, params, backend, mode, options(), -1.0f, tile_size);
    EXPECT_TRUE(r.ok()) << backend << ": " << r.error();
    if (!r.ok()) return nullptr;
    return r.take();
}

}  // namespace cuda_test
}  // namespace drape
