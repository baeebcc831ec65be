// The Solver panel, the Contacts and Files window, the helpers the panels share, and
// Panels::draw (the other windows have a file each: panels_scene.cpp, panels_stats.cpp,
// panels_overlay.cpp; the tabs' rows are in panels_contacts.cpp and panels_files.cpp).
#include "viewer/panels.h"

#include <algorithm>

#include "drape/param_table.h"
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
        case SolveMode::Tiled: return 't';
        case SolveMode::SeedSplit:
        case SolveMode::Auto: break;
    }
    return '\0';
}

void note_rect(std::map<std::string, std::array<float, 4>>& rects, const std::string& name) {
    const ImVec2 lo = ImGui::GetItemRectMin(), size = ImGui::GetItemRectSize();
    rects[name] = {lo.x, lo.y, size.x, size.y};
}

ViewRect free_area(int w, int h, bool panels_shown) {
    using L = PanelLayout;
    const float left = L::kLeftWidth + 2 * L::kMargin, right = L::kRightWidth + 2 * L::kMargin;
    const float bottom = L::kBottomHeight + 2 * L::kMargin;
    const float fw = static_cast<float>(std::max(w, 1)), fh = static_cast<float>(std::max(h, 1));
    // Below a third of the window left free, framing into the rest would show nothing.
    if (!panels_shown || fw - left - right < fw / 3.0f || fh - bottom < fh / 2.0f) return ViewRect{};
    return ViewRect{left / fw, 0.0f, 1.0f - right / fw, 1.0f - bottom / fh};
}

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

ImU32 to_imgui(Rgb c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); }

void disabled_wrapped(const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
}

