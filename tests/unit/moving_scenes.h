// Scenes with moving colliders and attachments, shared by the CPU tests
// (test_moving_colliders.cpp, test_collider_carry.cpp), the CUDA ones (test_cuda_moving.cpp) and
// the viewer's (tests/ui/collider_carry_tests.cpp).
#pragma once

#include <string>

#include "drape/collision.h"
#include "drape/params.h"
#include "drape/scene.h"

namespace drape::moving_scenes {

/// A square grid cloth of n x n cells of `spacing`, centred on (0, height, 0).
inline ClothModel flat_cloth(int n, float spacing, float height) {
    GridSpec g;
    g.nx = n;
    g.ny = n;
    g.spacing = spacing;
    g.height = height;
    return build_grid(g).take();
}

/// Box speed of carry_params (m/s along x).
constexpr float kBoxSpeed = 0.3f;

/// A 0.8 m box, its top at y = 0.6, sliding along x at kBoxSpeed; no sphere, no ground. A
/// cloth of 12 x 12 cells of 5 cm laid 1 cm above it (flat_cloth(12, 0.05f, 0.61f)) rests on it.
inline SimParams carry_params() {
    SimParams p;
    p.sphere = false;
    p.ground = false;
    Collider box = box_collider(Vec3{0.0f, 0.5f, 0.0f}, Vec3{0.4f, 0.1f, 0.4f});
    box.motion.kind = MotionKind::Velocity;
    box.motion.velocity = Vec3{kBoxSpeed, 0.0f, 0.0f};
    p.colliders.push_back(box);
    return p;
}

/// Bar height at the end of lift_params' motion (m).
constexpr float kLiftTop = 1.5f;

/// A thin bar (capsule along x) at the edge z = -0.3 of a 0.6 m cloth at y = 1
/// (flat_cloth(12, 0.05f, 1.0f)) holding the particles within 2 cm of it, keyed from y = 1 at
/// t = 0 to kLiftTop at t = 1 s (smooth); no sphere, no ground: the cloth hangs from it.
inline SimParams lift_params() {
    SimParams p;
    p.sphere = false;
    p.ground = false;
    Collider bar = capsule_collider(Vec3{-0.35f, 1.0f, -0.3f}, Vec3{0.35f, 1.0f, -0.3f}, 0.01f);
    bar.motion.kind = MotionKind::Keyframes;
    bar.motion.smooth = true;
    bar.motion.keys = {MotionKey{0.0f, Vec3{0.0f, 1.0f, -0.3f}, Vec3{}},
                       MotionKey{1.0f, Vec3{0.0f, kLiftTop, -0.3f}, Vec3{}}};
    bar.attach.region = ColliderAttach::Region::Within;
    bar.attach.within = 0.02f;
    p.colliders.push_back(bar);
    return p;
}

/// Everything at once, for bitwise comparisons: a spinning, sliding box under the cloth, a
/// keyed, turning bar holding one edge, a still sphere, self-collision on.
inline SimParams mixed_params() {
    SimParams p = carry_params();
    p.colliders[0].motion.angular_velocity_deg = Vec3{0.0f, 40.0f, 5.0f};
    p.colliders[0].rotation_deg = Vec3{0.0f, 10.0f, 0.0f};
    Collider bar = lift_params().colliders[0];
    bar.a.y = bar.b.y = 0.61f;
    bar.motion.smooth = false;
    bar.motion.keys = {MotionKey{0.0f, Vec3{0.0f, 0.61f, -0.3f}, Vec3{}},
                       MotionKey{0.3f, Vec3{0.1f, 0.9f, -0.3f}, Vec3{0.0f, 20.0f, 0.0f}},
                       MotionKey{0.6f, Vec3{0.0f, 1.0f, -0.2f}, Vec3{10.0f, 0.0f, 0.0f}}};
    p.colliders.push_back(bar);
    p.colliders.push_back(sphere_collider(Vec3{0.3f, 0.3f, 0.3f}, 0.1f));
    p.self_collision = true;
    return p;
}

/// A 0.5 m cloth (25 x 25 cells of 2 cm) dropped 5 cm onto a still 0.6 m box, no sphere
/// (assets/scenes/box_carry.json with the box still): the collider carried by hand.
inline SceneDesc box_rest_scene(const std::string& backend = "serial", int threads = 0) {
    SceneDesc d;
    d.grid.nx = d.grid.ny = 25;
    d.grid.spacing = 0.02f;
    d.grid.height = 0.65f;
    d.params.sphere = false;
    d.params.friction = 0.4f;
    d.params.thickness = 0.005f;
    d.params.colliders.push_back(box_collider(Vec3{0.0f, 0.5f, 0.0f}, Vec3{0.3f, 0.1f, 0.3f}));
    d.solve.mode = SolveMode::Coloring;
    d.solve.backend = backend;
    d.solve.options.threads = threads;
    return d;
}

}  // namespace drape::moving_scenes
