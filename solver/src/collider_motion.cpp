// A collider's pose over time and the particles it holds (drape/collider_motion.h). All in
// double precision on the host; the backends get the result rounded once.
#include "drape/collider_motion.h"

#include <cmath>

#include "common/collider_frames.h"
#include "common/collider_math.h"
#include "drape/tunables.h"

namespace drape {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

using Mat = double[3][3];

// R = Rz Ry Rx (degrees), as collision.cpp's rotation_axes.
void euler_matrix(double dx, double dy, double dz, Mat r) {
    const double cx = std::cos(dx * kDegree), sx = std::sin(dx * kDegree);
    const double cy = std::cos(dy * kDegree), sy = std::sin(dy * kDegree);
    const double cz = std::cos(dz * kDegree), sz = std::sin(dz * kDegree);
    const Mat m = {
        {cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx},
        {sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx},
        {-sy, cy * sx, cy * cx},
    };
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = m[i][j];
}

// Rotation by |w| degrees about the unit axis w / |w| (Rodrigues); identity for w = 0.
void axis_angle_matrix(const double w[3], Mat r) {
    const double deg = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    euler_matrix(0.0, 0.0, 0.0, r);
    if (!(deg > 0.0)) return;
    const double k[3] = {w[0] / deg, w[1] / deg, w[2] / deg};
    const double c = std::cos(deg * kDegree), s = std::sin(deg * kDegree), t = 1.0 - c;
    const Mat m = {
        {t * k[0] * k[0] + c, t * k[0] * k[1] - s * k[2], t * k[0] * k[2] + s * k[1]},
        {t * k[0] * k[1] + s * k[2], t * k[1] * k[1] + c, t * k[1] * k[2] - s * k[0]},
        {t * k[0] * k[2] - s * k[1], t * k[1] * k[2] + s * k[0], t * k[2] * k[2] + c},
    };
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = m[i][j];
}

void multiply(const Mat a, const Mat b, Mat out) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
}

// The rotation the collider's fields give it: its own for a box or mesh, none otherwise (a
// capsule's ends and a sphere's centre say where it is).
bool has_rotation(const Collider& c) { return c.type == ColliderType::Box || c.type == ColliderType::Mesh; }

RigidPose rest_pose(const Collider& c) {
    RigidPose p;
    const Vec3 o = collider_center(c);
    p.center[0] = o.x;
    p.center[1] = o.y;
    p.center[2] = o.z;
    if (has_rotation(c)) euler_matrix(c.rotation_deg.x, c.rotation_deg.y, c.rotation_deg.z, p.r);
    return p;
}

RigidPose keyed_pose(const ColliderMotion& m, double t) {
    size_t k = 0;
    while (k + 1 < m.keys.size() && m.keys[k + 1].time <= t) ++k;
    const MotionKey& a = m.keys[k];
    const MotionKey& b = k + 1 < m.keys.size() ? m.keys[k + 1] : a;
    double f = 0.0;
    if (b.time > a.time && t > a.time) f = std::fmin(1.0, (t - static_cast<double>(a.time)) / (b.time - a.time));
    if (m.smooth) f = f * f * (3.0 - 2.0 * f);
    auto mix = [f](float x, float y) { return x + (static_cast<double>(y) - x) * f; };
    RigidPose p;
    p.center[0] = mix(a.center.x, b.center.x);
    p.center[1] = mix(a.center.y, b.center.y);
    p.center[2] = mix(a.center.z, b.center.z);
    euler_matrix(mix(a.rotation_deg.x, b.rotation_deg.x), mix(a.rotation_deg.y, b.rotation_deg.y),
                 mix(a.rotation_deg.z, b.rotation_deg.z), p.r);
    return p;
}

