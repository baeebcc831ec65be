// Measurements of a cloth state: what the CLI reports and the tests check.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drape/model.h"
#include "drape/params.h"

namespace drape {

/// Relative stretch error |l - l0| / l0 over the stretch constraints.
struct StretchError {
    double mean = 0.0;  ///< mean over stretch constraints
    double max = 0.0;   ///< largest
};
/// Stretch error of `x` against the model's rest lengths.
StretchError stretch_error(const ClothModel& model, const std::vector<Vec3>& x);

/// Largest relative stretch (l - l0) / l0 of the stretch constraints with a pinned end (inverse
/// mass 0 in `inv_mass`): where a hanging cloth stretches most, and what tethers bound (they
/// keep particles from going too far from a pin, not from coming closer: compression is not
/// counted). 0 without pins or stretch.
double pin_stretch_max(const ClothModel& model, const std::vector<Vec3>& x, const std::vector<float>& inv_mass);

/// Particles that get a tether (a path over the constraints to a pin) with the pins (inverse
/// mass 0) of `inv_mass`: what the tethers stage holds (tethers.cpp's build_tethers).
int tethered_particles(const ClothModel& model, const std::vector<float>& inv_mass);

/// Pieces of the cloth: sets of triangles joined through shared particles (a cloth torn in
/// two has 2; particles in no triangle are not counted).
int cloth_pieces(const ClothModel& model);

/// Summary of positions for reports.
struct PositionStats {
    double min_y = 0.0;            ///< lowest particle
    double mean_y = 0.0;           ///< mean height
    double max_sphere_depth = 0.0;  ///< deepest penetration into the sphere (m), 0 if none
    bool finite = true;            ///< no NaN or infinity
};
/// Stats of `x` (sphere depth measured against params' sphere, if enabled).
PositionStats position_stats(const std::vector<Vec3>& x, const SimParams& params);

/// 64-bit FNV-1a over the bytes of the positions: equal hashes mean bitwise-equal states.
uint64_t state_hash(const std::vector<Vec3>& x);
/// The hash as 16 lower-case hex digits.
std::string hash_hex(uint64_t h);

/// Largest |a - b| component difference (for cross-backend comparisons).
double max_abs_diff(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

}  // namespace drape
