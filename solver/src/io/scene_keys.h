// The one table of scene-file keys (scene_keys.cpp), shared by the reader (scene_file.cpp)
// and the writer (scene_file_write.cpp): a key is read and written by the same entry.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "drape/scene.h"

namespace drape::scene_keys {

/// A file path (a mesh): written relative to the scene file, read relative to it.
struct Path {
    std::string* path;  ///< the SceneDesc's field
};
/// The self-collision radius: a number > 0 (m), or "auto" for 0 (from the cloth's edges).
struct Radius {
    float* value;  ///< SimParams::collision_radius
};
/// The colliders: an array of objects, each its "type" and that type's fields.
struct Colliders {
    std::vector<Collider>* list;  ///< SimParams::colliders
};
/// The pins: "none", "corners", or a list of particle indices (Pins::Listed and the list).
struct PinsRef {
    Pins* pins;              ///< SceneDesc::pins
    std::vector<int>* list;  ///< SceneDesc::pin_list
};
/// Where a key's value lives in a SceneDesc; its type says how the value is read and written.
using Ref = std::variant<float*, int*, bool*, Vec3*, std::string*, Path, SolveMode*, PinsRef, GridSpec*, Radius,
                         Colliders>;
/// Which cloths a key is written for (read for any; a grid's keys never describe a mesh).
enum class Cloth { Any, Grid, Mesh };
/// One key of the file.
struct Key {
    const char* name;          ///< dotted: "sphere.radius" is {"sphere": {"radius": ...}}
    Ref (*ref)(SceneDesc& s);  ///< the value it sets
    Cloth cloth = Cloth::Any;  ///< written for grids, meshes or both
};

/// Every key a scene has, in file order.
const std::vector<Key>& keys();

/// The key of that dotted name, or null.
const Key* find_key(const std::string& name);

/// True when `prefix` names a group of keys ("sphere" for "sphere.radius").
bool is_group(const std::string& prefix);

/// Where one field of a collider lives; its type says how it is read and written.
using FieldRef = std::variant<float*, Vec3*, std::string*>;

/// The fields a collider of c's type has in a file, in file order (after "type"). A mesh's
/// "file" is a path like cloth.mesh; its "center" is where the file's origin goes.
std::vector<std::pair<const char*, FieldRef>> collider_fields(Collider& c);

}  // namespace drape::scene_keys
