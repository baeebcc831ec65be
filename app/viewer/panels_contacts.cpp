// The Contacts tab: self-collision (switch, radius), friction and thickness, and the
// colliders: each one moved or removed, new ones added under the cloth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "drape/collision.h"
#include "drape/param_table.h"
#include "viewer/panels_internal.h"

namespace drape {

namespace {

constexpr const char* kShapes[] = {"sphere", "box", "capsule"};
constexpr int kNumShapes = 3;
constexpr int kShownColliders = 6;  // rows before the list scrolls

constexpr float kPiF = 3.14159265358979f;
constexpr float kDeg = kPiF / 180.0f;

std::string collider_label(const Collider& c) {
    if (c.type == ColliderType::Mesh)
        return c.mesh ? c.mesh->name : std::filesystem::path(c.mesh_file).filename().string();
    return to_string(c.type);
}

// The collider the editor shows: the one chosen, else the newest.
int chosen_collider(const Simulation& sim, const UiState& ui) {
    const int n = static_cast<int>(sim.params().colliders.size());
    return ui.collider_chosen >= 0 && ui.collider_chosen < n ? ui.collider_chosen : n - 1;
}

// A label at the rows' left, then a field where the position fields are.
void field_label(const char* label) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label);
    ImGui::SameLine(90);
    ImGui::SetNextItemWidth(170);
}

// A capsule's size (radius, length) and turn (yaw about y, tilt above the ground), kept about
// the segment's middle.
bool capsule_fields(Collider& c, Rects& r) {
    const Vec3 d = c.b - c.a, mid = (c.a + c.b) * 0.5f;
    const float len = length(d);
    float size[2] = {c.radius, len};
    float turn[2] = {std::atan2(d.x, d.z) / kDeg, len > 0.0f ? std::asin(std::clamp(d.y / len, -1.0f, 1.0f)) / kDeg : 0.0f};
    field_label("r, length");
    bool changed = ImGui::DragFloat2("##size", size, 0.005f, 0.005f, 20.0f, "%.3f m");
    note_rect(r, "collider size");
    field_label("yaw, tilt");
    changed |= ImGui::DragFloat2("##turn", turn, 0.5f, -360.0f, 360.0f, "%.1f deg");
    note_rect(r, "collider turn");
    if (!changed) return false;
    const float y = turn[0] * kDeg, t = turn[1] * kDeg;
    const Vec3 dir{std::cos(t) * std::sin(y), std::sin(t), std::cos(t) * std::cos(y)};
    c.radius = size[0];
    c.a = mid - dir * (0.5f * size[1]);
    c.b = mid + dir * (0.5f * size[1]);
    return true;
}

