// The help overlay: every key and mouse action of the viewer, in one window over the scene.
#include "viewer/panels_internal.h"

namespace drape {

namespace {

struct HelpLine {
    const char* what;  ///< key or mouse action
    const char* does;  ///< what it does
};

constexpr HelpLine kMouse[] = {
    {"left drag on the cloth", "drag the particle under the cursor"},
    {"left drag beside it", "orbit (Shift held: never orbit)"},
    {"right drag", "orbit (the eye stays above the ground)"},
    {"middle drag", "pan"},
    {"wheel", "zoom"},
    {"Ctrl+click", "pin or unpin a particle (r keeps it)"},
    {"Ctrl held as a drag ends", "the particle stays pinned there"},
    {"Alt+click", "attach a particle to the chosen collider"},
};

constexpr HelpLine kKeys[] = {
    {"p", "pause / resume (from an earlier frame: drops the later ones)"},
    {"space", "one frame while paused"},
    {"r", "reset (pins stay)"},
    {"f", "frame the scene from a good height"},
    {"j  c  h  t", "Jacobi / coloring / hybrid / tiled"},
    {"w", "wireframe"},
    {"s", "strain view: each triangle by its stretch"},
    {"Tab", "hide / show the panels"},
    {"F1 or ?", "this help"},
    {"Esc", "close a list, field or this help; then quit"},
};

template <size_t N>
void help_table(const char* id, const HelpLine (&lines)[N]) {
    if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingFixedFit)) return;
    for (const HelpLine& l : lines) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(l.what);
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", l.does);
    }
    ImGui::EndTable();
}

}  // namespace

void help_overlay(UiState& ui, Rects& r) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.92f);
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
    if (!ImGui::Begin("Keys and mouse", &ui.show_help, flags)) {
        ImGui::End();
        return;
    }
    ImGui::TextUnformatted("Mouse");
    help_table("##mouse", kMouse);
    ImGui::Separator();
    ImGui::TextUnformatted("Keys");
    help_table("##keys", kKeys);
    if (ImGui::Button("Close (F1 or Esc)")) ui.show_help = false;
    note_rect(r, "Close help");
    ImGui::End();
}

}  // namespace drape
