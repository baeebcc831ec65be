// Two cloths lying through each other, the scene of the tests that switch self-collision on
// over interpenetrating layers (ContactEnergy in test_contact_energy.cpp, RestPop in
// tests/ui/rest_pop_tests.cpp).
#pragma once

#include <gtest/gtest.h>

#include "drape/cloth_spec.h"
#include "drape/model.h"

namespace drape {

/// Appends a copy of `m` whose rest shape lies 5 m above (so every pair of the two is one that
/// self-collision keeps apart) and starts 2.7 cm off the first cloth and 4 mm above it.
inline void add_layer_through(ClothModel& m) {
    const int n = m.num_particles();
    CopySpec copies;
    copies.count = 2;
    copies.offset = Vec3{0.0f, 5.0f, 0.0f};  // far apart at rest: never "neighbours"
    copies.turn_deg = 0.0f;
    ASSERT_TRUE(copy_cloth(m, copies).ok());
    m.start = m.positions;
    for (int i = 0; i < n; ++i)
        m.start[static_cast<size_t>(n + i)] = m.positions[static_cast<size_t>(i)] + Vec3{0.021f, 0.004f, 0.017f};
}

}  // namespace drape
