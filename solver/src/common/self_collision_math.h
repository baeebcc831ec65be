// Self-collision formulas, written once for every backend (CUDA compiles them as
// __host__ __device__). Every particle is a sphere of radius r; pairs closer than the contact
// distance D = 2r are pushed apart, with friction, except pairs closer than D in the model's
// initial positions (the cloth's own neighbours).
//
// Neighbour search is a dense spatial hash: cells of the query distance D (1 + margin), each
// particle's cell hashed into a table of 2n buckets, the buckets filled by a counting sort
// (prefix sums), particles ascending within a bucket. From it every particle collects a list
// of up to kSelfMaxNeighbours partners within the query distance, scanning the 27 cells
// around its own in a fixed order; the lists are rebuilt only once some particle has moved
// more than half the margin. Each substep every particle then *gathers* its contacts from the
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
    float half_margin2 = 0.0f;  ///< (D margin / 2)^2: moving farther triggers a rebuild
    float friction = 0.0f;      ///< share of the relative displacement removed on contact
    uint32_t table = 1;         ///< hash buckets
};

/// Derives the constants from the radius, the friction and the particle count.
inline SelfConsts make_self_consts(float radius, float friction, int num_particles) {
    SelfConsts s;
    s.contact = 2.0f * radius;
    s.contact2 = s.contact * s.contact;
    const float query = s.contact * (1.0f + kSelfMargin);
    s.query2 = query * query;
    s.inv_cell = 1.0f / query;
    const float ex = kSelfRestExclusion * s.contact;
    s.exclude2 = ex * ex;
    const float hm = 0.5f * kSelfMargin * s.contact;
    s.half_margin2 = hm * hm;
    s.friction = friction;
    s.table = static_cast<uint32_t>(num_particles > 0 ? 2 * num_particles : 1);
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

/// Bucket of a cell (unsigned arithmetic: wrap-around is defined).
DRAPE_HD uint32_t cell_bucket(int32_t cx, int32_t cy, int32_t cz, uint32_t table) {
    const uint32_t h = (static_cast<uint32_t>(cx) * 92837111u) ^ (static_cast<uint32_t>(cy) * 689287499u) ^
                       (static_cast<uint32_t>(cz) * 283923481u);
    return h % table;
}

/// xyz of element j of an array of `stride` floats per element.
DRAPE_HD Vec3 load3(const float* base, int stride, int j) {
    const float* p = base + static_cast<int64_t>(j) * stride;
    return Vec3{p[0], p[1], p[2]};
}

/// True when the hash must be rebuilt for this particle: it moved more than half the margin.
DRAPE_HD bool moved_beyond_margin(Vec3 x, Vec3 built, const SelfConsts& s) {
    const Vec3 d = x - built;
    return dot(d, d) > s.half_margin2;
}

/// Builds particle i's contact list: up to kSelfMaxNeighbours partners j within the query
/// distance that were not rest neighbours, found by scanning the 27 cells around i's cell
/// (z, then y, then x, each from -1 to +1) and each bucket in ascending particle order. A
/// bucket entry counts only for the cell it really lies in (`cells`, 3 ints per particle),
/// so two cells hashed to one bucket never list a partner twice. Returns the number found,
/// which exceeds kSelfMaxNeighbours when the list overflowed (those beyond are dropped).
DRAPE_HD int self_query(int i, const SelfConsts& s, const float* x, int stride, const Vec3* rest,
                        const int32_t* cells, const int32_t* bucket_start, const int32_t* bucket_entries,
                        int32_t* out) {
    const Vec3 xi = load3(x, stride, i);
    const Vec3 ri = rest[i];
    const int32_t cx = cells[3 * i], cy = cells[3 * i + 1], cz = cells[3 * i + 2];
    int found = 0;
    int examined = 0;
    for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const int32_t qx = cx + dx, qy = cy + dy, qz = cz + dz;
                const uint32_t b = cell_bucket(qx, qy, qz, s.table);
                const int end = bucket_start[b + 1];
                for (int k = bucket_start[b]; k < end; ++k) {
                    const int j = bucket_entries[k];
                    if (j == i || cells[3 * j] != qx || cells[3 * j + 1] != qy || cells[3 * j + 2] != qz) continue;
                    if (++examined > kSelfMaxCandidates) return found;
                    const Vec3 d = xi - load3(x, stride, j);
                    if (!(dot(d, d) < s.query2)) continue;
                    const Vec3 dr = ri - rest[j];
                    if (dot(dr, dr) < s.exclude2) continue;
                    if (found < kSelfMaxNeighbours) out[found] = j;
                    ++found;
                }
            }
        }
    }
    return found;
}

/// New position of particle i after its self-contacts, gathered from the current positions
/// in list order: each partner closer than D pushes i out by i's mass share of the overlap
/// and removes the friction share of their relative displacement over the substep; i moves
/// by the mean over its contacts. `w` is read with stride `wstride` (inverse masses).
DRAPE_HD Vec3 self_contact_position(int i, const SelfConsts& s, const float* x, const float* prev, int stride,
                                    const float* w, int wstride, const int32_t* list, int count) {
    const Vec3 xi = load3(x, stride, i);
    const float wi = w[static_cast<int64_t>(i) * wstride];
    if (wi == 0.0f) return xi;
    const Vec3 di = xi - load3(prev, stride, i);
    const int n = count < kSelfMaxNeighbours ? count : kSelfMaxNeighbours;
    Vec3 sum{0.0f, 0.0f, 0.0f};
    int hits = 0;
    for (int k = 0; k < n; ++k) {
        const int j = list[k];
        const Vec3 xj = load3(x, stride, j);
        const Vec3 d = xi - xj;
        const float d2 = dot(d, d);
        if (!(d2 < s.contact2) || !(d2 > kMinConstraintLength * kMinConstraintLength)) continue;
        const float share = wi / (wi + w[static_cast<int64_t>(j) * wstride]);
        const float len = sqrtf(d2);
        const Vec3 push = d * ((s.contact - len) / len * share);
        const Vec3 slip = ((xj - load3(prev, stride, j)) - di) * (s.friction * share);
        sum += push + slip;
        ++hits;
    }
    if (hits == 0) return xi;
    return xi + sum * (1.0f / static_cast<float>(hits));
}

}  // namespace drape
