// The Files tab: scene files (open one of assets/scenes, save the running scene) and export
// of the timeline's frames (OBJ sequence, USD stage) through the same exporter as `drape run`.
#include <algorithm>
#include <filesystem>

#include "viewer/panels_internal.h"

namespace drape {

namespace {

void emit_path(std::vector<Action>& out, Action::Kind kind, const std::string& path) {
    Action a;
    a.kind = kind;
    a.path = path;
    out.push_back(a);
}

// A path field: ImGui edits a fixed buffer, the UiState keeps the string.
void path_field(const char* label, std::string& path, const char* name, Rects& r) {
    char buf[512];
    const size_t n = std::min(path.size(), sizeof buf - 1);
    path.copy(buf, n);
    buf[n] = '\0';
    ImGui::SetNextItemWidth(-110.0f);
    if (ImGui::InputText(label, buf, sizeof buf)) path = buf;
    note_rect(r, name);
}

void scene_rows(UiState& ui, std::vector<Action>& out, Rects& r) {
    if (ui.scenes.empty()) {
        ImGui::TextDisabled("no scene files found in assets/scenes");
    } else {
        const int k = std::clamp(ui.scene_choice, 0, static_cast<int>(ui.scenes.size()) - 1);
        ImGui::SetNextItemWidth(-110.0f);
        const std::string shown = std::filesystem::path(ui.scenes[k]).filename().string();
        const bool open = ImGui::BeginCombo("##scene file", shown.c_str());
        note_rect(r, "scene file");
        if (open) {
            for (size_t i = 0; i < ui.scenes.size(); ++i)
                if (ImGui::Selectable(std::filesystem::path(ui.scenes[i]).filename().string().c_str(),
                                      static_cast<int>(i) == k))
                    ui.scene_choice = static_cast<int>(i);
            ImGui::EndCombo();
        }
        ImGui::SameLine();
        if (ImGui::Button("Open scene")) emit_path(out, Action::Kind::OpenScene, ui.scenes[k]);
        note_rect(r, "Open scene");
    }
    path_field("##scene path", ui.scene_path, "scene path", r);
    ImGui::SameLine();
    if (ImGui::Button("Save scene")) emit_path(out, Action::Kind::SaveScene, ui.scene_path);
    note_rect(r, "Save scene");
}

void export_rows(const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r) {
    ImGui::TextDisabled("export the %d kept frame%s:", stats.replay_frames, stats.replay_frames == 1 ? "" : "s");
    path_field("##export path", ui.export_path, "export path", r);
    ImGui::SameLine();
    if (ImGui::Button("OBJ")) emit_path(out, Action::Kind::ExportObj, ui.export_path);
    note_rect(r, "Export OBJ");
    ImGui::SameLine();
    if (ImGui::Button("USD")) emit_path(out, Action::Kind::ExportUsd, ui.export_path + ".usda");
    note_rect(r, "Export USD");
}

}  // namespace

void files_rows(const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r) {
    scene_rows(ui, out, r);
    ImGui::Separator();
    export_rows(stats, ui, out, r);
    // The status line is always there, so a short message moves no button.
    ImGui::TextWrapped("%s", ui.file_status.empty() ? "no file opened, saved or exported yet" : ui.file_status.c_str());
}

}  // namespace drape
