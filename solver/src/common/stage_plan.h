// The substep as data: the list of stages every backend walks, built once from the pass plan
// and the parameters (make_stage_plan in stage_plan.cpp is the one place that says what a
// substep is and in which order). Executors only dispatch on StageKind: the CPU executor
// (cpu/cpu_solver.cpp) runs each stage on its threads' shares and places barriers as the
// list says; the CUDA executor (cuda/cuda_solver.cpp) records one launch sequence per frame.
//
// A new stage (a force, a constraint kind, an attachment) is one StageKind value, one line in
// make_stage_plan, and one case in each executor's dispatch.
#pragma once

#include <vector>

#include "drape/params.h"
#include "drape/plan.h"
#include "drape/solver.h"

namespace drape {

/// What a stage does.
enum class StageKind {
    /// Every particle: v += g dt, p = x, x += v dt, then the sphere and the ground. With
    /// StageOp::fold_velocity it first finishes the previous substep (see folds()).
    Integrate,
    /// An independent pass of the plan: every constraint moves its two particles.
    Colored,
    /// The air (SimParams::air): every triangle's vertex force from its velocity relative to the
    /// wind (common/air_math.h), then every particle gathers its triangles' and moves.
    Air,
    /// The drag: the attached particle moves toward its target (attachment_position).
    Attach,
    /// A dependent pass of the plan: terms, rates, then every particle gathers its moves.
    Jacobi,
    /// Self-collision and the colliders (common/host_contacts.h, cuda/cuda_self_collision.h).
    Contacts,
    /// Every particle: back onto a surface the solve pulled it through, v = (x - p) / dt.
    Velocity,
    /// Vertex normals, for rendering.
    Normals,
};

/// One stage with what its executor needs.
struct StageOp {
    StageKind kind = StageKind::Integrate;  ///< what it does
    Stage timer = Stage::Integrate;         ///< where StageTimes reports its time
    int begin = 0;                          ///< Colored, Jacobi: first plan-order constraint
    int end = 0;                            ///< Colored, Jacobi: one past the last
    int adjacency = -1;                     ///< Jacobi: index into PassPlan::adjacency
    /// Integrate: at a substep s > 0 it first runs the Velocity stage of substep s - 1 on the
    /// same particles (one sweep over memory instead of two); the frame's last substep is
    /// finished by the frame's Velocity stage.
    bool fold_velocity = false;
    /// CPU: one thread runs it while the others wait (a pass too small to share: a barrier
    /// costs more than the pass). Only for stages whose code has no work-sharing inside.
    bool alone = false;
    /// CPU: the threads meet after it. False where the next stage runs alone too: a run of
    /// small passes shares the one barrier at its end.
    bool barrier = true;
};

/// The stages of a frame: `substep` repeated `substeps` times, then `frame` once.
struct StagePlan {
    int substeps = 0;              ///< substeps per frame
    std::vector<StageOp> substep;  ///< in order, every substep
    std::vector<StageOp> frame;    ///< in order, after the frame's last substep
};

/// The stages for the plan's `passes` and `params` (substeps, the air); `contacts`: the contact
/// stage does something (self-collision on or colliders present); `attached`: a particle is
/// attached to a drag target (FrameInputs).
StagePlan make_stage_plan(const std::vector<Pass>& passes, const SimParams& params, bool contacts,
                          bool attached = false);

/// True when `op` at substep `s` of a frame finishes the previous substep first.
inline bool folds(const StageOp& op, int s) { return op.fold_velocity && s > 0; }

}  // namespace drape
