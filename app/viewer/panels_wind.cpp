// The Solver panel's wind rows, under a header that says what blows: the air on or off, the
// wind's speed and heading (about the vertical; its vertical part kept as the scene gave it) and
// its gusts. Each change is a
// SetParams like every other slider's: the wind's velocity changes, nothing of the cloth's
// state does, so a change adds no energy but what the new wind then does.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/panels_internal.h"

namespace drape {

namespace {

constexpr float kDegrees = 57.29577951f;
// The slider reaches a gale (validate_air accepts up to kMaxWindSpeed; a scene may give more).
constexpr float kWindSliderMax = 30.0f;

// The heading of the wind's horizontal part in degrees, 0 along +z, 90 along +x; `keep` when it
// has none.
float heading_of(Vec3 w, float keep) {
    if (!(w.x * w.x + w.z * w.z > 0.0f)) return keep;
    const float h = std::atan2(w.x, w.z) * kDegrees;
    return h < 0.0f ? h + 360.0f : h;
}

}  // namespace

void wind_rows(const Simulation& sim, UiState& ui, std::vector<Action>& out, Rects& r) {
    SimParams p = sim.params();
    AirParams& a = p.air;
    const float speed = length(a.wind);
    ui.wind_heading = heading_of(a.wind, ui.wind_heading);
    // One row while closed (the left column has no more room), saying what blows; "###": one ID
    // whatever it says.
    char title[96];
    if (!a.on) std::snprintf(title, sizeof title, "Air: off###air rows");
    else if (!(speed > 0.0f)) std::snprintf(title, sizeof title, "Air: still###air rows");
    else
        std::snprintf(title, sizeof title, "Air: wind %.1f m/s to %.0f deg, gusts %.2f###air rows", speed,
                      ui.wind_heading, a.gust);
    const bool open = ImGui::CollapsingHeader(title);
    note_rect(r, "air rows");
    if (!open) return;
    bool changed = ImGui::Checkbox("air", &a.on);
    note_rect(r, "air");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag and lift on every triangle from its velocity in the air");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - kLabelWidth);
    changed |= ImGui::SliderFloat("gusts", &a.gust, 0.0f, 1.0f, "%.2f");
    note_rect(r, "gusts");
    float s = speed, h = ui.wind_heading;
    bool wind = ImGui::SliderFloat("wind", &s, 0.0f, kWindSliderMax, "%.1f m/s");
    note_rect(r, "wind");
    wind |= ImGui::SliderFloat("wind heading", &h, 0.0f, 360.0f, "%.0f deg");
    note_rect(r, "wind heading");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("where the wind blows to, about the vertical: 0 along +z, 90 along +x");
    if (wind) {
        ui.wind_heading = h;
        const float up = speed > 0.0f ? a.wind.y / speed : 0.0f;  // the scene's vertical part, as a share
        const float flat = s * std::sqrt(std::max(1.0f - up * up, 0.0f));
        a.wind = Vec3{flat * std::sin(h / kDegrees), s * up, flat * std::cos(h / kDegrees)};
        a.on = a.on || s > 0.0f;  // a wind turns the air on, as --wind does
    }
    if (changed || wind) emit_params(out, p);
}

}  // namespace drape
