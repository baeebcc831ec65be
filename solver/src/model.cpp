#include "drape/model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/host_normals.h"
#include "drape/tunables.h"

namespace drape {

const char* to_string(ConstraintType t) {
    switch (t) {
        case ConstraintType::Stretch: return "stretch";
        case ConstraintType::Shear: return "shear";
        case ConstraintType::Bending: return "bending";
    }
    return "unknown";
}

int ClothModel::count(ConstraintType t) const {
    return static_cast<int>(std::count_if(constraints.begin(), constraints.end(),
                                          [t](const DistanceConstraint& c) { return c.type == t; }));
}

static bool finite3(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string validate_model(const ClothModel& m) {
    const long long n = static_cast<long long>(m.positions.size());
    if (n == 0) return "the cloth has no particles";
    if (n > kMaxParticles)
        return "the cloth has " + std::to_string(n) + " particles, above the limit of " +
               std::to_string(kMaxParticles);
    if (m.inv_mass.size() != m.positions.size()) return "inverse masses and positions differ in count";
    for (long long i = 0; i < n; ++i) {
        if (!finite3(m.positions[i])) return "particle " + std::to_string(i) + " has a non-finite position";
        if (!std::isfinite(m.inv_mass[i]) || m.inv_mass[i] < 0.0f)
            return "particle " + std::to_string(i) + " has an invalid inverse mass";
    }
    if (!m.start.empty() && m.start.size() != m.positions.size())
        return "start and rest positions differ in count";
    for (size_t i = 0; i < m.start.size(); ++i)
        if (!finite3(m.start[i])) return "particle " + std::to_string(i) + " has a non-finite start position";
    for (size_t k = 0; k < m.constraints.size(); ++k) {
        const DistanceConstraint& c = m.constraints[k];
        if (c.a < 0 || c.a >= n || c.b < 0 || c.b >= n || c.a == c.b)
            return "constraint " + std::to_string(k) + " has invalid particle indices";
        if (!std::isfinite(c.rest) || c.rest < 0.0f)
            return "constraint " + std::to_string(k) + " has an invalid rest length";
        if (static_cast<uint32_t>(c.type) >= static_cast<uint32_t>(kNumConstraintTypes))
            return "constraint " + std::to_string(k) + " has an unknown type";
    }
    for (size_t k = 0; k < m.triangles.size(); ++k)
        for (int j = 0; j < 3; ++j)
            if (m.triangles[k].v[j] < 0 || m.triangles[k].v[j] >= n)
                return "triangle " + std::to_string(k) + " has an index out of range";
    return "";
}

int max_valence(const ClothModel& m) {
    std::vector<int> deg(m.positions.size(), 0);
    for (const DistanceConstraint& c : m.constraints) { ++deg[c.a]; ++deg[c.b]; }
    return deg.empty() ? 0 : *std::max_element(deg.begin(), deg.end());
}

Csr vertex_triangles(const ClothModel& m) {
    Csr csr;
    const size_t n = m.positions.size();
    csr.offsets.assign(n + 1, 0);
    for (const Triangle& t : m.triangles)
        for (int j = 0; j < 3; ++j) ++csr.offsets[t.v[j] + 1];
    for (size_t i = 0; i < n; ++i) csr.offsets[i + 1] += csr.offsets[i];
    csr.entries.resize(csr.offsets[n]);
    std::vector<int32_t> fill(csr.offsets.begin(), csr.offsets.end() - 1);
    for (size_t k = 0; k < m.triangles.size(); ++k)
        for (int j = 0; j < 3; ++j) csr.entries[fill[m.triangles[k].v[j]]++] = static_cast<int32_t>(k);
    return csr;
}

std::vector<Vec3> cloth_normals(const ClothModel& model, const std::vector<Vec3>& x) {
    std::vector<Vec3> n;
    host_vertex_normals(model.triangles, x, n);
    return n;
}

}  // namespace drape
