// The Contacts tab: self-collision (switch, radius), friction and thickness, and the
// colliders: each one moved or removed, new ones added under the cloth.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "drape/collision.h"
#include "viewer/panels_internal.h"

namespace drape {

namespace {

constexpr const char* kShapes[] = {"sphere", "box", "capsule"};
constexpr int kNumShapes = 3;
constexpr int kShownColliders = 6;  // rows before the list scrolls

// Where a collider is moved from: the centre (the capsule's: its segment's middle).
Vec3 collider_position(const Collider& c) { return c.type == ColliderType::Capsule ? (c.a + c.b) * 0.5f : c.center; }

void move_collider(Collider& c, Vec3 to) {
    const Vec3 d = to - collider_position(c);
    if (c.type == ColliderType::Capsule) {
        c.a += d;
        c.b += d;
    } else {
        c.center += d;
    }
}

std::string collider_label(const Collider& c) {
    if (c.type == ColliderType::Mesh)
        return c.mesh ? c.mesh->name : std::filesystem::path(c.mesh_file).filename().string();
    return to_string(c.type);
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
    changed |= ImGui::SliderFloat("friction", &p.friction, 0.0f, 1.0f, "%.2f");
    note_rect(r, "friction");
    changed |= ImGui::SliderFloat("thickness", &p.thickness, 0.0f, 0.05f, "%.3f m");
    note_rect(r, "thickness");
    if (changed) emit_params(out, p);
}

// One row per collider: its name, where it is (drag to move) and a remove button. Beyond
// `shown` rows the list scrolls, so the window stays clear of the Stats panel above.
void collider_rows(const Simulation& sim, int shown, std::vector<Action>& out, Rects& r) {
    const std::vector<Collider>& list = sim.params().colliders;
    ImGui::Text("colliders: %d (drag a position to move one)", static_cast<int>(list.size()));
    const bool scroll = list.size() > static_cast<size_t>(shown);
    if (scroll) ImGui::BeginChild("##colliders", ImVec2(0, static_cast<float>(shown) * ImGui::GetFrameHeightWithSpacing()));
    for (size_t k = 0; k < list.size(); ++k) {
        const std::string n = std::to_string(k + 1);
        ImGui::PushID(static_cast<int>(k));
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted(collider_label(list[k]).c_str());
        ImGui::SameLine(90);
        Vec3 at = collider_position(list[k]);
        ImGui::SetNextItemWidth(170);
        if (ImGui::DragFloat3("##at", &at.x, 0.01f, -50.0f, 50.0f, "%.2f")) {
            SimParams p = sim.params();
            move_collider(p.colliders[k], at);
            emit_params(out, p);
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

// A new collider under the cloth's centre, standing on the ground.
Collider new_collider(int choice, const std::vector<std::string>& files, Vec3 under) {
    const Vec3 ground{under.x, 0.0f, under.z};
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
        Box cloth;
        for (const Vec3& p : sim.positions()) cloth.add(p);
        Action a;
        a.kind = Action::Kind::AddCollider;
        a.collider = new_collider(k, ui.collider_files, cloth.empty() ? Vec3{} : (cloth.lo + cloth.hi) * 0.5f);
        out.push_back(a);
    }
    note_rect(r, "Add collider");
}

}  // namespace

void contacts_rows(const Simulation& sim, UiState& ui, float room, std::vector<Action>& out, Rects& r) {
    ImGui::PushItemWidth(-kLabelWidth);
    self_rows(sim, out, r);
    ImGui::Separator();
    // As many collider rows as the room leaves beside the rest (the list's title and the add
    // row), at most kShownColliders: the add row stays in view.
    const float row = ImGui::GetFrameHeightWithSpacing();
    const float rest = ImGui::GetCursorPosY() + ImGui::GetTextLineHeightWithSpacing() + row +
                       ImGui::GetStyle().WindowPadding.y;
    const int fit = static_cast<int>((room - rest) / row);
    collider_rows(sim, std::clamp(fit, 1, kShownColliders), out, r);
    add_row(sim, ui, out, r);
    ImGui::PopItemWidth();
}

}  // namespace drape
