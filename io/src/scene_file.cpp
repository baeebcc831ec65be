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
#include "read_file.h"
#include "scene_keys.h"
#include "scene_motion.h"

namespace drape {

namespace {

using nlohmann::json;
using namespace scene_keys;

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

// "none", "corners" or [i, j, ...]: particle indices (checked against the cloth by validate_scene).
Status read_pins(const json& v, PinsRef out) {
    const char* what = "must be \"none\", \"corners\" or a list of particle indices [i, j, ...]";
    if (v.is_string()) {
        Result<Pins> pins = parse_pins(v.get<std::string>());
        if (!pins) return Status::failure(pins.error() + ", or a list of particle indices [i, j, ...]");
        *out.pins = pins.value();
        return Status::success();
    }
    if (!v.is_array()) return Status::failure(what);
    std::vector<int> list;
    for (const json& e : v) {
        int i = 0;
        if (!read_int(e, i, "a particle index").ok()) return Status::failure(what);
        list.push_back(i);
    }
    *out.pins = Pins::Listed;
    *out.list = std::move(list);
    return Status::success();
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

// One collider object; absent fields keep a fresh Collider's values. Fails with the problem.
Status read_collider(const json& v, Collider& out) {
    if (!v.is_object()) return Status::failure("must be an object {\"type\": ..., ...}");
    const auto type = v.find("type");
    if (type == v.end()) return Status::failure("has no \"type\" (sphere, box, capsule, mesh or plane)");
    std::string name;
    if (!read_string(*type, name).ok()) return Status::failure("type: must be a string");
    Result<ColliderType> t = parse_collider_type(name);
    if (!t) return Status::failure("type: " + printable(t.error(), 200));
    Collider c;
    c.type = t.value();
    auto fields = collider_fields(c);
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (it.key() == "type" || it.key() == "motion" || it.key() == "attach" || it.key() == "resolve")
            continue;  // after the fields
        auto f = std::find_if(fields.begin(), fields.end(), [&](const auto& e) { return it.key() == e.first; });
        if (f == fields.end()) {
            std::string names;
            for (const auto& e : fields) names += std::string(names.empty() ? "" : ", ") + e.first;
            return Status::failure("unknown field " + drape::quoted(it.key(), 64) + " (a " + name + " has " + names +
                                   ", motion, attach, resolve)");
        }
        const FieldRef& ref = f->second;
        Status st = std::holds_alternative<float*>(ref)  ? read_float(it.value(), *std::get<float*>(ref))
                    : std::holds_alternative<Vec3*>(ref) ? read_vec3(it.value(), *std::get<Vec3*>(ref))
                                                         : read_string(it.value(), *std::get<std::string*>(ref));
        if (!st.ok()) return Status::failure(it.key() + ": " + st.error);
    }
    if (c.type == ColliderType::Mesh && c.mesh_file.empty()) return Status::failure("a mesh needs its \"file\"");
    if (v.contains("resolve")) {  // when in the substep it acts (ColliderResolve)
        std::string when;
        if (!read_string(v["resolve"], when).ok()) return Status::failure("resolve: must be a string");
        Result<ColliderResolve> r = parse_collider_resolve(when);
        if (!r) return Status::failure("resolve: " + printable(r.error(), 200));
        c.resolve = r.value();
    }
    if (v.contains("motion")) {
        Status st = scene_motion::read_motion(v["motion"], c);
        if (!st.ok()) return st;
    }
    if (v.contains("attach")) {
        Status st = scene_motion::read_attach(v["attach"], c);
        if (!st.ok()) return st;
    }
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
    if (auto* pins = std::get_if<PinsRef>(&ref)) return read_pins(v, *pins);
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
    return Status::failure("internal: a scene key of no known type");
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
    for (const Key& k : keys()) names.push_back(k.key);
    return names;
}

Result<SceneDesc> parse_scene_file(const std::string& text, const SceneDesc& base, std::vector<std::string>* keys) {
    Result<json> doc = parse_json(text);
    if (!doc) return Result<SceneDesc>::failure(doc.error());
    return scene_from_json(doc.value(), base, keys);
}

Result<SceneDesc> scene_from_json(const json& doc, const SceneDesc& base, std::vector<std::string>* keys) {
    using R = Result<SceneDesc>;
    if (!doc.is_object()) return R::failure("a scene file is a JSON object { ... }");
    std::vector<std::pair<const Key*, json>> values;
    Status st = collect(doc, "", values);
    if (!st.ok()) return R::failure(st.error);
    std::vector<SceneSetting> settings;
    bool grid = false, mesh = false;
    for (const auto& entry : values) {
        const Key* key = entry.first;  // named, not bound: lambdas capture variables only (C++17)
        const json& value = entry.second;
        SceneDesc scratch = base;
        Status read = set_value(scratch, *key, value);
        if (!read.ok()) return R::failure(std::string(key->key) + ": " + read.error);
        grid |= std::holds_alternative<GridSpec*>(key->ref(scratch));
        mesh |= std::string(key->key) == "cloth.mesh";
        settings.push_back({key->key, [key, value](SceneDesc& s) { set_value(s, *key, value); }});
        if (keys) keys->push_back(key->key);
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

// Reads a scene twice when it names no cloth: first for its keys and backend, then over the
// default cloth for that backend (`read` reads it over a base, collecting the keys it set).
template <class Read>
Result<SceneDesc> read_with_default_cloth(const Read& read, std::string* note) {
    std::vector<std::string> keys;
    Result<SceneDesc> first = read(SceneDesc(), &keys);
    if (note) note->clear();
    if (!first) return first;
    auto has = [&](const char* k) { return std::find(keys.begin(), keys.end(), k) != keys.end(); };
    if (has("cloth.grid") || has("cloth.mesh")) return first;
    SceneDesc base;
    const GridSpec d = default_grid(first.value().solve.backend, note);
    base.grid.nx = d.nx;
    base.grid.ny = d.ny;
    if (has("cloth.spacing")) {
        if (note) note->clear();  // the file's spacing: not the default scene any more
    } else {
        base.grid.spacing = d.spacing;
    }
    return read(base, nullptr);
}

}  // namespace

Result<SceneDesc> scene_from_json_defaulted(const json& doc, std::string* note) {
    return read_with_default_cloth(
        [&](const SceneDesc& base, std::vector<std::string>* keys) { return scene_from_json(doc, base, keys); }, note);
}

Result<SceneDesc> load_scene_file_defaulted(const std::string& path, std::string* note) {
    return read_with_default_cloth(
        [&](const SceneDesc& base, std::vector<std::string>* keys) { return load_scene_file(path, base, keys); }, note);
}

}  // namespace drape
