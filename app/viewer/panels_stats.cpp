// The Stats panel: timings, sizes, the pass-size histogram and plots over time.
#include <algorithm>
#include <cstdio>

#include "viewer/panels_internal.h"

namespace drape {

namespace {

// One bar per pass, in solve order, coloured as in the pass view; hover names the pass.
void pass_histogram(const PassPlan& plan) {
    const int n = static_cast<int>(plan.passes.size());
    int biggest = 1, jacobi = 0;
    for (const Pass& p : plan.passes) {
        biggest = std::max(biggest, p.size());
        if (p.jacobi()) jacobi += p.size();
    }
    const float w = ImGui::GetContentRegionAvail().x, h = 70.0f;
    const ImVec2 o = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(o, ImVec2(o.x + w, o.y + h), IM_COL32(30, 30, 36, 255));
    const float bw = n > 0 ? w / static_cast<float>(n) : w;
    int hovered = -1;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    for (int i = 0; i < n; ++i) {
        const float bh = (h - 2.0f) * static_cast<float>(plan.passes[i].size()) / static_cast<float>(biggest);
        const float x0 = o.x + bw * static_cast<float>(i), x1 = x0 + std::max(1.0f, bw - 1.0f);
        dl->AddRectFilled(ImVec2(x0, o.y + h - bh), ImVec2(x1, o.y + h), to_imgui(pass_color(plan, i)));
        if (mouse.x >= x0 && mouse.x < x0 + bw && mouse.y >= o.y && mouse.y < o.y + h) hovered = i;
    }
    ImGui::InvisibleButton("##passes", ImVec2(w, h));
    if (hovered >= 0 && ImGui::IsItemHovered()) {
        const Pass& p = plan.passes[hovered];
        ImGui::SetTooltip("pass %d: %d constraints, %s", hovered, p.size(),
                          p.independent ? "independent (one color)"
                          : p.tiled()   ? "tiled (tiles of colors)"
                                        : "Jacobi (dependent)");
    }
    const int colored = static_cast<int>(plan.constraints.size()) - jacobi;
    ImGui::Text("%d pass%s: %d constraints colored,", n, n == 1 ? "" : "es", colored);
    ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.05f, 1.0f), "%d in Jacobi passes", jacobi);
}

void plot(const char* label, const std::vector<float>& v, const char* fmt) {
    if (v.empty()) return;
    char overlay[64];
    std::snprintf(overlay, sizeof(overlay), fmt, static_cast<double>(v.back()));
    const float hi = *std::max_element(v.begin(), v.end());
    ImGui::PlotLines(label, v.data(), static_cast<int>(v.size()), 0, overlay, 0.0f, hi * 1.1f + 1e-9f,
                     ImVec2(0, 40));
}


// fps, how the simulation keeps up, and the solver's stage times (measured ones only).
void timing_rows(const Simulation& sim, const Stats& stats, const UiState& ui) {
    if (stats.headless) {
        // No wall clock here: show the simulated time, and say that nothing was timed.
        ImGui::Text("headless: %.2f s simulated (frame %lld)", stats.frame * sim.params().frame_dt, stats.frame);
        ImGui::TextDisabled("fps and stage times: not measured (headless)");
        return;
    }
    ImGui::Text("%.0f fps (%.1f ms)   sim %.2f ms/frame", stats.fps, stats.frame_ms, stats.sim_ms);
    if (ui.paused)
        ImGui::TextColored(ImVec4(0.6f, 0.8f, 1.0f, 1.0f), "paused at frame %lld", stats.frame);
    else if (stats.slower_than_real_time && stats.solver_limited)
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.2f, 1.0f), "slower than real time: %.0f of %.0f frames/s",
                           stats.sim_fps, 1.0 / sim.params().frame_dt);
    else if (stats.slower_than_real_time)  // the solver could keep up: drawing (or the machine) is the limit
        ImGui::TextColored(ImVec4(0.6f, 0.8f, 1.0f, 1.0f), "drawing is the limit: %.0f of %.0f frames/s",
                           stats.sim_fps, 1.0 / sim.params().frame_dt);
    else if (stats.lockstep)
        ImGui::Text("lockstep (1 sim frame per drawn frame), #%lld", stats.frame);
    else
        ImGui::Text("real time: %.0f frames/s, frame %lld", stats.sim_fps, stats.frame);
    if (!ImGui::BeginTable("stages", 2, ImGuiTableFlags_SizingStretchProp)) return;
    const bool contacts = sim.params().self_collision || !sim.params().colliders.empty();
    for (int s = 0; s < static_cast<int>(Stage::Count); ++s) {
        if (stats.stages.fused && s > 0) break;
        if (static_cast<Stage>(s) == Stage::Collision && !contacts) continue;  // no such stage then
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(stats.stages.fused ? "all stages (fused)" : to_string(static_cast<Stage>(s)));
        ImGui::TableNextColumn();
        ImGui::Text("%.3f ms", stats.stages.ms[s]);
    }
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("upload");
    ImGui::TableNextColumn();
    ImGui::Text("%.3f ms", stats.upload_ms);
    ImGui::EndTable();
}

}  // namespace

float stats_panel(const Simulation& sim, const Stats& stats, const UiState& ui) {
    using L = PanelLayout;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - L::kMargin - L::kRightWidth, L::kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(L::kRightWidth, 0), ImVec2(L::kRightWidth, 10000));
    if (!ImGui::Begin("Stats", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const float bottom = ImGui::GetWindowPos().y + ImGui::GetWindowHeight();  // collapsed: its title bar
        ImGui::End();
        return bottom;
    }
    timing_rows(sim, stats, ui);
    if (!stats.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.35f, 1.0f), "%s", stats.error.c_str());
    ImGui::TextDisabled("vertices: %s", stats.vertex_path.c_str());
    if (stats.draw_stride > 1)
        ImGui::TextDisabled("drawn over every %d. vertex (software GL)", stats.draw_stride);

    ImGui::Separator();
    const ClothModel& m = sim.model();
    ImGui::Text("%d particles, %d constraints", m.num_particles(), m.num_constraints());
    ImGui::Text("  stretch %d  shear %d  bending %d", stats.type_counts[0], stats.type_counts[1],
                stats.type_counts[2]);
    ImGui::Text("%d colors (max valence %d), mode %s", sim.coloring().num_colors, sim.max_valence(),
                to_string(sim.mode()));
    ImGui::TextUnformatted("pass sizes (solve order):");
    pass_histogram(sim.plan());

    ImGui::Separator();
    ImGui::Text("stretch error: mean %.2e  max %.2e", stats.stretch.mean, stats.stretch.max);
    if (!stats.headless) {
        plot("fps", stats.fps_history, "%.0f fps");
        plot("sim ms", stats.sim_ms_history, "%.2f ms/frame");
    }
    plot("stretch", stats.stretch_history, "mean %.2e");
    ImGui::TextDisabled("GL %s", stats.gl_version.c_str());
    const float bottom = ImGui::GetWindowPos().y + ImGui::GetWindowHeight();
    ImGui::End();
    return bottom;
}

}  // namespace drape
