#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace drape {

namespace {
constexpr float kPitchLimit = 1.5f;  // just short of straight up/down: keeps the up vector valid
constexpr float kOrbitRadPerPx = 0.006f;
constexpr float kZoomPerStep = 0.9f;
constexpr float kMinDistance = 0.05f;  // zoom limits (m)
constexpr float kMaxDistance = 200.0f;  // the far plane
constexpr float kFrameFill = 0.92f;     // framing leaves 4% of the free area on each side
constexpr float kFloorClearance = 0.02f;  // the eye stays this far above the floor (m): the near plane never cuts it

Vec3 normalized(Vec3 v) {
    float l = length(v);
    return l > 0.0f ? v * (1.0f / l) : Vec3{0.0f, 0.0f, 0.0f};
}

// Camera basis: forward (eye -> target), right, up.
void basis(const Camera& c, Vec3& fwd, Vec3& right, Vec3& up) {
    fwd = normalized(c.target - c.eye());
    right = normalized(cross(fwd, Vec3{0.0f, 1.0f, 0.0f}));
    up = cross(right, fwd);
}
}  // namespace

Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int c = 0; c < 4; ++c) {
        for (int row = 0; row < 4; ++row) {
            float s = 0.0f;
            for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * b.m[c * 4 + k];
            r.m[c * 4 + row] = s;
        }
    }
    return r;
}

Mat4 translate_scale(Vec3 center, float s) {
    Mat4 r;
    r.m[0] = r.m[5] = r.m[10] = s;
    r.m[12] = center.x;
    r.m[13] = center.y;
    r.m[14] = center.z;
    return r;
}

void Box::add(Vec3 p) {
    lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
}

void Camera::frame(const Box& box, float aspect, const ViewRect& area) {
    if (box.empty()) return;
    const Vec3 c = (box.lo + box.hi) * 0.5f;
    target = c;
    distance = 1.0f;
    Vec3 fwd, right, up;
    basis(*this, fwd, right, up);
    Vec3 corners[8];
    for (int i = 0; i < 8; ++i)
        corners[i] = Vec3{i & 1 ? box.hi.x : box.lo.x, i & 2 ? box.hi.y : box.lo.y, i & 4 ? box.hi.z : box.lo.z} - c;
    const float ty = std::tan(fov_y * 0.5f), tx = ty * aspect;
    // The free area in normalised device coordinates (y up): centre and half extents, less a margin.
    const float cx = area.x0 + area.x1 - 1.0f, cy = 1.0f - (area.y0 + area.y1);
    const float hw = (area.x1 - area.x0) * kFrameFill, hh = (area.y1 - area.y0) * kFrameFill;
    // The corners' extents in device coordinates seen from distance d along fwd (centred on c).
    auto extents = [&](float d, float& mx, float& my, float& wx, float& wy) {
        float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
        for (const Vec3& p : corners) {
            const float depth = std::max(d + dot(p, fwd), 1e-3f);
            const float nx = dot(p, right) / (depth * tx), ny = dot(p, up) / (depth * ty);
            x0 = std::min(x0, nx); x1 = std::max(x1, nx);
            y0 = std::min(y0, ny); y1 = std::max(y1, ny);
        }
        mx = 0.5f * (x0 + x1); my = 0.5f * (y0 + y1);
        wx = 0.5f * (x1 - x0); wy = 0.5f * (y1 - y0);
    };
    // Farther always shrinks the extents: bisect for the nearest distance that fits.
    float lo = kMinDistance, hi = kMaxDistance, mx = 0, my = 0, wx = 0, wy = 0;
    for (int it = 0; it < 48; ++it) {
        const float d = 0.5f * (lo + hi);
        extents(d, mx, my, wx, wy);
        (wx <= hw && wy <= hh ? hi : lo) = d;
    }
    distance = hi;
    extents(distance, mx, my, wx, wy);
    // Shift the view so the extents' centre lands on the free area's centre. (The target may end
    // below the floor for a cloth lying on it; the eye, above the box, stays above.)
    target = c + right * ((mx - cx) * distance * tx) + up * ((my - cy) * distance * ty);
}

