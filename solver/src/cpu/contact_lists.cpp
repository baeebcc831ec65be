// The CPU's list rebuild. The particles are sorted into cells of the query distance
// (self_collision_math.h): through a dense grid over the cells' bounding box where it is small
// enough (tunables.h kSelfGridCellsPerParticle), where a row of three neighbouring cells is
// one range of the sorted particles, else through the hash of self_query. Then the lists are
// built a cell at a time: the entries of the 27 cells around the cell gathered once, in
// self_query's scan order (cells z, then y, then x; particles ascending within a cell), and
// each of the cell's particles' lists filtered from them. So every list is the one
// self_query (and the GPU) gives, in either mode, for any thread count.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/host_contacts.h"
#include "cpu/cpu_contacts.h"
#include "cpu/cpu_kernels.h"
#include "drape/tunables.h"

namespace drape {

namespace {

bool same_cell(const int32_t* a, const int32_t* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

}  // namespace

size_t HostContacts::max_grid_cells(int n) { return static_cast<size_t>(n) * kSelfGridCellsPerParticle; }

// The grid of this rebuild, from every thread's cell bounds (each thread derives the same).
HostContacts::Grid HostContacts::grid_of(int n) const {
    int32_t lo[3] = {INT32_MAX, INT32_MAX, INT32_MAX}, hi[3] = {INT32_MIN, INT32_MIN, INT32_MIN};
    for (int t = 0; t < omp_get_num_threads(); ++t)  // this team's threads
        for (int a = 0; a < 3; ++a) {
            const CellBounds& b = thread_cells_[static_cast<size_t>(t)];
            lo[a] = std::min(lo[a], b.lo[a]);
            hi[a] = std::max(hi[a], b.hi[a]);
        }
    Grid g;
    int64_t cells = 1;
    for (int a = 0; a < 3; ++a) {
        g.lo[a] = lo[a];
        g.dim[a] = static_cast<int64_t>(hi[a]) - lo[a] + 3;  // a cell of margin on each side
        const int64_t most = INT64_C(1) << 40;  // (far more than any grid used: no overflow)
        cells = cells > most / g.dim[a] ? most : cells * g.dim[a];
    }
    g.dense = cells <= static_cast<int64_t>(max_grid_cells(n));
    g.buckets = g.dense ? cells : static_cast<int64_t>(self_.table);
    return g;
}

// Bucket of a cell: its grid index, or its hash.
uint32_t HostContacts::bucket_in(const Grid& g, const int32_t* c) const {
    if (!g.dense) return cell_bucket(c[0], c[1], c[2], self_.table);
    return static_cast<uint32_t>((c[0] - g.lo[0] + 1) + g.dim[0] * ((c[1] - g.lo[1] + 1) + g.dim[1] * (c[2] - g.lo[2] + 1)));
}

// Called by every thread of the team (or one thread outside a region).
void HostContacts::rebuild(const float* x, int stride, int n) {
#pragma omp single
    size_scratch(omp_get_num_threads(), n);  // (set_params sized it for the usual team)
    CellBounds mine;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
        const Vec3 xi = load3(x, stride, i);
        const Cell c = cell_of(xi, self_.inv_cell);
        const int32_t cc[3] = {c.x, c.y, c.z};
        for (int a = 0; a < 3; ++a) {
            cells_[3 * static_cast<size_t>(i) + a] = cc[a];
            mine.lo[a] = std::min(mine.lo[a], cc[a]);
            mine.hi[a] = std::max(mine.hi[a], cc[a]);
        }
        for (int k = 0; k < stride && k < 4; ++k) built_[4 * static_cast<size_t>(i) + k] = x[static_cast<int64_t>(i) * stride + k];
    }
    thread_cells_[static_cast<size_t>(omp_get_thread_num())] = mine;
#pragma omp barrier
    const Grid g = grid_of(n);
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) bucket_of_[i] = bucket_in(g, &cells_[3 * static_cast<size_t>(i)]);
#pragma omp single
    {
        fill_buckets(n, static_cast<int>(g.buckets));
        force_ = false;
        ++rebuilds_;
    }
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k) {  // copies next to the entries: a bucket is one sweep
        const int j = bucket_entries_[k];
        for (int a = 0; a < 3; ++a) entry_cells_[3 * static_cast<size_t>(k) + a] = cells_[3 * static_cast<size_t>(j) + a];
        float* e = &entry4_[4 * static_cast<size_t>(k)];
        const Vec3 p = load3(x, stride, j);
        e[0] = p.x;
        e[1] = p.y;
        e[2] = p.z;
        std::memcpy(e + 3, &j, sizeof j);
    }
    if (g.dense) lists_by_grid(g, n);
    else lists_by_hash();
}

// A cell is a bucket: its entries are one run of the sorted particles, and the three cells of
// a row are one range.
void HostContacts::lists_by_grid(const Grid& g, int n) {
    ThreadScratch& mine = scratch_[static_cast<size_t>(omp_get_thread_num())];
    const int64_t row = g.dim[0], plane = g.dim[0] * g.dim[1];
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k) {
        const uint32_t b = bucket_of_[bucket_entries_[k]];
        if (k > 0 && bucket_of_[bucket_entries_[k - 1]] == b) continue;  // not the cell's first
        int count = 0;
        for (int dz = -1; dz <= 1 && count <= kSelfMaxCandidates; ++dz)
            for (int dy = -1; dy <= 1 && count <= kSelfMaxCandidates; ++dy) {
                const int64_t mid = b + dy * row + dz * plane;
                count = append_candidates(bucket_start_[mid - 1], bucket_start_[mid + 2], mine.candidates, count);
            }
        pad_candidates(mine.candidates, count);
        const int end = bucket_start_[b + 1];
        for (int e = k; e < end; ++e) list_from_candidates(bucket_entries_[e], e, mine, count);
    }
}

