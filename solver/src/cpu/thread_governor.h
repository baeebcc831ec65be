// How many OpenMP threads the next frame should use, from the measured times of the last
// ones. On a busy machine a thread that shares its core with another process is descheduled
// for milliseconds at a time while the others wait at the next barrier, so all threads can
// be far slower than one; the governor notices by trying its neighbours now and then.
// Results do not depend on the thread count (bitwise), so switching is invisible.
#pragma once

#include <array>

namespace drape {

/// Chooses a thread count in [1, max] frame by frame: starts at 1, runs the current count, and
/// every `interval` frames runs the first few substeps of a frame with another count (one
/// more, all, one fewer, 1). A probe whose time per substep beats the current count's recent
/// median by a margin twice in a row becomes the current count; a losing probe doubles the
/// interval (up to a cap), so a machine whose best count does not change pays rarely, and
/// then for a few substeps (a probe at a bad count on a busy machine can be 10x slower).
class ThreadGovernor {
public:
    /// What the next frame runs: `probe` threads for its first substeps when `probe` > 0,
    /// `threads` for the rest.
    struct Choice {
        int threads = 1;  ///< the current count
        int probe = 0;    ///< a count to try, or 0
    };
    /// At most `max_threads` (>= 1).
    explicit ThreadGovernor(int max_threads);
    /// The next frame's counts.
    Choice next();
    /// Wall ms per substep of a whole frame run with the current count `threads`.
    void record(int threads, double ms_per_substep);
    /// Wall ms per substep of the probe part of a frame, run with `probe` threads.
    void record_probe(int probe, double ms_per_substep);
    /// The work per frame changed (plan, parameters, model): forget every time measured.
    void reset();
    /// The count used when not probing.
    int current() const { return cur_; }
    /// The most threads it may use.
    int max_threads() const { return max_; }

private:
    double recent_median() const;
    int probe_candidate();

    int max_;
    int cur_;
    int interval_;
    int since_probe_ = 0;
    int probe_ = 0;          // count being probed (0: none pending)
    int probe_wins_ = 0;     // consecutive wins of probe_
    int next_candidate_ = 0;  // rotates over the neighbours
    std::array<double, 3> recent_{};  // last times per substep at cur_ (ring)
    int recent_count_ = 0;
    int recent_pos_ = 0;
    double baseline_ = 0.0;  // best recent median at cur_ since it was chosen
};

}  // namespace drape
