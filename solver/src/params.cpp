#include <cmath>
#include <cstdio>
#include <string>

#include "drape/params.h"
#include "drape/param_table.h"
#include "drape/scene_colliders.h"
#include "drape/tunables.h"

namespace drape {

static bool fin(float v) { return std::isfinite(v); }
static std::string num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
    return buf;
}

// The ranges of the table's parameters (param_table.cpp), then what relates several values or
// has no scene key.
std::string validate_params(const SimParams& p) {
    const std::string range = check_sim_param_ranges(p);
    if (!range.empty()) return range;
    if (!(p.sdt() >= kMinSubstepDt))
        return "the substep (frame step / substeps) must be at least " + num(kMinSubstepDt * 1e3f) +
               " ms: float32 positions cannot resolve a resting particle's first fall in shorter ones";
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
    if (!fin(p.drag_damping) || p.drag_damping < 0.0f || p.drag_damping > kMaxDragDamping)
        return "the drag damping must be in [0, " + num(kMaxDragDamping) + "] 1/s";
    return "";
}

std::string validate_air(const AirParams& a) {
    SimParams p;  // the defaults, which pass: only the air's own ranges can fail
    p.air = a;
    return check_sim_param_ranges(p);
}

}  // namespace drape
