// Entry points of the CUDA backend used by the factory (factory.cpp). Only compiled and
// called in builds with DRAPE_HAS_CUDA; the rest of the backend stays inside src/cuda/.
#pragma once

#include <memory>
#include <string>

#include "drape/solver.h"

namespace drape {

/// True when a CUDA device can run our kernels; `detail` gets its name, or why not
/// (no driver, no device, too old).
bool cuda_usable(std::string* detail);

/// Creates the CUDA solver on options.device; nullptr with `error` set when it cannot.
std::unique_ptr<Solver> make_cuda_solver(const SolverOptions& options, std::string* error);

}  // namespace drape
