// Solver and Scene panels (the Stats panel is in panels_stats.cpp).
#include "viewer/panels.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>

#include "viewer/panels_internal.h"

namespace drape {

void push_history(std::vector<float>& history, float value) {
    history.push_back(value);
    if (history.size() > static_cast<size_t>(kHistory))
        history.erase(history.begin(), history.begin() + static_cast<long>(history.size() - kHistory));
}

char mode_key(SolveMode m) {
    switch (m) {
        case SolveMode::Jacobi: return 'j';
        case SolveMode::Coloring: return 'c';
        case SolveMode::Hybrid: return 'h';
        case SolveMode::SeedSplit: break;
    }
    return '\0';
}

void note_rect(std::map<std::string, std::array<float, 4>>& rects, const std::string& name) {
    const ImVec2 lo = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
    rects[name] = {lo.x, lo.y, size.x, size.y};
}

namespace {

using Rects = std::map<std::string, std::array<float, 4>>;

void emit(std::vector<Action>& out, Action::Kind kind) {
    Action a;
    a.kind = kind;
    out.push_back(a);
}

void emit_params(std::vector<Action>& out, const SimParams& p) {
    Action a;
    a.kind = Action::Kind::SetParams;
    a.params = p;
    out.push_back(a);
}

void emit_rebuild(std::vector<Action>& out, const SceneDesc& scene) {
    Action a;
    a.kind = Action::Kind::Rebuild;
    a.scene = scene;
    out.push_back(a);
}

void backend_row(const Stats& stats, const UiState& ui, std::vector<Action>& out, Rects& r) {
    const std::string current = stats.backend.name;
    ImGui::Text("%s on %s", current.c_str(), stats.backend.device.c_str());
    if (!stats.backend_note.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", stats.backend_note.c_str());
        ImGui::PopStyleColor();
    }
    const bool backend_open = ImGui::BeginCombo("backend", current.c_str());
    note_rect(r, "backend");
    if (!backend_open) return;
    for (const std::string& b : ui.backends) {
        if (ImGui::Selectable(b.c_str(), b == current) && b != current) {
            Action a;
            a.kind = Action::Kind::SetBackend;
            a.backend = b;
            out.push_back(a);
        }
    }
    ImGui::EndCombo();
}

// Two radio buttons a row, recorded under the mode's label.
void mode_buttons(const Simulation& sim, std::vector<Action>& out, Rects& r) {
    const std::vector<SolveMode>& modes = solve_modes();
    for (size_t i = 0; i < modes.size(); ++i) {
        if (i % 2) ImGui::SameLine(160);
        const char key = mode_key(modes[i]);
        const std::string label = key ? std::string(mode_label(modes[i])) + " (" + key + ")" : mode_label(modes[i]);
        const bool pressed = ImGui::RadioButton(label.c_str(), sim.mode() == modes[i]);
        note_rect(r, mode_label(modes[i]));
        if (pressed && sim.mode() != modes[i]) {
            Action a;
            a.kind = Action::Kind::SetMode;
            a.mode = modes[i];
            out.push_back(a);
        }
    }
}

void parameter_sliders(const Simulation& sim, std::vector<Action>& out, Rects& r) {
    SimParams p = sim.params();
    bool changed = false;
    changed |= ImGui::SliderInt("substeps", &p.substeps, 1, 100);
    note_rect(r, "substeps");
    changed |= ImGui::SliderFloat("Jacobi scale", &p.jacobi_scale, 0.05f, 1.0f, "%.2f");
    note_rect(r, "Jacobi scale");
    float frac = sim.hybrid_fraction();
    ImGui::SliderFloat("hybrid threshold", &frac, 0.0f, 0.2f, "%.3f");
    note_rect(r, "hybrid threshold");
    if (ImGui::IsItemDeactivatedAfterEdit()) {  // replanning per slider tick would stall
        Action a;
        a.kind = Action::Kind::SetHybrid;
        a.fraction = frac;
        out.push_back(a);
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("colors with at least this fraction of all constraints stay colored;\n"
                          "smaller ones join one Jacobi pass");
    ImGui::TextUnformatted("compliance (m/N, 0 = hard)");
    for (int t = 0; t < kNumConstraintTypes; ++t)
        changed |= ImGui::SliderFloat(to_string(static_cast<ConstraintType>(t)), &p.compliance[t], 0.0f, 1e-2f,
                                      "%.1e", ImGuiSliderFlags_Logarithmic);
    changed |= ImGui::DragFloat3("gravity", &p.gravity.x, 0.1f, -50.0f, 50.0f, "%.1f");
    if (changed) emit_params(out, p);
}

void run_buttons(const UiState& ui, std::vector<Action>& out, Rects& r) {
    // "###pause": one ID whichever label shows, so a click lands on the same widget.
    if (ImGui::Button(ui.paused ? "Resume (p)###pause" : "Pause (p)###pause")) emit(out, Action::Kind::TogglePause);
    note_rect(r, "Pause");
    ImGui::SameLine();
    if (ImGui::Button("Step (space)")) emit(out, Action::Kind::Step);
    note_rect(r, "Step");
    ImGui::SameLine();
    if (ImGui::Button("Reset (r)")) emit(out, Action::Kind::Reset);
    note_rect(r, "Reset");
}

void view_toggles(UiState& ui, Rects& r) {
    ImGui::Checkbox("wireframe (w)", &ui.view.wireframe);
    note_rect(r, "wireframe");
    ImGui::SameLine(160);
    ImGui::Checkbox("ground", &ui.view.show_ground);
    note_rect(r, "ground");
    ImGui::Checkbox("paint by pass", &ui.view.pass_view);
    note_rect(r, "paint by pass");
    if (ui.view.pass_view) {
        const char* filters[] = {"all constraints", "stretch", "shear", "bending"};
        int f = ui.view.pass_type + 1;
        ImGui::SetNextItemWidth(160);
        if (ImGui::Combo("show", &f, filters, 4)) ui.view.pass_type = f - 1;
        ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.05f, 1.0f), "red-orange");
        ImGui::SameLine();
        ImGui::TextUnformatted("= Jacobi pass, hues = colors");
    }
    if (ImGui::Button("Reset camera")) ui.view.camera = ui.view.home;
    note_rect(r, "Reset camera");
    ImGui::SameLine();
    ImGui::TextDisabled("RMB orbit, MMB pan, wheel zoom");
    ImGui::TextDisabled("LMB (or Shift+LMB) on cloth drags it");
}

void solver_panel(const Simulation& sim, const Stats& stats, UiState& ui, std::vector<Action>& out,
                  Rects& r) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(330, 0), ImVec2(330, 10000));
    if (!ImGui::Begin("Solver", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    backend_row(stats, ui, out, r);
    mode_buttons(sim, out, r);
    parameter_sliders(sim, out, r);
    run_buttons(ui, out, r);
    ImGui::Separator();
    view_toggles(ui, r);
    ImGui::End();
}

void grid_row(UiState& ui, std::vector<Action>& out, Rects& r) {
    SceneDesc& sc = ui.scene;
    int n[2] = {sc.grid.nx, sc.grid.ny};
    ImGui::SetNextItemWidth(140);
    if (ImGui::InputInt2("grid", n)) {
        sc.grid.nx = std::clamp(n[0], 1, 4000);
        sc.grid.ny = std::clamp(n[1], 1, 4000);
    }
    note_rect(r, "grid");
    ImGui::SameLine();
    if (ImGui::Button("Rebuild")) {
        SceneDesc d = sc;
        d.mesh_path.clear();
        emit_rebuild(out, d);
    }
    note_rect(r, "Rebuild");
}

void sphere_row(const Simulation& sim, std::vector<Action>& out, Rects& r) {
    SimParams p = sim.params();
    bool changed = ImGui::Checkbox("sphere", &p.sphere);
    note_rect(r, "sphere");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    changed |= ImGui::SliderFloat("radius", &p.sphere_radius, 0.1f, 2.0f, "%.2f m");
    note_rect(r, "radius");
    if (changed) emit_params(out, p);
}

void pins_row(const UiState& ui, std::vector<Action>& out, Rects& r) {
    int pins = ui.scene.pins == Pins::TopCorners ? 1 : 0;
    ImGui::TextUnformatted("pins:");
    ImGui::SameLine();
    bool repin = ImGui::RadioButton("none", &pins, 0);
    note_rect(r, "pins none");
    ImGui::SameLine();
    repin |= ImGui::RadioButton("top corners", &pins, 1);
    note_rect(r, "pins top corners");
    if (repin) {
        SceneDesc d = ui.scene;
        d.pins = pins ? Pins::TopCorners : Pins::None;
        emit_rebuild(out, d);
    }
}

void preset_row(std::vector<Action>& out, Rects& r) {
    ImGui::TextUnformatted("presets:");
    ImGui::SameLine();
    if (ImGui::Button("seed 500x500")) {
        SceneDesc d;
        d.grid = GridSpec();  // the seed's scene: 500x500 cells of 1 cm
        emit_rebuild(out, d);
    }
    note_rect(r, "seed 500x500");
    ImGui::SameLine();
    if (ImGui::Button("small fast")) {
        SceneDesc d;
        d.grid.nx = d.grid.ny = 40;
        d.grid.spacing = 0.05f;  // 2 m: drapes over the 1 m sphere
        emit_rebuild(out, d);
    }
    note_rect(r, "small fast");
}

void mesh_row(UiState& ui, std::vector<Action>& out, Rects& r) {
    if (ui.meshes.empty()) {
        ImGui::TextDisabled("no OBJ meshes found in assets/meshes");
        return;
    }
    const int k = std::clamp(ui.mesh_choice, 0, static_cast<int>(ui.meshes.size()) - 1);
    const std::string shown = std::filesystem::path(ui.meshes[k]).filename().string();
    ImGui::SetNextItemWidth(170);
    if (ImGui::BeginCombo("##mesh", shown.c_str())) {
        for (size_t i = 0; i < ui.meshes.size(); ++i) {
            std::string name = std::filesystem::path(ui.meshes[i]).filename().string();
            if (ImGui::Selectable(name.c_str(), static_cast<int>(i) == k)) ui.mesh_choice = static_cast<int>(i);
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("Load mesh")) {
        SceneDesc d = ui.scene;
        d.mesh_path = ui.meshes[k];
        d.mesh_width = 2.0f;  // wider than the sphere, so it drapes
        emit_rebuild(out, d);
    }
    note_rect(r, "Load mesh");
}

void scene_panel(const Simulation& sim, UiState& ui, std::vector<Action>& out, Rects& r) {
    // Anchored bottom-left, so the Solver panel above may grow (pass view options).
    ImGui::SetNextWindowPos(ImVec2(8, ImGui::GetIO().DisplaySize.y - 8), ImGuiCond_FirstUseEver, ImVec2(0, 1));
    ImGui::SetNextWindowSizeConstraints(ImVec2(330, 0), ImVec2(330, 10000));
    if (!ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    ImGui::Text("%s: %d particles", sim.model().name.c_str(), sim.model().num_particles());
    grid_row(ui, out, r);
    sphere_row(sim, out, r);
    pins_row(ui, out, r);
    preset_row(out, r);
    mesh_row(ui, out, r);
    ImGui::End();
}

}  // namespace

std::vector<Action> Panels::draw(const Simulation& sim, const Stats& stats, UiState& ui) {
    std::vector<Action> out;
    rects_.clear();
    solver_panel(sim, stats, ui, out, rects_);
    scene_panel(sim, ui, out, rects_);
    stats_panel(sim, stats, ui);
    return out;
}

}  // namespace drape
