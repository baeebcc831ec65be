#include "scene_motion.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "drape/printable.h"

namespace drape::scene_motion {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

Status number(const json& v, const char* name, float& out) {
    if (!v.is_number() || !(std::fabs(v.get<double>()) <= FLT_MAX))
        return Status::failure(std::string(name) + ": must be a number in the float range");
    out = static_cast<float>(v.get<double>());
    return Status::success();
}

Status vec3(const json& v, const char* name, Vec3& out) {
    const Status bad = Status::failure(std::string(name) + ": must be [x, y, z] with numbers in the float range");
    if (!v.is_array() || v.size() != 3) return bad;
    float c[3];
    for (int i = 0; i < 3; ++i)
        if (!number(v[i], name, c[i]).ok()) return bad;
    out = Vec3{c[0], c[1], c[2]};
    return Status::success();
}

// Every key of `v` is one of `names`, else the one that is not.
Status known(const json& v, std::initializer_list<const char*> names, const char* what) {
    for (auto it = v.begin(); it != v.end(); ++it) {
        bool found = false;
        std::string list;
        for (const char* n : names) {
            found = found || it.key() == n;
            list += std::string(list.empty() ? "" : ", ") + n;
        }
        if (!found) return Status::failure("unknown field " + drape::quoted(it.key(), 64) + " (" + what + " has " + list + ")");
    }
    return Status::success();
}

Status read_key(const json& v, const Collider& c, MotionKey& key) {
    if (!v.is_object()) return Status::failure("must be an object {\"time\": s, \"center\": [x, y, z], ...}");
    Status st = known(v, {"time", "center", "rotation"}, "a key");
    if (!st.ok()) return st;
    if (!v.contains("time") || !v.contains("center")) return Status::failure("needs its \"time\" and \"center\"");
    key.rotation_deg = c.type == ColliderType::Box || c.type == ColliderType::Mesh ? c.rotation_deg : Vec3{};
    st = number(v["time"], "time", key.time);
    if (st.ok()) st = vec3(v["center"], "center", key.center);
    if (st.ok() && v.contains("rotation")) st = vec3(v["rotation"], "rotation", key.rotation_deg);
    return st;
}

Status read_keys(const json& v, const Collider& c, ColliderMotion& m) {
    if (!v.is_array() || v.empty()) return Status::failure("keys: must be a list of keys [{\"time\": ...}, ...]");
    m.kind = MotionKind::Keyframes;
    m.keys.resize(v.size());
    for (size_t k = 0; k < v.size(); ++k) {
        Status st = read_key(v[k], c, m.keys[k]);
        if (!st.ok()) return Status::failure("keys: key " + std::to_string(k + 1) + ": " + st.error);
    }
    return Status::success();
}

// Particle indices: integers >= 0, ascending, each once (their range is the cloth's to check).
Status particle_list(const json& v, std::vector<int>& out) {
    const Status bad = Status::failure("particles: must be a list of particle indices (integers >= 0, ascending)");
    if (!v.is_array()) return bad;
    out.clear();
    for (const json& e : v) {
        if (!e.is_number_integer() || e.get<long long>() < 0 || e.get<long long>() > INT32_MAX) return bad;
        const int i = static_cast<int>(e.get<long long>());
        if (!out.empty() && i <= out.back()) return bad;
        out.push_back(i);
    }
    return Status::success();
}

}  // namespace

