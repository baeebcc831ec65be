// Small builders shared by the core tests.
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "drape/scene.h"
#include "drape/simulation.h"

namespace drape::test {

/// A grid cloth (asserting the build succeeds).
inline ClothModel grid(int nx, int ny, float height = 2.2f) {
    GridSpec s;
    s.nx = nx;
    s.ny = ny;
    s.height = height;
    Result<ClothModel> m = build_grid(s);
    EXPECT_TRUE(m.ok()) << m.error();
    return m.take();
}

/// A simulation of `model` with default (seed) parameters.
inline std::unique_ptr<Simulation> sim(ClothModel model, const std::string& backend, SolveMode mode,
                                       int threads = 0, SimParams params = SimParams{},
                                       float hybrid_fraction = -1.0f) {
    SolverOptions o;
    o.threads = threads;
    auto r = Simulation::create(std::move(model), params, backend, mode, o, hybrid_fraction);
    EXPECT_TRUE(r.ok()) << r.error();
    return r.take();
}

/// Every mode the solver offers (solve_modes(), so a new mode is tested wherever modes are).
inline const std::vector<SolveMode>& kAllModes = solve_modes();

}  // namespace drape::test
