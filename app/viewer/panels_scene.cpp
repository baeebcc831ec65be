// The Scene panel: what runs, a new grid or mesh, the sphere, the pins, presets.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "drape/param_table.h"
#include "viewer/panels_internal.h"

namespace drape {

namespace {

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// What runs: the cloth's source, its particles and its size in metres.
void running_rows(const Simulation& sim, const Stats& stats, const UiState& ui) {
    const SceneDesc& sc = ui.scene;
    const Vec3 e = stats.cloth_size;
    // The two largest extents: width and depth of a cloth lying flat, width and height of one standing.
    float ext[3] = {e.x, e.y, e.z};
    std::sort(ext, ext + 3);
    if (sc.mesh_path.empty())
        ImGui::Text("running: grid %dx%d, %d particles", sc.grid.nx, sc.grid.ny, sim.model().num_particles());
    else
        ImGui::Text("running: mesh %s, %d particles", file_name(sc.mesh_path).c_str(), sim.model().num_particles());
    if (sc.mesh_path.empty())
        ImGui::Text("  %.2f x %.2f m, cells of %.1f cm", ext[2], ext[1], sc.grid.spacing * 100.0f);
    else
        ImGui::Text("  %.2f x %.2f m, %d triangles", ext[2], ext[1], static_cast<int>(sim.model().triangles.size()));
}

// The running scene for a new cloth: pins made by hand name particles of this cloth, not of
// the next one, so they go.
SceneDesc for_new_cloth(const UiState& ui) {
    SceneDesc d = ui.scene;
    if (d.pins == Pins::Listed) {
        d.pins = Pins::None;
        d.pin_list.clear();
    }
    return d;
}

void grid_rows(UiState& ui, std::vector<Action>& out, Rects& r) {
    GridSpec& g = ui.next_grid;
    int n[2] = {g.nx, g.ny};
    if (ImGui::InputInt2("grid", n)) {
        g.nx = std::clamp(n[0], 1, 4000);
        g.ny = std::clamp(n[1], 1, 4000);
    }
    note_rect(r, "grid");
    ImGui::SliderFloat("cell", &g.spacing, 0.002f, 0.2f, "%.3f m", ImGuiSliderFlags_Logarithmic);
    note_rect(r, "cell");
    if (ImGui::Button("Build grid")) {
        SceneDesc d = for_new_cloth(ui);
        d.mesh_path.clear();
        d.grid = g;
        emit_rebuild(out, d);
    }
    note_rect(r, "Build grid");
    ImGui::SameLine();
    ImGui::TextDisabled("%.2f x %.2f m", g.nx * g.spacing, g.ny * g.spacing);
}

void mesh_row(UiState& ui, std::vector<Action>& out, Rects& r) {
    if (ui.meshes.empty()) {
        ImGui::TextDisabled("no OBJ meshes found in assets/meshes");
        return;
    }
    const int k = std::clamp(ui.mesh_choice, 0, static_cast<int>(ui.meshes.size()) - 1);
    ImGui::SetNextItemWidth(170);
    const bool open = ImGui::BeginCombo("##mesh", file_name(ui.meshes[k]).c_str());
    note_rect(r, "mesh");
    if (open) {
        for (size_t i = 0; i < ui.meshes.size(); ++i)
            if (ImGui::Selectable(file_name(ui.meshes[i]).c_str(), static_cast<int>(i) == k))
                ui.mesh_choice = static_cast<int>(i);
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("Load mesh")) {
        SceneDesc d = for_new_cloth(ui);
        d.mesh_path = ui.meshes[k];
        d.mesh_width = 2.0f;  // wider than the sphere, so it drapes
        emit_rebuild(out, d);
    }
    note_rect(r, "Load mesh");
}

void sphere_row(const Simulation& sim, std::vector<Action>& out, Rects& r) {
    SimParams p = sim.params();
    bool changed = ImGui::Checkbox("sphere", &p.sphere);
    note_rect(r, "sphere");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    const ParamSpec& radius = param("sphere.radius");  // label and range: the table's
    changed |= ImGui::SliderFloat(radius.label, &p.sphere_radius, radius.slider_lo, radius.slider_hi, "%.2f m");
    note_rect(r, radius.label);
    if (changed) emit_params(out, p);
}

void pins_row(const UiState& ui, std::vector<Action>& out, Rects& r) {
    int pins = ui.scene.pins == Pins::TopCorners ? 1 : ui.scene.pins == Pins::Listed ? 2 : 0;
    ImGui::TextUnformatted("pins:");
    ImGui::SameLine();
    bool repin = ImGui::RadioButton("none", &pins, 0);
    note_rect(r, "pins none");
    ImGui::SameLine();
    repin |= ImGui::RadioButton("top corners", &pins, 1);
    note_rect(r, "pins top corners");
    ImGui::SameLine();
    if (ui.scene.pins == Pins::Listed)  // pinned by hand (Ctrl+click): kept by r, saved as a list
        ImGui::TextDisabled("%d by hand", static_cast<int>(ui.view.pins.size()));
    else
        ImGui::TextDisabled("%d pinned", static_cast<int>(ui.view.pins.size()));
    if (repin && pins != 2) {
        SceneDesc d = ui.scene;
        d.pins = pins ? Pins::TopCorners : Pins::None;
        emit_rebuild(out, d);
    }
}

void emit_preset(const Preset& p, std::vector<Action>& out) {
    if (p.file.empty()) {
        emit_rebuild(out, p.scene);
        return;
    }
    Action a;
    a.kind = Action::Kind::OpenScene;
    a.path = p.file;
    out.push_back(a);
}

// "about 560 ms a frame here (omp), 34x slower than real time", or "" when not known.
std::string cost_text(const Preset& p, const Simulation& sim, const Stats& stats) {
    const double ms = estimate_frame_ms(p.scene, sim, stats), real = p.scene.params.frame_dt * 1000.0;
    if (!(ms > 0.0)) return "";
    char text[160];
    if (ms > real)
        std::snprintf(text, sizeof text, "about %.0f ms a frame on %s here: %.0fx slower than real time", ms,
                      stats.backend.name.c_str(), ms / real);
    else
        std::snprintf(text, sizeof text, "about %.1f ms a frame on %s here: real time", ms, stats.backend.name.c_str());
    return text;
}

// The dialog of a slow preset: what it will cost, then run it or not.
void preset_dialog(const Simulation& sim, const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r) {
    const char* title = "Run a slow preset?";
    if (ui.preset_asked >= 0 && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const int k = std::clamp(ui.preset_asked, 0, static_cast<int>(ui.presets.size()) - 1);
    const Preset& p = ui.presets[static_cast<size_t>(k)];
    ImGui::Text("%s: %s.", p.name.c_str(), cost_text(p, sim, stats).c_str());
    ImGui::TextDisabled("The window stays responsive; the cloth moves slowly.");
    if (ImGui::Button("Run it")) {
        emit_preset(p, out);
        ui.preset_asked = -1;
        ImGui::CloseCurrentPopup();
    }
    note_rect(r, "Run preset");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
        ui.preset_asked = -1;
        ImGui::CloseCurrentPopup();
    }
    note_rect(r, "Cancel preset");
    ImGui::EndPopup();
}

// One button per preset, wrapped; a preset slower than real time here asks first.
void preset_row(const Simulation& sim, const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r) {
    ImGui::TextUnformatted("presets (hover: what they cost here):");
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    float prev_right = 0.0f;  // the last button's right edge
    for (size_t i = 0; i < ui.presets.size(); ++i) {
        const Preset& p = ui.presets[i];
        const float w = ImGui::CalcTextSize(p.name.c_str()).x + 2 * ImGui::GetStyle().FramePadding.x;
        if (i > 0 && prev_right + ImGui::GetStyle().ItemSpacing.x + w <= right) ImGui::SameLine();
        const bool clicked = ImGui::Button(p.name.c_str());
        note_rect(r, p.name);
        prev_right = ImGui::GetItemRectMax().x;
        const std::string cost = cost_text(p, sim, stats);
        if (ImGui::IsItemHovered() && !cost.empty()) ImGui::SetTooltip("%s", cost.c_str());
        if (!clicked) continue;
        if (estimate_frame_ms(p.scene, sim, stats) > p.scene.params.frame_dt * 1000.0)
            ui.preset_asked = static_cast<int>(i);
        else
            emit_preset(p, out);
    }
    if (ui.presets.empty()) ImGui::TextDisabled("no presets");
    preset_dialog(sim, stats, ui, out, r);
}

}  // namespace

void scene_panel(const Simulation& sim, const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r) {
    using L = PanelLayout;
    // Anchored bottom-left, so the Solver panel above may grow.
    ImGui::SetNextWindowPos(ImVec2(L::kMargin, ImGui::GetIO().DisplaySize.y - L::kMargin), ImGuiCond_FirstUseEver,
                            ImVec2(0, 1));
    ImGui::SetNextWindowSizeConstraints(ImVec2(L::kLeftWidth, 0), ImVec2(L::kLeftWidth, 10000));
    if (!ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    ImGui::PushItemWidth(-kLabelWidth);
    running_rows(sim, stats, ui);
    ImGui::Separator();
    grid_rows(ui, out, r);
    mesh_row(ui, out, r);
    ImGui::Separator();
    sphere_row(sim, out, r);
    pins_row(ui, out, r);
    preset_row(sim, stats, ui, out, r);
    ImGui::PopItemWidth();
    ImGui::End();
}

}  // namespace drape
