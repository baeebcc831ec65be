// Scene files (JSON, nlohmann-json): one table of keys, read and written by the same entries.
#include "drape/scene_file.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <set>
#include <variant>

#include <nlohmann/json.hpp>

#include "drape/atomic_file.h"
#include "drape/printable.h"
#include "io/read_file.h"

namespace drape {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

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
/// Where a key's value lives in a SceneDesc; its type says how the value is read and written.
using Ref = std::variant<float*, int*, bool*, Vec3*, std::string*, Path, SolveMode*, Pins*, GridSpec*, Radius,
                         Colliders>;
/// Which cloths a key is written for (read for any; a grid's keys never describe a mesh).
enum class Cloth { Any, Grid, Mesh };
/// One key of the file.
struct Key {
    const char* name;          ///< dotted: "sphere.radius" is {"sphere": {"radius": ...}}
    Ref (*ref)(SceneDesc& s);  ///< the value it sets
    Cloth cloth = Cloth::Any;  ///< written for grids, meshes or both
};

constexpr int kStretch = static_cast<int>(ConstraintType::Stretch);
constexpr int kShear = static_cast<int>(ConstraintType::Shear);
constexpr int kBending = static_cast<int>(ConstraintType::Bending);

// Every key a scene has, in file order. A new SceneDesc or SimParams field is one line here.
const Key kKeys[] = {
    {"cloth.grid", [](SceneDesc& s) -> Ref { return &s.grid; }, Cloth::Grid},
    {"cloth.mesh", [](SceneDesc& s) -> Ref { return Path{&s.mesh_path}; }, Cloth::Mesh},
    {"cloth.spacing", [](SceneDesc& s) -> Ref { return &s.grid.spacing; }, Cloth::Grid},
    {"cloth.height", [](SceneDesc& s) -> Ref { return &s.grid.height; }},
    {"cloth.mesh_width", [](SceneDesc& s) -> Ref { return &s.mesh_width; }, Cloth::Mesh},
    {"cloth.pins", [](SceneDesc& s) -> Ref { return &s.pins; }},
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
    {"step.frame_dt", [](SceneDesc& s) -> Ref { return &s.params.frame_dt; }},
    {"step.substeps", [](SceneDesc& s) -> Ref { return &s.params.substeps; }},
    {"solve.mode", [](SceneDesc& s) -> Ref { return &s.solve.mode; }},
    {"solve.backend", [](SceneDesc& s) -> Ref { return &s.solve.backend; }},
    {"solve.jacobi_scale", [](SceneDesc& s) -> Ref { return &s.params.jacobi_scale; }},
    {"solve.hybrid_fraction", [](SceneDesc& s) -> Ref { return &s.solve.hybrid_fraction; }},
};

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

Status read_float(const json& v, float& out) {
    if (!v.is_number()) return Status::failure("must be a number");
    const double d = v.get<double>();
    if (!(std::fabs(d) <= FLT_MAX)) return Status::failure("is out of the float range");
    out = static_cast<float>(d);
    return Status::success();
}

Status read_int(const json& v, int& out, const char* what = "a whole number") {
    if (!v.is_number_integer()) return Status::failure(std::string("must be ") + what);
    if (v.is_number_unsigned() ? v.get<unsigned long long>() > INT_MAX
                               : v.get<long long>() > INT_MAX || v.get<long long>() < INT_MIN)
        return Status::failure("is out of range");
    out = static_cast<int>(v.get<long long>());
    return Status::success();
}

Status read_vec3(const json& v, Vec3& out) {
    if (!v.is_array() || v.size() != 3) return Status::failure("must be [x, y, z]");
    float c[3];
    for (int i = 0; i < 3; ++i) {
        Status s = read_float(v[i], c[i]);
        if (!s.ok()) return Status::failure("must be [x, y, z] with numbers in the float range");
    }
    out = Vec3{c[0], c[1], c[2]};
    return Status::success();
}

Status read_grid(const json& v, GridSpec& g) {
    const char* what = "must be [NX, NY] (cells, whole numbers >= 1) or N";
    if (v.is_array() && v.size() == 2)
        return read_int(v[0], g.nx, what).ok() && read_int(v[1], g.ny, what).ok() ? Status::success()
                                                                                    : Status::failure(what);
    if (read_int(v, g.nx, what).ok()) {
        g.ny = g.nx;
        return Status::success();
    }
    return Status::failure(what);
}

Status read_string(const json& v, std::string& out) {
    if (!v.is_string()) return Status::failure("must be a string");
    out = v.get<std::string>();
    return out.empty() ? Status::failure("must not be empty") : Status::success();
}

Status read_radius(const json& v, float& out) {
    const char* what = "must be \"auto\" or a number > 0 (m)";
    if (v.is_string()) {
        if (v.get<std::string>() != "auto") return Status::failure(what);
        out = 0.0f;
        return Status::success();
    }
    float r = 0.0f;
    if (!read_float(v, r).ok() || !(r > 0.0f)) return Status::failure(what);
    out = r;
    return Status::success();
}

/// Where one field of a collider lives; its type says how it is read and written.
using FieldRef = std::variant<float*, Vec3*, std::string*>;

// The fields a collider of c's type has in a file, in file order (after "type"). A mesh's
// "file" is a path like cloth.mesh; its "center" is where the file's origin goes.
std::vector<std::pair<const char*, FieldRef>> collider_fields(Collider& c) {
    switch (c.type) {
        case ColliderType::Sphere: return {{"center", &c.center}, {"radius", &c.radius}};
        case ColliderType::Box:
            return {{"center", &c.center}, {"half_extents", &c.half_extents}, {"rotation", &c.rotation_deg}};
        case ColliderType::Capsule: return {{"a", &c.a}, {"b", &c.b}, {"radius", &c.radius}};
        case ColliderType::Mesh:
            return {{"file", &c.mesh_file}, {"center", &c.center}, {"rotation", &c.rotation_deg},
                    {"scale", &c.mesh_scale}};
    }
    return {};
}

// One collider object; absent fields keep a fresh Collider's values. Fails with the problem.
Status read_collider(const json& v, Collider& out) {
    if (!v.is_object()) return Status::failure("must be an object {\"type\": ..., ...}");
    const auto type = v.find("type");
    if (type == v.end()) return Status::failure("has no \"type\" (sphere, box, capsule or mesh)");
    std::string name;
    if (!read_string(*type, name).ok()) return Status::failure("type: must be a string");
    Result<ColliderType> t = parse_collider_type(name);
    if (!t) return Status::failure("type: " + printable(t.error(), 200));
    Collider c;
    c.type = t.value();
    auto fields = collider_fields(c);
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (it.key() == "type") continue;
        auto f = std::find_if(fields.begin(), fields.end(), [&](const auto& e) { return it.key() == e.first; });
        if (f == fields.end()) {
            std::string names;
            for (const auto& e : fields) names += std::string(names.empty() ? "" : ", ") + e.first;
            return Status::failure("unknown field " + drape::quoted(it.key(), 64) + " (a " + name + " has " + names + ")");
        }
        const FieldRef& ref = f->second;
        Status st = std::holds_alternative<float*>(ref)  ? read_float(it.value(), *std::get<float*>(ref))
                    : std::holds_alternative<Vec3*>(ref) ? read_vec3(it.value(), *std::get<Vec3*>(ref))
                                                         : read_string(it.value(), *std::get<std::string*>(ref));
        if (!st.ok()) return Status::failure(it.key() + ": " + st.error);
    }
    if (c.type == ColliderType::Mesh && c.mesh_file.empty()) return Status::failure("a mesh needs its \"file\"");
    out = c;
    return Status::success();
}

