// The JSON report of a run: what `drape run --json` prints, `drape bench` prints per run and the
// Python module's Simulation.report() returns. One builder, so all three say the same.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drape/scene.h"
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

/// Runs `frames` frames, timing each with the solver's own clock (its step alone) into
/// `frame_ms` and, when given, the whole frame on the wall clock (the step, the simulation's
/// checks and the hooks: exports, progress) into `wall_ms`. On a non-finite state returns the
/// error (naming the frame) and leaves them partial; a stop leaves them with the frames done.
Status run_frames(Simulation& sim, int frames, std::vector<double>& frame_ms, const FrameHooks& hooks = {},
                  std::vector<double>* wall_ms = nullptr);

/// The report: backend, device, threads, mode, sizes, colors, passes, timings (the median of
/// `frame_ms`), errors, hash, self-collision switch and radius, collider count.
nlohmann::json make_report(const Simulation& sim, const std::vector<double>& frame_ms, const std::string& note);

/// Adds what the contacts left (`drape run` only: a pass over every particle and collider):
/// close_pairs, pairs closer than one collision radius that were not neighbours at rest (self-
/// collision keeps them two radii apart), and inside_colliders, particles inside a collider.
void add_contact_report(nlohmann::json& r, const Simulation& sim);

/// What `drape run --json` prints for a run of `scene` (exports aside): make_report, the
/// contact report, wall_ms_per_frame (the mean of `wall_ms`, run_frames' wall times: the
/// progress line's figure, which counts slow frames on a busy machine, the checks and the
/// exports that the median of `frame_ms` leaves out), frames_requested, interrupted and
/// scene_file (the scene with the backend that ran, as a scene file's JSON: it replays the run).
nlohmann::json run_report(const Simulation& sim, const std::vector<double>& frame_ms,
                          const std::vector<double>& wall_ms, const std::string& note, const SceneDesc& scene,
                          long long frames_requested, bool interrupted);

}  // namespace drape
