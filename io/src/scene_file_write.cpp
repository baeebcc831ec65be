// Writing scene files: every key of the one table (scene_keys.h), floats in their shortest
// exact form, so that parse_scene_file gives back the same scene bit for bit.
#include <charconv>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "drape/atomic_file.h"
#include "drape/printable.h"
#include "drape/scene_file.h"
#include "scene_keys.h"
#include "scene_motion.h"

namespace drape {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;
using namespace scene_keys;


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
        if (c.motion.kind != MotionKind::None) o["motion"] = scene_motion::motion_json(c.motion, vec3_json, float_json);
        if (c.attach.region != ColliderAttach::Region::None)
            o["attach"] = scene_motion::attach_json(c.attach, vec3_json, float_json);
        if (c.resolve != ColliderResolve::AfterSolve) o["resolve"] = to_string(c.resolve);  // the default unwritten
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
    if (auto* pins = std::get_if<PinsRef>(&ref))
        return *pins->pins == Pins::Listed ? ordered_json(*pins->list) : ordered_json(to_string(*pins->pins));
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
    for (const Key& k : keys()) {
        if (k.cloth != Cloth::Any && k.cloth != cloth) continue;
        const std::string name = k.key;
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
