#include <algorithm>
#include <cmath>
#include <new>
#include <string>

#include "drape/cloth_spec.h"
#include "drape/out_of_memory.h"
#include "drape/simulation.h"
#include "drape/tunables.h"

namespace drape {

static Result<ClothModel> build_grid_unchecked(const GridSpec& s, long long particles);

Result<ClothModel> build_grid(const GridSpec& s) {
    if (s.nx < 1 || s.ny < 1) return Result<ClothModel>::failure("grid size must be at least 1x1");
    const long long particles = (static_cast<long long>(s.nx) + 1) * (static_cast<long long>(s.ny) + 1);
    if (particles > kMaxParticles)
        return Result<ClothModel>::failure("grid " + std::to_string(s.nx) + "x" + std::to_string(s.ny) + " has " +
                                           std::to_string(particles) + " particles, above the limit of " +
                                           std::to_string(kMaxParticles));
    if (!(s.spacing > 0.0f) || !std::isfinite(s.spacing) || !std::isfinite(s.height))
        return Result<ClothModel>::failure("grid spacing must be positive and finite");

    try {
        return build_grid_unchecked(s, particles);
    } catch (const std::bad_alloc&) {
        const long long nx = s.nx, ny = s.ny;
        const long long constraints = (s.stretch ? nx * (ny + 1) + (nx + 1) * ny : 0) + (s.shear ? 2 * nx * ny : 0) +
                                      (s.bending ? (nx + 1) * std::max(0LL, ny - 1) + (ny + 1) * std::max(0LL, nx - 1) : 0);
        throw OutOfMemory(out_of_memory_message(particles, constraints));
    }
}

static Result<ClothModel> build_grid_unchecked(const GridSpec& s, long long particles) {
    ClothModel m;
    m.name = "grid " + std::to_string(s.nx) + "x" + std::to_string(s.ny);
    const int cols = s.nx + 1, rows = s.ny + 1;
    auto id = [cols](int i, int j) { return j * cols + i; };
    m.positions.resize(particles);
    m.inv_mass.assign(particles, 1.0f);
    const float x0 = -0.5f * s.nx * s.spacing, z0 = -0.5f * s.ny * s.spacing;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i)
            m.positions[id(i, j)] = Vec3{x0 + i * s.spacing, s.height, z0 + j * s.spacing};

    auto add = [&](int a, int b, ConstraintType t) {
        Vec3 d = m.positions[a] - m.positions[b];
        m.constraints.push_back(DistanceConstraint{a, b, length(d), t});
    };
    // Grouped by type and direction in row-major order: greedy coloring in this natural order
    // fills two perfect matchings per direction family, reaching 12 colors (the max valence).
    if (s.stretch) {
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < s.nx; ++i) add(id(i, j), id(i + 1, j), ConstraintType::Stretch);
        for (int j = 0; j < s.ny; ++j)
            for (int i = 0; i < cols; ++i) add(id(i, j), id(i, j + 1), ConstraintType::Stretch);
    }
    if (s.shear) {
        for (int j = 0; j < s.ny; ++j)
            for (int i = 0; i < s.nx; ++i) add(id(i, j), id(i + 1, j + 1), ConstraintType::Shear);
        for (int j = 0; j < s.ny; ++j)
            for (int i = 0; i < s.nx; ++i) add(id(i + 1, j), id(i, j + 1), ConstraintType::Shear);
    }
    if (s.bending) {
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i + 2 < cols; ++i) add(id(i, j), id(i + 2, j), ConstraintType::Bending);
        for (int j = 0; j + 2 < rows; ++j)
            for (int i = 0; i < cols; ++i) add(id(i, j), id(i, j + 2), ConstraintType::Bending);
    }
    for (int j = 0; j < s.ny; ++j)
        for (int i = 0; i < s.nx; ++i) {
            // Counter-clockwise seen from +y, so the front faces up.
            m.triangles.push_back(Triangle{{id(i, j), id(i, j + 1), id(i + 1, j)}});
            m.triangles.push_back(Triangle{{id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)}});
        }
    return m;
}

// Here, not with the scene file's parse_pins (drape_io): the parameter table's text of a
// default (param_text.cpp, in this library) names the pins too.
const char* to_string(Pins pins) {
    switch (pins) {
        case Pins::None: break;
        case Pins::TopCorners: return "corners";
        case Pins::Listed: return "list";
    }
    return "none";
}

void apply_pins(ClothModel& m, Pins pins) {
    if (pins != Pins::TopCorners || m.positions.empty()) return;
    // The two extreme particles of the edge with the smallest z: smallest z, then min / max x.
    float zmin = m.positions[0].z;
    for (const Vec3& p : m.positions) zmin = std::fmin(zmin, p.z);
    const float tol = 1e-6f + 1e-4f * std::fabs(zmin);
    int lo = -1, hi = -1;
    for (int i = 0; i < m.num_particles(); ++i) {
        if (std::fabs(m.positions[i].z - zmin) > tol) continue;
        if (lo < 0 || m.positions[i].x < m.positions[lo].x) lo = i;
        if (hi < 0 || m.positions[i].x > m.positions[hi].x) hi = i;
    }
    if (lo >= 0) m.inv_mass[lo] = 0.0f;
    if (hi >= 0) m.inv_mass[hi] = 0.0f;
}

}  // namespace drape
