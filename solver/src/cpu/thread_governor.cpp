#include "cpu/thread_governor.h"

#include <algorithm>

#include "drape/tunables.h"

namespace drape {

// Starts at one thread: a probe frame at the wrong count costs most on a busy machine (a
// frame of stalled barriers can take 20 frames' time), and there 1 is usually right; on an
// idle one the first probes move up within a few frames.
ThreadGovernor::ThreadGovernor(int max_threads)
    : max_(std::max(1, max_threads)), cur_(1), interval_(kGovernorMinInterval) {}

void ThreadGovernor::reset() {
    recent_count_ = 0;
    recent_pos_ = 0;
    baseline_ = 0.0;
    probe_ = 0;
    probe_wins_ = 0;
    since_probe_ = 0;
    interval_ = kGovernorMinInterval;
}

double ThreadGovernor::recent_median() const {
    // Only called with the ring full (3 frames).
    const double a = recent_[0], b = recent_[1], c = recent_[2];
    return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

int ThreadGovernor::probe_candidate() {
    const int options[4] = {cur_ + 1, max_, cur_ - 1, 1};
    for (int tries = 0; tries < 4; ++tries) {
        const int t = options[next_candidate_];
        next_candidate_ = (next_candidate_ + 1) % 4;
        if (t >= 1 && t <= max_ && t != cur_) return t;
    }
    return 0;
}

ThreadGovernor::Choice ThreadGovernor::next() {
    if (max_ == 1) return Choice{1, 0};
    if (probe_ == 0 && recent_count_ == static_cast<int>(recent_.size()) && since_probe_ >= interval_)
        probe_ = probe_candidate();
    return Choice{cur_, probe_};
}

void ThreadGovernor::record_probe(int probe, double ms_per_substep) {
    if (probe_ == 0 || probe != probe_) return;
    const bool wins = ms_per_substep < recent_median() * (1.0 - kGovernorMargin);
    if (wins && ++probe_wins_ >= 2) {  // confirmed: switch, and measure the new count afresh
        cur_ = probe_;
        reset();
        return;
    }
    if (!wins) {
        probe_ = 0;
        probe_wins_ = 0;
        interval_ = std::min(2 * interval_, kGovernorMaxInterval);
    }
    since_probe_ = 0;  // a first win keeps probe_ set: the next frame confirms it
}

void ThreadGovernor::record(int threads, double ms) {
    if (max_ == 1) return;
    if (threads != cur_) return;
    recent_[recent_pos_] = ms;
    recent_pos_ = (recent_pos_ + 1) % static_cast<int>(recent_.size());
    if (recent_count_ < static_cast<int>(recent_.size())) ++recent_count_;
    ++since_probe_;
    if (recent_count_ < static_cast<int>(recent_.size())) return;
    const double m = recent_median();
    if (baseline_ == 0.0 || m < baseline_) baseline_ = m;
    // Frames at the current count got much slower (load arrived): look around soon.
    if (m > baseline_ * kGovernorSlowdown) {
        interval_ = kGovernorMinInterval;
        baseline_ = m;
    }
}

}  // namespace drape
