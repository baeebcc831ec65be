// The hot loops of the CPU backends over a range of particles or constraints, vectorised with
// Google Highway (runtime dispatch: one binary picks AVX-512, AVX2, SSE4, NEON or plain C++ on
// the machine it runs on). Each lane does exactly the float operations of the formula in
// common/constraint_math.h, in the same order (IEEE sqrt and division, no fused multiply-add),
// so every target gives the bits of the scalar formula; tests/unit/test_cpu_kernels.cpp checks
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

/// A tiled pass's tiles (drape::Tiling's arrays): tile t holds segments [tile_segments[t],
/// tile_segments[t + 1]), segment s constraints [segment_begin[s], segment_begin[s + 1]) (one
/// color of the tile), and particles parts[part_offsets[t] .. part_offsets[t + 1]) (ascending).
struct TileArrays {
    const int32_t* tile_segments = nullptr;  ///< per tile + 1: first segment
    const int32_t* segment_begin = nullptr;  ///< per segment + 1: first plan-order constraint
    const int32_t* part_offsets = nullptr;   ///< per tile + 1: first entry of parts
    const int32_t* parts = nullptr;          ///< the tiles' particles
};

/// Tiles [first, last) of a tiled pass, one after the other: each tile's colors in order, each
/// as solve_colored does it. Tiles share no particle, so any split of a pass's tiles between
/// threads gives the bits of one thread doing them all in order.
void solve_tiled(const ConstraintArrays& k, const TileArrays& t, float* xw, int first, int last);

/// Particles per block of JacobiRows (every vector width here divides it).
constexpr int kJacobiBlock = 16;

/// A Jacobi pass's rows (one per particle: its constraints in the pass, ascending) laid out
/// for sweeps over particles. Each row entry has a slot: a code (the constraint's other
/// particle * 16 + its type * 2 + the particle's side, 1 for b) and the rest length; the
/// sweeps put the constraint's term as seen from this end at the slot's place in a ring of
/// `ring` slots (slot s at s mod ring). Particles go in blocks of kJacobiBlock, each starting
/// at a multiple of kJacobiBlock slots. A wide block holds entry k of all its rows side by
/// side (slot start + k kJacobiBlock + lane; the step's terms as n.x, n.y, n.z and dlambda
/// of its lanes, kJacobiBlock floats each), so one vector step reads entry k of every lane
/// from consecutive memory; rows shorter than the block's longest are padded with slots
/// naming the particle itself (a zero term). A block that would be mostly padding
/// (tunables.h kJacobiBlockPadding: a hub next to short rows, the sparse rows of a hybrid
/// pass) keeps its rows one after the other (slot start + row offset, 4 floats per term) and
/// is done one particle at a time.
struct JacobiRows {
    const Csr* csr = nullptr;    ///< the plan's adjacency of the pass (its row lengths)
    std::vector<int32_t> start;  ///< per block: its first slot
    std::vector<uint8_t> wide;   ///< per block: 1 = entries side by side, 0 = rows in turn
    std::vector<int32_t> slots;  ///< slot codes
    std::vector<float> rest;     ///< per slot: rest length
    std::vector<float> terms;    ///< scratch of jacobi_pass: its ring of terms
    int reach = 0;               ///< most blocks between a particle's and a partner's
    int ring = 0;                ///< slots of a sweep's ring of terms: a power of two >= those
                                 ///< of any reach + 1 blocks
    /// A pass of few rows (tunables.h kJacobiSparseShare: hybrid's tail): the particles whose
    /// rows hold entries, ascending, done alone (jacobi_sparse_*); empty for the sweeps.
    std::vector<int32_t> touched;
    std::vector<float> all_terms;  ///< the sparse pass's terms: every slot's, no ring
    int all_mask = 0;              ///< all_terms' slots - 1 (a power of two - 1)
    bool sparse() const { return !touched.empty(); }
};

/// The rows of `adjacency` (which must outlive the result) over `constraints` (plan order).
JacobiRows make_jacobi_rows(const Csr& adjacency, const std::vector<DistanceConstraint>& constraints);

// A Jacobi pass over the rows: each slot gets its constraint's jacobi_term seen from the
// slot's particle (jacobi_term(x_i, x_other, w_i, w_other): n points away from the other
// particle; at side a that is the constraint's own term, at side b its negation), each
// particle rate[i] = jacobi_rate of its Gram sum in row order, then each particle
// x += gather_jacobi of its terms scaled by jacobi_fraction(rate[a], rate[b]). Negated terms
// give the same bits: -n differs from n only in the sign of zero components, whose products
// the Gram and move sums (which start at +0 and so are never -0) add without effect, and
// d + (-c) is how IEEE defines d - c.

/// A whole Jacobi pass on one thread, in one sweep over the blocks (the move of a block
/// follows the terms of the blocks up to `reach` after it; the terms in JacobiRows::terms, a
/// ring).
void jacobi_pass(const SubstepConsts& c, JacobiRows& rows, float* rate, const float* w, float* xw);

/// A sparse pass (JacobiRows::sparse), part 1: the terms and rates of the touched rows
/// [first, last) (indices into `touched`). Every thread's part 1 must end before any part 2.
void jacobi_sparse_terms(const SubstepConsts& c, JacobiRows& rows, const float* xw, float* rate, int first, int last);

/// Part 2: particles [pfirst, plast) moved: the touched ones by their terms, the others by the
/// +0 the sweeps add to an empty row (a -0 coordinate becomes +0). The same bits as
/// jacobi_pass's sweep or the strips and sweep.
void jacobi_sparse_moves(const JacobiRows& rows, const float* rate, const float* w, float* xw, int pfirst, int plast);

/// Floats of a thread's scratch for jacobi_strips and jacobi_sweep.
inline size_t jacobi_scratch_floats(const JacobiRows& rows) { return 12 * static_cast<size_t>(rows.ring); }

/// A thread's share of a pass, blocks [first, last), part 1: the terms and rates of its first
/// and last `reach` blocks (whose partners may be another thread's), into `scratch` (the
/// thread's own, jacobi_scratch_floats). Every thread's part 1 must end before any part 2.
void jacobi_strips(const SubstepConsts& c, const JacobiRows& rows, float* scratch, const float* xw, float* rate,
                   int first, int last);

/// Part 2: blocks [first, last) as jacobi_pass does them, with the same `scratch` (the
/// strips' terms from part 1, a ring for the others).
void jacobi_sweep(const SubstepConsts& c, const JacobiRows& rows, float* scratch, float* rate, const float* w,
                  float* xw, int first, int last);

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
