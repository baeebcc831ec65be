// The scene's colliders as one list: the sphere and the ground of SimParams (the user's
// switches, scene keys and CLI flags) become ordinary colliders resolved before the solve, and
// join SimParams::colliders. Every backend, the renderer and the run report read this list;
// ColliderResolve says which stage of the substep a collider acts in.
#pragma once

#include <string>
#include <vector>

#include "drape/collision.h"
#include "drape/params.h"

namespace drape {

/// The scene's sphere (SimParams::sphere): a sphere collider resolved before the solve.
Collider builtin_sphere(const SimParams& p);
/// The scene's ground (SimParams::ground): the plane y = 0 resolved before the solve.
Collider builtin_ground();

/// Every collider of the scene in the order the solver resolves them: the sphere (when on),
/// SimParams::colliders, then the ground (when on). The ground comes last so that a sphere
/// given as a collider resolved before the solve acts in the sphere's place, ahead of it.
std::vector<Collider> scene_colliders(const SimParams& p);

/// The colliders of scene_colliders resolved after the solve (the contact stage's), in list
/// order. Moving and attaching colliders are among these: indices of ColliderAttachment and
/// of the contact stage's items count along this list.
std::vector<Collider> after_solve_colliders(const SimParams& p);

/// A name for each collider of scene_colliders: "Sphere", "Ground", and collider_name (its
/// type and place in SimParams::colliders, "Box_2") for the others.
std::vector<std::string> scene_collider_names(const SimParams& p);

/// "" or why the scene has more colliders resolved before the solve than the integrate holds
/// (tunables.h kMaxIntegrateColliders).
std::string validate_integrate_colliders(const SimParams& p);

}  // namespace drape
