// Input for ImGui from an InputState, for platforms without an ImGui backend of their own.
#include <imgui.h>

#include <algorithm>

#include "platform/platform.h"

namespace drape {

void feed_imgui_input(const InputState& in, float dt) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(in.window_w), static_cast<float>(in.window_h));
    io.DisplayFramebufferScale = ImVec2(static_cast<float>(in.fb_w) / static_cast<float>(std::max(in.window_w, 1)),
                                        static_cast<float>(in.fb_h) / static_cast<float>(std::max(in.window_h, 1)));
    io.DeltaTime = dt > 0.0f ? dt : 1.0f / 60.0f;
    io.MousePos = ImVec2(in.mouse_x, in.mouse_y);
    for (int i = 0; i < 3; ++i) io.MouseDown[i] = in.mouse_down[i];
    io.MouseWheel = in.wheel;
    io.KeyShift = in.shift;
    io.KeyCtrl = in.ctrl;
    io.KeyAlt = in.alt;
}

}  // namespace drape
