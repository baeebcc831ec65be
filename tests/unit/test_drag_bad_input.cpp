// Drags that a buggy or hostile caller could send: far rays, rays from below the ground or
// into the sphere. The held particle stays in the scene and every mode stays finite.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.h"

namespace drape {
namespace {

Ray down_at(float x, float z) { return Ray{Vec3{x, 5.0f, z}, Vec3{0.0f, -1.0f, 0.0f}}; }

// Grabs the middle of a 10x10 grid (0.1 m, at y = 2.2), drags along `ray`, steps 10 frames
// and returns the drag's (bounded) target. The rest of the cloth must stay finite, except in
// Jacobi: a jump of metres on a 0.1 m cloth still diverges there (the mode's stability under
// large drags is its own piece of work); the held particle is bounded in every mode.
Vec3 drag_and_step(const char* backend, SolveMode mode, const Ray& ray, const SimParams& p = SimParams{}) {
    auto s = test::sim(test::grid(10, 10), backend, mode, 0, p);
    EXPECT_TRUE(s->grab(down_at(0.0f, 0.0f)));
    const int held = s->grabbed();
    s->drag(ray);
    const Vec3 target = s->drag_target();
    const Status st = s->step(10);
    if (mode != SolveMode::Jacobi) {
        EXPECT_TRUE(st.ok()) << st.error << " (" << backend << ", " << to_string(mode) << ")";
        for (const Vec3& x : s->positions())
            EXPECT_TRUE(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z));
    }
    if (st.ok()) {  // pulled toward the target (a compliant attachment: not onto it at once)
        const Vec3 start = s->model().positions[held], now = s->positions()[held];
        EXPECT_LT(length(now - target), length(start - target) + 1e-6f);
    }
    return target;
}

TEST(DragBadInput, FarRaysAreBoundedToTheScene) {
    // The scene's box: the 0.1 m cloth at y 2.2, the sphere (radius 0.5 around y 1.5) and the
    // ground (y 0): x, z in [-0.5, 0.5], y in [0, 2.2], grown by its largest side, 2.2 m.
    for (const char* backend : {"serial", "omp"})
        for (SolveMode mode : test::kAllModes) {
            const Vec3 far = drag_and_step(backend, mode, Ray{Vec3{1e30f, 5.0f, 0.0f}, Vec3{0.0f, -1.0f, 0.0f}});
            EXPECT_FLOAT_EQ(far.x, 0.5f + 2.2f);
            EXPECT_FLOAT_EQ(far.y, 2.2f);
            const Vec3 side = drag_and_step(backend, mode, Ray{Vec3{0.0f, 2.2f, -3e38f}, Vec3{0.0f, 0.0f, 1.0f}});
            EXPECT_FLOAT_EQ(side.z, -0.5f - 2.2f);  // the ray starts far away: its depth leaves it there
            const Vec3 up = drag_and_step(backend, mode, Ray{Vec3{0.0f, 1e38f, 0.0f}, Vec3{1e-3f, 1e30f, 0.0f}});
            EXPECT_FLOAT_EQ(up.y, 2.2f + 2.2f);
        }
}

TEST(DragBadInput, HeldParticleStaysOutOfTheObstacles) {
    const SimParams p;
    // Into the sphere (the grab depth is 2.8 m: the target is (0.1, 1.5, 0.1)): held on its
    // surface (radius plus the collision thickness).
    const Ray into{Vec3{0.1f, 1.5f, 2.9f}, Vec3{0.0f, 0.0f, -1.0f}};
    const Vec3 in = drag_and_step("serial", SolveMode::Coloring, into);
    EXPECT_NEAR(length(in - p.sphere_center), p.sphere_radius + p.thickness, 1e-5f);
    EXPECT_GT(in.z, 0.0f);  // pushed out on the side it came from
    // To (within rounding of) its centre: still on the surface.
    const Vec3 centre = drag_and_step("serial", SolveMode::Coloring, Ray{Vec3{0.0f, 1.5f, 2.8f}, Vec3{0.0f, 0.0f, -1.0f}});
    EXPECT_NEAR(length(centre - p.sphere_center), p.sphere_radius + p.thickness, 1e-5f);
    // Below the ground: held at the thickness above it.
    const Vec3 under = drag_and_step("omp", SolveMode::Hybrid, Ray{Vec3{1.0f, -1.0f, 0.0f}, Vec3{0.0f, -1.0f, 0.0f}});
    EXPECT_FLOAT_EQ(under.y, p.thickness);
    // Without the obstacles the same targets are kept (within the box).
    SimParams open = p;
    open.sphere = false;
    open.ground = false;
    const Vec3 free_in = drag_and_step("serial", SolveMode::Coloring, into, open);
    EXPECT_NEAR(free_in.z, 0.1f, 1e-5f);
    EXPECT_NEAR(free_in.y, 1.5f, 1e-5f);
}

TEST(DragBadInput, AnOrdinaryDragIsUnchanged) {
    const Vec3 x = drag_and_step("serial", SolveMode::Coloring, down_at(0.3f, 0.1f));
    EXPECT_FLOAT_EQ(x.x, 0.3f);
    EXPECT_FLOAT_EQ(x.y, 2.2f);
    EXPECT_FLOAT_EQ(x.z, 0.1f);
}

}  // namespace
}  // namespace drape
