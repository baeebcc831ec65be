// The strain view's legend: the colour bar of strain_view.h with its range in %, the stretch
// error now, and the slider that sets the range.
#include <algorithm>
#include <cstdio>

#include "render/strain_view.h"
#include "viewer/panels_internal.h"

namespace drape {

namespace {

// "12.5 %", "0.8 %": three significant digits at most.
void percent(char* out, size_t n, float fraction) { std::snprintf(out, n, "%.3g %%", 100.0 * fraction); }

// The bar: the scale's stops joined linearly, as the shader mixes them; ticks at 0, half and
// the range below it.
void colour_bar(float range) {
    const float w = ImGui::GetContentRegionAvail().x, h = 14.0f;
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float seg = w / static_cast<float>(kStrainStops - 1);
    for (int k = 0; k + 1 < kStrainStops; ++k) {
        const ImU32 a = to_imgui(strain_color(static_cast<float>(k) / (kStrainStops - 1)));
        const ImU32 b = to_imgui(strain_color(static_cast<float>(k + 1) / (kStrainStops - 1)));
        const float x0 = o.x + seg * static_cast<float>(k);
        dl->AddRectFilledMultiColor(ImVec2(x0, o.y), ImVec2(x0 + seg, o.y + h), a, b, b, a);
    }
    ImGui::Dummy(ImVec2(w, h));
    char lo[24] = "0 %", mid[24], hi[32], top[24];
    percent(mid, sizeof mid, 0.5f * range);
    percent(top, sizeof top, range);
    std::snprintf(hi, sizeof hi, ">= %s", top);
    const float y = ImGui::GetCursorPosY();
    ImGui::TextUnformatted(lo);
    ImGui::SameLine(0, 0);
    ImGui::SetCursorPos(ImVec2(ImGui::GetCursorStartPos().x + 0.5f * (w - ImGui::CalcTextSize(mid).x), y));
    ImGui::TextUnformatted(mid);
    ImGui::SameLine(0, 0);
    ImGui::SetCursorPos(ImVec2(ImGui::GetCursorStartPos().x + w - ImGui::CalcTextSize(hi).x, y));
    ImGui::TextUnformatted(hi);
}

}  // namespace

void strain_legend(const Stats& stats, UiState& ui, Rects& r) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const ViewRect free = free_area(static_cast<int>(display.x), static_cast<int>(display.y), ui.show_panels);
    const float m = PanelLayout::kMargin;
    // Narrower in a small shot, so it leaves the cloth in view.
    const float room = (free.x1 - free.x0) * display.x - 2 * m;
    const float width = std::min(std::min(260.0f, std::max(170.0f, 0.4f * room)), room);
    // Top right of the scene's part of the window: the pass legend takes its bottom left.
    ImGui::SetNextWindowPos(ImVec2(free.x1 * display.x - m, free.y0 * display.y + m), ImGuiCond_Always, ImVec2(1, 0));
    ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, 10000));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar |
                                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
    if (!ImGui::Begin("Strain", nullptr, flags)) {
        ImGui::End();
        return;
    }
    float& range = ui.view.strain_range;
    range = std::clamp(range, kMinStrainRange, kMaxStrainRange);
    ImGui::TextUnformatted("stretch |l - l0| / l0");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("each triangle: the largest of its three edges");
    colour_bar(range);
    note_rect(r, "strain bar");
    char mean[24], max[24];
    percent(mean, sizeof mean, static_cast<float>(stats.stretch.mean));
    percent(max, sizeof max, static_cast<float>(stats.stretch.max));
    char now[80];
    std::snprintf(now, sizeof now, "now: mean %s, max %s", mean, max);
    disabled_wrapped(now);
    // A small shot has no room for the slider (as the pass legend's).
    if (display.y >= 360.0f) {
        float pct = 100.0f * range;
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::SliderFloat("##strain range", &pct, 100.0f * kMinStrainRange, 100.0f * kMaxStrainRange,
                               "range %.3g %%", ImGuiSliderFlags_Logarithmic))
            range = std::clamp(pct / 100.0f, kMinStrainRange, kMaxStrainRange);
        note_rect(r, "strain range");
    }
    ImGui::End();
}

}  // namespace drape
