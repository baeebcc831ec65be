// The stage list every backend walks (solver/src/common/stage_plan.h): the substep's order,
// the contact stage only when on, the velocity folded into the next integrate, and the CPU's
// barrier economy (a run of small passes alone on one thread, sharing one barrier), tiled
// passes as one stage each, integrated inside the first only where the executor asks.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/stage_plan.h"
#include "drape/tunables.h"

namespace drape {
namespace {

Pass pass(int begin, int size, bool independent, int adjacency = -1) {
    Pass p;
    p.begin = begin;
    p.end = begin + size;
    p.independent = independent;
    p.adjacency = adjacency;
    return p;
}

Pass tiled_pass(int begin, int size, int tiling) {
    Pass p = pass(begin, size, false);
    p.tiling = tiling;
    return p;
}

StageOptions with(bool contacts, bool integrate_in_tiles = false) {
    StageOptions o;
    o.contacts = contacts;
    o.integrate_in_tiles = integrate_in_tiles;
    return o;
}

// The tiled mode's shape: a small Jacobi pass of hubs, then three tiled passes (the last small).
std::vector<Pass> tiled_passes() {
    const int big = kSerialPassMax;
    return {pass(0, 3, false, 0), tiled_pass(3, big, 0), tiled_pass(3 + big, big, 1),
            tiled_pass(3 + 2 * big, 5, 2)};
}

// Big colored, two small colored, a big Jacobi, a small Jacobi.
std::vector<Pass> mixed_passes() {
    const int big = kSerialPassMax, small = kSerialPassMax - 1;
    return {pass(0, big, true), pass(big, small, true), pass(big + small, 1, true),
            pass(big + small + 1, big, false, 0), pass(2 * big + small + 1, small, false, 1)};
}

TEST(StagePlan, SubstepIsIntegratePassesContactsAndTheFrameEndsWithVelocityAndNormals) {
    SimParams params;
    params.substeps = 7;
    const std::vector<Pass> passes = mixed_passes();
    for (bool contacts : {false, true}) {
        SCOPED_TRACE(contacts ? "contacts" : "no contacts");
        const StagePlan s = make_stage_plan(passes, params, with(contacts));
        EXPECT_EQ(s.substeps, 7);
        ASSERT_EQ(s.substep.size(), 1 + passes.size() + (contacts ? 1 : 0));
        EXPECT_EQ(s.substep.front().kind, StageKind::Integrate);
        EXPECT_EQ(s.substep.front().timer, Stage::Integrate);
        for (size_t k = 0; k < passes.size(); ++k) {
            const StageOp& op = s.substep[1 + k];
            EXPECT_EQ(op.kind, passes[k].independent ? StageKind::Colored : StageKind::Jacobi) << k;
            EXPECT_EQ(op.timer, passes[k].independent ? Stage::SolveColored : Stage::SolveJacobi) << k;
            EXPECT_EQ(op.begin, passes[k].begin) << k;
            EXPECT_EQ(op.end, passes[k].end) << k;
            EXPECT_EQ(op.adjacency, passes[k].adjacency) << k;
        }
        if (contacts) {
            EXPECT_EQ(s.substep.back().kind, StageKind::Contacts);
            EXPECT_EQ(s.substep.back().timer, Stage::Collision);
            EXPECT_TRUE(s.substep.back().barrier);
            EXPECT_FALSE(s.substep.back().alone);  // its loops are work-shared by every thread
        }
        ASSERT_EQ(s.frame.size(), 2u);
        EXPECT_EQ(s.frame[0].kind, StageKind::Velocity);
        EXPECT_TRUE(s.frame[0].barrier);  // the normals read every thread's positions
        EXPECT_EQ(s.frame[1].kind, StageKind::Normals);
    }
}

TEST(StagePlan, VelocityIsFoldedIntoTheNextIntegrateOnly) {
    const StagePlan s = make_stage_plan(mixed_passes(), SimParams{}, with(false));
    const StageOp& integrate = s.substep.front();
    EXPECT_FALSE(folds(integrate, 0));  // the previous frame ended with its own velocity stage
    EXPECT_TRUE(folds(integrate, 1));
    EXPECT_TRUE(folds(integrate, 29));
    for (size_t k = 1; k < s.substep.size(); ++k) EXPECT_FALSE(folds(s.substep[k], 1)) << k;
}

TEST(StagePlan, SmallPassesRunAloneAndShareTheBarrierAtTheEndOfTheirRun) {
    const StagePlan s = make_stage_plan(mixed_passes(), SimParams{}, with(false));
    // integrate, big, small, small, big Jacobi, small Jacobi
    const bool alone[] = {false, false, true, true, false, true};
    const bool barrier[] = {true, true, false, true, true, true};
    ASSERT_EQ(s.substep.size(), 6u);
    for (size_t k = 0; k < s.substep.size(); ++k) {
        EXPECT_EQ(s.substep[k].alone, alone[k]) << k;
        EXPECT_EQ(s.substep[k].barrier, barrier[k]) << k;
    }
}

TEST(StagePlan, ATiledPassIsOneStageOfItsTiling) {
    const std::vector<Pass> passes = tiled_passes();
    const StagePlan s = make_stage_plan(passes, SimParams{}, with(true));
    // integrate, the hubs' Jacobi pass, three tiled passes, contacts
    ASSERT_EQ(s.substep.size(), 6u);
    EXPECT_EQ(s.substep[0].kind, StageKind::Integrate);
    EXPECT_EQ(s.substep[1].kind, StageKind::Jacobi);
    EXPECT_EQ(s.substep[1].tiling, -1);
    for (int k = 1; k < 4; ++k) {
        const StageOp& op = s.substep[1 + k];
        EXPECT_EQ(op.kind, StageKind::Tiled) << k;
        EXPECT_EQ(op.timer, Stage::SolveColored) << k;
        EXPECT_EQ(op.tiling, passes[k].tiling) << k;
        EXPECT_EQ(op.adjacency, -1) << k;
        EXPECT_EQ(op.begin, passes[k].begin) << k;
        EXPECT_EQ(op.end, passes[k].end) << k;
        EXPECT_FALSE(op.integrate) << k;  // the CPU's list: an Integrate stage of its own
        EXPECT_TRUE(op.barrier) << k;     // one barrier per tiled pass
    }
    EXPECT_TRUE(s.substep[1].alone);   // 3 hubs
    EXPECT_FALSE(s.substep[2].alone);  // big tiled passes: tiles shared by the threads
    EXPECT_TRUE(s.substep[4].alone);   // a tiled pass of 5 constraints
    EXPECT_EQ(s.substep[5].kind, StageKind::Contacts);
}

TEST(StagePlan, TheFirstTiledPassIntegratesOnlyWhereAskedAndFirst) {
    std::vector<Pass> passes = tiled_passes();
    passes.erase(passes.begin());  // no hubs: the tiled pass is first
    passes.back().end = passes.back().begin + kSerialPassMax;
    const StagePlan s = make_stage_plan(passes, SimParams{}, with(false, true));
    ASSERT_EQ(s.substep.size(), 3u);  // no Integrate stage
    EXPECT_TRUE(s.substep[0].integrate);
    EXPECT_FALSE(folds(s.substep[0], 0));
    EXPECT_TRUE(folds(s.substep[0], 1));  // it finishes the previous substep as Integrate does
    EXPECT_FALSE(s.substep[0].alone);
    for (size_t k = 1; k < s.substep.size(); ++k) {
        EXPECT_FALSE(s.substep[k].integrate) << k;
        EXPECT_FALSE(folds(s.substep[k], 1)) << k;
    }
    // Asked for, but the first pass is not tiled (the hubs' Jacobi pass): an Integrate stage.
    const StagePlan hubs = make_stage_plan(tiled_passes(), SimParams{}, with(false, true));
    ASSERT_EQ(hubs.substep.size(), 5u);
    EXPECT_EQ(hubs.substep[0].kind, StageKind::Integrate);
    for (const StageOp& op : hubs.substep) EXPECT_FALSE(op.integrate);
}

// Stages that read or set predictions before the solve (the air, the drag, particles held by
// colliders) need every particle integrated first: with any of them an Integrate stage leads,
// the stage follows it and no tiled pass integrates, even where the executor asks for it.
// (With the integration folded into the first tiled pass and collider-held particles, the
// Carry stage once took the fold and nothing integrated: the cuda tiled mode went wrong.)
TEST(StagePlan, StagesBeforeTheSolveKeepIntegrateOutOfTheTiles) {
    std::vector<Pass> passes = tiled_passes();
    passes.erase(passes.begin());  // no hubs: the tiled pass is first
    for (int which = 0; which < 3; ++which) {
        SCOPED_TRACE(which);
        SimParams params;
        StageOptions o = with(false, true);
        StageKind expected = StageKind::Air;
        if (which == 0) params.air.on = true;
        if (which == 1) o.attached = true, expected = StageKind::Dashpot;
        if (which == 2) o.carried = true, expected = StageKind::Carry;
        const StagePlan s = make_stage_plan(passes, params, o);
        ASSERT_GE(s.substep.size(), 3u);
        EXPECT_EQ(s.substep[0].kind, StageKind::Integrate);
        EXPECT_TRUE(s.substep[0].fold_velocity);
        EXPECT_EQ(s.substep[1].kind, expected);
        for (const StageOp& op : s.substep) {
            EXPECT_FALSE(op.integrate);
            if (op.kind != StageKind::Integrate) {
                EXPECT_FALSE(op.fold_velocity);
            }
        }
    }
}

// The forces stage: the air and the drag's attachment come right after integrate, only when
// on (without them the list, and so the bits, is what it was), timed as "forces".
TEST(StagePlan, AirAndAttachmentFollowIntegrateOnlyWhenOn) {
    SimParams params;
    const std::vector<Pass> passes = mixed_passes();
    const size_t plain = make_stage_plan(passes, params, with(false)).substep.size();
    for (bool air : {false, true})
        for (bool attached : {false, true}) {
            params.air.on = air;
            StageOptions o = with(false);
            o.attached = attached;
            const StagePlan s = make_stage_plan(passes, params, o);
            ASSERT_EQ(s.substep.size(), plain + (air ? 1 : 0) + (attached ? 2 : 0));  // the dashpot too
            size_t k = 1;
            if (air) {
                EXPECT_EQ(s.substep[k].kind, StageKind::Air);
                EXPECT_EQ(s.substep[k].timer, Stage::Forces);
                EXPECT_FALSE(s.substep[k].alone);  // its loops are work-shared
                ++k;
            }
            if (attached) {
                EXPECT_EQ(s.substep[k].kind, StageKind::Dashpot);  // the default drag damping is on
                EXPECT_EQ(s.substep[k].timer, Stage::Forces);
                EXPECT_FALSE(s.substep[k].alone);  // a sum over every particle, work-shared
                EXPECT_TRUE(s.substep[k].barrier);  // Attach reads the positions it moved
                ++k;
                EXPECT_EQ(s.substep[k].kind, StageKind::Attach);
                EXPECT_EQ(s.substep[k].timer, Stage::Forces);
                EXPECT_TRUE(s.substep[k].alone);  // one particle
                EXPECT_TRUE(s.substep[k].barrier);
                ++k;
            }
            EXPECT_EQ(s.substep[k].kind, StageKind::Colored);  // then the passes
        }
}

// The drag's dashpot comes only with the drag and only while its damping is on: at 0 the drag
// runs the stages (and bits) it had before the dashpot; without a drag it never runs.
TEST(StagePlan, DashpotOnlyWithADampedDrag) {
    SimParams params;
    const std::vector<Pass> passes = mixed_passes();
    auto count = [&](const StageOptions& o) {
        const StagePlan s = make_stage_plan(passes, params, o);
        return std::count_if(s.substep.begin(), s.substep.end(),
                             [](const StageOp& op) { return op.kind == StageKind::Dashpot; });
    };
    StageOptions held = with(false);
    held.attached = true;
    EXPECT_EQ(count(with(false)), 0);
    EXPECT_EQ(count(held), 1);
    params.drag_damping = 0.0f;
    EXPECT_EQ(count(held), 0);
}

}  // namespace
}  // namespace drape
