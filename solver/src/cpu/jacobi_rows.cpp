// make_jacobi_rows: the layout of a Jacobi pass's rows that the sweeps of cpu_jacobi.cpp read
// (cpu_kernels.h, JacobiRows), built once per plan; plain code, compiled once.
#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "cpu/cpu_kernels.h"
#include "drape/tunables.h"

namespace drape::cpu {

namespace {
// Slot code of row entry e (2 c + side) of particle i: the other particle, c's type, the side.
int32_t slot_code(const DistanceConstraint& con, int32_t e) {
    const int32_t side = e & 1;
    return (side ? con.a : con.b) * 16 + static_cast<int32_t>(con.type) * 2 + side;
}
// Where few particles have entries (tunables.h kJacobiSparseShare): those particles, and room
// for every slot's term; elsewhere nothing (the sweeps).
void make_sparse(JacobiRows& rows) {
    const std::vector<int32_t>& off = rows.csr->offsets;
    const int n = off.empty() ? 0 : static_cast<int>(off.size()) - 1;
    for (int i = 0; i < n; ++i)
        if (off[i + 1] > off[i]) rows.touched.push_back(i);
    if (rows.touched.empty() || static_cast<long long>(rows.touched.size()) * kJacobiSparseShare > n) {
        rows.touched.clear();
        return;
    }
    int all = kJacobiBlock;
    while (all < static_cast<int>(rows.slots.size())) all *= 2;
    rows.all_mask = all - 1;
    rows.all_terms.assign(4 * static_cast<size_t>(all), 0.0f);
}
}  // namespace

JacobiRows make_jacobi_rows(const Csr& adjacency, const std::vector<DistanceConstraint>& constraints) {
    static_assert(kMaxParticles * 16 <= INT32_MAX && kNumConstraintTypes <= 4, "slot code must fit");
    JacobiRows rows;
    rows.csr = &adjacency;
    const std::vector<int32_t>& off = adjacency.offsets;
    const std::vector<int32_t>& ent = adjacency.entries;
    const int n = off.empty() ? 0 : static_cast<int>(off.size()) - 1;
    const int blocks = (n + kJacobiBlock - 1) / kJacobiBlock;
    rows.start.resize(blocks);
    rows.wide.resize(blocks);
    auto add = [&](int32_t code, float rest) {
        rows.slots.push_back(code);
        rows.rest.push_back(rest);
    };
    for (int b = 0; b < blocks; ++b) {
        const int lo = b * kJacobiBlock, hi = std::min(n, lo + kJacobiBlock);
        int longest = 0;
        for (int i = lo; i < hi; ++i) longest = std::max(longest, off[i + 1] - off[i]);
        rows.start[b] = static_cast<int32_t>(rows.slots.size());
        rows.wide[b] = static_cast<long long>(longest) * kJacobiBlock <= kJacobiBlockPadding * (off[hi] - off[lo]);
        if (!rows.wide[b]) {
            for (int e = off[lo]; e < off[hi]; ++e)
                add(slot_code(constraints[ent[e] >> 1], ent[e]), constraints[ent[e] >> 1].rest);
            while (rows.slots.size() % kJacobiBlock) add(lo * 16, 0.0f);  // the next block's steps stay whole
            continue;
        }
        for (int k = 0; k < longest; ++k)
            for (int j = 0; j < kJacobiBlock; ++j) {
                const int i = std::min(lo + j, hi - 1);
                if (lo + j < hi && k < off[i + 1] - off[i]) {
                    const int32_t e = ent[off[i] + k];
                    add(slot_code(constraints[e >> 1], e), constraints[e >> 1].rest);
                } else {
                    add(i * 16, 0.0f);  // the particle itself: a zero term
                }
            }
    }
    for (int i = 0; i < n; ++i)
        for (int e = off[i]; e < off[i + 1]; ++e) {
            const DistanceConstraint& con = constraints[ent[e] >> 1];
            const int other = (ent[e] & 1) ? con.a : con.b;
            rows.reach = std::max(rows.reach, std::abs(other / kJacobiBlock - i / kJacobiBlock));
        }
    // The ring of jacobi_pass: a power of two of slots >= those of any reach + 1 blocks.
    const int total = static_cast<int>(rows.slots.size());
    int window = 0;
    for (int b = 0; b < blocks; ++b) {
        const int last = std::min(blocks, b + rows.reach + 1);
        window = std::max(window, (last < blocks ? rows.start[last] : total) - rows.start[b]);
    }
    rows.ring = kJacobiBlock;
    while (rows.ring < window) rows.ring *= 2;
    rows.terms.assign(4 * static_cast<size_t>(rows.ring), 0.0f);
    make_sparse(rows);
    return rows;
}

}  // namespace drape::cpu
