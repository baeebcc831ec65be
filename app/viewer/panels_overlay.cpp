// The replay timeline bar and the pass view's legend.
#include <algorithm>
#include <cstdio>

#include "viewer/panels_internal.h"

namespace drape {

namespace {

// One cell per pass in solve order, coloured as in the pass view; Jacobi passes marked "J".
// A click selects a pass; `selected` (-1: none) is outlined and the others dimmed.
int pass_strip(const PassPlan& plan, int selected, Rects& r) {
    const int n = static_cast<int>(plan.passes.size());
    const float w = ImGui::GetContentRegionAvail().x, h = 16.0f;
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float cw = n > 0 ? w / static_cast<float>(n) : w;
    for (int i = 0; i < n; ++i) {
        const ImVec2 a(o.x + cw * static_cast<float>(i), o.y), b(o.x + cw * static_cast<float>(i + 1) - 1.0f, o.y + h);
        Rgb c = pass_color(plan, i);
        if (selected >= 0 && i != selected) c = Rgb{c.r * 0.35f, c.g * 0.35f, c.b * 0.35f};
        dl->AddRectFilled(a, ImVec2(std::max(b.x, a.x + 1.0f), b.y), to_imgui(c));
        if (plan.passes[i].jacobi() && cw >= 9.0f) dl->AddText(ImVec2(a.x + 0.5f * cw - 3.5f, a.y + 1.0f), IM_COL32(0, 0, 0, 255), "J");
        if (i == selected) dl->AddRect(ImVec2(a.x - 1, a.y - 1), ImVec2(b.x + 1, b.y + 1), IM_COL32(255, 255, 255, 255), 0, 0, 2.0f);
    }
    ImGui::InvisibleButton("##strip", ImVec2(w, h));
    note_rect(r, "pass strip");
    if (ImGui::IsItemClicked() && n > 0) {
        const int i = static_cast<int>((ImGui::GetIO().MousePos.x - o.x) / cw);
        return std::clamp(i, 0, n - 1) == selected ? -1 : std::clamp(i, 0, n - 1);
    }
    return selected;
}

// Wrapped text, in the Jacobi colour when `jacobi`.
void legend_line(bool jacobi, const char* text) {
    if (jacobi) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.25f, 1.0f));
    ImGui::TextWrapped("%s", text);
    if (jacobi) ImGui::PopStyleColor();
}

// What the legend says: the passes at a glance, or the one shown.
void legend_text(const PassPlan& plan, int selected) {
    const int n = static_cast<int>(plan.passes.size());
    char text[160];
    if (selected >= 0 && selected < n) {
        const Pass& p = plan.passes[selected];
        if (p.independent)
            std::snprintf(text, sizeof text, "pass %d of %d: color %d, %d constraints", selected + 1, n, p.color, p.size());
        else if (p.tiled())  // painted by tile (hue) and the tile's own color (brightness)
            std::snprintf(text, sizeof text, "pass %d of %d: %d tiles, %d tile colors, %d constraints", selected + 1, n,
                          plan.tilings[p.tiling].num_tiles(), plan.tilings[p.tiling].num_segments(), p.size());
        else
            std::snprintf(text, sizeof text, "pass %d of %d: the Jacobi tail (J), %d constraints", selected + 1, n,
                          p.size());
        legend_line(p.jacobi(), text);
        return;
    }
    int jacobi = 0, tiled = 0;
    for (const Pass& p : plan.passes) {
        jacobi += p.jacobi() ? 1 : 0;
        tiled += p.tiled() ? 1 : 0;
    }
    if (tiled > 0)
        std::snprintf(text, sizeof text, "%d passes: %d tiled (by tile and tile color), %d colors, %d Jacobi (J)", n,
                      tiled, n - tiled - jacobi, jacobi);
    else if (jacobi == 0)
        std::snprintf(text, sizeof text, "%d passes in solve order, one color each", n);
    else if (jacobi == n)
        std::snprintf(text, sizeof text, "%d Jacobi pass%s (J): every constraint at once", n, n == 1 ? "" : "es");
    else
        std::snprintf(text, sizeof text, "%d passes: %d colors, %d Jacobi (J)", n, n - jacobi, jacobi);
    legend_line(jacobi == n, text);
}

}  // namespace

