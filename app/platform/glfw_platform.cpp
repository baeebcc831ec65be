#include "platform/glfw_platform.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

namespace drape {

namespace {
constexpr int kWindowSamples = 4;  // MSAA samples asked for (what GPUs and llvmpipe do cheaply)
std::string g_last_error;  // GLFW reports errors through a callback; keep the last for messages
void on_error(int, const char* description) { g_last_error = description ? description : "?"; }
}  // namespace

struct GlfwPlatform::Impl {
    GLFWwindow* window = nullptr;
    InputState input;
    float wheel_accum = 0.0f;
    std::vector<char> keys;
    bool imgui = false;
};

namespace {
GlfwPlatform::Impl* impl_of(GLFWwindow* w) { return static_cast<GlfwPlatform::Impl*>(glfwGetWindowUserPointer(w)); }

void on_scroll(GLFWwindow* w, double, double dy) { impl_of(w)->wheel_accum += static_cast<float>(dy); }

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) return;
    std::vector<char>& keys = impl_of(w)->keys;
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z && action == GLFW_PRESS)
        keys.push_back(static_cast<char>('a' + (key - GLFW_KEY_A)));
    else if (key == GLFW_KEY_SPACE)  // repeat allowed: hold space to step slowly
        keys.push_back(' ');
    else if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS)
        keys.push_back(kKeyEscape);
    else if (key == GLFW_KEY_TAB && action == GLFW_PRESS)
        keys.push_back(kKeyTab);
    else if ((key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) && action == GLFW_PRESS)
        keys.push_back(kKeyEnter);
    else if (key == GLFW_KEY_F1 && action == GLFW_PRESS)
        keys.push_back(kKeyF1);
}

// '?' as typed: where it is depends on the keyboard layout, so it comes from the character.
void on_char(GLFWwindow* w, unsigned int codepoint) {
    if (codepoint == '?') impl_of(w)->keys.push_back('?');
}
}  // namespace

Result<std::unique_ptr<GlfwPlatform>> GlfwPlatform::create(int width, int height, const std::string& title,
                                                           bool vsync) {
    using R = Result<std::unique_ptr<GlfwPlatform>>;
    glfwSetErrorCallback(on_error);
    if (!glfwInit())
        return R::failure("cannot open a window (" + g_last_error + ")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // 4x multisampling where the GL offers it (a soft hint: without it the window still opens):
    // the cloth's silhouette and folds without stair steps. OSMesa buffers have none.
    glfwWindowHint(GLFW_SAMPLES, kWindowSamples);
    GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!w) {
        std::string why = g_last_error;
        glfwTerminate();
        return R::failure("no OpenGL 3.3 core context (" + why + ")");
    }
    std::unique_ptr<GlfwPlatform> p(new GlfwPlatform());
    p->impl_ = std::make_unique<Impl>();
    p->impl_->window = w;
    glfwSetWindowUserPointer(w, p->impl_.get());
    glfwMakeContextCurrent(w);
    glfwSwapInterval(vsync ? 1 : 0);
    // Installed before ImGui's backend, which then chains to them.
    glfwSetScrollCallback(w, on_scroll);
    glfwSetKeyCallback(w, on_key);
    glfwSetCharCallback(w, on_char);
    // Sizes known before the first poll: the viewer frames its camera at start.
    InputState& in = p->impl_->input;
    glfwGetWindowSize(w, &in.window_w, &in.window_h);
    glfwGetFramebufferSize(w, &in.fb_w, &in.fb_h);
    return R(std::move(p));
}

GlfwPlatform::~GlfwPlatform() {
    if (!impl_) return;
    if (impl_->window) glfwDestroyWindow(impl_->window);
    glfwTerminate();
}

GlGetProcAddress GlfwPlatform::gl_loader() const { return glfwGetProcAddress; }

bool GlfwPlatform::init_imgui() {
    impl_->imgui = ImGui_ImplGlfw_InitForOpenGL(impl_->window, true);
    return impl_->imgui;
}

void GlfwPlatform::shutdown_imgui() {
    if (impl_->imgui) ImGui_ImplGlfw_Shutdown();
    impl_->imgui = false;
}

bool GlfwPlatform::poll() {
    Impl& m = *impl_;
    m.wheel_accum = 0.0f;
    m.keys.clear();
    glfwPollEvents();
    InputState& in = m.input;
    double x = 0, y = 0;
    glfwGetCursorPos(m.window, &x, &y);
    in.mouse_x = static_cast<float>(x);
    in.mouse_y = static_cast<float>(y);
    in.mouse_down[kMouseLeft] = glfwGetMouseButton(m.window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    in.mouse_down[kMouseRight] = glfwGetMouseButton(m.window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    in.mouse_down[kMouseMiddle] = glfwGetMouseButton(m.window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    in.shift = glfwGetKey(m.window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
               glfwGetKey(m.window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    in.ctrl = glfwGetKey(m.window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
              glfwGetKey(m.window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    in.alt = glfwGetKey(m.window, GLFW_KEY_LEFT_ALT) == GLFW_PRESS || glfwGetKey(m.window, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS;
    in.wheel = m.wheel_accum;
    in.keys_pressed = m.keys;
    glfwGetWindowSize(m.window, &in.window_w, &in.window_h);
    glfwGetFramebufferSize(m.window, &in.fb_w, &in.fb_h);
    return !glfwWindowShouldClose(m.window);
}

const InputState& GlfwPlatform::input() const { return impl_->input; }
void GlfwPlatform::new_imgui_frame() { ImGui_ImplGlfw_NewFrame(); }
void GlfwPlatform::present() { glfwSwapBuffers(impl_->window); }
double GlfwPlatform::time() const { return glfwGetTime(); }
void GlfwPlatform::set_title(const std::string& title) { glfwSetWindowTitle(impl_->window, title.c_str()); }

}  // namespace drape