Status read_motion(const json& v, Collider& c) {
    auto fail = [](const Status& s) { return Status::failure("motion: " + s.error); };
    if (!v.is_object())
        return Status::failure("motion: must be an object {\"velocity\": [x, y, z], ...} or {\"keys\": [...], ...}");
    Status st = known(v, {"velocity", "angular_velocity", "keys", "interpolation"}, "a motion");
    if (!st.ok()) return fail(st);
    ColliderMotion m;
    const bool velocity = v.contains("velocity") || v.contains("angular_velocity");
    if (velocity == v.contains("keys"))
        return Status::failure("motion: give either \"velocity\" / \"angular_velocity\" or \"keys\"");
    if (velocity) {
        if (v.contains("interpolation")) return Status::failure("motion: \"interpolation\" is for \"keys\"");
        m.kind = MotionKind::Velocity;
        if (v.contains("velocity")) st = vec3(v["velocity"], "velocity", m.velocity);
        if (st.ok() && v.contains("angular_velocity"))
            st = vec3(v["angular_velocity"], "angular_velocity", m.angular_velocity_deg);
        if (!st.ok()) return fail(st);
    } else {
        st = read_keys(v["keys"], c, m);
        if (!st.ok()) return fail(st);
        if (v.contains("interpolation")) {
            const json& i = v["interpolation"];
            const std::string name = i.is_string() ? i.get<std::string>() : "";
            if (name != "linear" && name != "smooth")
                return Status::failure("motion: interpolation: must be \"linear\" or \"smooth\"");
            m.smooth = name == "smooth";
        }
    }
    c.motion = m;
    return Status::success();
}

Status read_attach(const json& v, Collider& c) {
    auto fail = [](const Status& s) { return Status::failure("attach: " + s.error); };
    if (!v.is_object())
        return Status::failure(
            "attach: must be an object {\"min\": [x, y, z], \"max\": [x, y, z]}, {\"within\": m} or "
            "{\"particles\": [i, ...]}");
    Status st = known(v, {"min", "max", "within", "particles"}, "an attach");
    if (!st.ok()) return fail(st);
    ColliderAttach a;
    const bool box = v.contains("min") || v.contains("max");
    if (int(box) + int(v.contains("within")) + int(v.contains("particles")) != 1)
        return Status::failure("attach: give one of \"min\" and \"max\", \"within\" or \"particles\"");
    if (v.contains("particles")) {
        st = particle_list(v["particles"], a.particles);
        if (!st.ok()) return fail(st);
        a.region = ColliderAttach::Region::Listed;
    } else if (box) {
        if (!v.contains("min") || !v.contains("max")) return Status::failure("attach: a box needs \"min\" and \"max\"");
        a.region = ColliderAttach::Region::Box;
        st = vec3(v["min"], "min", a.min);
        if (st.ok()) st = vec3(v["max"], "max", a.max);
    } else {
        a.region = ColliderAttach::Region::Within;
        st = number(v["within"], "within", a.within);
    }
    if (!st.ok()) return fail(st);
    c.attach = a;
    return Status::success();
}

ordered_json motion_json(const ColliderMotion& m, ordered_json (*vec)(Vec3), ordered_json (*num)(float)) {
    ordered_json o = ordered_json::object();
    if (m.kind == MotionKind::Velocity) {
        o["velocity"] = vec(m.velocity);
        o["angular_velocity"] = vec(m.angular_velocity_deg);
        return o;
    }
    ordered_json keys = ordered_json::array();
    for (const MotionKey& k : m.keys) {
        ordered_json key = ordered_json::object();
        key["time"] = num(k.time);
        key["center"] = vec(k.center);
        key["rotation"] = vec(k.rotation_deg);
        keys.push_back(key);
    }
    o["keys"] = keys;
    o["interpolation"] = m.smooth ? "smooth" : "linear";
    return o;
}

ordered_json attach_json(const ColliderAttach& a, ordered_json (*vec)(Vec3), ordered_json (*num)(float)) {
    ordered_json o = ordered_json::object();
    if (a.region == ColliderAttach::Region::Box) {
        o["min"] = vec(a.min);
        o["max"] = vec(a.max);
    } else if (a.region == ColliderAttach::Region::Listed) {
        o["particles"] = a.particles;  // held where they start when the file is read
    } else {
        o["within"] = num(a.within);
    }
    return o;
}

}  // namespace drape::scene_motion
