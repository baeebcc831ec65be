// The replay timeline: the last frames of the simulation's state, kept in memory so the viewer
// can scrub back through them and continue from any of them (as Box2D's and Jolt's sample
// apps do). Bounded in frames and in bytes, whichever is hit first.
#pragma once

#include <cstddef>
#include <deque>

#include "drape/solver.h"

namespace drape {

/// Most frames kept: 10 s at 60 frames/s, "the last few hundred frames".
constexpr int kReplayMaxFrames = 600;
/// Most memory kept (bytes): a 100x100 cloth (28 bytes per particle and frame) keeps all 600
/// frames in 171 MB; the seed's 500x500 keeps 38 frames. Above this the oldest frames go.
constexpr size_t kReplayMaxBytes = size_t(256) << 20;

/// Recorded frames, oldest first, frame numbers consecutive.
class Replay {
public:
    /// Drops everything (a new cloth, a reset).
    void clear() { frames_.clear(); }
    /// Records `state` as frame `frame`. Frames at or after `frame` (a branch that was scrubbed
    /// away from) go first; the oldest go when a bound is reached. Vectors are reused.
    void record(long long frame, const ParticleState& state);
    /// Number of frames kept.
    int size() const { return static_cast<int>(frames_.size()); }
    /// Oldest frame kept (only when size() > 0).
    long long first() const { return frames_.front().frame; }
    /// Newest frame kept (only when size() > 0).
    long long last() const { return frames_.back().frame; }
    /// The state of `frame`, or nullptr when it is not kept.
    const ParticleState* find(long long frame) const;
    /// Bytes held by the kept states.
    size_t bytes() const;
    /// Frames that fit the byte bound for a cloth of `particles` (at most kReplayMaxFrames).
    static int capacity(int particles);

private:
    struct Entry {
        long long frame = 0;
        ParticleState state;
    };
    std::deque<Entry> frames_;  ///< oldest first
};

}  // namespace drape