Vec3 rounded(const double v[3]) {
    return Vec3{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// r v + o, in double.
void apply(const RigidPose& p, const double v[3], double out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = p.center[i] + p.r[i][0] * v[0] + p.r[i][1] * v[1] + p.r[i][2] * v[2];
}

bool finite3(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool in_scene3(Vec3 v) {
    return finite3(v) && std::fabs(v.x) <= kMaxSceneExtent && std::fabs(v.y) <= kMaxSceneExtent &&
           std::fabs(v.z) <= kMaxSceneExtent;
}

std::string validate_keys(const ColliderMotion& m) {
    if (m.keys.empty()) return "keyframed motion needs at least one key";
    if (m.keys.size() > static_cast<size_t>(kMaxMotionKeys))
        return "at most " + std::to_string(kMaxMotionKeys) + " motion keys";
    for (size_t k = 0; k < m.keys.size(); ++k) {
        const MotionKey& key = m.keys[k];
        const std::string which = "motion key " + std::to_string(k + 1) + ": ";
        if (!std::isfinite(key.time) || key.time < 0.0f) return which + "the time must be finite and >= 0 (s)";
        if (k > 0 && !(key.time > m.keys[k - 1].time)) return which + "the times must ascend";
        if (!in_scene3(key.center))
            return which + "the centre must be finite and within +-" +
                   std::to_string(static_cast<int>(kMaxSceneExtent)) + " m";
        if (!finite3(key.rotation_deg)) return which + "the rotation must be finite";
    }
    return "";
}

}  // namespace

Vec3 collider_center(const Collider& c) {
    if (c.type == ColliderType::Capsule) return (c.a + c.b) * 0.5f;
    return c.center;
}

RigidPose collider_pose(const Collider& c, double t) {
    const ColliderMotion& m = c.motion;
    if (m.kind == MotionKind::Keyframes && !m.keys.empty()) {
        return keyed_pose(m, t);  // a box's or mesh's key rotation replaces its field's
    }
    RigidPose p = rest_pose(c);
    if (m.kind != MotionKind::Velocity) return p;
    const double v[3] = {m.velocity.x, m.velocity.y, m.velocity.z};
    for (int i = 0; i < 3; ++i) p.center[i] += v[i] * t;
    const double turn[3] = {m.angular_velocity_deg.x * t, m.angular_velocity_deg.y * t, m.angular_velocity_deg.z * t};
    Mat spin, out;
    axis_angle_matrix(turn, spin);
    multiply(spin, p.r, out);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) p.r[i][j] = out[i][j];
    return p;
}

std::vector<Collider> colliders_at(const std::vector<Collider>& colliders, double t) {
    std::vector<Collider> out;
    out.reserve(colliders.size());
    for (const Collider& c : colliders) out.push_back(c.motion.kind == MotionKind::None ? c : collider_at(c, t));
    return out;
}

bool any_motion(const std::vector<Collider>& colliders) {
    for (const Collider& c : colliders)
        if (c.motion.kind != MotionKind::None) return true;
    return false;
}

std::string validate_motion(const Collider& c) {
    const ColliderMotion& m = c.motion;
    switch (m.kind) {
        case MotionKind::None: break;
        case MotionKind::Velocity:
            if (!finite3(m.velocity) || !finite3(m.angular_velocity_deg))
                return "the motion's velocity and angular velocity must be finite";
            break;
        case MotionKind::Keyframes: {
            const std::string e = validate_keys(m);
            if (!e.empty()) return e;
            break;
        }
        default: return "unknown motion kind";
    }
    const ColliderAttach& a = c.attach;
    if (a.region == ColliderAttach::Region::Box) {
        if (!in_scene3(a.min) || !in_scene3(a.max)) return "the attach box must be finite and within the scene";
        if (!(a.min.x <= a.max.x && a.min.y <= a.max.y && a.min.z <= a.max.z))
            return "the attach box's min must be at most its max on every axis";
    } else if (a.region == ColliderAttach::Region::Within) {
        if (!std::isfinite(a.within) || a.within < 0.0f || a.within > kMaxSceneExtent)
            return "the attach distance must be finite and >= 0 (m)";
    } else if (a.region == ColliderAttach::Region::Listed) {
        for (size_t k = 0; k < a.particles.size(); ++k)
            if (a.particles[k] < 0 || (k > 0 && a.particles[k] <= a.particles[k - 1]))
                return "the attached particles must be indices >= 0, ascending, each once";
        if (!a.local.empty() && a.local.size() != a.particles.size())
            return "internal: an attach list's held places must be one per particle";
        for (Vec3 l : a.local)
            if (!in_scene3(l)) return "the attached particles' places must be finite and within the scene";
    }
    return "";
}

// The capsule's ends (a, b) or the centre and rotation of the others, at the pose.
Collider collider_at(const Collider& c, double t) {
    Collider out = c;
    out.motion = ColliderMotion{};
    const RigidPose p = collider_pose(c, t);
    out.center = rounded(p.center);
    if (c.type == ColliderType::Capsule) {
        const Vec3 mid = collider_center(c);
        const double da[3] = {c.a.x - mid.x, c.a.y - mid.y, c.a.z - mid.z};
        const double db[3] = {c.b.x - mid.x, c.b.y - mid.y, c.b.z - mid.z};
        double a[3], b[3];
        apply(p, da, a);
        apply(p, db, b);
        out.a = rounded(a);
        out.b = rounded(b);
    } else if (has_rotation(c)) {  // R = Rz Ry Rx back to angles (degrees)
        const double sy = std::fmax(-1.0, std::fmin(1.0, -p.r[2][0]));
        const double ry = std::asin(sy);
        double rx = std::atan2(p.r[2][1], p.r[2][2]), rz = std::atan2(p.r[1][0], p.r[0][0]);
        if (std::fabs(sy) > 0.999999) {  // gimbal lock: all of the turn about z
            rx = 0.0;
            rz = std::atan2(-p.r[0][1], p.r[1][1]);
        }
        out.rotation_deg = Vec3{static_cast<float>(rx / kDegree), static_cast<float>(ry / kDegree),
                                static_cast<float>(rz / kDegree)};
    }
    return out;
}

std::vector<ColliderAttachment> collider_attachments(const std::vector<Collider>& colliders,
                                                     const std::vector<Vec3>& start) {
    std::vector<ColliderAttachment> out;
    std::vector<size_t> listed(colliders.size(), 0);  // each list's next entry (lists ascend, as i)
    for (size_t i = 0; i < start.size(); ++i) {
        const Vec3 x = start[i];
        for (size_t k = 0; k < colliders.size(); ++k) {
            const Collider& c = colliders[k];
            const ColliderAttach& a = c.attach;
            if (a.region == ColliderAttach::Region::Listed) {
                size_t& e = listed[k];
                while (e < a.particles.size() && a.particles[e] < static_cast<int>(i)) ++e;
                if (e == a.particles.size() || a.particles[e] != static_cast<int>(i)) continue;
                if (!a.local.empty()) {  // where it was picked
                    out.push_back({static_cast<int>(i), static_cast<int>(k), a.local[e]});
                    break;
                }
            }
            const bool held =
                a.region == ColliderAttach::Region::Listed ||
                (a.region == ColliderAttach::Region::Box
                     ? x.x >= a.min.x && x.y >= a.min.y && x.z >= a.min.z && x.x <= a.max.x && x.y <= a.max.y &&
                           x.z <= a.max.z
                     : a.region == ColliderAttach::Region::Within &&
                           collider_distance(collider_at(c, 0.0), x) <= a.within);
            if (!held) continue;
            // Its place in the frame of the item at time 0 (the point `center` and the axes).
            const ColliderItem it = posed_item(c, collider_pose(c, 0.0));
            const Vec3 d = x - it.center;
            out.push_back({static_cast<int>(i), static_cast<int>(k), Vec3{dot(d, it.u), dot(d, it.v), dot(d, it.w)}});
            break;
        }
    }
    return out;
}

}  // namespace drape
