// The hot loops of the CPU backends over a range of particles or constraints, vectorised with
// Google Highway (runtime dispatch: one binary picks AVX-512, AVX2, SSE4, NEON or plain C++ on
// the machine it runs on). Each lane does exactly the float operations of the formula in
// common/constraint_math.h, in the same order (IEEE sqrt and division, no fused multiply-add),
// so every target gives the bits of the scalar formula; tests/test_cpu_kernels.cpp checks
// that on every target the machine supports. Ranges that do not fill a vector end with the
// scalar formula itself.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/constraint_math.h"

namespace drape::cpu {

/// Per-particle arrays of a cloth while a step runs: 4 floats per particle each, so one
/// 16-byte load or store moves all a constraint needs of a particle, and a vector of them
/// turns into one vector per component with in-block transposes. Positions carry the inverse
/// mass as their 4th float; the 4th float of v4 and p4 is scratch.
struct ParticleArrays {
    float* xw = nullptr;       ///< position, inverse mass
    float* v4 = nullptr;       ///< velocity, scratch
    float* p4 = nullptr;       ///< position at the start of the substep, scratch
    const float* w = nullptr;  ///< inverse masses (the same values as in xw)
};

/// First three floats of particle i in a 4-float array.
inline Vec3 get3(const float* a, int i) { return Vec3{a[4 * i], a[4 * i + 1], a[4 * i + 2]}; }
/// Sets the first three floats of particle i in a 4-float array.
inline void set3(float* a, int i, Vec3 x) {
    a[4 * i] = x.x;
    a[4 * i + 1] = x.y;
    a[4 * i + 2] = x.z;
}

/// Constraints in plan order as structure of arrays, for vector loads.
struct ConstraintArrays {
    const int32_t* a = nullptr;     ///< first particle
    const int32_t* b = nullptr;     ///< second particle
    const float* rest = nullptr;    ///< rest length
    const float* alpha = nullptr;   ///< compliance / dt^2 of the constraint's type
};

/// Particles [begin, end): with `fold_velocity`, first v = finish_substep(x, prev) (the
/// previous substep's end, folded in to save a pass); then integrate_particle.
void integrate(const SubstepConsts& c, const ParticleArrays& p, int begin, int end, bool fold_velocity);

/// Particles [begin, end): v = finish_substep(x, prev) (the surfaces, then the velocity).
void velocity(const SubstepConsts& c, const ParticleArrays& p, int begin, int end);

/// Constraints [begin, end) of one independent pass (no two share a particle): each moves its
/// particles by +-w * distance_correction, as the serial loop does one after the other.
void solve_colored(const ConstraintArrays& k, float* xw, int begin, int end);

/// Constraints [begin, end) of a Jacobi pass: g[c] = jacobi_term from the same x.
void jacobi_terms(const ConstraintArrays& k, const float* xw, JacobiTerm* g, int begin, int end);

/// Particles [begin, end) of a Jacobi pass: rate[i] = gather_jacobi_rate.
void jacobi_rates(const SubstepConsts& c, const Csr& adjacency, const JacobiTerm* g, float* rate, int begin,
                  int end);

/// Constraints [begin, end) of a Jacobi pass: jacobi_scale_term by jacobi_fraction of the
/// rates of the constraint's particles.
void jacobi_fractions(const ConstraintArrays& k, const float* rate, JacobiTerm* g, int begin, int end);

/// Particles [begin, end) of a Jacobi pass: x += gather_jacobi (the shared per-particle
/// formula, scalar).
void jacobi_apply(const Csr& adjacency, const JacobiTerm* g, const float* w, float* xw, int begin, int end);

/// Floats per vector on the target chosen here (ranges split at multiples of it keep every
/// lane busy).
int simd_lanes();

/// Name of the SIMD target the kernels run on here ("AVX3", "AVX2", "NEON", ...).
std::string simd_target();

/// Every target compiled in that this CPU can run, as Highway target bits (for tests).
std::vector<int64_t> simd_targets_here();

/// Runs the kernels on `target` only (one of simd_targets_here()); 0 restores the best.
void force_simd_target(int64_t target);

}  // namespace drape::cpu
