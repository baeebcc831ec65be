// The off-screen platform: an OSMesa GL 3.3 core context, input set by the caller (the UI
// tests click through it), and a clock that advances exactly one frame per present() so
// every shot is reproducible bit for bit.
#pragma once

#include <memory>

#include "osmesa_context.h"
#include "platform/platform.h"

namespace drape {

/// Platform for `drape shot` and the UI tests.
class OsmesaPlatform final : public Platform {
public:
    /// Creates the context (see OsmesaContext::create for the failures).
    static Result<std::unique_ptr<OsmesaPlatform>> create(int width, int height);

    /// "osmesa".
    const char* name() const override { return "osmesa"; }
    /// OSMesaGetProcAddress.
    GlGetProcAddress gl_loader() const override;
    /// Nothing to install: input reaches ImGui through new_imgui_frame().
    bool init_imgui() override { return true; }
    /// Nothing to remove.
    void shutdown_imgui() override {}
    /// Makes the queued input current (keys and wheel last one poll); never asks to close.
    bool poll() override;
    /// Input as of the last poll().
    const InputState& input() const override { return input_; }
    /// Sets io.DisplaySize, io.DeltaTime (1/60), mouse, wheel and shift from input().
    void new_imgui_frame() override;
    /// glFinish and advances the clock by one frame.
    void present() override;
    /// Frames presented / 60: wall time never enters a shot.
    double time() const override { return static_cast<double>(frames_) / 60.0; }

    /// Queues input for the next poll(): mouse position (window pixels) and buttons.
    void set_mouse(float x, float y, bool left, bool right = false, bool middle = false);
    /// Queues a shortcut key for the next poll().
    void press_key(char key) { pending_keys_.push_back(key); }
    /// Queues wheel steps for the next poll().
    void scroll(float steps) { pending_wheel_ += steps; }
    /// Sets the shift modifier for the following polls.
    void set_shift(bool down) { pending_.shift = down; }

    /// Reads the frame last rendered (rows top-down, opaque).
    Image read_pixels() const { return context_->read_pixels(); }
    /// GL renderer and version string.
    const std::string& description() const { return context_->description(); }

private:
    OsmesaPlatform() = default;
    std::unique_ptr<OsmesaContext> context_;
    InputState input_;
    InputState pending_;
    std::vector<char> pending_keys_;
    float pending_wheel_ = 0.0f;
    long long frames_ = 0;
};

}  // namespace drape
