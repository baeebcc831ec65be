// The test oracle: the substep as the plain loops of its definition, one particle or
// constraint at a time, with the formulas of common/constraint_math.h and nothing else (no
// vector kernels, no stage list, no threads). The backends (the stage list walked by the CPU
// and CUDA executors) must give its bits; tests compare them with it.
//
//     per substep: integrate, the plan's passes in order, the contacts (when on), velocity
//     per frame:   vertex normals
//
// A Jacobi pass scatters each constraint's direction and correction into per-particle sums in
// constraint order: exactly the order the backends gather in.
#pragma once

#include <memory>
#include <vector>

#include "drape/model.h"
#include "drape/params.h"
#include "drape/plan.h"
#include "drape/solver.h"

namespace drape {

/// The reference solver (BackendInfo name "reference", one thread).
std::unique_ptr<Solver> make_reference_solver();

/// Positions after `frames` frames of the reference solver on `model`, with the plan a
/// Simulation makes for `mode` (default hybrid fraction).
std::vector<Vec3> reference_positions(const ClothModel& model, const SimParams& params, SolveMode mode, int frames);

}  // namespace drape
