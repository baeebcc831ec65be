// A collider's "motion" and "attach" in scene files (read by scene_file.cpp, written by
// scene_file_write.cpp from the same names):
//   "motion": {"velocity": [x, y, z], "angular_velocity": [x, y, z]}   m/s, degrees/s
//   "motion": {"keys": [{"time": s, "center": [x, y, z], "rotation": [x, y, z]}, ...],
//              "interpolation": "linear" | "smooth"}
//   "attach": {"min": [x, y, z], "max": [x, y, z]} | {"within": m}
#pragma once

#include <nlohmann/json.hpp>

#include "drape/collision.h"
#include "drape/result.h"

namespace drape::scene_motion {

/// Reads a "motion" object into c.motion (a key's rotation defaults to c's own, a box's or
/// mesh's; read after c's other fields). Fails with the problem, naming the field.
Status read_motion(const nlohmann::json& v, Collider& c);
/// Reads an "attach" object into c.attach. Fails with the problem, naming the field.
Status read_attach(const nlohmann::json& v, Collider& c);
/// The "motion" object of m (write only when m.kind is not None).
nlohmann::ordered_json motion_json(const ColliderMotion& m, nlohmann::ordered_json (*vec3)(Vec3),
                                   nlohmann::ordered_json (*number)(float));
/// The "attach" object of a (write only when a.region is not None).
nlohmann::ordered_json attach_json(const ColliderAttach& a, nlohmann::ordered_json (*vec3)(Vec3),
                                   nlohmann::ordered_json (*number)(float));

}  // namespace drape::scene_motion
