// The scene-file keys: the parameter table's (scene_keys.h), and the colliders' fields.
#include "scene_keys.h"

namespace drape::scene_keys {

const std::vector<Key>& keys() { return param_table(); }

const Key* find_key(const std::string& name) { return find_param(name); }

// True when `prefix` names a group of keys ("sphere" for "sphere.radius").
bool is_group(const std::string& prefix) {
    for (const Key& k : keys())
        if (std::string(k.key).rfind(prefix + ".", 0) == 0) return true;
    return false;
}

std::vector<std::pair<const char*, FieldRef>> collider_fields(Collider& c) {
    switch (c.type) {
        case ColliderType::Sphere: return {{"center", &c.center}, {"radius", &c.radius}};
        case ColliderType::Box:
            return {{"center", &c.center}, {"half_extents", &c.half_extents}, {"rotation", &c.rotation_deg}};
        case ColliderType::Capsule: return {{"a", &c.a}, {"b", &c.b}, {"radius", &c.radius}};
        case ColliderType::Mesh:
            return {{"file", &c.mesh_file}, {"center", &c.center}, {"rotation", &c.rotation_deg},
                    {"scale", &c.mesh_scale}};
        case ColliderType::Plane: return {{"center", &c.center}};  // its y is the height
    }
    return {};
}

}  // namespace drape::scene_keys
