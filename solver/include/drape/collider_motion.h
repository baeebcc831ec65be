// Moving colliders and attachments to them: a collider's pose at a time (ColliderMotion in
// collision.h), checked and evaluated on the host in double precision, and the particles a
// collider holds. Every backend gets the poses from here (per substep, rounded to float once),
// so they all see a collider in the same place at the same substep.
#pragma once

#include <string>
#include <vector>

#include "drape/collision.h"
#include "drape/math.h"

namespace drape {

/// A rigid placement: the point l of the collider's own frame is at center + r l (r's
/// columns: the frame's x, y and z axes in world space).
struct RigidPose {
    double center[3] = {0.0, 0.0, 0.0};  ///< the collider's centre (a capsule's: mid a-b) (m)
    double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  ///< rotation, row-major
};

/// The collider's centre where its fields place it (a capsule's: the midpoint of a-b).
Vec3 collider_center(const Collider& c);

/// Where the collider is at time t (s): its fields' placement for MotionKind::None; moved by
/// velocity * t and turned by angular_velocity * t about its centre for Velocity; the keys
/// interpolated (clamped to the first and last) for Keyframes.
RigidPose collider_pose(const Collider& c, double t);

/// The collider as it stands at time t: its centre, rotation (box, mesh) or ends (capsule)
/// moved to collider_pose(c, t), no motion. What a renderer draws.
Collider collider_at(const Collider& c, double t);

/// collider_at of every collider of the list.
std::vector<Collider> colliders_at(const std::vector<Collider>& colliders, double t);

/// True when any collider of the list moves.
bool any_motion(const std::vector<Collider>& colliders);

/// "" or why the motion and attachment of `c` cannot be used (not finite, keys not ascending,
/// no keys, a centre beyond the scene's bounds, an empty box, a negative distance).
std::string validate_motion(const Collider& c);

/// One particle held by a collider: where it sits in the collider's frame.
struct ColliderAttachment {
    int particle = 0;  ///< the particle (model order)
    int collider = 0;  ///< index into the collider list
    Vec3 local;        ///< its position in the collider's frame at time 0 (ColliderItem axes)
};

/// The particles the colliders' attach regions hold, at positions `start` (where the cloth
/// starts), ascending by particle; a particle in several regions goes to the first collider.
std::vector<ColliderAttachment> collider_attachments(const std::vector<Collider>& colliders,
                                                     const std::vector<Vec3>& start);

}  // namespace drape
