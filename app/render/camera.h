// Orbit camera and the small matrix math the renderer needs (column-major, like GL).
#pragma once

#include "drape/math.h"
#include "drape/pick.h"

namespace drape {

/// A 4x4 matrix, column-major (m[col * 4 + row]), as glUniformMatrix4fv expects.
struct Mat4 {
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  ///< identity by default
};
/// Matrix product a * b.
Mat4 operator*(const Mat4& a, const Mat4& b);
/// Translation then uniform scale: maps p to center + s * p.
Mat4 translate_scale(Vec3 center, float s);

/// An axis-aligned box (m).
struct Box {
    Vec3 lo{1e30f, 1e30f, 1e30f};     ///< smallest corner (empty by default)
    Vec3 hi{-1e30f, -1e30f, -1e30f};  ///< largest corner

    /// Grows the box to hold `p`.
    void add(Vec3 p);
    /// True until something was added.
    bool empty() const { return lo.x > hi.x; }
};

/// A part of the window in fractions of its size: x to the right, y down, 0..1.
struct ViewRect {
    float x0 = 0.0f;  ///< left
    float y0 = 0.0f;  ///< top
    float x1 = 1.0f;  ///< right
    float y1 = 1.0f;  ///< bottom
};

/// Camera::floor_y of a scene without a ground plane: no floor.
constexpr float kNoFloor = -1e30f;

/// Lowest pitch `f` leaves (radians, about 11 degrees): from lower, a cloth lying on the ground
/// or draped over the sphere is seen edge-on.
constexpr float kGoodMinPitch = 0.2f;

/// Orbits a target point: yaw around +y, pitch above the horizon, distance from the target.
struct Camera {
    Vec3 target{0.0f, 1.0f, 0.0f};  ///< point looked at (m)
    float yaw = 0.7f;               ///< radians around +y
    float pitch = 0.35f;            ///< radians above the horizon
    float distance = 4.0f;          ///< m from the target
    float fov_y = 0.8f;             ///< vertical field of view (radians)
    /// The eye stays above this height (m), and a pan never takes the target below it: the ground
    /// plane where the scene has one (the viewer sets it), so nothing looks from under the floor.
    float floor_y = kNoFloor;

    /// Back to the default view of the scene.
    void reset() { *this = Camera(); }
    /// Rotates by a mouse motion in pixels (the eye stays above floor_y).
    void orbit(float dx_px, float dy_px);
    /// Moves the target in the view plane by a mouse motion in pixels (window height `h_px`).
    void pan(float dx_px, float dy_px, int h_px);
    /// Moves closer (steps > 0) or farther, geometrically.
    void zoom(float steps);
    /// Keeps yaw and pitch and sets target and distance so that the whole box is seen inside
    /// `area` of a window of width / height `aspect`, as large as fits (with a small margin).
    void frame(const Box& box, float aspect, const ViewRect& area);
    /// Raises the pitch to at least kGoodMinPitch (a view along the ground, or from below the
    /// target, shows the scene edge-on): what `f` does before it frames.
    void lift_to_good_pitch();
    /// Keeps the eye above floor_y (raising the pitch): after orbit, pan and zoom.
    void keep_above_floor();
    /// Eye position (m).
    Vec3 eye() const;
    /// World to view matrix.
    Mat4 view() const;
    /// Perspective projection for a width / height ratio.
    Mat4 projection(float aspect) const;
    /// The ray through window pixel (x, y) (origin top-left) of a w x h window.
    Ray ray(float x, float y, int w, int h) const;
};

}  // namespace drape
