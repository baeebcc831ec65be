// The JSON report of one run, shared by `drape run` and `drape bench`.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drape/simulation.h"

namespace drape {

/// What run_frames does between frames (each part optional).
struct FrameHooks {
    /// After each frame (e.g. export it); a failure stops the run with that error.
    std::function<Status(const Simulation&)> after_frame;
    /// Checked after each frame: true stops the run there (Ctrl-C), successfully.
    std::function<bool()> stop;
    /// After each frame with the number of frames done (the progress line).
    std::function<void(int)> progress;
};

/// Runs `frames` frames, timing each with the solver's own clock. On a non-finite state
/// returns the error (naming the frame) and leaves `frame_ms` partial; a stop leaves it with
/// the frames done.
Status run_frames(Simulation& sim, int frames, std::vector<double>& frame_ms, const FrameHooks& hooks = {});

/// The report: backend, device, threads, mode, sizes, colors, passes, timings (the median of
/// `frame_ms`), errors, hash.
nlohmann::json make_report(const Simulation& sim, const std::vector<double>& frame_ms, const std::string& note);

/// A short human-readable version of the report.
std::string format_report(const nlohmann::json& r);

}  // namespace drape
