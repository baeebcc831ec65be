// The JSON report of one run, shared by `drape run` and `drape bench`.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drape/simulation.h"

namespace drape {

/// Runs `frames` frames, timing each with the solver's own clock. On a non-finite state
/// returns the error (naming the frame) and leaves `frame_ms` partial.
Status run_frames(Simulation& sim, int frames, std::vector<double>& frame_ms);

/// The report: backend, device, threads, mode, sizes, colors, passes, timings (the median of
/// `frame_ms`), errors, hash.
nlohmann::json make_report(const Simulation& sim, const std::vector<double>& frame_ms, const std::string& note);

/// A short human-readable version of the report.
std::string format_report(const nlohmann::json& r);

}  // namespace drape