void pass_legend(const Simulation& sim, UiState& ui, Rects& r) {
    const PassPlan& plan = sim.plan();
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const ViewRect free = free_area(static_cast<int>(display.x), static_cast<int>(display.y), ui.show_panels);
    const float m = PanelLayout::kMargin;
    const float width = std::min(360.0f, (free.x1 - free.x0) * display.x - 2 * m);
    ImGui::SetNextWindowPos(ImVec2(free.x0 * display.x + m, free.y1 * display.y - m), ImGuiCond_Always, ImVec2(0, 1));
    ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, 10000));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar |
                                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
    if (!ImGui::Begin("Passes", nullptr, flags)) {
        ImGui::End();
        return;
    }
    const int n = static_cast<int>(plan.passes.size());
    int& shown = ui.view.pass_index;
    if (shown >= n) shown = -1;  // a new plan with fewer passes
    shown = pass_strip(plan, shown, r);
    legend_text(plan, shown);
    // The slider: 0 shows every pass, k the k-th alone (a small shot has no room for it).
    if (display.y >= 360.0f) {
        int k = shown + 1;
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::SliderInt("##pass", &k, 0, n, k == 0 ? "all passes" : "pass %d")) shown = k - 1;
        note_rect(r, "pass");
    }
    ImGui::End();
}

std::string timeline_text(const Stats& stats, const UiState& ui) {
    const long long last = stats.replay_first + std::max(stats.replay_frames, 1) - 1;
    char text[200];
    if (stats.frame < last && !ui.playing_back) {
        std::snprintf(text, sizeof text, "Continue simulates from frame %lld and drops frames %lld-%lld", stats.frame,
                      stats.frame + 1, last);
        return text;
    }
    const bool mb = stats.replay_mb >= 1.0;
    std::snprintf(text, sizeof text, "kept %d frame%s (%lld-%lld, at most %d), %.1f %s", stats.replay_frames,
                  stats.replay_frames == 1 ? "" : "s", stats.replay_first, last, stats.replay_capacity,
                  mb ? stats.replay_mb : stats.replay_mb * 1024.0, mb ? "MB" : "KB");
    std::string out = text;
    if (!stats.headless && stats.record_ms > 0.0) {
        std::snprintf(text, sizeof text, "; recording %.2f ms a frame", stats.record_ms);
        out += text;
    }
    if (!stats.timeline_note.empty()) out += "; " + stats.timeline_note;
    return out;
}

void timeline_panel(const Stats& stats, const UiState& ui, std::vector<Action>& out, Rects& r) {
    using L = PanelLayout;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float x0 = 2 * L::kMargin + L::kLeftWidth, x1 = display.x - 2 * L::kMargin - L::kRightWidth;
    const float width = std::max(x1 - x0, 200.0f);
    ImGui::SetNextWindowPos(ImVec2(x0, display.y - L::kMargin), ImGuiCond_FirstUseEver, ImVec2(0, 1));
    ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, L::kBottomHeight));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar;
    if (!ImGui::Begin("Timeline", nullptr, flags)) {
        ImGui::End();
        return;
    }
    const long long last = stats.replay_first + std::max(stats.replay_frames, 1) - 1;
    const bool earlier = stats.frame < last && !ui.playing_back;
    // "###play": one ID whichever label shows. From an earlier frame it continues (dropping the rest).
    const char* play = !ui.paused ? "Pause###play" : earlier ? "Continue###play" : "Play###play";
    if (ImGui::Button(play)) emit(out, Action::Kind::TogglePause);
    note_rect(r, "play");
    ImGui::SameLine();
    // Plays the kept frames back as recorded, without simulating ("###replay": one ID).
    if (ImGui::Button(ui.playing_back ? "Stop###replay" : "Replay###replay")) emit(out, Action::Kind::TogglePlayback);
    note_rect(r, "replay");
    ImGui::SameLine();
    int f = static_cast<int>(std::clamp(stats.frame, stats.replay_first, last));
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderInt("##timeline", &f, static_cast<int>(stats.replay_first), static_cast<int>(last), "frame %d") &&
        f != stats.frame) {
        Action a;
        a.kind = Action::Kind::Seek;
        a.frame = f;
        out.push_back(a);
    }
    note_rect(r, "timeline");
    const std::string text = timeline_text(stats, ui);
    if (earlier)
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.2f, 1.0f), "%s", text.c_str());
    else
        ImGui::TextDisabled("%s", text.c_str());
    ImGui::End();
}

}  // namespace drape
