#include <glad/gl.h>

#include "render/renderer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/collider_meshes.h"
#include "render/gl_interop.h"
#include "render/scene_meshes.h"
#include "render/shaders.h"

namespace drape {

namespace {

// Vertex layout of every mesh here: interleaved position (location 0) and normal (location 1),
// 6 floats per vertex (what Solver::write_vertices_to_device writes too).
void set_position_normal_layout() {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
}

constexpr float kBackground[3] = {kBackgroundColor.r, kBackgroundColor.g, kBackgroundColor.b};
const Vec3 kLightDir{0.35f, 0.85f, 0.4f};  // towards the light; normalised at use
// Software GL (llvmpipe) draws about 5M triangles/s on the 2-core VM: 500x500 cells (500k
// triangles) held the window at 3.8 fps (docs/BENCHMARKS.md, "Viewer"). Above this many,
// grid cloths are drawn over every k-th vertex there; the solver and picking keep all of them.
constexpr size_t kSoftwareTriangleBudget = 120000;

Vec3 unit(Vec3 v) { return v * (1.0f / length(v)); }

// What every draw of one frame shares.
struct Frame {
    Mat4 viewproj;  ///< world to clip
    Vec3 eye;       ///< camera position
    Vec3 light;     ///< towards the light, unit
};
}  // namespace

struct Renderer::Impl {
    bool ready = false;
    bool imgui_ready = false;
    std::string gl_version;
    GLuint lit = 0, ground = 0, pass = 0;
    // Cloth.
    GLuint cloth_vao = 0, cloth_vbo = 0, cloth_ebo = 0, cloth_tbo = 0;
    int num_particles = 0;
    GLsizei cloth_indices = 0;
    std::vector<float> staging;
    // Pass view lines.
    GLuint pass_vao = 0, pass_inst = 0;
    GLsizei pass_count = 0;
    int pass_type = -2;   // type filter the buffer was built for; -2 = stale
    int pass_index = -1;  // pass filter it was built for
    PassPlan plan_copy;
    // Sphere and ground.
    GLuint sphere_vao = 0, sphere_vbo = 0, sphere_ebo = 0;
    GLsizei sphere_indices = 0;
    GLuint ground_vao = 0, ground_vbo = 0;
    // Colliders: one mesh of all their surfaces, remade when the list changes.
    GLuint coll_vao = 0, coll_vbo = 0, coll_ebo = 0;
    GLsizei coll_indices = 0;
    std::vector<Collider> coll_drawn;
    float scene_size = 1.0f;  // cloth extent (m): scales the checker and the marker
    // Vertex path.
    GlInterop interop;
    bool interop_refused = false;
    std::string vertex_path = "host upload";
    bool software_gl = false;  // llvmpipe / softpipe: vertex throughput is the limit
    int draw_stride = 1;       // grid vertices skipped per drawn one (1 = full resolution)

