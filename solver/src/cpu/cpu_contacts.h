// The per-substep loops of the CPU self-collision stage, vectorised with Google Highway like
// cpu/cpu_kernels.h (runtime dispatch; every lane does the float operations of the formula in
// common/self_collision_math.h in the same order, so every target gives the scalar bits;
// tests/unit/test_cpu_kernels.cpp checks that on every target the machine supports). They read
// the kernels' 4-float particle arrays.
#pragma once

#include <cstdint>
#include <cstring>

#include "common/self_collision_math.h"

namespace drape::cpu {

/// Particles per block of a contact list array: a block holds slot k of all its particles'
/// lists side by side, so a vector of particles reads slot k in one load (every vector width
/// here divides it).
constexpr int kSelfListBlock = 16;

/// Where slot k of particle i's list lies in a contact list array.
inline int64_t list_slot(int i, int k) {
    return static_cast<int64_t>(i / kSelfListBlock) * kSelfListBlock * kSelfMaxNeighbours +
           static_cast<int64_t>(k) * kSelfListBlock + i % kSelfListBlock;
}

/// What the self-contact solve reads.
struct SelfSolveArrays {
    const float* xw = nullptr;       ///< positions (4 floats per particle)
    const float* p4 = nullptr;       ///< positions at the substep's start (4 floats per particle)
    const float* w = nullptr;        ///< inverse masses
    const int32_t* list = nullptr;   ///< contact lists (list_slot layout)
    const int32_t* count = nullptr;  ///< per particle: partners found (may exceed the capacity)
};

/// Particles [begin, end): out (4 floats per particle, the first 3 written) =
/// self_contact_position of each; the particles whose position's bits changed go to `moved`
/// in ascending order (room for end - begin); returns how many.
int self_solve(const SelfConsts& s, const SelfSolveArrays& a, float* out, int32_t* moved, int begin, int end);

/// The particle of candidate k in an array of 4 floats per candidate (x, y, z and the
/// particle's index, its bits in the 4th float).
inline int32_t candidate_particle(const float* c4, int k) {
    int32_t j;
    std::memcpy(&j, c4 + 4 * static_cast<int64_t>(k) + 3, sizeof j);
    return j;
}

/// The candidates k in [0, count) of another particle than i (candidate_particle) within the
/// query distance of xi (self_partner's distance test) in `c4` (4 floats per candidate, padded
/// to whole list blocks with candidates at infinity), ascending, into `out` (room for count +
/// kSelfListBlock); returns how many.
int near_candidates(Vec3 xi, int i, const float* c4, int count, float query2, int32_t* out);

/// Particles [begin, end): grows `box` by each particle's displacement xw - built (both 4
/// floats per particle), as grow_box does.
void displacement_box(const float* xw, const float* built, int begin, int end, DisplacementBox& box);

}  // namespace drape::cpu
