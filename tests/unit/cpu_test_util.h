// Helpers shared by the CPU kernel and backend tests (drape_cpu_tests, one unity build).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/cpu_kernels.h"
#include "drape/math.h"

namespace drape::test {

/// True when the two arrays hold the same bits (not merely equal floats: -0 and +0 differ).
inline bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

/// Runs `body` once per SIMD target this machine has, the kernels forced to it, then restores
/// the default choice.
template <class F>
void for_each_target(F body) {
    const std::vector<int64_t> targets = cpu::simd_targets_here();
    ASSERT_FALSE(targets.empty());
    for (int64_t t : targets) {
        cpu::force_simd_target(t);
        SCOPED_TRACE(cpu::simd_target() + " (" + std::to_string(cpu::simd_lanes()) + " lanes)");
        body();
    }
    cpu::force_simd_target(0);
}

}  // namespace drape::test