    void build_pass_lines(int type, int index) {
        std::vector<PassLine> lines = pass_lines(plan_copy, type, index);
        glBindBuffer(GL_ARRAY_BUFFER, pass_inst);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(PassLine)),
                     lines.data(), GL_STATIC_DRAW);
        pass_count = static_cast<GLsizei>(lines.size());
        pass_type = type;
        pass_index = index;
    }

    // The unit sphere (collider and marker), drawn scaled.
    void make_sphere() {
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
    void make_ground() {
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
    void sync_colliders(const std::vector<Collider>& list) {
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

    void draw_colliders(const std::vector<Collider>& list) {
        sync_colliders(list);
        if (coll_indices == 0) return;
        Mat4 identity;
        glUniformMatrix4fv(u_model, 1, GL_FALSE, identity.m);
        set_colors(kColliderColor, kColliderColor);
        glBindVertexArray(coll_vao);
        // Pushed back a little: cloth resting on a face (its thickness, 1 mm, above it) wins.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(2.0f, 16.0f);
        glDrawElements(GL_TRIANGLES, coll_indices, GL_UNSIGNED_INT, nullptr);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    // Cloth and pass-view buffers (sized in set_cloth).
    void make_cloth_buffers() {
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

    // Uniform locations of the lit program, looked up by begin_lit().
    GLint u_model = -1, u_front = -1, u_back = -1, u_flat = -1;

    void draw_ground(const Frame& f) {
        glUseProgram(ground);
        glUniformMatrix4fv(glGetUniformLocation(ground, "u_viewproj"), 1, GL_FALSE, f.viewproj.m);
        // Checker squares a tenth of the cloth; the ground fades out a few cloths away.
        glUniform1f(glGetUniformLocation(ground, "u_cell"), std::max(0.25f, scene_size * 0.1f));
        glUniform1f(glGetUniformLocation(ground, "u_fade"), std::max(4.0f, scene_size * 3.0f));
        glUniform3fv(glGetUniformLocation(ground, "u_background"), 1, kBackground);
        glUniform3f(glGetUniformLocation(ground, "u_light"), f.light.x, f.light.y, f.light.z);
        glBindVertexArray(ground_vao);
        // Pushed back in depth further than the cloth's own offset (draw_cloth uses
        // (1, 1)): a cloth lying on the ground, 1 mm above it, must win the depth test.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(4.0f, 64.0f);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    // The lit program with the frame's camera and light; what follows draws with it.
    void begin_lit(const Frame& f) {
        glUseProgram(lit);
        u_model = glGetUniformLocation(lit, "u_model");
        u_front = glGetUniformLocation(lit, "u_front");
        u_back = glGetUniformLocation(lit, "u_back");
        u_flat = glGetUniformLocation(lit, "u_flat");
        glUniformMatrix4fv(glGetUniformLocation(lit, "u_viewproj"), 1, GL_FALSE, f.viewproj.m);
        glUniform3f(glGetUniformLocation(lit, "u_eye"), f.eye.x, f.eye.y, f.eye.z);
        glUniform3f(glGetUniformLocation(lit, "u_light"), f.light.x, f.light.y, f.light.z);
        glUniform1i(u_flat, 0);
    }

    void set_colors(Rgb front, Rgb back) {
        glUniform3f(u_front, front.r, front.g, front.b);
        glUniform3f(u_back, back.r, back.g, back.b);
    }

    void draw_sphere(const SimParams& prm) {
        // Drawn a little inside the collision radius so the resting cloth never dips into it.
        Mat4 model = translate_scale(prm.sphere_center, prm.sphere_radius * 0.98f);
        glUniformMatrix4fv(u_model, 1, GL_FALSE, model.m);
        set_colors(kSphereColor, kSphereColor);
        glBindVertexArray(sphere_vao);
        glDrawElements(GL_TRIANGLES, sphere_indices, GL_UNSIGNED_INT, nullptr);
    }

    void draw_cloth(const ViewState& view) {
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
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);  // lines of the pass view win the depth test
        if (view.pass_view) set_colors(Rgb{0.32f, 0.32f, 0.34f}, Rgb{0.26f, 0.26f, 0.28f});
        else set_colors(kClothFront, kClothBack);
        glDrawElements(GL_TRIANGLES, cloth_indices, GL_UNSIGNED_INT, nullptr);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    void draw_pass_lines(const Frame& f, int type, int index) {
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
    void draw_marker(Vec3 at, Rgb color, float scale) {
        Mat4 model = translate_scale(at, std::max(0.012f, scene_size * 0.015f) * scale);
        glUniformMatrix4fv(u_model, 1, GL_FALSE, model.m);
        set_colors(color, color);
        glBindVertexArray(sphere_vao);
        glDisable(GL_DEPTH_TEST);
        glDrawElements(GL_TRIANGLES, sphere_indices, GL_UNSIGNED_INT, nullptr);
        glEnable(GL_DEPTH_TEST);
    }
};

Renderer::Renderer() : impl_(new Impl) {}
Renderer::~Renderer() { shutdown(); }

const std::string& Renderer::gl_version() const { return impl_->gl_version; }
const std::string& Renderer::vertex_path() const { return impl_->vertex_path; }
int Renderer::draw_stride() const { return impl_->draw_stride; }

Status Renderer::init(GlGetProcAddress loader) {
    Impl& m = *impl_;
    int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
    if (version == 0) return Status::failure("could not load OpenGL entry points");
    const char* vs = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    m.gl_version = vs ? vs : "?";
    const char* rs = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string renderer = rs ? rs : "";
    m.software_gl = renderer.find("llvmpipe") != std::string::npos ||
                    renderer.find("softpipe") != std::string::npos ||
                    renderer.find("Software") != std::string::npos;
    int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major * 10 + minor < 33)
        return Status::failure("OpenGL 3.3 core needed, the context gives " + m.gl_version);

    std::string err;
    m.lit = build_program(kLitVertexShader, kLitFragmentShader, &err);
    if (m.lit) m.ground = build_program(kGroundVertexShader, kGroundFragmentShader, &err);
    if (m.ground) m.pass = build_program(kPassVertexShader, kPassFragmentShader, &err);
    if (!m.pass) return Status::failure(err);

    m.make_sphere();
    m.make_ground();
    m.make_cloth_buffers();
    glGenVertexArrays(1, &m.coll_vao);
    glGenBuffers(1, &m.coll_vbo);
    glGenBuffers(1, &m.coll_ebo);

    if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
        return Status::failure("the ImGui OpenGL3 backend failed to initialise");
    m.imgui_ready = true;
    m.ready = true;
    return Status::success();
}

void Renderer::shutdown() {
    Impl& m = *impl_;
    if (m.imgui_ready) {
        ImGui_ImplOpenGL3_Shutdown();
        m.imgui_ready = false;
    }
    if (!m.ready) return;
    m.interop.detach();
    GLuint bufs[] = {m.cloth_vbo, m.cloth_ebo, m.pass_inst, m.sphere_vbo, m.sphere_ebo, m.ground_vbo,
                     m.coll_vbo, m.coll_ebo};
    glDeleteBuffers(8, bufs);
    GLuint vaos[] = {m.cloth_vao, m.pass_vao, m.sphere_vao, m.ground_vao, m.coll_vao};
    glDeleteVertexArrays(5, vaos);
    m.coll_drawn.clear();
    m.coll_indices = 0;
    glDeleteTextures(1, &m.cloth_tbo);
    glDeleteProgram(m.lit);
    glDeleteProgram(m.ground);
    glDeleteProgram(m.pass);
    m.ready = false;
}

void Renderer::set_cloth(const ClothModel& model, const PassPlan& plan) {
    Impl& m = *impl_;
    m.interop.detach();  // the buffer is reallocated below
    m.num_particles = model.num_particles();
    glBindVertexArray(m.cloth_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.cloth_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.num_particles) * 6 * sizeof(float), nullptr,
                 GL_DYNAMIC_DRAW);
    set_position_normal_layout();
    std::vector<Triangle> coarse;
    if (m.software_gl) coarse = coarse_grid_triangles(model, kSoftwareTriangleBudget, &m.draw_stride);
    else m.draw_stride = 1;
    const std::vector<Triangle>& tris = coarse.empty() ? model.triangles : coarse;
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.cloth_ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(tris.size() * sizeof(Triangle)), tris.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    m.cloth_indices = static_cast<GLsizei>(tris.size() * 3);
    glBindTexture(GL_TEXTURE_BUFFER, m.cloth_tbo);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, m.cloth_vbo);
    glBindTexture(GL_TEXTURE_BUFFER, 0);

    float lo = 1e30f, hi = -1e30f;
    for (const Vec3& p : model.positions) {
        lo = std::min({lo, p.x, p.z});
        hi = std::max({hi, p.x, p.z});
    }
    m.scene_size = model.positions.empty() ? 1.0f : std::max(hi - lo, 0.2f);
    m.plan_copy = plan;
    m.pass_type = -2;
}

void Renderer::upload_vertices(const std::vector<Vec3>& x, const std::vector<Vec3>& n) {
    Impl& m = *impl_;
    const size_t count = std::min({x.size(), n.size(), static_cast<size_t>(m.num_particles)});
    m.staging.resize(count * 6);
    for (size_t i = 0; i < count; ++i) {
        float* d = &m.staging[i * 6];
        d[0] = x[i].x; d[1] = x[i].y; d[2] = x[i].z;
        d[3] = n[i].x; d[4] = n[i].y; d[5] = n[i].z;
    }
    glBindBuffer(GL_ARRAY_BUFFER, m.cloth_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(m.staging.size() * sizeof(float)),
                    m.staging.data());
}

bool Renderer::upload_from_solver(Solver& solver) {
    Impl& m = *impl_;
    if (m.interop_refused) return false;
    std::string why;
    if (solver.info().name != "cuda") {
        m.vertex_path = "host upload (CPU backend)";
        return false;  // CPU backends: not a refusal, a later CUDA backend may still use interop
    }
    if (!m.interop.attached() && !m.interop.attach(m.cloth_vbo, &why)) {
        m.interop_refused = true;
        m.vertex_path = "host upload (interop refused: " + why + ")";
        return false;
    }
    if (!m.interop.write(solver, &why)) {
        m.interop.detach();
        m.interop_refused = true;
        m.vertex_path = "host upload (interop failed: " + why + ")";
        return false;
    }
    m.vertex_path = "CUDA-GL interop (no host copy)";
    return true;
}

void Renderer::draw(const Simulation& sim, const ViewState& view, int fb_w, int fb_h) {
    Impl& m = *impl_;
    glViewport(0, 0, fb_w, fb_h);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);

    const Camera& cam = view.camera;
    Frame f;
    f.viewproj = cam.projection(static_cast<float>(fb_w) / static_cast<float>(std::max(fb_h, 1))) * cam.view();
    f.eye = cam.eye();
    f.light = unit(kLightDir);

    if (view.show_ground) m.draw_ground(f);
    m.begin_lit(f);
    if (sim.params().sphere) m.draw_sphere(sim.params());
    m.draw_colliders(sim.params().colliders);
    m.draw_cloth(view);
    if (view.pass_view) m.draw_pass_lines(f, view.pass_type, view.pass_index);
    for (const Vec3& p : view.pins) m.draw_marker(p, kPinColor, 0.8f);
    if (view.marked >= 0) m.draw_marker(view.marked_at, kDragColor, 1.0f);
    glBindVertexArray(0);
    glUseProgram(0);
}

void Renderer::new_imgui_frame() { ImGui_ImplOpenGL3_NewFrame(); }

void Renderer::draw_imgui() { ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData()); }

Image Renderer::read_pixels(int fb_w, int fb_h) const {
    Image img;
    img.width = std::max(fb_w, 0);
    img.height = std::max(fb_h, 0);
    img.rgba.resize(static_cast<size_t>(img.width) * img.height * 4);
    if (img.rgba.empty()) return img;
    glFinish();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    flip_rows(img);  // GL rows are bottom-up, PNG rows top-down
    // Alpha in the framebuffer is whatever blending left there; a screenshot is opaque.
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}

}  // namespace drape