// A bucket may hold several cells: each is done once, from its first entry in the bucket.
void HostContacts::lists_by_hash() {
    ThreadScratch& mine = scratch_[static_cast<size_t>(omp_get_thread_num())];
    int32_t* firsts = mine.firsts.data();
    const int table = static_cast<int>(self_.table);
    const int32_t* cells = entry_cells_.data();
#pragma omp for schedule(static)
    for (int b = 0; b < table; ++b) {
        const int begin = bucket_start_[b], end = bucket_start_[b + 1];
        int distinct = 0;  // cells of this bucket done so far (their first entries)
        for (int k = begin; k < end; ++k) {
            const int32_t* c = cells + 3 * static_cast<size_t>(k);
            bool seen = false;
            for (int e = 0; e < distinct && !seen; ++e) seen = same_cell(cells + 3 * static_cast<size_t>(firsts[e]), c);
            if (seen) continue;
            firsts[distinct++] = k;
            int count = 0;
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int32_t q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
                        const uint32_t qb = cell_bucket(q[0], q[1], q[2], self_.table);
                        for (int e = bucket_start_[qb]; e < bucket_start_[qb + 1] && count <= kSelfMaxCandidates; ++e)
                            if (same_cell(cells + 3 * static_cast<size_t>(e), q)) count = append_candidates(e, e + 1, mine.candidates, count);
                    }
            pad_candidates(mine.candidates, count);
            for (int e = k; e < end; ++e)
                if (same_cell(cells + 3 * static_cast<size_t>(e), c)) list_from_candidates(bucket_entries_[e], e, mine, count);
        }
    }
}

// Counting sort of the particles by bucket: counts, exclusive prefix sums, then one ordered
// pass, so each bucket lists its particles in ascending order (the order the GPU sorts to).
void HostContacts::fill_buckets(int n, int buckets) {
    int32_t* start = bucket_start_.data();
    std::fill(start, start + buckets + 1, 0);
    for (int i = 0; i < n; ++i) ++start[bucket_of_[i] + 1];
    for (int b = 1; b <= buckets; ++b) start[b] += start[b - 1];
    for (int i = 0; i < n; ++i) bucket_entries_[start[bucket_of_[i]]++] = i;  // start[b]: b's next slot
    for (int b = buckets; b > 0; --b) start[b] = start[b - 1];  // each now ends where the next begins
    start[0] = 0;
}

// Entries [begin, end) after the first `count` candidates, up to what any particle can read:
// kSelfMaxCandidates + 1 (one of them may be the particle itself). Returns the new count.
// Copied in whole chunks (a range holds a few entries): the arrays have room past their ends,
// and what a chunk writes past the range is overwritten by the next range or the padding.
int HostContacts::append_candidates(int begin, int end, Candidates& c, int count) const {
    const int len = std::min(end, begin + kSelfMaxCandidates + 1 - count) - begin;
    float* to = c.c4.data() + 4 * static_cast<size_t>(count);
    const float* from = entry4_.data() + 4 * static_cast<size_t>(begin);
    for (int k = 0; k < len; k += kChunk) std::memcpy(to + 4 * k, from + 4 * k, 16 * kChunk);
    return count + std::max(len, 0);
}

// Candidates that never pass after the first `count`, to a whole number of list blocks.
void HostContacts::pad_candidates(Candidates& c, int count) {
    const int32_t none = -1;
    for (int k = count; k % cpu::kSelfListBlock != 0; ++k) {
        float* p = &c.c4[4 * static_cast<size_t>(k)];
        p[0] = p[1] = p[2] = HUGE_VALF;
        std::memcpy(p + 3, &none, sizeof none);
    }
}

// Particle i's list (entry e) from its cell's candidates: self_query's list, into list_.
void HostContacts::list_from_candidates(int i, int e, ThreadScratch& t, int count) {
    const float* c4 = t.candidates.c4.data();
    if (count > kSelfMaxCandidates) {  // self_query examines kSelfMaxCandidates others at most
        bool self = false;
        for (int k = 0; k < count && !self; ++k) self = cpu::candidate_particle(c4, k) == i;
        if (!self) count = kSelfMaxCandidates;
    }
    const int near = cpu::near_candidates(cpu::get3(entry4_.data(), e), i, c4, count, self_.query2, t.near.data());
    const Vec3 ri = rest_[i];
    int32_t list[kSelfMaxNeighbours];
    int found = 0;
    for (int k = 0; k < near; ++k) {
        const int j = cpu::candidate_particle(c4, t.near[k]);
        const Vec3 dr = ri - rest_[j];
        if (dot(dr, dr) < self_.exclude2) continue;  // the rest exclusion of self_partner
        if (found < kSelfMaxNeighbours) list[found] = j;
        ++found;
    }
    sort_list(list, found);
    for (int k = 0; k < std::min(found, kSelfMaxNeighbours); ++k) list_[cpu::list_slot(i, k)] = list[k];
    list_count_[i] = found;
}

}  // namespace drape
