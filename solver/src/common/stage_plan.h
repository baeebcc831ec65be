// The substep as data: the list of stages every backend walks, built once from the pass plan
// and the parameters (make_stage_plan in stage_plan.cpp is the one place that says what a
// substep is and in which order). Executors only dispatch on StageKind: the CPU executor
// (cpu/cpu_solver.cpp) runs each stage on its threads' shares and places barriers as the
// list says (a tiled pass: a range of tiles per thread, one barrier); the CUDA executor
// (cuda/cuda_frame.cpp) records one launch sequence per frame (a tiled pass: one kernel, a
// block per tile).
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
    /// Every particle: v += g dt, p = x, x += v dt, then the colliders resolved before the solve
    /// (the sphere and the ground: SubstepConsts::integrate_colliders). With
    /// StageOp::fold_velocity it first finishes the previous substep (see folds()).
    Integrate,
    /// An independent pass of the plan: every constraint moves its two particles.
    Colored,
    /// The air (SimParams::air): every triangle's vertex force from its velocity relative to the
    /// wind (common/air_math.h), then every particle gathers its triangles' and moves.
    Air,
    /// The drag's dashpot (SimParams::drag_damping > 0, only with Attach, right before it):
    /// every free particle's prediction moves by the same vector, taking a fraction of the
    /// cloth's mean velocity relative to the anchor's (common/dashpot_math.h).
    Dashpot,
    /// The drag: the attached particle moves toward its target (attachment_position).
    Attach,
    /// Particles held by colliders go where their collider is at the substep's end
    /// (attachment_at, common/collider_frames.h), before the solve.
    Carry,
    /// A dependent pass of the plan: terms, rates, then every particle gathers its moves.
    Jacobi,
    /// A tiled pass of the plan: tile by tile, each tile's colors in order (tiles share no
    /// particle, so tiles may run on any thread or block in any order: same bits).
    Tiled,
    /// Every tethered particle: back within its tether's length of its pin (common/tethers.h).
    Tether,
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
    int tiling = -1;                        ///< Tiled: index into PassPlan::tilings
    /// Tiled: each tile integrates its particles before solving them (with fold_velocity as
    /// Integrate's); the substep then has no Integrate stage. Only for a first tiled pass whose
    /// tiling holds every particle, and only where the executor asks for it (StageOptions).
    bool integrate = false;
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

/// What an executor asks of the list beyond the plan and the parameters.
struct StageOptions {
    /// The contact stage does something (self-collision on or colliders present).
    bool contacts = false;
    /// The first pass is tiled over every particle (Tiling::covers_all) and integrates its tiles
    /// itself (StageOp::integrate) instead of an Integrate stage before it. CUDA asks for it
    /// (one kernel less a substep, every particle read once); the CPU does not (measured:
    /// serial tiled 100x100 4.7 % more CPU time with it, 500x500 16 %).
    bool integrate_in_tiles = false;
    /// A particle is attached to a drag target (FrameInputs): an Attach stage after integrate.
    bool attached = false;
    /// SimParams::tethers is on and some particle has a tether (the cloth has pins): a Tether
    /// stage after the passes.
    bool tethered = false;
    /// Particles are held by colliders (ColliderAttachment): a Carry stage after integrate.
    bool carried = false;
};

/// The stages for the plan's `passes` and `params` (substeps, the air).
StagePlan make_stage_plan(const std::vector<Pass>& passes, const SimParams& params, const StageOptions& options);

/// True when `op` at substep `s` of a frame finishes the previous substep first.
inline bool folds(const StageOp& op, int s) { return op.fold_velocity && s > 0; }

}  // namespace drape