void Camera::orbit(float dx_px, float dy_px) {
    yaw += dx_px * kOrbitRadPerPx;
    pitch = std::clamp(pitch + dy_px * kOrbitRadPerPx, -kPitchLimit, kPitchLimit);
    keep_above_floor();
}

void Camera::keep_above_floor() {
    // The lowest pitch whose eye is kFloorClearance above the floor: d sin(pitch) >= floor - target.
    // With the target on or near the floor and d >= kMinDistance, the bound is below the limit.
    const float need = (floor_y + kFloorClearance - target.y) / std::max(distance, kMinDistance);
    pitch = std::clamp(pitch, std::max(-kPitchLimit, std::asin(std::clamp(need, -1.0f, 1.0f))), kPitchLimit);
}

void Camera::lift_to_good_pitch() { pitch = std::clamp(pitch, kGoodMinPitch, kPitchLimit); }

void Camera::pan(float dx_px, float dy_px, int h_px) {
    const float old_y = target.y;
    Vec3 fwd, right, up;
    basis(*this, fwd, right, up);
    // One pixel at the target's depth spans this many metres.
    float m_per_px = 2.0f * distance * std::tan(fov_y * 0.5f) / static_cast<float>(std::max(h_px, 1));
    target = target - right * (dx_px * m_per_px) + up * (dy_px * m_per_px);
    target.y = std::max(target.y, std::min(floor_y, old_y));  // never panned below the floor
    keep_above_floor();
}

void Camera::zoom(float steps) {
    distance = std::clamp(distance * std::pow(kZoomPerStep, steps), kMinDistance, kMaxDistance);
    keep_above_floor();
}

Vec3 Camera::eye() const {
    float cp = std::cos(pitch);
    return target + Vec3{distance * cp * std::sin(yaw), distance * std::sin(pitch),
                         distance * cp * std::cos(yaw)};
}

Mat4 Camera::view() const {
    Vec3 f, s, u;
    basis(*this, f, s, u);
    Vec3 e = eye();
    Mat4 r;
    r.m[0] = s.x; r.m[4] = s.y; r.m[8] = s.z;
    r.m[1] = u.x; r.m[5] = u.y; r.m[9] = u.z;
    r.m[2] = -f.x; r.m[6] = -f.y; r.m[10] = -f.z;
    r.m[12] = -dot(s, e);
    r.m[13] = -dot(u, e);
    r.m[14] = dot(f, e);
    return r;
}

Mat4 Camera::projection(float aspect) const {
    // Near plane scales with the distance so zooming in close never clips the cloth.
    float n = std::max(0.01f, distance * 0.01f), fa = 200.0f;
    float t = 1.0f / std::tan(fov_y * 0.5f);
    Mat4 r;
    r.m[0] = t / aspect;
    r.m[5] = t;
    r.m[10] = (fa + n) / (n - fa);
    r.m[11] = -1.0f;
    r.m[14] = 2.0f * fa * n / (n - fa);
    r.m[15] = 0.0f;
    return r;
}

Ray Camera::ray(float x, float y, int w, int h) const {
    Vec3 f, s, u;
    basis(*this, f, s, u);
    float ndc_x = 2.0f * x / static_cast<float>(std::max(w, 1)) - 1.0f;
    float ndc_y = 1.0f - 2.0f * y / static_cast<float>(std::max(h, 1));
    float ty = std::tan(fov_y * 0.5f);
    float aspect = static_cast<float>(std::max(w, 1)) / static_cast<float>(std::max(h, 1));
    Vec3 dir = f + s * (ndc_x * ty * aspect) + u * (ndc_y * ty);
    return Ray{eye(), normalized(dir)};
}

}  // namespace drape
