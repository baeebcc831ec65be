#include "osmesa_platform.h"

#include <glad/gl.h>
#include <GL/osmesa.h>
#include <imgui.h>

namespace drape {

Result<std::unique_ptr<OsmesaPlatform>> OsmesaPlatform::create(int width, int height) {
    using R = Result<std::unique_ptr<OsmesaPlatform>>;
    auto ctx = OsmesaContext::create(width, height);
    if (!ctx) return R::failure(ctx.error());
    std::unique_ptr<OsmesaPlatform> p(new OsmesaPlatform());
    p->context_ = ctx.take();
    for (InputState* s : {&p->input_, &p->pending_}) {
        s->window_w = s->fb_w = width;
        s->window_h = s->fb_h = height;
    }
    return R(std::move(p));
}

GlGetProcAddress OsmesaPlatform::gl_loader() const { return OSMesaGetProcAddress; }

bool OsmesaPlatform::poll() {
    input_ = pending_;
    input_.keys_pressed.swap(pending_keys_);
    pending_keys_.clear();
    input_.wheel = pending_wheel_;
    pending_wheel_ = 0.0f;
    return true;
}

void OsmesaPlatform::new_imgui_frame() {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(input_.window_w), static_cast<float>(input_.window_h));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = 1.0f / 60.0f;  // fixed: hover/click timings must not depend on the machine
    io.MousePos = ImVec2(input_.mouse_x, input_.mouse_y);
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = input_.mouse_down[b];
    io.MouseWheel = input_.wheel;
    io.KeyShift = input_.shift;
}

void OsmesaPlatform::present() {
    glFinish();
    ++frames_;
}

void OsmesaPlatform::set_mouse(float x, float y, bool left, bool right, bool middle) {
    pending_.mouse_x = x;
    pending_.mouse_y = y;
    pending_.mouse_down[kMouseLeft] = left;
    pending_.mouse_down[kMouseRight] = right;
    pending_.mouse_down[kMouseMiddle] = middle;
}

}  // namespace drape
