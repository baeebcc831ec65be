// The platform layer: what the viewer needs from a window system, and nothing more. A platform
// creates the GL 3.3 core context (and keeps it current on the calling thread), feeds input,
// and presents frames. Two backends sit side by side, as Dear ImGui's platform backends do: the
// GLFW window (glfw_platform.h, `drape view`) and the OSMesa off-screen buffer
// (osmesa_platform.h, `drape shot` and the UI tests). The viewer (app/viewer/) sees this
// header only; the renderer (app/render/) sees none of app/platform/.
#pragma once

#include <string>
#include <vector>

#include "render/gl_loader.h"

namespace drape {

/// Mouse buttons in InputState::mouse_down.
enum MouseButton { kMouseLeft = 0, kMouseRight = 1, kMouseMiddle = 2 };
/// InputState::keys_pressed entries of keys that have no printable character.
constexpr char kKeyEscape = '\x1b';
/// The Tab key.
constexpr char kKeyTab = '\t';
/// The Enter (Return) key.
constexpr char kKeyEnter = '\r';
/// The F1 key (help).
constexpr char kKeyF1 = '\x01';

/// Input as of the last Platform::poll(). Coordinates are window pixels, origin top-left.
struct InputState {
    float mouse_x = 0.0f;                       ///< cursor x (window pixels)
    float mouse_y = 0.0f;                       ///< cursor y (window pixels, down)
    bool mouse_down[3] = {false, false, false};  ///< left, right, middle held
    float wheel = 0.0f;                         ///< wheel steps since the last poll (+ = away from user)
    bool shift = false;                         ///< a shift key is held
    bool ctrl = false;                          ///< a control key is held
    bool alt = false;                           ///< an Alt key is held
    /// Shortcut keys pressed since the last poll, as lower-case ASCII ('p', 'r', ' ', ...),
    /// '?' (typed, on any keyboard layout), kKeyEscape, kKeyTab, kKeyEnter and kKeyF1.
    std::vector<char> keys_pressed;
    int window_w = 1;   ///< window size (the mouse's coordinate space)
    int window_h = 1;   ///< window size
    int fb_w = 1;       ///< framebuffer size in pixels (what glViewport gets)
    int fb_h = 1;       ///< framebuffer size in pixels
};

/// A window (or off-screen buffer) with a current GL 3.3 core context.
class Platform {
public:
    virtual ~Platform() = default;

    /// Short name for messages ("glfw", "osmesa").
    virtual const char* name() const = 0;
    /// GL entry point lookup for the current context (for Renderer::init).
    virtual GlGetProcAddress gl_loader() const = 0;

    /// Installs the platform side of Dear ImGui on the current ImGui context (the GLFW
    /// backend, or nothing off-screen). Called once after ImGui::CreateContext().
    virtual bool init_imgui() = 0;
    /// Removes what init_imgui installed. Called before ImGui::DestroyContext().
    virtual void shutdown_imgui() = 0;

    /// Processes window events and refreshes input(). Returns false once the user asked
    /// to close the window (off-screen: never).
    virtual bool poll() = 0;
    /// Input as of the last poll(). Wheel and keys_pressed cover only the last poll.
    virtual const InputState& input() const = 0;
    /// The platform half of an ImGui frame: must set io.DisplaySize, io.DeltaTime,
    /// io.MousePos, io.MouseDown[0..2], io.MouseWheel, io.KeyShift and io.KeyCtrl (the GLFW backend
    /// does all of it; off-screen, feed_imgui_input() does).
    /// Called once per frame, before ImGui::NewFrame().
    virtual void new_imgui_frame() = 0;
    /// Shows the frame just rendered (swap buffers; off-screen: glFinish).
    virtual void present() = 0;
    /// Monotonic seconds (for fps and real-time pacing).
    virtual double time() const = 0;
    /// Sets the window title (off-screen: ignored).
    virtual void set_title(const std::string& title) { (void)title; }
};

/// Sets the ImGui IO for one frame from platform input (what the GLFW backend does in a
/// window): display size, delta time, mouse position / buttons / wheel, shift, ctrl. For platforms
/// without an ImGui backend; call before ImGui::NewFrame().
void feed_imgui_input(const InputState& in, float dt);

}  // namespace drape
