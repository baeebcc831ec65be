// How many OpenMP threads the next frame should use, from the measured times of the last
// ones. On a busy machine a thread that shares its core with another process is descheduled
// for milliseconds at a time while the others wait at the next barrier, so all threads can
// be far slower than one; the governor notices by trying its neighbours now and then.
// Results do not depend on the thread count (bitwise), so switching is invisible.
#pragma once

#include <array>

namespace drape {

/// Chooses a thread count in [1, max] frame by frame: starts at 1, runs the current count, and
/// every `interval` frames one probe frame with another count (one more, all, one fewer, 1).
/// A probe that beats the current count's recent median by a margin twice in a row becomes
/// the current count; a losing probe doubles the interval (up to a cap), so a machine whose
/// best count does not change pays for a probe rarely.
class ThreadGovernor {
public:
    /// At most `max_threads` (>= 1).
    explicit ThreadGovernor(int max_threads);
    /// Threads for the next frame.
    int next();
    /// Wall time in ms of a frame that ran with `threads` (what next() returned).
    void record(int threads, double ms);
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
    std::array<double, 3> recent_{};  // last frame times at cur_ (ring)
    int recent_count_ = 0;
    int recent_pos_ = 0;
    double baseline_ = 0.0;  // best recent median at cur_ since it was chosen
};

}  // namespace drape
