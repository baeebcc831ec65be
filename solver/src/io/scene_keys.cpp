// The scene-file keys: one line per SceneDesc or SimParams field (scene_keys.h).
#include "io/scene_keys.h"

namespace drape::scene_keys {

namespace {

constexpr int kStretch = static_cast<int>(ConstraintType::Stretch);
constexpr int kShear = static_cast<int>(ConstraintType::Shear);
constexpr int kBending = static_cast<int>(ConstraintType::Bending);

// Every key a scene has, in file order. A new SceneDesc or SimParams field is one line here.
const std::vector<Key> kKeys = {
    {"cloth.grid", [](SceneDesc& s) -> Ref { return &s.grid; }, Cloth::Grid},
    {"cloth.mesh", [](SceneDesc& s) -> Ref { return Path{&s.mesh_path}; }, Cloth::Mesh},
    {"cloth.spacing", [](SceneDesc& s) -> Ref { return &s.grid.spacing; }, Cloth::Grid},
    {"cloth.height", [](SceneDesc& s) -> Ref { return &s.grid.height; }},
    {"cloth.mesh_width", [](SceneDesc& s) -> Ref { return &s.mesh_width; }, Cloth::Mesh},
    {"cloth.pins", [](SceneDesc& s) -> Ref { return PinsRef{&s.pins, &s.pin_list}; }},
    {"cloth.folds", [](SceneDesc& s) -> Ref { return &s.fold.folds; }},
    {"cloth.fold_gap", [](SceneDesc& s) -> Ref { return &s.fold.gap; }},
    {"cloth.copies", [](SceneDesc& s) -> Ref { return &s.copies.count; }},
    {"cloth.copy_offset", [](SceneDesc& s) -> Ref { return &s.copies.offset; }},
    {"cloth.copy_turn", [](SceneDesc& s) -> Ref { return &s.copies.turn_deg; }},
    {"sphere.on", [](SceneDesc& s) -> Ref { return &s.params.sphere; }},
    {"sphere.center", [](SceneDesc& s) -> Ref { return &s.params.sphere_center; }},
    {"sphere.radius", [](SceneDesc& s) -> Ref { return &s.params.sphere_radius; }},
    {"ground.on", [](SceneDesc& s) -> Ref { return &s.params.ground; }},
    {"colliders", [](SceneDesc& s) -> Ref { return Colliders{&s.params.colliders}; }},
    {"gravity", [](SceneDesc& s) -> Ref { return &s.params.gravity; }},
    {"compliance.stretch", [](SceneDesc& s) -> Ref { return &s.params.compliance[kStretch]; }},
    {"compliance.shear", [](SceneDesc& s) -> Ref { return &s.params.compliance[kShear]; }},
    {"compliance.bending", [](SceneDesc& s) -> Ref { return &s.params.compliance[kBending]; }},
    {"contact.friction", [](SceneDesc& s) -> Ref { return &s.params.friction; }},
    {"contact.thickness", [](SceneDesc& s) -> Ref { return &s.params.thickness; }},
    {"contact.self_collision", [](SceneDesc& s) -> Ref { return &s.params.self_collision; }},
    {"contact.collision_radius", [](SceneDesc& s) -> Ref { return Radius{&s.params.collision_radius}; }},
    {"air.on", [](SceneDesc& s) -> Ref { return &s.params.air.on; }},
    {"air.wind", [](SceneDesc& s) -> Ref { return &s.params.air.wind; }},
    {"air.gust", [](SceneDesc& s) -> Ref { return &s.params.air.gust; }},
    {"air.gust_period", [](SceneDesc& s) -> Ref { return &s.params.air.gust_period; }},
    {"air.gust_seed", [](SceneDesc& s) -> Ref { return &s.params.air.seed; }},
    {"air.drag", [](SceneDesc& s) -> Ref { return &s.params.air.drag; }},
    {"air.lift", [](SceneDesc& s) -> Ref { return &s.params.air.lift; }},
    {"air.density", [](SceneDesc& s) -> Ref { return &s.params.air.density; }},
    {"air.cloth_density", [](SceneDesc& s) -> Ref { return &s.params.air.cloth_density; }},
    {"tear.strain", [](SceneDesc& s) -> Ref { return &s.params.tear_strain; }},
    {"step.frame_dt", [](SceneDesc& s) -> Ref { return &s.params.frame_dt; }},
    {"step.substeps", [](SceneDesc& s) -> Ref { return &s.params.substeps; }},
    {"solve.mode", [](SceneDesc& s) -> Ref { return &s.solve.mode; }},
    {"solve.backend", [](SceneDesc& s) -> Ref { return &s.solve.backend; }},
    {"solve.jacobi_scale", [](SceneDesc& s) -> Ref { return &s.params.jacobi_scale; }},
    {"solve.hybrid_fraction", [](SceneDesc& s) -> Ref { return &s.solve.hybrid_fraction; }},
    {"solve.tile_size", [](SceneDesc& s) -> Ref { return &s.solve.tile_size; }},
    {"solve.tethers", [](SceneDesc& s) -> Ref { return &s.params.tethers; }},
};

}  // namespace

const std::vector<Key>& keys() { return kKeys; }

const Key* find_key(const std::string& name) {
    for (const Key& k : kKeys)
        if (name == k.name) return &k;
    return nullptr;
}

// True when `prefix` names a group of keys ("sphere" for "sphere.radius").
bool is_group(const std::string& prefix) {
    for (const Key& k : kKeys)
        if (std::string(k.name).rfind(prefix + ".", 0) == 0) return true;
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
