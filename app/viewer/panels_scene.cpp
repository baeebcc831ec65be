// The Scene panel: what runs, a new grid or mesh, the sphere, the pins, presets.
#include <algorithm>
#include <cmath>
#include <filesystem>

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
    changed |= ImGui::SliderFloat("radius", &p.sphere_radius, 0.1f, 2.0f, "%.2f m");
    note_rect(r, "radius");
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
    preset_row(out, r);
    ImGui::PopItemWidth();
    ImGui::End();
}

}  // namespace drape
