#include "render/renderer_impl.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>

#include "render/scene_meshes.h"
#include "render/shaders.h"
#include "drape/collider_motion.h"
#include "drape/scene_colliders.h"

namespace drape {

namespace {
Vec3 unit(Vec3 v) { return v * (1.0f / length(v)); }
}  // namespace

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
    if (m.pass) m.strain = build_program(kStrainVertexShader, kStrainGeometryShader, kStrainFragmentShader, &err);
    if (!m.strain) return Status::failure(err);

    m.make_sphere();
    m.make_ground();
    m.make_cloth_buffers();
    m.make_strain_buffers();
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
                     m.coll_vbo, m.coll_ebo, m.strain_buf, m.arrow_vbo};
    glDeleteBuffers(10, bufs);  // names 0 (never made) are ignored
    GLuint vaos[] = {m.cloth_vao, m.pass_vao, m.sphere_vao, m.ground_vao, m.coll_vao, m.arrow_vao};
    glDeleteVertexArrays(6, vaos);
    m.arrow_vao = m.arrow_vbo = 0;
    m.coll_drawn.clear();
    m.coll_indices = 0;
    glDeleteTextures(1, &m.cloth_tbo);
    glDeleteTextures(1, &m.strain_tbo);
    glDeleteProgram(m.lit);
    glDeleteProgram(m.ground);
    glDeleteProgram(m.pass);
    glDeleteProgram(m.strain);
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
    m.upload_rest_lengths(model.positions, tris);

    float lo = 1e30f, hi = -1e30f;
    Vec3 box_lo{1e30f, 1e30f, 1e30f}, box_hi{-1e30f, -1e30f, -1e30f};
    for (const Vec3& p : model.positions) {
        lo = std::min({lo, p.x, p.z});
        hi = std::max({hi, p.x, p.z});
        box_lo = Vec3{std::min(box_lo.x, p.x), std::min(box_lo.y, p.y), std::min(box_lo.z, p.z)};
        box_hi = Vec3{std::max(box_hi.x, p.x), std::max(box_hi.y, p.y), std::max(box_hi.z, p.z)};
    }
    m.cloth_center = model.positions.empty() ? Vec3{} : (box_lo + box_hi) * 0.5f;
    m.scene_size = model.positions.empty() ? 1.0f : std::max(hi - lo, 0.2f);
    m.cloth_edge = 0.0f;  // of the triangles drawn (coarser than the model's on software GL)
    for (const Triangle& t : tris)
        for (int k = 0; k < 3; ++k)
            m.cloth_edge = std::max(m.cloth_edge, length(model.positions[t.v[k]] - model.positions[t.v[(k + 1) % 3]]));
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
    glEnable(GL_MULTISAMPLE);  // where the context has samples (the window); a no-op without
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);

    const Camera& cam = view.camera;
    Frame f;
    f.viewproj = cam.projection(static_cast<float>(fb_w) / static_cast<float>(std::max(fb_h, 1))) * cam.view();
    f.eye = cam.eye();
    f.light = unit(kLightDir);

    if (view.show_ground) m.draw_ground(f);
    m.begin_lit(f);
    m.draw_scene_colliders(colliders_at(scene_colliders(sim.params()), sim.time()), sim.params().thickness);
    if (view.strain_view) m.draw_strain(f, view);
    else m.draw_cloth(view);
    if (view.pass_view) m.draw_pass_lines(f, view.pass_type, view.pass_index);
    m.draw_wind_arrow(sim);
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
