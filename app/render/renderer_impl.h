// The renderer's state and its drawing steps, shared by renderer.cpp (the public calls) and
// renderer_draw.cpp (making buffers, drawing each part). Internal to drape_render.
#pragma once

#include <glad/gl.h>

#include <string>
#include <vector>

#include "render/gl_interop.h"
#include "render/renderer.h"

namespace drape {

/// Vertex layout of every mesh here: interleaved position (location 0) and normal (location 1),
/// 6 floats per vertex (what Solver::write_vertices_to_device writes too).
void set_position_normal_layout();

/// The background (clear) colour as GL takes it.
constexpr float kBackground[3] = {kBackgroundColor.r, kBackgroundColor.g, kBackgroundColor.b};
/// Towards the light; normalised at use.
const Vec3 kLightDir{0.35f, 0.85f, 0.4f};
/// Software GL (llvmpipe) draws about 5M triangles/s on the 2-core VM: 500x500 cells (500k
/// triangles) held the window at 3.8 fps (docs/BENCHMARKS.md, "Viewer"). Above this many,
/// grid cloths are drawn over every k-th vertex there; the solver and picking keep all of them.
constexpr size_t kSoftwareTriangleBudget = 120000;

/// How far a flat triangle of the cloth with edges up to `edge` (m), its corners resting on a
/// surface curved with `radius` (m), can dip below it: its circumradius is at most edge / sqrt(3),
/// and its plane cuts a sphere that far below the surface.
float chord_depth(float radius, float edge);

/// The same for a cloth folded over a right-angled edge (a box's, a table's): a triangle across
/// it dips edge / (2 sqrt(2)) inside at most (its two halves flat on the two faces).
float edge_chord_depth(float edge);

/// The collider as drawn under a cloth of triangle edges up to `edge` resting `thickness` above
/// it: a sphere or capsule with its radius, a box with its half sizes, inset by the chord depth
/// less the thickness (at most by half), so nothing of it shows through the cloth, its outline
/// included. Measured against pushing it back in depth only (which left its rim showing above
/// the cloth's polygonal outline) and offsetting the cloth along its normals (which has no
/// outward side once the cloth folds over): screenshots at 5, 10 and 20 cm cells. A mesh is
/// returned as it is (draw_colliders pushes it back in depth instead).
Collider drawn_collider(const Collider& c, float edge, float thickness);

/// What every draw of one frame shares.
struct Frame {
    Mat4 viewproj;  ///< world to clip
    Vec3 eye;       ///< camera position
    Vec3 light;     ///< towards the light, unit
};

/// The renderer's GL objects and what they were built for.
struct Renderer::Impl {
    bool ready = false;
    bool imgui_ready = false;
    std::string gl_version;
    GLuint lit = 0, ground = 0, pass = 0, strain = 0;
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
    // Strain view: the drawn triangles' rest lengths (3 floats each) as a texture buffer.
    GLuint strain_buf = 0, strain_tbo = 0;
    // Sphere and ground.
    GLuint sphere_vao = 0, sphere_vbo = 0, sphere_ebo = 0;
    GLsizei sphere_indices = 0;
    GLuint ground_vao = 0, ground_vbo = 0;
    // Colliders: one mesh of all their surfaces, remade when the list changes.
    GLuint coll_vao = 0, coll_vbo = 0, coll_ebo = 0;
    GLsizei coll_indices = 0;
    std::vector<Collider> coll_drawn;
    float scene_size = 1.0f;  // cloth extent (m): scales the checker and the marker
    Vec3 cloth_center;        // middle of the cloth's rest bounding box (m): the wind arrow points at it
    GLuint arrow_vao = 0, arrow_vbo = 0;  // the wind arrow (made on first use)
    // Vertex path.
    GlInterop interop;
    bool interop_refused = false;
    std::string vertex_path = "host upload";
    bool software_gl = false;  // llvmpipe / softpipe: vertex throughput is the limit
    int draw_stride = 1;       // grid vertices skipped per drawn one (1 = full resolution)

    // The pass view's instanced lines for a type and pass filter.
    void build_pass_lines(int type, int index);

    // The unit sphere (collider and marker), drawn scaled.
    void make_sphere();

    // One big ground quad; the shader fades it out long before its edge.
    void make_ground();

    // The colliders' surfaces, remade only when a collider changed shape or place.
    void sync_colliders(const std::vector<Collider>& list);

    // The colliders, shaded, behind a cloth lying on them.
    void draw_colliders(const std::vector<Collider>& list, float thickness);

    // Cloth and pass-view buffers (sized in set_cloth).
    void make_cloth_buffers();

    // Uniform locations of the lit program, looked up by begin_lit().
    GLint u_model = -1, u_front = -1, u_back = -1, u_flat = -1, u_push = -1;
    float cloth_edge = 0.0f;  // longest edge of the cloth's drawn triangles at rest (m)

    // The checkered ground, fading out, pushed back behind a cloth lying on it.
    void draw_ground(const Frame& f);

    // The lit program with the frame's camera and light; what follows draws with it.
    void begin_lit(const Frame& f);

    // The lit program's front and back colours.
    void set_colors(Rgb front, Rgb back);

    // The scene's colliders (scene_colliders, placed at the time drawn): a sphere resolved before
    // the solve (the scene's sphere) in the sphere's grey, the plane y = 0 as the checkered
    // ground (draw_ground), the others as draw_colliders does.
    void draw_scene_colliders(const std::vector<Collider>& list, float thickness);
    // A sphere resolved before the solve, in the sphere's grey.
    void draw_sphere(const Collider& sphere, float thickness);

    // The cloth: two-sided and lit, wireframe, or grey under the pass view's lines.
    void draw_cloth(const ViewState& view);

    // The pass view's lines over the cloth.
    void draw_pass_lines(const Frame& f, int type, int index);

    // The strain view's buffers (made once in init).
    void make_strain_buffers();

    // The drawn triangles' rest lengths into the strain view's texture buffer (set_cloth).
    void upload_rest_lengths(const std::vector<Vec3>& rest, const std::vector<Triangle>& tris);

    // The cloth painted flat per triangle by its strain (renderer_strain.cpp); ends with the lit program bound.
    void draw_strain(const Frame& f, const ViewState& view);

    // The wind's arrow, where the air is on and moving (renderer_wind.cpp).
    void draw_wind_arrow(const Simulation& sim);

    // A small ball at `at` that shows through the cloth it marks.
    void draw_marker(Vec3 at, Rgb color, float scale);
};

}  // namespace drape
