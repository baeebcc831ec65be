// The cloth model: a generic constraint graph over particles. Nothing here (or in any
// solver) assumes a grid; grids and meshes are just two builders of this structure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drape/math.h"

namespace drape {

/// What a distance constraint models; each type has its own XPBD compliance.
enum class ConstraintType : uint32_t {
    Stretch = 0,  ///< along the cloth's edges
    Shear = 1,    ///< across a cell's diagonals
    Bending = 2,  ///< between particles two edges apart
};
/// Number of constraint types (size of per-type arrays).
constexpr int kNumConstraintTypes = 3;
/// Lower-case name of a constraint type ("stretch", "shear", "bending").
const char* to_string(ConstraintType t);

/// One distance constraint |x_a - x_b| = rest. 16 bytes so a GPU thread reads it in one load.
struct DistanceConstraint {
    int32_t a = 0;                                ///< first particle
    int32_t b = 0;                                ///< second particle
    float rest = 0.0f;                            ///< rest length (m)
    ConstraintType type = ConstraintType::Stretch;  ///< which compliance applies
};
static_assert(sizeof(DistanceConstraint) == 16, "constraint must stay 16 bytes");

/// A rendering / picking triangle (counter-clockwise seen from the front side).
struct Triangle {
    int32_t v[3] = {0, 0, 0};  ///< particle indices
};

/// Particles (structure of arrays), constraints and triangles of one cloth.
struct ClothModel {
    /// Rest positions (m): the shape the builders took the rest lengths from and the one
    /// self-collision measures "already close" in; also where the particles start unless
    /// `start` says otherwise.
    std::vector<Vec3> positions;
    /// Where the particles start (m) when that is not the rest shape (a folded cloth); empty:
    /// they start at `positions`.
    std::vector<Vec3> start;
    std::vector<float> inv_mass;                 ///< inverse masses; 0 = pinned
    std::vector<DistanceConstraint> constraints;  ///< in builder order (solvers reorder by pass)
    std::vector<Triangle> triangles;             ///< surface for rendering and ray picks
    std::string name;                            ///< e.g. "grid 100x100" or a mesh file name
    /// How many unit masses the cloth weighs (the air's kg per unit of model mass comes from
    /// it): 0 means one per particle, as every builder makes it. A tear splits a particle's
    /// mass among its copies and keeps this count, so the cloth weighs what it weighed.
    int unit_masses = 0;

    /// Number of particles.
    int num_particles() const { return static_cast<int>(positions.size()); }
    /// Number of constraints.
    int num_constraints() const { return static_cast<int>(constraints.size()); }
    /// The cloth's mass in units of model mass: `unit_masses`, or its particle count.
    int mass_units() const { return unit_masses > 0 ? unit_masses : num_particles(); }
    /// Count of constraints of one type.
    int count(ConstraintType t) const;
    /// Where the particles start: `start`, or the rest positions when it is empty.
    const std::vector<Vec3>& start_positions() const { return start.empty() ? positions : start; }
};

/// Checks indices, finiteness and sizes; returns an error message or "" when the model is usable.
std::string validate_model(const ClothModel& model);

/// Largest number of constraints meeting at one particle: a lower bound on the colors.
int max_valence(const ClothModel& model);

/// Compressed rows: for each particle (or other row) a contiguous run of entries.
struct Csr {
    std::vector<int32_t> offsets;  ///< size rows + 1
    std::vector<int32_t> entries;  ///< row r is entries[offsets[r] .. offsets[r+1])
};

/// Triangles incident to each particle, in increasing triangle order (for normals by gathering).
Csr vertex_triangles(const ClothModel& model);

/// Vertex normals of positions `x` over the model's triangles, by the formula and in the order
/// the solvers compute them (bitwise what a step gives).
std::vector<Vec3> cloth_normals(const ClothModel& model, const std::vector<Vec3>& x);

}  // namespace drape
