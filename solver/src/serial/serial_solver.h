// The serial backend: the reference loops, written for clarity, and the same substep through
// the vector kernels (the default).
#pragma once

#include <memory>

#include "drape/solver.h"

namespace drape {

/// Creates the single-threaded solver: the plain reference loops with `reference`, else the
/// vector kernels (same bits).
std::unique_ptr<Solver> make_serial_solver(bool reference);

}  // namespace drape
