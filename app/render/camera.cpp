#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace drape {

namespace {
constexpr float kPitchLimit = 1.5f;  // just short of straight up/down: keeps the up vector valid
constexpr float kOrbitRadPerPx = 0.006f;
constexpr float kZoomPerStep = 0.9f;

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

void Camera::orbit(float dx_px, float dy_px) {
    yaw += dx_px * kOrbitRadPerPx;
    pitch = std::clamp(pitch + dy_px * kOrbitRadPerPx, -kPitchLimit, kPitchLimit);
}

void Camera::pan(float dx_px, float dy_px, int h_px) {
    Vec3 fwd, right, up;
    basis(*this, fwd, right, up);
    // One pixel at the target's depth spans this many metres.
    float m_per_px = 2.0f * distance * std::tan(fov_y * 0.5f) / static_cast<float>(std::max(h_px, 1));
    target = target - right * (dx_px * m_per_px) + up * (dy_px * m_per_px);
}

void Camera::zoom(float steps) {
    distance = std::clamp(distance * std::pow(kZoomPerStep, steps), 0.05f, 200.0f);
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
