#include <cmath>
#include <cstdio>
#include <string>

#include "drape/params.h"
#include "drape/scene_colliders.h"
#include "drape/tunables.h"

namespace drape {

static bool fin(float v) { return std::isfinite(v); }
static bool fin3(Vec3 v) { return fin(v.x) && fin(v.y) && fin(v.z); }
static bool within(Vec3 v, float m) { return std::fabs(v.x) <= m && std::fabs(v.y) <= m && std::fabs(v.z) <= m; }
static std::string num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
    return buf;
}

std::string validate_params(const SimParams& p) {
    if (!fin3(p.gravity) || !within(p.gravity, kMaxGravity))
        return "gravity components must be finite and within +-" + num(kMaxGravity) + " m/s^2";
    if (!fin(p.frame_dt) || !(p.frame_dt > 0.0f) || p.frame_dt > kMaxFrameDt)
        return "the frame step must be in (0, " + num(kMaxFrameDt) + "] s";
    if (p.substeps < 1) return "substeps must be at least 1";
    if (p.substeps > kMaxSubsteps) return "substeps must be at most " + std::to_string(kMaxSubsteps);
    if (!(p.sdt() >= kMinSubstepDt))
        return "the substep (frame step / substeps) must be at least " + num(kMinSubstepDt * 1e3f) +
               " ms: float32 positions cannot resolve a resting particle's first fall in shorter ones";
    for (int t = 0; t < kNumConstraintTypes; ++t)
        if (!fin(p.compliance[t]) || p.compliance[t] < 0.0f)
            return std::string("the ") + to_string(static_cast<ConstraintType>(t)) +
                   " compliance must be finite and >= 0";
    if (!fin(p.jacobi_scale) || !(p.jacobi_scale > 0.0f) || p.jacobi_scale > kMaxJacobiScale)
        return "the Jacobi scale must be in (0, " + num(kMaxJacobiScale) + "]";
    const std::string extent = num(kMaxSceneExtent) + " m";
    if (!fin3(p.sphere_center) || !within(p.sphere_center, kMaxSceneExtent))
        return "the sphere centre must be finite and within +-" + extent;
    if (!fin(p.sphere_radius) || p.sphere_radius < 0.0f || p.sphere_radius > kMaxSceneExtent)
        return "the sphere radius must be in [0, " + extent + "]";
    if (!fin(p.thickness) || p.thickness < 0.0f || p.thickness > kMaxSceneExtent)
        return "the thickness must be in [0, " + extent + "]";
    if (!fin(p.friction) || p.friction < 0.0f || p.friction > 1.0f) return "friction must be in [0, 1]";
    // Contacts (the radius against the cloth's size is checked where the cloth is known).
    if (!fin(p.collision_radius) || p.collision_radius < 0.0f)
        return "the collision radius must be finite and > 0 (0 = from the cloth's spacing)";
    if (p.colliders.size() > static_cast<size_t>(kMaxColliders))
        return "at most " + std::to_string(kMaxColliders) + " colliders";
    for (size_t k = 0; k < p.colliders.size(); ++k) {
        const std::string e = validate_collider(p.colliders[k]);
        if (!e.empty()) return "collider " + std::to_string(k + 1) + ": " + e;
    }
    if (const std::string e = validate_integrate_colliders(p); !e.empty()) return e;
    if (!fin(p.drag_compliance) || p.drag_compliance < 0.0f) return "the drag compliance must be finite and >= 0";
    if (!fin(p.drag_speed) || p.drag_speed <= 0.0f || p.drag_speed > kMaxDragSpeed)
        return "the drag speed must be in (0, " + num(kMaxDragSpeed) + "] m/s";
    if (!fin(p.tear_strain) || p.tear_strain < 0.0f || p.tear_strain > kMaxTearStrain)
        return "the tear strain must be in [0, " + num(kMaxTearStrain) + "] (0 = no tearing)";
    return validate_air(p.air);
}

std::string validate_air(const AirParams& a) {
    if (!fin3(a.wind) || !(length(a.wind) <= kMaxWindSpeed))
        return "the wind must be finite and at most " + num(kMaxWindSpeed) + " m/s";
    if (a.seed < 0) return "the gust seed must be >= 0";
    if (!fin(a.gust) || a.gust < 0.0f || a.gust > 1.0f) return "the gust strength must be in [0, 1]";
    if (!fin(a.gust_period) || !(a.gust_period > 0.0f) || a.gust_period > 1000.0f)
        return "the gust period must be in (0, 1000] s";
    if (!fin(a.drag) || a.drag < 0.0f || a.drag > 10.0f) return "the air drag coefficient must be in [0, 10]";
    if (!fin(a.lift) || a.lift < 0.0f || a.lift > 10.0f) return "the air lift coefficient must be in [0, 10]";
    if (!fin(a.density) || a.density < 0.0f || a.density > 1000.0f) return "the air density must be in [0, 1000] kg/m^3";
    if (!fin(a.cloth_density) || !(a.cloth_density >= 1e-3f) || a.cloth_density > 100.0f)
        return "the cloth density must be in [0.001, 100] kg/m^2";
    return "";
}

}  // namespace drape
