// The off-screen platform: an OSMesa GL 3.3 core context (Mesa's software GL, llvmpipe by
// default; no display needed), input set by the caller (the UI tests click through it), and a
// clock that advances exactly one frame per present() so every shot is reproducible bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drape/result.h"
#include "platform/platform.h"

namespace drape {

/// Largest width or height the off-screen buffer accepts: 8192^2 RGBA is 256 MiB, the most a
/// test or a user sensibly asks of a software renderer (OSMesa's own limit is checked as well).
constexpr int kMaxOffscreenSize = 8192;

/// Platform for `drape shot` and the UI tests.
class OsmesaPlatform final : public Platform {
public:
    /// Creates a GL 3.3 core context of width x height rendering into client memory and makes
    /// it current. Fails with one line for sizes outside 1..kMaxOffscreenSize (or OSMesa's
    /// limit), for a Mesa that gives no core 3.3 context, or when no GL entry points load.
    static Result<std::unique_ptr<OsmesaPlatform>> create(int width, int height);
    /// Destroys the context.
    ~OsmesaPlatform() override;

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
    /// feed_imgui_input() with a fixed 1/60 s step: hover and click timings never depend on the machine.
    void new_imgui_frame() override;
    /// glFinish and advances the clock by one frame.
    void present() override;
    /// Frames presented / the frame rate (60 unless set): wall time never enters a shot.
    double time() const override { return static_cast<double>(frames_) / frame_rate_; }
    /// Presented frames per second of the clock (before the first frame): tests of real-time
    /// pacing draw "slowly" with it.
    void set_frame_rate(double frames_per_second) { frame_rate_ = frames_per_second; }

    /// Queues input for the next poll(): mouse position (window pixels) and buttons. Until the
    /// first call the pointer is off the buffer (hovering nothing).
    void set_mouse(float x, float y, bool left, bool right = false, bool middle = false);
    /// Queues a key press (InputState::keys_pressed) for the next poll only.
    void press_key(char key) { pending_.keys_pressed.push_back(key); }
    /// Sets the modifiers held from the next poll on.
    void set_modifiers(bool shift, bool ctrl, bool alt = false) {
        pending_.shift = shift;
        pending_.ctrl = ctrl;
        pending_.alt = alt;
    }
    /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
    const std::string& description() const { return description_; }

private:
    OsmesaPlatform() = default;
    void* ctx_ = nullptr;          ///< the OSMesaContext (opaque, so GL headers stay out of here)
    std::vector<uint8_t> buffer_;  ///< the colour buffer OSMesa renders into
    std::string description_;      ///< renderer and version
    InputState input_;             ///< as of the last poll
    InputState pending_;           ///< what the next poll delivers
    long long frames_ = 0;         ///< frames presented
    double frame_rate_ = 60.0;     ///< presented frames per second of time()
};

}  // namespace drape