Status read_colliders(const json& v, std::vector<Collider>& out) {
    if (!v.is_array()) return Status::failure("must be an array of colliders [{\"type\": ...}, ...]");
    std::vector<Collider> list(v.size());
    for (size_t k = 0; k < v.size(); ++k) {
        Status st = read_collider(v[k], list[k]);
        if (!st.ok()) return Status::failure("collider " + std::to_string(k + 1) + ": " + st.error);
    }
    out = std::move(list);
    return Status::success();
}

// Reads `v` into the key's place in `s`; fails with the problem (without the key's name).
Status set_value(SceneDesc& s, const Key& key, const json& v) {
    Ref ref = key.ref(s);
    if (auto* f = std::get_if<float*>(&ref)) return read_float(v, **f);
    if (auto* r = std::get_if<Radius>(&ref)) return read_radius(v, *r->value);
    if (auto* c = std::get_if<Colliders>(&ref)) return read_colliders(v, *c->list);
    if (auto* i = std::get_if<int*>(&ref)) return read_int(v, **i);
    if (auto* b = std::get_if<bool*>(&ref)) {
        if (!v.is_boolean()) return Status::failure("must be true or false");
        **b = v.get<bool>();
        return Status::success();
    }
    if (auto* p = std::get_if<Vec3*>(&ref)) return read_vec3(v, **p);
    if (auto* g = std::get_if<GridSpec*>(&ref)) {
        Status st = read_grid(v, **g);
        if (st.ok()) s.mesh_path.clear();  // a grid replaces the base's mesh
        return st;
    }
    std::string text;
    Status st = read_string(v, text);
    if (!st.ok()) return st;
    if (auto* str = std::get_if<std::string*>(&ref)) {
        **str = text;
        return Status::success();
    }
    if (auto* path = std::get_if<Path>(&ref)) {
        *path->path = text;
        return Status::success();
    }
    if (auto* m = std::get_if<SolveMode*>(&ref)) {
        Result<SolveMode> mode = parse_mode(text);
        if (!mode) return Status::failure("unknown mode " + drape::quoted(text) + " (choose " + mode_choices() + ")");
        **m = mode.value();
        return Status::success();
    }
    Result<Pins> pins = parse_pins(text);
    if (!pins) return Status::failure(pins.error());
    *std::get<Pins*>(ref) = pins.value();
    return Status::success();
}

