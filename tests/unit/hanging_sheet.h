// The tearing tests' cloth: a 24 x 24 sheet of 5 cm cells hanging from its two top corners, no
// sphere, no ground, torn at 2 % strain (shared by test_tearing.cpp and, on the GPU,
// test_cuda_tearing.cpp).
#pragma once

#include <gtest/gtest.h>

#include "drape/cloth_spec.h"
#include "drape/model.h"
#include "drape/params.h"

namespace drape::hanging_sheet {

/// Frames over which the sheet tears (its corners tear off their pins first).
constexpr int kFrames = 120;

/// The sheet swings down (3.5 % at most without tearing) and tears off. Without tethers: they
/// hold every particle within its rest distance of its pin, so the constraints at the pins (the
/// ones that tear here) carry no stretch (Tethers.* tests).
inline SimParams params() {
    SimParams p;
    p.tethers = false;
    p.sphere = false;
    p.ground = false;
    p.tear_strain = 0.02f;
    return p;
}

/// The sheet, pinned at its top corners.
inline ClothModel cloth() {
    GridSpec g;
    g.nx = g.ny = 24;
    g.spacing = 0.05f;
    Result<ClothModel> m = build_grid(g);
    EXPECT_TRUE(m.ok());
    ClothModel c = m.take();
    apply_pins(c, Pins::TopCorners);
    return c;
}

}  // namespace drape::hanging_sheet
