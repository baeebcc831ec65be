// The colliders' surfaces (drape/collider_surface.h, which the exporters write too) as the
// renderer's interleaved vertex arrays, for drawing and framing: no GL here.
#pragma once

#include <vector>

#include "drape/collision.h"
#include "render/camera.h"

namespace drape {

/// Appends the collider's surface: `verts` gets x y z nx ny nz per vertex (world space, outward
/// normals; flat per face for boxes and meshes, smooth for spheres and capsules), `indices`
/// its triangles (indices into all of `verts`, counter-clockwise seen from outside).
void append_collider_surface(const Collider& c, std::vector<float>& verts, std::vector<unsigned>& indices);

/// The bounding box of the surface append_collider_surface draws.
Box collider_bounds(const Collider& c);

/// How much of an endless motion (MotionKind::Velocity) the start view frames (s): the first
/// seconds a new user watches, not wherever the collider will have drifted to.
constexpr double kFramedVelocitySeconds = 2.0;
/// Poses sampled along a motion for its bounds: keys a few tenths of a second apart in a
/// scene of seconds, so the box between samples strays by millimetres.
constexpr int kFramedMotionSamples = 48;

/// The bounding box of the collider over its motion (collider_bounds where it does not move):
/// its keys' span, or kFramedVelocitySeconds of a constant velocity, sampled. The start view
/// frames this, so a collider that moves stays in the picture (assets/scenes/box_carry.json).
Box collider_path_bounds(const Collider& c);

/// True when the two colliders have the same shape and place (what drawing depends on).
bool same_surface(const Collider& a, const Collider& b);

}  // namespace drape