// The leaves of the document by dotted key; fails on an unknown key or a group that is not an
// object.
Status collect(const json& obj, const std::string& prefix, std::vector<std::pair<const Key*, json>>& out) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
        if (const Key* k = find_key(name)) {
            out.emplace_back(k, it.value());
        } else if (is_group(name)) {
            if (!it.value().is_object()) return Status::failure(name + ": must be an object of keys");
            Status s = collect(it.value(), name, out);
            if (!s.ok()) return s;
        } else {
            return Status::failure("unknown key " + drape::quoted(name, 64));
        }
    }
    return Status::success();
}

// Parses JSON (comments allowed), refusing repeated keys (JSON readers differ on which wins)
// and nesting deeper than kMaxSceneFileNesting. The parser itself does not recurse; values
// nested deeper are dropped as they are read (their objects never get an object_end event),
// so nothing deep is ever built.
Result<json> parse_json(const std::string& text) {
    using Event = json::parse_event_t;
    std::vector<std::set<std::string>> open;
    std::string repeated;
    bool too_deep = false;
    json::parser_callback_t note_keys = [&](int depth, Event event, json& parsed) {
        if (event == Event::object_start || event == Event::array_start) {
            too_deep = too_deep || depth >= kMaxSceneFileNesting;
            if (too_deep) return false;
        }
        if (event == Event::object_start) open.emplace_back();
        if (event == Event::object_end && !open.empty()) open.pop_back();
        if (event == Event::key && depth <= kMaxSceneFileNesting && !open.empty() && parsed.is_string() &&
            !open.back().insert(parsed.get<std::string>()).second && repeated.empty())
            repeated = parsed.get<std::string>();
        return true;
    };
    try {
        json doc = json::parse(text, note_keys, true, true);
        if (too_deep)
            return Result<json>::failure("nested deeper than " + std::to_string(kMaxSceneFileNesting) +
                                         " levels (a scene file has 4: the file, a group or the colliders, a collider, an array)");
        if (!repeated.empty()) return Result<json>::failure("key " + drape::quoted(repeated, 64) + " appears twice");
        if (!doc.is_object()) return Result<json>::failure("a scene file is a JSON object { ... }");
        return doc;
    } catch (const json::exception& e) {
        std::string what = e.what();  // "[json.exception.parse_error.101] parse error at ..."
        const size_t cut = what.find("] ");
        return Result<json>::failure("not JSON: " + printable(cut == std::string::npos ? what : what.substr(cut + 2), 200));
    }
}

}  // namespace

