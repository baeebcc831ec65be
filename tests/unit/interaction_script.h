// One script of user actions (pins set and cleared, a drag pulled and released, mode switches),
// shared by the tests that replay it on two simulations and compare their bits
// (test_interaction.cpp on the CPU backends, test_cuda_meshes.cpp on cuda against serial).
#pragma once

#include <gtest/gtest.h>

#include "drape/math.h"
#include "drape/cloth_spec.h"
#include "drape/simulation.h"

namespace drape::interaction_script {

/// A 30 x 30 grid, 1.6 m wide, at 2.1 m: wider than the default sphere, so it drapes over it.
inline ClothModel draped_cloth() {
    GridSpec g;
    g.nx = g.ny = 30;
    g.spacing = 1.6f / 30.0f;
    g.height = 2.1f;
    return build_grid(g).take();
}

/// Two corners pinned, the middle grabbed from above and pulled up and sideways for six
/// frames, released, one pin let go, then Jacobi, tiled and hybrid five frames each.
inline void interact(Simulation& s) {
    const int n = static_cast<int>(s.model().num_particles());
    s.set_pinned(0, true);
    s.set_pinned(n - 1, true);
    ASSERT_TRUE(s.step(5).ok());
    const Vec3 mid = s.positions()[n / 2];
    ASSERT_TRUE(s.grab(Ray{Vec3{mid.x, mid.y + 2.0f, mid.z}, Vec3{0.0f, -1.0f, 0.0f}}));
    for (int k = 1; k <= 6; ++k) {
        s.drag(Ray{Vec3{mid.x + 0.05f * k, mid.y + 2.0f + 0.04f * k, mid.z}, Vec3{0.0f, -1.0f, 0.0f}});
        ASSERT_TRUE(s.step(1).ok());
    }
    s.release();
    s.set_pinned(0, false);
    s.set_mode(SolveMode::Jacobi);
    ASSERT_TRUE(s.step(5).ok());
    s.set_mode(SolveMode::Tiled);
    ASSERT_TRUE(s.step(5).ok());
    s.set_mode(SolveMode::Hybrid);
    ASSERT_TRUE(s.step(5).ok());
}

}  // namespace drape::interaction_script
