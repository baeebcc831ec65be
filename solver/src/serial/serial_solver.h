// The serial backend: the reference implementation, written for clarity.
#pragma once

#include <memory>

#include "drape/solver.h"

namespace drape {

/// Creates the single-threaded reference solver.
std::unique_ptr<Solver> make_serial_solver();

}  // namespace drape
