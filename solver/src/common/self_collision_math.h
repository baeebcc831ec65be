// Self-collision formulas, written once for every backend (CUDA compiles them as
// __host__ __device__). Every particle is a sphere of radius r; pairs closer than the contact
// distance D = 2r are pushed apart, with friction, except pairs closer than D in the model's
// rest positions (the cloth's own neighbours).
//
// Neighbour search is a dense spatial hash: cells of the query distance D (1 + margin), each
// particle's cell hashed into a table of 2n to 4n buckets, the buckets filled by a counting sort
// (prefix sums), particles ascending within a bucket. From it every particle collects a list
// of up to kSelfMaxNeighbours partners within the query distance, scanning the 27 cells
// around its own in a fixed order, sorted by partner; the lists are rebuilt only once the particles have moved
// apart by more than the margin (lists_stale). Each substep every particle then *gathers* its contacts from the
// same positions (Jacobi: no particle writes another's position, no float atomics) and moves
// by their mean. Positions are read through (base, stride) so CPU arrays of Vec3 and GPU
// arrays of float4 go through the same code.
#pragma once

#include <cstdint>

#include "drape/math.h"
#include "drape/tunables.h"

namespace drape {

/// Constants of the self-collision stage, derived from the radius once per set_params.
struct SelfConsts {
    float contact = 0.0f;       ///< D = 2r
    float contact2 = 0.0f;      ///< D^2
    float query2 = 0.0f;        ///< (D (1 + margin))^2: pairs kept in the lists
    float inv_cell = 0.0f;      ///< 1 / cell size, cell = D (1 + margin)
    float exclude2 = 0.0f;      ///< (kSelfRestExclusion D)^2: rest pairs closer are never pushed
    float margin2 = 0.0f;       ///< (D margin)^2: displacements spreading wider trigger a rebuild
    float friction = 0.0f;      ///< share of the relative displacement removed on contact
    /// Separation a pair closer than D at the substep's start gains per substep at most
    /// (contact_lift): self-collision switched on over layers that already interpenetrate
    /// parts them at kMaxDepenetrationSpeed instead of by the whole overlap at once.
    float lift = 0.0f;
    uint32_t table = 1;         ///< hash buckets (a power of two, >= 2 particles)
};

/// Derives the constants from the radius, the friction, the particle count and the lift (m
/// per substep, contact_lift; 0: pairs overlapping at a substep's start are never parted).
inline SelfConsts make_self_consts(float radius, float friction, int num_particles, float lift) {
    SelfConsts s;
    s.lift = lift;
    s.contact = 2.0f * radius;
    s.contact2 = s.contact * s.contact;
    const float query = s.contact * (1.0f + kSelfMargin);
    s.query2 = query * query;
    s.inv_cell = 1.0f / query;
    const float ex = kSelfRestExclusion * s.contact;
    s.exclude2 = ex * ex;
    const float m = kSelfMargin * s.contact;
    s.margin2 = m * m;
    s.friction = friction;
    s.table = 1;
    while (s.table < 2u * static_cast<uint32_t>(num_particles > 0 ? num_particles : 1)) s.table <<= 1;
    return s;
}

/// Integer cell coordinates of a point (clamped far beyond any real scene: no overflow).
struct Cell {
    int32_t x = 0;  ///< cell along x
    int32_t y = 0;  ///< cell along y
    int32_t z = 0;  ///< cell along z
};

/// Cell index along one axis.
DRAPE_HD int32_t cell_coord(float p, float inv_cell) {
    float f = floorf(p * inv_cell);
    f = f < -1.0e9f ? -1.0e9f : (f > 1.0e9f ? 1.0e9f : f);
    return static_cast<int32_t>(f);
}

/// Cell of a point.
DRAPE_HD Cell cell_of(Vec3 p, float inv_cell) {
    return Cell{cell_coord(p.x, inv_cell), cell_coord(p.y, inv_cell), cell_coord(p.z, inv_cell)};
}

/// Bucket of a cell: the coordinates mixed (unsigned arithmetic: wrap-around is defined),
/// then the low bits (the table is a power of two). The mix matters: the plain xor of scaled
/// coordinates sent 38 of the 89 entries a particle scanned in a settled pile to other cells.
DRAPE_HD uint32_t cell_bucket(int32_t cx, int32_t cy, int32_t cz, uint32_t table) {
    uint32_t h = static_cast<uint32_t>(cx) * 0x8da6b343u + static_cast<uint32_t>(cy) * 0xd8163841u +
                 static_cast<uint32_t>(cz) * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    return h & (table - 1u);
}

/// xyz of element j of an array of `stride` floats per element.
DRAPE_HD Vec3 load3(const float* base, int stride, int j) {
    const float* p = base + static_cast<int64_t>(j) * stride;
    return Vec3{p[0], p[1], p[2]};
}

// When to rebuild. Since the last rebuild every particle i has moved by some d_i, and a pair's
// distance has changed by at most |d_i - d_j|, which is at most the diagonal of the bounding
// box of all the d_i. The lists hold every pair that was within D (1 + margin), so while that
// diagonal stays within D margin no pair can have come closer than D unlisted. A cloth that
// falls or slides as a whole (every d_i alike) keeps its lists. The box is a min/max over
// ordered integer keys of the floats: exact and the same in any order (also for -0 and +0).

/// A float as an int that orders like the float.
DRAPE_HD int32_t ordered_key(float f) {
#if defined(__CUDA_ARCH__)
    const int32_t i = __float_as_int(f);
#else
    int32_t i;
    static_assert(sizeof i == sizeof f, "32-bit float");
    __builtin_memcpy(&i, &f, sizeof i);
#endif
    return i >= 0 ? i : i ^ 0x7fffffff;
}

/// The float of an ordered key.
DRAPE_HD float from_ordered_key(int32_t k) {
    const int32_t i = k >= 0 ? k : k ^ 0x7fffffff;
#if defined(__CUDA_ARCH__)
    return __int_as_float(i);
#else
    float f;
    __builtin_memcpy(&f, &i, sizeof f);
    return f;
#endif
}

/// Displacement box as ordered keys: min x, y, z, then max x, y, z.
struct DisplacementBox {
    int32_t k[6] = {0x7fffffff, 0x7fffffff, 0x7fffffff, -0x7fffffff - 1, -0x7fffffff - 1, -0x7fffffff - 1};
};

/// Grows the box by one particle's displacement since the rebuild.
DRAPE_HD void grow_box(DisplacementBox& b, Vec3 x, Vec3 built) {
    const Vec3 d = x - built;
    const int32_t v[3] = {ordered_key(d.x), ordered_key(d.y), ordered_key(d.z)};
    for (int a = 0; a < 3; ++a) {
        b.k[a] = v[a] < b.k[a] ? v[a] : b.k[a];
        b.k[3 + a] = v[a] > b.k[3 + a] ? v[a] : b.k[3 + a];
    }
}

/// True when the box's diagonal exceeds the margin: the lists may miss a contact.
DRAPE_HD bool lists_stale(const int32_t k[6], const SelfConsts& s) {
    const float ex = from_ordered_key(k[3]) - from_ordered_key(k[0]);
    const float ey = from_ordered_key(k[4]) - from_ordered_key(k[1]);
    const float ez = from_ordered_key(k[5]) - from_ordered_key(k[2]);
    return ex * ex + ey * ey + ez * ez > s.margin2;
}

/// The buckets after a rebuild: particles by bucket (ascending within one), and next to each
/// entry a copy of that particle's cell and position, so a bucket is scanned in one sweep.
struct BucketView {
    const int32_t* start = nullptr;    ///< table + 1 offsets
    const int32_t* entries = nullptr;  ///< particle of each entry
    const int32_t* cells = nullptr;    ///< 3 ints per entry: the particle's cell
    const float* x = nullptr;          ///< the particle's position at the rebuild
    int stride = 3;                    ///< floats per entry in x
};

/// True when a scanned entry j belongs in particle i's list: within the query distance now,
/// and not a rest neighbour (farther apart than kSelfRestExclusion D in the rest positions).
DRAPE_HD bool self_partner(Vec3 xi, Vec3 xj, Vec3 ri, Vec3 rj, const SelfConsts& s) {
    const Vec3 d = xi - xj;
    if (!(dot(d, d) < s.query2)) return false;
    const Vec3 dr = ri - rj;
    return !(dot(dr, dr) < s.exclude2);
}

/// Sorts a list's first min(count, kSelfMaxNeighbours) partners ascending (insertion sort: a
/// list holds a few). Sorted, a list's contacts are summed in partner order, so the result
/// depends only on which pairs touch, not on when the lists were built or how they were found.
DRAPE_HD void sort_list(int32_t* list, int count) {
    const int n = count < kSelfMaxNeighbours ? count : kSelfMaxNeighbours;
    for (int k = 1; k < n; ++k) {
        const int32_t v = list[k];
        int m = k - 1;
        while (m >= 0 && list[m] > v) {
            list[m + 1] = list[m];
            --m;
        }
        list[m + 1] = v;
    }
}

/// Builds particle i's contact list: up to kSelfMaxNeighbours partners j (self_partner),
/// found by scanning the 27 cells around i's cell (z, then y, then x, each from -1 to +1) and
/// each bucket in ascending particle order, then sorted (sort_list). A bucket entry counts
/// only for the cell it really lies in, so two cells hashed to one bucket never list a
/// partner twice. The scan stops after kSelfMaxCandidates entries of those cells (i itself
/// not counted). Returns the number found, which exceeds kSelfMaxNeighbours when the list
/// overflowed (those beyond are dropped). The CPU backends build the same lists a cell at a
/// time (common/host_contacts.cpp).
DRAPE_HD int self_query(int i, Vec3 xi, Cell ci, const SelfConsts& s, const Vec3* rest, const BucketView& bv,
                        int32_t* out) {
    const Vec3 ri = rest[i];
    int found = 0;
    int examined = 0;
    for (int dz = -1; dz <= 1 && examined <= kSelfMaxCandidates; ++dz) {
        for (int dy = -1; dy <= 1 && examined <= kSelfMaxCandidates; ++dy) {
            for (int dx = -1; dx <= 1 && examined <= kSelfMaxCandidates; ++dx) {
                const int32_t qx = ci.x + dx, qy = ci.y + dy, qz = ci.z + dz;
                const uint32_t b = cell_bucket(qx, qy, qz, s.table);
                const int end = bv.start[b + 1];
                for (int k = bv.start[b]; k < end; ++k) {
                    const int32_t* c = bv.cells + 3 * static_cast<int64_t>(k);
                    if (c[0] != qx || c[1] != qy || c[2] != qz) continue;
                    const int j = bv.entries[k];
                    if (j == i) continue;
                    if (++examined > kSelfMaxCandidates) break;
                    if (!self_partner(xi, load3(bv.x, bv.stride, k), ri, rest[j], s)) continue;
                    if (found < kSelfMaxNeighbours) out[found] = j;
                    ++found;
                }
            }
        }
    }
    sort_list(out, found);
    return found;
}

/// How much farther apart (m) a pair `len` apart, closer than D, is pushed: to D, or, when it
/// already was closer than D less one lift at the substep's start (`start`: its distance then),
/// toward that distance plus one lift but by one lift at most (common/depenetration.h: an
/// overlap made within the substep is resolved fully; one that was there parts at the bounded
/// speed and yields to the cloth, which otherwise would store the parting as stretch and throw
/// the layers when it lets go).
DRAPE_HD float self_gap(const SelfConsts& s, float start, float len) {
    const float t = start + s.lift;
    if (!(t < s.contact)) return s.contact - len;
    const float g = t - len;
    return g > s.lift ? s.lift : (g > 0.0f ? g : 0.0f);
}

/// New position of particle i after its self-contacts, gathered from the current positions
/// in list order: each partner closer than D pushes i out by i's mass share of the overlap
/// (self_gap) and removes the friction share of their relative displacement over
/// the substep; i moves by the mean over its contacts. `w` is read with stride `wstride` (inverse masses), the
/// list's partners with stride `lstride`.
DRAPE_HD Vec3 self_contact_position(int i, const SelfConsts& s, const float* x, const float* prev, int stride,
                                    const float* w, int wstride, const int32_t* list, int lstride, int count) {
    const Vec3 xi = load3(x, stride, i);
    const float wi = w[static_cast<int64_t>(i) * wstride];
    if (wi == 0.0f) return xi;
    const Vec3 pi = load3(prev, stride, i);
    const Vec3 di = xi - pi;
    const int n = count < kSelfMaxNeighbours ? count : kSelfMaxNeighbours;
    Vec3 sum{0.0f, 0.0f, 0.0f};
    int hits = 0;
    for (int k = 0; k < n; ++k) {
        const int j = list[static_cast<int64_t>(k) * lstride];
        const Vec3 xj = load3(x, stride, j);
        const Vec3 d = xi - xj;
        const float d2 = dot(d, d);
        if (!(d2 < s.contact2) || !(d2 > kMinConstraintLength * kMinConstraintLength)) continue;
        const float share = wi / (wi + w[static_cast<int64_t>(j) * wstride]);
        const float len = sqrtf(d2);
        const Vec3 pj = load3(prev, stride, j);
        const Vec3 push = d * (self_gap(s, length(pi - pj), len) / len * share);
        const Vec3 slip = ((xj - pj) - di) * (s.friction * share);
        sum += push + slip;
        ++hits;
    }
    if (hits == 0) return xi;
    return xi + sum * (1.0f / static_cast<float>(hits));
}

}  // namespace drape