std::vector<std::string> list_scene_files(const std::string& dir) {
    namespace fs = std::filesystem;
    std::vector<std::string> out;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().extension() == ".json" && it->is_regular_file(ec)) out.push_back(it->path().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::string> scene_file_keys() {
    std::vector<std::string> names;
    for (const Key& k : kKeys) names.push_back(k.name);
    return names;
}

Result<SceneDesc> parse_scene_file(const std::string& text, const SceneDesc& base, std::vector<std::string>* keys) {
    using R = Result<SceneDesc>;
    Result<json> doc = parse_json(text);
    if (!doc) return R::failure(doc.error());
    std::vector<std::pair<const Key*, json>> values;
    Status st = collect(doc.value(), "", values);
    if (!st.ok()) return R::failure(st.error);
    std::vector<SceneSetting> settings;
    bool grid = false, mesh = false;
    for (const auto& entry : values) {
        const Key* key = entry.first;  // named, not bound: lambdas capture variables only (C++17)
        const json& value = entry.second;
        SceneDesc scratch = base;
        Status read = set_value(scratch, *key, value);
        if (!read.ok()) return R::failure(std::string(key->name) + ": " + read.error);
        grid |= std::holds_alternative<GridSpec*>(key->ref(scratch));
        mesh |= std::string(key->name) == "cloth.mesh";
        settings.push_back({key->name, [key, value](SceneDesc& s) { set_value(s, *key, value); }});
        if (keys) keys->push_back(key->name);
    }
    if (grid && mesh) return R::failure("cloth.grid and cloth.mesh exclude each other");
    return apply_settings(base, settings);
}

Result<SceneDesc> load_scene_file(const std::string& path, const SceneDesc& base, std::vector<std::string>* keys) {
    using R = Result<SceneDesc>;
    const std::string name = printable(path, 200);
    std::string text;
    const std::string why = read_regular_file(path, kMaxSceneFileBytes, &text);
    if (!why.empty()) return R::failure(name + ": " + why);
    std::vector<std::string> set;
    R scene = parse_scene_file(text, base, &set);
    if (!scene) return R::failure(name + ": " + scene.error());
    namespace fs = std::filesystem;
    SceneDesc& s = scene.value();
    auto beside = [&](std::string& file) {
        if (fs::path(file).is_relative()) file = (fs::path(path).parent_path() / file).lexically_normal().string();
    };
    for (const std::string& k : set) {
        if (k == "cloth.mesh") beside(s.mesh_path);
        if (k == "colliders")
            for (Collider& c : s.params.colliders)
                if (c.type == ColliderType::Mesh) beside(c.mesh_file);
    }
    if (keys) keys->insert(keys->end(), set.begin(), set.end());
    return scene;
}

namespace {

// The shortest decimal that reads back as the same float: 0.2, not 0.20000000298023224.
ordered_json float_json(float f) {
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
    double d = 0.0;
    std::from_chars(buf, end, d);
    return d;
}

ordered_json vec3_json(Vec3 v) { return {float_json(v.x), float_json(v.y), float_json(v.z)}; }

// A path as written: relative to `folder` when given, else absolute.
ordered_json path_json(const std::string& path, const std::string& folder) {
    namespace fs = std::filesystem;
    if (path.empty()) return path;  // (a mesh collider made without a file: refused when read)
    std::error_code ec;
    const fs::path abs = fs::absolute(path, ec);
    if (folder.empty() || ec) return ec ? path : abs.lexically_normal().string();
    return fs::proximate(abs, fs::absolute(folder, ec), ec).string();
}

ordered_json colliders_json(std::vector<Collider> list, const std::string& folder) {
    ordered_json out = ordered_json::array();
    for (Collider& c : list) {
        ordered_json o = ordered_json::object();
        o["type"] = to_string(c.type);
        for (const auto& [name, field] : collider_fields(c)) {
            if (auto* f = std::get_if<float*>(&field)) o[name] = float_json(**f);
            if (auto* p = std::get_if<Vec3*>(&field)) o[name] = vec3_json(**p);
            if (auto* str = std::get_if<std::string*>(&field)) o[name] = path_json(**str, folder);
        }
        out.push_back(o);
    }
    return out;
}

ordered_json value_json(Ref ref, const std::string& folder) {
    if (auto* f = std::get_if<float*>(&ref)) return float_json(**f);
    if (auto* r = std::get_if<Radius>(&ref)) return *r->value == 0.0f ? ordered_json("auto") : float_json(*r->value);
    if (auto* c = std::get_if<Colliders>(&ref)) return colliders_json(*c->list, folder);
    if (auto* i = std::get_if<int*>(&ref)) return **i;
    if (auto* b = std::get_if<bool*>(&ref)) return **b;
    if (auto* p = std::get_if<Vec3*>(&ref)) return vec3_json(**p);
    if (auto* g = std::get_if<GridSpec*>(&ref)) return {(*g)->nx, (*g)->ny};
    if (auto* m = std::get_if<SolveMode*>(&ref)) return to_string(**m);
    if (auto* pins = std::get_if<Pins*>(&ref)) return to_string(**pins);
    if (auto* str = std::get_if<std::string*>(&ref)) return **str;
    return path_json(*std::get<Path>(ref).path, folder);
}

// An object on one line, its keys in order: {"type": "box", "center": [0.0,0.3,0.0]}.
std::string one_line(const ordered_json& j) {
    std::string out = "{";
    for (auto it = j.begin(); it != j.end(); ++it)
        out += (it == j.begin() ? "" : ", ") + ordered_json(it.key()).dump() + ": " + it.value().dump();
    return out + "}";
}

// Objects one key a line, arrays and numbers on the key's line, an array of objects (the
// colliders) one object a line.
void dump(const ordered_json& j, int indent, std::string& out) {
    if (j.is_array() && !j.empty() && j.front().is_object()) {
        out += "[\n";
        for (size_t k = 0; k < j.size(); ++k)
            out += std::string(indent + 2, ' ') + one_line(j[k]) + (k + 1 < j.size() ? ",\n" : "\n");
        out += std::string(indent, ' ') + "]";
        return;
    }
    if (!j.is_object()) {
        out += j.dump(-1, ' ', false, ordered_json::error_handler_t::replace);  // JSON holds only UTF-8
        return;
    }
    out += "{\n";
    size_t n = 0;
    for (auto it = j.begin(); it != j.end(); ++it) {
        out += std::string(indent + 2, ' ') + ordered_json(it.key()).dump() + ": ";
        dump(it.value(), indent + 2, out);
        out += ++n < j.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "}";
}

}  // namespace

std::string write_scene_file(const SceneDesc& scene, const std::string& folder) {
    SceneDesc s = scene;
    const Cloth cloth = s.mesh_path.empty() ? Cloth::Grid : Cloth::Mesh;
    ordered_json doc = ordered_json::object();
    for (const Key& k : kKeys) {
        if (k.cloth != Cloth::Any && k.cloth != cloth) continue;
        const std::string name = k.name;
        const size_t dot = name.find('.');
        ordered_json value = value_json(k.ref(s), folder);
        if (dot == std::string::npos)
            doc[name] = value;
        else
            doc[name.substr(0, dot)][name.substr(dot + 1)] = value;
    }
    std::string out;
    dump(doc, 0, out);
    return out + "\n";
}

Status save_scene_file(const std::string& path, const SceneDesc& scene) {
    std::vector<std::string> paths = {scene.mesh_path};
    for (const Collider& c : scene.params.colliders) paths.push_back(c.mesh_file);
    for (const std::string& p : paths) {
        try {
            (void)json(p).dump();
        } catch (const json::type_error&) {
            return Status::failure("cannot save " + printable(path, 200) + ": the mesh path " + drape::quoted(p, 200) +
                                   " is not UTF-8, which a scene file cannot hold");
        }
    }
    std::string folder = std::filesystem::path(path).parent_path().string();
    return write_file_atomic(path, write_scene_file(scene, folder.empty() ? "." : folder));
}

}  // namespace drape