namespace {

// `text`, or as much of it as fits in `width` pixels followed by "...".
std::string fit_row(const std::string& text, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
    std::string cut = text;
    while (!cut.empty() && ImGui::CalcTextSize((cut + "...").c_str()).x > width) cut.pop_back();
    return cut + "...";
}

void backend_row(const Stats& stats, const UiState& ui, std::vector<Action>& out, Rects& r) {
    const std::string current = stats.backend.name;
    // One row whatever the names: the Scene panel stands right below, and a CPU's or GPU's name
    // is often wider than the panel (then the row ends in "...", and hovering it, like the
    // window's title, shows it whole).
    std::string line = current + " on " + stats.backend.device;
    if (!stats.backend_note.empty()) line += " (" + stats.backend_note + ")";
    ImGui::TextUnformatted(fit_row(line, ImGui::GetContentRegionAvail().x).c_str());
    note_rect(r, "device");
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
        ImGui::TextUnformatted(line.c_str());
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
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

// Three radio buttons a row (a row less than two a row: the left column is full), recorded under
// the mode's label.
void mode_buttons(const Simulation& sim, std::vector<Action>& out, Rects& r) {
    const std::vector<SolveMode>& modes = solve_modes();
    for (size_t i = 0; i < modes.size(); ++i) {
        if (i % 3) ImGui::SameLine(108.0f * static_cast<float>(i % 3));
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
    // Labels and ranges from the parameter table (param_table.cpp).
    const ParamSpec &sub = param("step.substeps"), &jacobi = param("solve.jacobi_scale"),
                    &hybrid = param("solve.hybrid_fraction");
    changed |= ImGui::SliderInt(sub.label, &p.substeps, static_cast<int>(sub.slider_lo), static_cast<int>(sub.slider_hi));
    note_rect(r, sub.label);
    changed |= ImGui::SliderFloat(jacobi.label, &p.jacobi_scale, jacobi.slider_lo, jacobi.slider_hi, "%.2f");
    note_rect(r, jacobi.label);
    float frac = sim.hybrid_fraction();
    ImGui::SliderFloat(hybrid.label, &frac, hybrid.slider_lo, hybrid.slider_hi, "%.3f");
    note_rect(r, hybrid.label);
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
    // On the heading's row: the Scene panel stands right below, so every row pushes it down.
    ImGui::SameLine(215);
    // Tethers (long-range attachments): switched live they take the slack they find.
    changed |= ImGui::Checkbox("tethers", &p.tethers);
    note_rect(r, "tethers");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("every particle stays within its rest distance (along the cloth)\n"
                          "of its nearest pin: no stretch at the pins");
    for (int t = 0; t < kNumConstraintTypes; ++t) {
        const char* name = to_string(static_cast<ConstraintType>(t));
        changed |= ImGui::SliderFloat(name, &p.compliance[t], 0.0f, 1e-2f, "%.1e", ImGuiSliderFlags_Logarithmic);
        note_rect(r, name);
    }
    changed |= ImGui::DragFloat3("gravity", &p.gravity.x, 0.1f, -50.0f, 50.0f, "%.1f");
    note_rect(r, "gravity");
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

void view_toggles(UiState& ui, std::vector<Action>& out, Rects& r) {
    ImGui::Checkbox("wireframe (w)", &ui.view.wireframe);
    note_rect(r, "wireframe");
    ImGui::SameLine(125);
    ImGui::Checkbox("ground", &ui.view.show_ground);
    note_rect(r, "ground");
    ImGui::SameLine(210);
    ImGui::Checkbox("strain (s)", &ui.view.strain_view);
    note_rect(r, "strain");
    ImGui::Checkbox("paint by pass", &ui.view.pass_view);
    note_rect(r, "paint by pass");
    if (ui.view.pass_view) {
        const char* filters[] = {"all types", "stretch", "shear", "bending"};
        int f = ui.view.pass_type + 1;
        ImGui::SameLine(160);
        ImGui::SetNextItemWidth(-1.0f);
        if (ImGui::Combo("##type", &f, filters, 4)) ui.view.pass_type = f - 1;
        note_rect(r, "pass type");
    }
    // One row: the Scene panel stands right below, so every row here pushes it down (the mouse
    // and Tab hints are in the help).
    if (ImGui::Button("Frame (f)")) emit(out, Action::Kind::Frame);
    note_rect(r, "Frame");
    ImGui::SameLine();
    if (ImGui::Button("Keys and mouse (F1 or ?)")) ui.show_help = !ui.show_help;
    note_rect(r, "Help");
}

// A tab's rows below its tab bar. While they fit the window's room they are the window's own
// (it sizes itself to them, as every panel does); rows taller than that (`height`, as measured
// last frame) go into a child region of the room that scrolls, so the tab bar stays in view.
// Returns the most the rows may take; `scrolled` says whether the child region was begun.
float begin_tab_body(float height, float room, bool& scrolled) {
    const float avail = std::max(room - ImGui::GetCursorPosY() - ImGui::GetStyle().WindowPadding.y, 40.0f);
    scrolled = height > avail;
    if (scrolled) ImGui::BeginChild("##tab body", ImVec2(0, avail));
    return avail;
}

// Ends the rows, keeping their height for the next frame.
void end_tab_body(float& height, float top, bool scrolled) {
    height = ImGui::GetCursorPosY() - (scrolled ? 0.0f : top);  // the rows' height, scrolled or not
    if (scrolled) ImGui::EndChild();
}

}  // namespace

void contacts_files_panel(const Simulation& sim, const Stats& stats, UiState& ui, float top, std::vector<Action>& out,
                          Rects& r) {
    using L = PanelLayout;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float bottom = display.y - L::kMargin;
    ImGui::SetNextWindowPos(ImVec2(display.x - L::kMargin, bottom), ImGuiCond_Always, ImVec2(1, 1));
    // As tall as its tab needs, up to the Stats panel; then it scrolls.
    const float room = std::max(bottom - top - L::kMargin, kMinTabsHeight);
    ImGui::SetNextWindowSizeConstraints(ImVec2(L::kRightWidth, 0), ImVec2(L::kRightWidth, room));
    // The tabs are its title. NoFocusOnAppearing: the last window made would otherwise start focused.
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoFocusOnAppearing;
    if (!ImGui::Begin("Contacts and files", nullptr, flags)) {
        ImGui::End();
        return;
    }
    if (ImGui::BeginTabBar("##contacts_files")) {
        const bool contacts = ImGui::BeginTabItem("Contacts");
        note_rect(r, "Contacts tab");
        bool scrolled = false;
        const float rows_top = ImGui::GetCursorPosY();
        if (contacts) {
            const float avail = begin_tab_body(ui.tab_heights[0], room, scrolled);
            contacts_rows(sim, ui, scrolled ? avail : room, out, r);  // measured from the rows' own top
            end_tab_body(ui.tab_heights[0], rows_top, scrolled);
            ImGui::EndTabItem();
        }
        const bool files = ImGui::BeginTabItem("Files");
        note_rect(r, "Files tab");
        if (files) {
            begin_tab_body(ui.tab_heights[1], room, scrolled);
            files_rows(stats, ui, out, r);
            end_tab_body(ui.tab_heights[1], rows_top, scrolled);
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void quit_dialog(const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r) {
    const char* title = "Quit drape?";
    if (ui.ask_quit) ImGui::OpenPopup(title);
    ui.ask_quit = false;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ui.quit_dialog_open = ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    if (!ui.quit_dialog_open) return;
    ImGui::Text("The timeline keeps %d frames that were not exported.", stats.replay_frames);
    ImGui::TextDisabled("Files tab: export them as OBJ or USD first.");
    if (ImGui::Button("Quit (Enter)")) emit(out, Action::Kind::Quit);
    note_rect(r, "Quit");
    ImGui::SameLine();
    if (ImGui::Button("Keep running (Esc)")) ImGui::CloseCurrentPopup();
    note_rect(r, "Keep running");
    ImGui::EndPopup();
}

void solver_panel(const Simulation& sim, const Stats& stats, UiState& ui, std::vector<Action>& out, Rects& r) {
    ImGui::SetNextWindowPos(ImVec2(PanelLayout::kMargin, PanelLayout::kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(PanelLayout::kLeftWidth, 0), ImVec2(PanelLayout::kLeftWidth, 10000));
    if (!ImGui::Begin("Solver", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    ImGui::PushItemWidth(-kLabelWidth);
    backend_row(stats, ui, out, r);
    mode_buttons(sim, out, r);
    parameter_sliders(sim, out, r);
    wind_rows(sim, ui, out, r);
    run_buttons(ui, out, r);
    ImGui::Separator();
    view_toggles(ui, out, r);
    ImGui::PopItemWidth();
    ImGui::End();
}

std::vector<Action> Panels::draw(const Simulation& sim, const Stats& stats, UiState& ui) {
    std::vector<Action> out;
    rects_.clear();
    if (ui.show_panels) {
        solver_panel(sim, stats, ui, out, rects_);
        scene_panel(sim, stats, ui, out, rects_);
        const float stats_bottom = stats_panel(sim, stats, ui);
        contacts_files_panel(sim, stats, ui, stats_bottom, out, rects_);
        timeline_panel(stats, ui, out, rects_);
    }
    if (ui.view.pass_view) pass_legend(sim, ui, rects_);
    if (ui.view.strain_view) strain_legend(stats, ui, rects_);
    if (ui.show_help) help_overlay(ui, rects_);
    quit_dialog(stats, ui, out, rects_);
    return out;
}

}  // namespace drape
