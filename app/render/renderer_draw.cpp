// The renderer's drawing steps: buffers for the sphere, ground, colliders and cloth, and how
// each part is drawn.
#include "render/renderer_impl.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/collider_meshes.h"
#include "render/scene_meshes.h"

namespace drape {

void set_position_normal_layout() {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
}

float chord_depth(float radius, float edge) {
    const float rc2 = edge * edge / 3.0f;  // the circumradius, squared, at most
    return rc2 >= radius * radius ? radius : radius - std::sqrt(radius * radius - rc2);
}

float edge_chord_depth(float edge) { return edge * 0.35356f; }

namespace {

// Cloth edges stretch a little beyond their rest length (stretch error, drags): a margin.
constexpr float kStretchMargin = 1.25f;

}  // namespace

Collider drawn_collider(const Collider& c, float edge, float thickness) {
    Collider d = c;
    switch (c.type) {
        case ColliderType::Sphere:
        case ColliderType::Capsule:
            d.radius = c.radius - std::min(std::max(chord_depth(c.radius, edge) - thickness, 0.0f), 0.5f * c.radius);
            break;
        case ColliderType::Box: {
            const float inset = std::max(edge_chord_depth(edge) - thickness, 0.0f);
            const float h[3] = {c.half_extents.x, c.half_extents.y, c.half_extents.z};
            float out[3];
            for (int k = 0; k < 3; ++k) out[k] = h[k] - std::min(inset, 0.5f * h[k]);
            d.half_extents = Vec3{out[0], out[1], out[2]};
            break;
        }
        case ColliderType::Mesh:   // drawn as it is and pushed back (draw_colliders)
        case ColliderType::Plane:  // flat: a cloth on it is its thickness above
            break;
    }
    return d;
}

void Renderer::Impl::build_pass_lines(int type, int index) {
    std::vector<PassLine> lines = pass_lines(plan_copy, type, index);
    glBindBuffer(GL_ARRAY_BUFFER, pass_inst);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(PassLine)),
                 lines.data(), GL_STATIC_DRAW);
    pass_count = static_cast<GLsizei>(lines.size());
    pass_type = type;
    pass_index = index;
}

// The unit sphere (collider and marker), drawn scaled.
void Renderer::Impl::make_sphere() {
    std::vector<float> sv;
    std::vector<unsigned> si;
    make_unit_sphere(48, 24, sv, si);
    glGenVertexArrays(1, &sphere_vao);
    glBindVertexArray(sphere_vao);
    glGenBuffers(1, &sphere_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sv.size() * sizeof(float)), sv.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &sphere_ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphere_ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(si.size() * sizeof(unsigned)), si.data(),
                 GL_STATIC_DRAW);
    set_position_normal_layout();
    sphere_indices = static_cast<GLsizei>(si.size());
}

// One big ground quad; the shader fades it out long before its edge.
void Renderer::Impl::make_ground() {
    const float g = 60.0f;
    const float quad[8] = {-g, -g, g, -g, -g, g, g, g};
    glGenVertexArrays(1, &ground_vao);
    glBindVertexArray(ground_vao);
    glGenBuffers(1, &ground_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, ground_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof(quad), quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
}

// The colliders' surfaces, remade only when a collider changed shape or place.
void Renderer::Impl::sync_colliders(const std::vector<Collider>& list) {
    bool same = list.size() == coll_drawn.size();
    for (size_t k = 0; same && k < list.size(); ++k) same = same_surface(list[k], coll_drawn[k]);
    if (same) return;
    coll_drawn = list;
    std::vector<float> v;
    std::vector<unsigned> idx;
    for (const Collider& c : list) append_collider_surface(c, v, idx);
    glBindVertexArray(coll_vao);
    glBindBuffer(GL_ARRAY_BUFFER, coll_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, coll_ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(unsigned)), idx.data(),
                 GL_DYNAMIC_DRAW);
    set_position_normal_layout();
    glBindVertexArray(0);
    coll_indices = static_cast<GLsizei>(idx.size());
}

