// The CPU backends: one executor of the stage list (common/stage_plan.h) over the vector
// kernels (cpu_kernels.h), on one thread (`serial`) or a team of OpenMP threads (`omp`).
#pragma once

#include <memory>
#include <string>

#include "drape/solver.h"

namespace drape {

/// The single-threaded solver ("serial"): the executor on one thread.
std::unique_ptr<Solver> make_serial_solver();

/// The OpenMP solver ("omp") with `threads` threads; 0 = chosen frame by frame from measured
/// times, up to all cores (thread_governor.h).
std::unique_ptr<Solver> make_omp_solver(int threads);

}  // namespace drape
