// The air's force on the cloth, written once for every backend (CUDA compiles it as
// __host__ __device__): per triangle from its velocity relative to the air, its normal and its
// area, then gathered per particle (docs/DESIGN.md, "Wind and air", says which model and why).
#pragma once

#include "drape/math.h"
#include "drape/model.h"
#include "drape/params.h"

namespace drape {

/// What the air stage needs, derived from AirParams, the substep and the cloth once per load.
struct AirConsts {
    float k_drag = 0.0f;  ///< 1/2 rho_air C_d / 3: a vertex's share of the drag per area and (m/s)^2
    float k_lift = 0.0f;  ///< 1/2 rho_air C_l / 3: likewise for lift
    /// dt^2 / (the mass per model mass unit): a particle of inverse mass w moves by
    /// move_scale w f in a substep under a force f (N).
    float move_scale = 0.0f;
};

/// The cloth's physical mass per unit of model mass (kg): the cloth's rest area times its
/// density over its total model mass, `mass_units` (ClothModel::mass_units: one per particle
/// as built, kept through a tear). `rest_area` in m^2.
inline float air_mass_unit(const AirParams& a, double rest_area, int mass_units) {
    if (mass_units <= 0 || !(rest_area > 0.0)) return 1.0f;
    return static_cast<float>(rest_area * a.cloth_density / mass_units);
}

/// Rest area of the cloth's triangles (m^2). Host only (common/air.cpp).
double cloth_rest_area(const ClothModel& model);

/// The constants for a substep of `dt` (s) and a cloth whose model mass 1 weighs `mass_unit` kg.
inline AirConsts make_air_consts(const AirParams& a, float dt, float mass_unit) {
    AirConsts c;
    c.k_drag = 0.5f * a.density * a.drag / 3.0f;
    c.k_lift = 0.5f * a.density * a.lift / 3.0f;
    c.move_scale = dt * dt / mass_unit;
    return c;
}

/// The force on each vertex of a triangle (a third of the triangle's): thin-plate drag and
/// lift from u = the mean of its vertices' velocities minus the wind,
///   drag  -1/2 rho C_d A |u.n| u              (dynamic pressure on the area facing the flow)
///   lift  -1/2 rho C_l A (u.n) (|u| n - (u.n / |u|) u)
/// the lift perpendicular to u in the plane of u and n, of size 1/2 rho C_l A |u|^2 sin 2a / 2
/// at angle of attack a. Degenerate triangles and still air give 0.
DRAPE_HD Vec3 air_vertex_force(const AirConsts& c, Vec3 x0, Vec3 x1, Vec3 x2, Vec3 v0, Vec3 v1, Vec3 v2,
                               Vec3 wind) {
    const Vec3 zero{0.0f, 0.0f, 0.0f};
    const Vec3 twice_area_n = cross(x1 - x0, x2 - x0);
    const float twice_area = length(twice_area_n);
    if (!(twice_area > 0.0f)) return zero;
    const Vec3 n = twice_area_n * (1.0f / twice_area);
    const float area = 0.5f * twice_area;
    const Vec3 u = (v0 + v1 + v2) * (1.0f / 3.0f) - wind;
    const float speed = length(u);
    if (!(speed > 0.0f)) return zero;
    const float un = dot(u, n);
    const Vec3 drag = u * (-c.k_drag * area * fabsf(un));
    const Vec3 lift = (n * speed - u * (un / speed)) * (-c.k_lift * area * un);
    return drag + lift;
}

/// The move of a particle of inverse mass w over a substep from its triangles' vertex forces
/// (their sum, gathered in ascending triangle order).
DRAPE_HD Vec3 air_move(const AirConsts& c, float w, Vec3 force_sum) { return force_sum * (c.move_scale * w); }

}  // namespace drape
