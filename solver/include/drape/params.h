// Run-time simulation parameters: what the viewer's panels and the CLI change.
// Compile-time tunables with their reasons live in tunables.h.
#pragma once

#include <vector>

#include "drape/collision.h"
#include "drape/math.h"
#include "drape/model.h"
#include "drape/tunables.h"

namespace drape {

/// Air: wind and the aerodynamic force on every triangle (docs/DESIGN.md, "Wind and air"):
/// drag -k_d A |u.n| u and lift -k_l A (u.n) (|u| n - (u.n / |u|) u), u the triangle's
/// velocity relative to the air, n its unit normal, A its area, k = 1/2 rho_air C. Off: no
/// stage, the bits of a run without air.
struct AirParams {
    bool on = false;                    ///< apply the air stage (a wind, or still air's drag)
    Vec3 wind{0.0f, 0.0f, 0.0f};        ///< mean air velocity (m/s)
    float gust = 0.0f;                  ///< gust strength: the wind's speed varies by +-gust of it, 0..1
    float gust_period = kGustPeriod;    ///< gust time scale (s)
    int seed = 1;                       ///< gust noise seed, >= 0 (same seed, same gusts)
    float drag = kAirDragCoefficient;   ///< drag coefficient C_d of a flat plate face-on
    float lift = kAirLiftCoefficient;   ///< lift coefficient C_l (peak at 45 degrees)
    float density = kAirDensity;        ///< air density (kg/m^3)
    float cloth_density = kClothDensity;  ///< the cloth's mass per area (kg/m^2), for the air's acceleration
};

/// Everything a substep needs besides the model. Defaults are the seed's scene, except friction
/// (tunables.h: the seed's let smaller cloths slide off the sphere).
struct SimParams {
    Vec3 gravity{0.0f, -10.0f, 0.0f};  ///< m/s^2
    float frame_dt = 1.0f / 60.0f;     ///< one frame (s), split into substeps
    int substeps = 30;                 ///< substeps per frame
    /// XPBD compliance per ConstraintType (m/N); 0 = the seed's hard constraints.
    float compliance[kNumConstraintTypes] = {0.0f, 0.0f, 0.0f};
    /// Jacobi relaxation omega in (0, kMaxJacobiScale]. Each particle i takes the rate
    /// r_i = omega / b_i, b_i a bound of how much its constraints in the pass overlap; each
    /// constraint's two ends move by the fraction min(r_a, r_b) of its XPBD correction, and a
    /// particle adds up its constraints' scaled moves (constraint_math.h, above JacobiTerm).
    float jacobi_scale = 1.2f;
    bool sphere = true;                ///< collide with the sphere
    Vec3 sphere_center{0.0f, 1.5f, 0.0f};  ///< m
    float sphere_radius = 0.5f;        ///< m
    bool ground = true;                ///< collide with the plane y = 0
    float thickness = kDefaultThickness;  ///< collision thickness (m); tunables.h says why this
    float friction = kDefaultFriction;    ///< blend toward the previous position on contact, 0..1 (tunables.h)

    // Contacts after the constraint passes (collision.h): self-collision and colliders.
    bool self_collision = false;       ///< keep particles 2 collision radii apart (off: it costs 2.3-7.5x a CPU frame)
    float collision_radius = 0.0f;     ///< particle radius (m); 0 = half the cloth's mean edge length
    std::vector<Collider> colliders;   ///< spheres, boxes, capsules, meshes; thickness and friction above

    AirParams air;                     ///< wind and aerodynamic drag and lift (off by default)
    /// XPBD compliance of the mouse drag's attachment (m/N, per unit inverse mass): a
    /// zero-length distance constraint from the held particle to the target.
    float drag_compliance = kDragCompliance;
    /// Fastest the drag's anchor follows the target (m/s, tunables.h kDragSpeed): a target
    /// jumped far is reached at this speed, so the held particle is never yanked.
    float drag_speed = kDragSpeed;
    /// Damping of the drag (1/s, tunables.h kDragDamping): while a particle is held, the free
    /// particles' mean velocity relaxes toward the anchor's at this rate (a dashpot on the
    /// whole cloth, common/dashpot_math.h), so a lifted cloth does not bounce on the drag's
    /// spring. 0 = undamped.
    float drag_damping = kDragDamping;
    /// Long-range attachments (common/tethers.h): every particle that can reach a pin stays
    /// within its geodesic rest distance of its nearest pin. Only cloths with pins have them.
    bool tethers = true;
    /// Tearing (src/tearing.h): at every frame's end a stretch constraint stretched by more
    /// than this fraction of its rest length ((l - l0) / l0) splits the cloth there. 0 = off
    /// (the default: a cloth does not come apart unless its scene asks for it).
    float tear_strain = 0.0f;

    /// Substep length (s).
    float sdt() const { return frame_dt / static_cast<float>(substeps); }
};

/// Returns an error message for unusable parameters (NaN, negative, zero substeps...), or "".
std::string validate_params(const SimParams& p);
/// The air's velocity at time `t` (s since the start): the mean wind, its speed scaled by
/// 1 + gust * g(t), g a smooth value noise in [-1, 1] over the gust period, seeded. The same
/// inputs give the same bits on every machine (integer hashing, double arithmetic).
Vec3 wind_at(const AirParams& a, double t);
/// The AirParams part of validate_params.
std::string validate_air(const AirParams& a);

}  // namespace drape