void Renderer::Impl::draw_colliders(const std::vector<Collider>& list, float thickness) {
    const float edge = cloth_edge * kStretchMargin;
    std::vector<Collider> drawn;
    bool mesh = false;
    for (const Collider& c : list) {
        drawn.push_back(drawn_collider(c, edge, thickness));
        mesh |= c.type == ColliderType::Mesh;
    }
    sync_colliders(drawn);
    if (coll_indices == 0) return;
    Mat4 identity;
    glUniformMatrix4fv(u_model, 1, GL_FALSE, identity.m);
    set_colors(kColliderColor, kColliderColor);
    glBindVertexArray(coll_vao);
    // A mesh has no inset proxy: pushed back (its outline kept) as deep as a triangle across
    // one of its edges can dip, so cloth lying on it wins the depth test.
    glUniform1f(u_push, mesh ? std::max(edge_chord_depth(edge) - thickness, 0.0f) : 0.0f);
    glDrawElements(GL_TRIANGLES, coll_indices, GL_UNSIGNED_INT, nullptr);
    glUniform1f(u_push, 0.0f);
}

// Cloth and pass-view buffers (sized in set_cloth).
void Renderer::Impl::make_cloth_buffers() {
    glGenVertexArrays(1, &cloth_vao);
    glGenBuffers(1, &cloth_vbo);
    glGenBuffers(1, &cloth_ebo);
    glGenTextures(1, &cloth_tbo);
    glGenVertexArrays(1, &pass_vao);
    glGenBuffers(1, &pass_inst);
    glBindVertexArray(pass_vao);
    glBindBuffer(GL_ARRAY_BUFFER, pass_inst);
    glEnableVertexAttribArray(0);
    glVertexAttribIPointer(0, 2, GL_INT, sizeof(PassLine), reinterpret_cast<void*>(offsetof(PassLine, a)));
    glVertexAttribDivisor(0, 1);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(PassLine),
                          reinterpret_cast<void*>(offsetof(PassLine, rgb)));
    glVertexAttribDivisor(1, 1);
    glBindVertexArray(0);
}

