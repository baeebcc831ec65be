// The GLFW window platform: a 1280x720 window with an OpenGL 3.3 core context.
#pragma once

#include <memory>
#include <string>

#include "drape/result.h"
#include "platform/platform.h"

namespace drape {

/// A GLFW window (the only file that includes GLFW is glfw_platform.cpp).
class GlfwPlatform : public Platform {
public:
    /// Opens the window and makes its context current; fails with one line naming the cause
    /// (no display, no GL 3.3 core context).
    static Result<std::unique_ptr<GlfwPlatform>> create(int width, int height,
                                                        const std::string& title, bool vsync);
    /// Closes the window and terminates GLFW.
    ~GlfwPlatform() override;

    /// "glfw".
    const char* name() const override { return "glfw"; }
    /// glfwGetProcAddress.
    GlGetProcAddress gl_loader() const override;
    /// ImGui_ImplGlfw_InitForOpenGL (chained after the platform's own callbacks).
    bool init_imgui() override;
    /// ImGui_ImplGlfw_Shutdown.
    void shutdown_imgui() override;
    /// glfwPollEvents and input refresh; false when the window should close.
    bool poll() override;
    /// Input of the last poll.
    const InputState& input() const override;
    /// ImGui_ImplGlfw_NewFrame.
    void new_imgui_frame() override;
    /// glfwSwapBuffers.
    void present() override;
    /// glfwGetTime.
    double time() const override;
    /// glfwSetWindowTitle.
    void set_title(const std::string& title) override;

    /// Window state (defined in glfw_platform.cpp; public so GLFW's C callbacks reach it).
    struct Impl;

private:
    /// Use create().
    GlfwPlatform() = default;
    std::unique_ptr<Impl> impl_;  ///< the state
};

}  // namespace drape
