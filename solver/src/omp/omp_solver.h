// The OpenMP backend: the serial loops spread over all cores, with gathers instead of scatters.
#pragma once

#include <memory>

#include "drape/solver.h"

namespace drape {

/// Creates the OpenMP solver with `threads` threads (0 = all cores).
std::unique_ptr<Solver> make_omp_solver(int threads);

}  // namespace drape