void Renderer::Impl::draw_ground(const Frame& f) {
    glUseProgram(ground);
    glUniformMatrix4fv(glGetUniformLocation(ground, "u_viewproj"), 1, GL_FALSE, f.viewproj.m);
    // Checker squares a tenth of the cloth; the ground fades out a few cloths away.
    glUniform1f(glGetUniformLocation(ground, "u_cell"), std::max(0.25f, scene_size * 0.1f));
    glUniform1f(glGetUniformLocation(ground, "u_fade"), std::max(4.0f, scene_size * 3.0f));
    glUniform3fv(glGetUniformLocation(ground, "u_background"), 1, kBackground);
    glUniform3f(glGetUniformLocation(ground, "u_light"), f.light.x, f.light.y, f.light.z);
    glBindVertexArray(ground_vao);
    // Pushed back in depth (by slope and units): a cloth lying on the ground, its contact
    // thickness above it, must win the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(4.0f, 64.0f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

// The lit program with the frame's camera and light; what follows draws with it.
void Renderer::Impl::begin_lit(const Frame& f) {
    glUseProgram(lit);
    u_model = glGetUniformLocation(lit, "u_model");
    u_front = glGetUniformLocation(lit, "u_front");
    u_back = glGetUniformLocation(lit, "u_back");
    u_flat = glGetUniformLocation(lit, "u_flat");
    u_push = glGetUniformLocation(lit, "u_depth_push");
    glUniform1f(u_push, 0.0f);
    glUniformMatrix4fv(glGetUniformLocation(lit, "u_viewproj"), 1, GL_FALSE, f.viewproj.m);
    glUniform3f(glGetUniformLocation(lit, "u_eye"), f.eye.x, f.eye.y, f.eye.z);
    glUniform3f(glGetUniformLocation(lit, "u_light"), f.light.x, f.light.y, f.light.z);
    glUniform1i(u_flat, 0);
}

void Renderer::Impl::set_colors(Rgb front, Rgb back) {
    glUniform3f(u_front, front.r, front.g, front.b);
    glUniform3f(u_back, back.r, back.g, back.b);
}

void Renderer::Impl::draw_scene_colliders(const std::vector<Collider>& list, float thickness) {
    std::vector<Collider> solids;
    for (const Collider& c : list) {
        if (c.type == ColliderType::Plane && c.center.y == 0.0f) continue;  // the checkered ground shows it
        if (c.resolve == ColliderResolve::BeforeSolve && c.type == ColliderType::Sphere) draw_sphere(c, thickness);
        else solids.push_back(c);
    }
    draw_colliders(solids, thickness);
}

void Renderer::Impl::draw_sphere(const Collider& sphere, float thickness) {
    // Inset by as much as the cloth's triangles can dip into it (less the contact thickness the
    // cloth rests above it): nothing of it shows through the cloth, outline included.
    const Collider drawn = drawn_collider(sphere, cloth_edge * kStretchMargin, thickness);
    Mat4 model = translate_scale(sphere.center, drawn.radius);
    glUniformMatrix4fv(u_model, 1, GL_FALSE, model.m);
    set_colors(kSphereColor, kSphereColor);
    glBindVertexArray(sphere_vao);
    glDrawElements(GL_TRIANGLES, sphere_indices, GL_UNSIGNED_INT, nullptr);
}

void Renderer::Impl::draw_cloth(const ViewState& view) {
    Mat4 identity;
    glUniformMatrix4fv(u_model, 1, GL_FALSE, identity.m);
    glBindVertexArray(cloth_vao);
    if (view.wireframe && !view.pass_view) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glUniform1i(u_flat, 1);
        glUniform3f(u_front, 0.55f, 0.85f, 1.0f);
        glDrawElements(GL_TRIANGLES, cloth_indices, GL_UNSIGNED_INT, nullptr);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glUniform1i(u_flat, 0);
        return;
    }
    // Under the pass view's lines the cloth is pushed back so they win the depth test; shaded, it
    // keeps its depth (an offset by slope let the sphere win where the cloth is seen at a slant).
    if (view.pass_view) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
        set_colors(Rgb{0.32f, 0.32f, 0.34f}, Rgb{0.26f, 0.26f, 0.28f});
    } else {
        set_colors(kClothFront, kClothBack);
    }
    glDrawElements(GL_TRIANGLES, cloth_indices, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::Impl::draw_pass_lines(const Frame& f, int type, int index) {
    if (pass_type != type || pass_index != index) build_pass_lines(type, index);
    glUseProgram(pass);
    glUniformMatrix4fv(glGetUniformLocation(pass, "u_viewproj"), 1, GL_FALSE, f.viewproj.m);
    glUniform3f(glGetUniformLocation(pass, "u_eye"), f.eye.x, f.eye.y, f.eye.z);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, cloth_tbo);
    glUniform1i(glGetUniformLocation(pass, "u_vertices"), 0);
    glBindVertexArray(pass_vao);
    glDrawArraysInstanced(GL_LINES, 0, 2, pass_count);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glUseProgram(lit);
}

// A small ball at `at` that shows through the cloth it marks.
void Renderer::Impl::draw_marker(Vec3 at, Rgb color, float scale) {
    Mat4 model = translate_scale(at, std::max(0.012f, scene_size * 0.015f) * scale);
    glUniformMatrix4fv(u_model, 1, GL_FALSE, model.m);
    set_colors(color, color);
    glBindVertexArray(sphere_vao);
    glDisable(GL_DEPTH_TEST);
    glDrawElements(GL_TRIANGLES, sphere_indices, GL_UNSIGNED_INT, nullptr);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace drape
