// The scene-file keys, shared by the reader (scene_file.cpp) and the writer
// (scene_file_write.cpp): the parameter table's entries (drape/param_table.h), so a key is read
// and written by the same entry, and named as its option and its checks name it.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "drape/param_table.h"

namespace drape::scene_keys {

using Ref = ParamRef;
using Path = ParamPath;
using Radius = ParamRadius;
using Colliders = ParamColliders;
using PinsRef = ParamPins;
using Cloth = ParamCloth;
/// One key of the file: a parameter of the table.
using Key = ParamSpec;

/// Every key a scene has, in file order (param_table()).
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
