// The substep: where every backend's order of stages comes from.
#include "common/stage_plan.h"

#include "drape/tunables.h"

namespace drape {

namespace {

StageOp stage(StageKind kind, Stage timer) {
    StageOp op;
    op.kind = kind;
    op.timer = timer;
    return op;
}

// The plan's passes in order. Consecutive passes under kSerialPassMax constraints run alone,
// one after the other on one thread, and share the barrier after the last of them.
void add_passes(const std::vector<Pass>& passes, std::vector<StageOp>& out) {
    for (const Pass& pass : passes) {
        StageOp op = pass.tiled()       ? stage(StageKind::Tiled, Stage::SolveColored)
                     : pass.independent ? stage(StageKind::Colored, Stage::SolveColored)
                                        : stage(StageKind::Jacobi, Stage::SolveJacobi);
        op.begin = pass.begin;
        op.end = pass.end;
        op.adjacency = pass.jacobi() ? pass.adjacency : -1;
        op.tiling = pass.tiled() ? pass.tiling : -1;
        op.alone = pass.size() < kSerialPassMax;
        if (op.alone && !out.empty() && out.back().alone) out.back().barrier = false;
        out.push_back(op);
    }
}

}  // namespace

StagePlan make_stage_plan(const std::vector<Pass>& passes, const SimParams& params, const StageOptions& options) {
    StagePlan s;
    s.substeps = params.substeps;
    // A substep: predict (finishing the previous substep), the outside forces on the
    // prediction (the air, explicit in the velocity integrate left; the drag's attachment),
    // the particles collider-held put in place, solve (the cloth's constraints have the last
    // word), resolve contacts. Those stages need the prediction of every particle before the
    // first pass, so with any of them the first tiled pass does not integrate its tiles itself
    // (the same bits: only the launches differ).
    const bool before_solve = params.air.on || options.attached || options.carried;
    const bool in_tiles = options.integrate_in_tiles && !before_solve && !passes.empty() && passes.front().tiled();
    if (!in_tiles) {
        StageOp integrate = stage(StageKind::Integrate, Stage::Integrate);
        integrate.fold_velocity = true;
        s.substep.push_back(integrate);
    }
    if (params.air.on) {
        StageOp air = stage(StageKind::Air, Stage::Forces);
        air.barrier = true;  // its triangle loop ends in its own barrier, the particles' here
        s.substep.push_back(air);
    }
    if (options.attached && params.drag_damping > 0.0f)  // a sum over every particle: shared
        s.substep.push_back(stage(StageKind::Dashpot, Stage::Forces));
    if (options.attached) {
        StageOp attach = stage(StageKind::Attach, Stage::Forces);
        attach.alone = true;  // one particle
        s.substep.push_back(attach);
    }
    if (options.carried) {
        StageOp carry = stage(StageKind::Carry, Stage::Forces);
        carry.alone = true;  // a cloth's edge or a patch: fewer than a barrier's worth
        s.substep.push_back(carry);
    }
    add_passes(passes, s.substep);
    if (in_tiles) {  // the first tiled pass predicts its tiles' particles: one kernel, not two
        StageOp& first = s.substep.front();
        first.integrate = true;
        first.fold_velocity = true;
        first.alone = false;  // it integrates every particle: never a stage for one thread
        first.barrier = true;
    }
    // The tethers after the constraint passes, as Kim et al. place them: the passes spread the
    // stretch along the cloth, then each particle is pulled back within reach of its pin, which
    // no later constraint undoes in this substep; before the contacts, so a tether never pulls
    // a particle back into a collider. Timed with the forces: an attachment too.
    if (options.tethered) s.substep.push_back(stage(StageKind::Tether, Stage::Forces));
    if (options.contacts) s.substep.push_back(stage(StageKind::Contacts, Stage::Collision));
    // The frame's end: finish its last substep, then the normals of the positions it leaves.
    s.frame.push_back(stage(StageKind::Velocity, Stage::Velocity));
    StageOp normals = stage(StageKind::Normals, Stage::Normals);
    normals.barrier = false;  // the normals' loops end in their own barriers
    s.frame.push_back(normals);
    return s;
}

}  // namespace drape