// The chosen collider's size and turn. A mesh's scale is typed (Enter applies it: its distance
// field is sampled again); everything else changes as it is dragged.
void collider_editor(const Simulation& sim, const UiState& ui, std::vector<Action>& out, Rects& r) {
    const int k = chosen_collider(sim, ui);
    if (k < 0) return;
    SimParams p = sim.params();
    Collider& c = p.colliders[static_cast<size_t>(k)];
    ImGui::PushID("editor");
    bool changed = false;
    if (c.type == ColliderType::Sphere) {
        field_label("radius");
        changed = ImGui::DragFloat("##size", &c.radius, 0.005f, 0.005f, 20.0f, "%.3f m");
        note_rect(r, "collider size");
    } else if (c.type == ColliderType::Capsule) {
        changed = capsule_fields(c, r);
    } else {
        if (c.type == ColliderType::Box) {
            field_label("half size");
            changed = ImGui::DragFloat3("##size", &c.half_extents.x, 0.005f, 0.005f, 20.0f, "%.2f");
        } else {
            field_label("scale");
            float scale = c.mesh_scale;
            if (ImGui::InputFloat("##size", &scale, 0.0f, 0.0f, "%.3f", ImGuiInputTextFlags_EnterReturnsTrue) &&
                scale > 0.0f && scale != c.mesh_scale) {
                c.mesh_scale = scale;
                c.mesh.reset();  // read again at the new scale (Action SetParams loads it)
                changed = true;
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("type a scale; Enter applies it (the mesh is read again)");
        }
        note_rect(r, "collider size");
        field_label("turn xyz");
        changed |= ImGui::DragFloat3("##turn", &c.rotation_deg.x, 0.5f, -360.0f, 360.0f, "%.0f");
        note_rect(r, "collider turn");
    }
    // Held particles: Alt+click adds one; the button, every particle touching it now.
    const size_t held = c.attach.region == ColliderAttach::Region::Listed ? c.attach.particles.size() : 0;
    if (ImGui::SmallButton("attach touching")) {
        Action a;
        a.kind = Action::Kind::AttachTouching;
        a.index = k;
        out.push_back(a);
    }
    note_rect(r, "attach touching");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("hold the particles touching it where they are (Alt+click holds one)");
    ImGui::SameLine();
    ImGui::Text("holds %d", static_cast<int>(held));
    ImGui::PopID();
    if (changed) emit_params(out, p);
}

void self_rows(const Simulation& sim, std::vector<Action>& out, Rects& r) {
    SimParams p = sim.params();
    bool changed = ImGui::Checkbox("self-collision", &p.self_collision);
    note_rect(r, "self-collision");
    float radius = effective_collision_radius(sim.model(), p.collision_radius);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    if (ImGui::SliderFloat("radius##self", &radius, 0.001f, 0.1f, "%.4f m", ImGuiSliderFlags_Logarithmic)) {
        p.collision_radius = radius;
        changed = true;
    }
    note_rect(r, "collision radius");
    const ParamSpec &friction = param("contact.friction"), &thickness = param("contact.thickness");  // the table's
    changed |= ImGui::SliderFloat(friction.label, &p.friction, friction.slider_lo, friction.slider_hi, "%.2f");
    note_rect(r, friction.label);
    changed |= ImGui::SliderFloat(thickness.label, &p.thickness, thickness.slider_lo, thickness.slider_hi, "%.3f m");
    note_rect(r, thickness.label);
    if (changed) emit_params(out, p);
}

// One row per collider: its name (a click chooses it for the editor below), where it is (drag to
// move) and a remove button. Beyond `shown` rows the list scrolls, so the window stays clear of
// the Stats panel above.
void collider_rows(const Simulation& sim, UiState& ui, int shown, std::vector<Action>& out, Rects& r) {
    const std::vector<Collider>& list = sim.params().colliders;
    ImGui::Text("colliders: %d (drag a field to change it)", static_cast<int>(list.size()));
    const bool scroll = list.size() > static_cast<size_t>(shown);
    if (scroll) ImGui::BeginChild("##colliders", ImVec2(0, static_cast<float>(shown) * ImGui::GetFrameHeightWithSpacing()));
    for (size_t k = 0; k < list.size(); ++k) {
        const std::string n = std::to_string(k + 1);
        ImGui::PushID(static_cast<int>(k));
        ImGui::AlignTextToFramePadding();
        if (ImGui::Selectable(collider_label(list[k]).c_str(), chosen_collider(sim, ui) == static_cast<int>(k), 0,
                              ImVec2(80, 0)))
            ui.collider_chosen = static_cast<int>(k);
        note_rect(r, "choose " + n);
        ImGui::SameLine(90);
        // Where it is going (a collider moved while running follows at a bounded speed).
        Vec3 at = sim.collider_goal(static_cast<int>(k));
        ImGui::SetNextItemWidth(170);
        if (ImGui::DragFloat3("##at", &at.x, 0.01f, -50.0f, 50.0f, "%.2f")) {
            Action a;
            a.kind = Action::Kind::MoveCollider;
            a.index = static_cast<int>(k);
            a.point = at;
            out.push_back(a);
        }
        note_rect(r, "collider " + n);
        ImGui::SameLine();
        if (ImGui::SmallButton("remove")) {
            SimParams p = sim.params();
            p.colliders.erase(p.colliders.begin() + static_cast<long>(k));
            emit_params(out, p);
        }
        note_rect(r, "remove " + n);
        ImGui::PopID();
    }
    if (scroll) ImGui::EndChild();
}

// A new collider standing on the ground at the origin; applying the action moves it under the
// cloth's centre (the cloth is read there, with the solver idle: here it may be stepping).
Collider new_collider(int choice, const std::vector<std::string>& files) {
    const Vec3 ground{};
    if (choice == 0) return sphere_collider(ground + Vec3{0.0f, 0.25f, 0.0f}, 0.25f);
    if (choice == 1) return box_collider(ground + Vec3{0.0f, 0.25f, 0.0f}, Vec3{0.25f, 0.25f, 0.25f});
    if (choice == 2)
        return capsule_collider(ground + Vec3{-0.4f, 0.15f, 0.0f}, ground + Vec3{0.4f, 0.15f, 0.0f}, 0.15f);
    Collider c;
    c.type = ColliderType::Mesh;
    c.center = ground;
    c.mesh_file = files[static_cast<size_t>(choice - kNumShapes)];
    return c;
}

void add_row(const Simulation& sim, UiState& ui, std::vector<Action>& out, Rects& r) {
    const int n = kNumShapes + static_cast<int>(ui.collider_files.size());
    const int k = std::clamp(ui.collider_choice, 0, n - 1);
    auto name = [&](int i) {
        return i < kNumShapes ? std::string(kShapes[i])
                              : std::filesystem::path(ui.collider_files[static_cast<size_t>(i - kNumShapes)])
                                    .filename()
                                    .string();
    };
    ImGui::SetNextItemWidth(150);
    const bool open = ImGui::BeginCombo("##add", name(k).c_str());
    note_rect(r, "new collider");
    if (open) {
        for (int i = 0; i < n; ++i)
            if (ImGui::Selectable(name(i).c_str(), i == k)) ui.collider_choice = i;
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    const bool full = sim.params().colliders.size() >= static_cast<size_t>(kMaxColliders);
    if (ImGui::Button("Add collider") && !full) {
        Action a;
        a.kind = Action::Kind::AddCollider;
        a.collider = new_collider(k, ui.collider_files);
        out.push_back(a);
    }
    note_rect(r, "Add collider");
}

}  // namespace

Collider translated(const Collider& c, Vec3 d) {
    Collider out = c;
    if (c.type == ColliderType::Capsule) {
        out.a += d;
        out.b += d;
    } else {
        out.center += d;
    }
    return out;
}

void contacts_rows(const Simulation& sim, UiState& ui, float room, std::vector<Action>& out, Rects& r) {
    ImGui::PushItemWidth(-kLabelWidth);
    self_rows(sim, out, r);
    ImGui::Separator();
    add_row(sim, ui, out, r);  // above the list, so it stays in view however long the list is
    // As many collider rows as the room leaves beside the rest (the list's title and the chosen
    // collider's size, turn and attach rows), at most kShownColliders.
    const float row = ImGui::GetFrameHeightWithSpacing();
    const float rest = ImGui::GetCursorPosY() + ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().WindowPadding.y;
    const int editor = sim.params().colliders.empty() ? 0 : 3;  // size, turn, attach
    const int fit = static_cast<int>((room - rest) / row) - editor;
    collider_rows(sim, ui, std::clamp(fit, 1, kShownColliders), out, r);
    collider_editor(sim, ui, out, r);
    ImGui::PopItemWidth();
}

}  // namespace drape
