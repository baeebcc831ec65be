// The timeline: showing a kept frame, playing the kept frames back without simulating, and
// resuming from an earlier frame (which drops the later ones, and says so).
#include <algorithm>
#include <cmath>
#include <string>

#include "viewer/viewer_app_impl.h"

namespace drape {

void ViewerApp::Impl::seek(long long frame) {
    if (!show_frame(frame)) return;
    ui.paused = true;
    owed_frames = 0.0;
}

bool ViewerApp::Impl::show_frame(long long frame) {
    const ParticleState* state = replay.find(frame);
    if (!state) return false;
    Status s = sim->restore(*state, frame);
    if (!s.ok()) {
        stats.error = s.error;
        return false;
    }
    ui.view.marked = -1;
    left_grabbing = false;
    stats.frame = frame;
    refresh_pins();
    return true;
}

void ViewerApp::Impl::toggle_pause() {
    ui.playing_back = false;
    if (ui.paused && replay.size() > 0 && stats.frame < replay.last())  // the next recorded frame drops the rest
        stats.timeline_note = "continued from frame " + std::to_string(stats.frame) + ", frames " +
                              std::to_string(stats.frame + 1) + "-" + std::to_string(replay.last()) + " dropped";
    ui.paused = !ui.paused;
}

void ViewerApp::Impl::toggle_playback() {
    if (ui.playing_back || replay.size() < 2) {
        ui.playing_back = false;
        return;
    }
    if (stats.frame >= replay.last()) seek(replay.first());  // from the newest: play it all again
    ui.paused = true;
    ui.playing_back = true;
    owed_frames = 0.0;
}

void ViewerApp::Impl::play_back() {
    const int frames = config.lockstep ? 1 : static_cast<int>(std::floor(owed_frames));
    if (frames < 1) return;
    owed_frames -= frames;
    const long long next = std::min(stats.frame + frames, replay.last());
    if (!show_frame(next) || next >= replay.last()) ui.playing_back = false;  // stops at the newest frame
}

void ViewerApp::Impl::update_replay_stats() {
    stats.replay_frames = replay.size();
    stats.replay_first = replay.size() > 0 ? replay.first() : sim->frame();
    stats.replay_capacity = Replay::capacity(sim->model().num_particles());
    stats.replay_mb = static_cast<double>(replay.bytes()) / (1024.0 * 1024.0);
}

}  // namespace drape
