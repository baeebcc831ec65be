#include "viewer/replay.h"

#include <algorithm>

namespace drape {

namespace {
size_t state_bytes(size_t particles) { return particles * (2 * sizeof(Vec3) + sizeof(float)); }
}  // namespace

int Replay::capacity(int particles) {
    const size_t per_frame = std::max<size_t>(state_bytes(static_cast<size_t>(std::max(particles, 1))), 1);
    return static_cast<int>(std::clamp<size_t>(kReplayMaxBytes / per_frame, 1, kReplayMaxFrames));
}

void Replay::record(long long frame, const ParticleState& state) {
    Entry e;  // takes over the vectors of a dropped entry, if any, so steady state allocates nothing
    while (!frames_.empty() && frames_.back().frame >= frame) {
        e = std::move(frames_.back());
        frames_.pop_back();
    }
    if (!frames_.empty() && frames_.back().frame != frame - 1) frames_.clear();  // keep frames consecutive
    const int cap = capacity(static_cast<int>(state.x.size()));
    while (static_cast<int>(frames_.size()) >= cap) {
        e = std::move(frames_.front());
        frames_.pop_front();
    }
    e.frame = frame;
    e.state.x.assign(state.x.begin(), state.x.end());
    e.state.v.assign(state.v.begin(), state.v.end());
    e.state.inv_mass.assign(state.inv_mass.begin(), state.inv_mass.end());
    frames_.push_back(std::move(e));
}

const ParticleState* Replay::find(long long frame) const {
    if (frames_.empty() || frame < first() || frame > last()) return nullptr;
    return &frames_[static_cast<size_t>(frame - first())].state;
}

size_t Replay::bytes() const {
    size_t n = 0;
    for (const Entry& e : frames_) n += state_bytes(e.state.x.size());
    return n;
}

}  // namespace drape
