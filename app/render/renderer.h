// The scene renderer: cloth (two-sided, smooth-shaded, or wireframe, or painted by solver
// pass or by strain), sphere, colliders, checkered ground, the dragged particle, and the ImGui
// draw data. It draws into whatever GL 3.3 core context is current and makes none: a platform
// (app/platform/) did. No GLFW, no OSMesa in here: the window and the screenshot tests share
// this code.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drape/plan.h"
#include "drape/result.h"
#include "drape/simulation.h"
#include "render/camera.h"
#include "render/gl_loader.h"
#include "render/image.h"
#include "render/strain_view.h"

namespace drape {

/// What to draw and from where; edited by the camera controls, the keys and the panels.
struct ViewState {
    Camera camera;            ///< the view
    bool wireframe = false;   ///< cloth triangles as lines
    bool pass_view = false;   ///< paint constraints by solver pass instead of shading
    int pass_type = -1;       ///< pass view: -1 all constraints, else one ConstraintType
    int pass_index = -1;      ///< pass view: -1 every pass, else only this one
    bool strain_view = false;  ///< paint each triangle by its stretch (strain_view.h) instead of shading
    float strain_range = kDefaultStrainRange;  ///< strain view: strain at the top of the scale (fraction)
    bool show_ground = true;  ///< draw the checkered ground
    int marked = -1;          ///< particle to mark (the dragged one), -1 none
    Vec3 marked_at;           ///< where to draw the mark (m)
    std::vector<Vec3> pins;   ///< where pinned particles are: each gets a marker
};

/// An RGB colour, components 0..1.
struct Rgb {
    float r = 1.0f;  ///< red
    float g = 1.0f;  ///< green
    float b = 1.0f;  ///< blue
};
/// Cloth front side (the side the triangles' counter-clockwise winding faces): blue.
constexpr Rgb kClothFront{0.20f, 0.45f, 0.85f};
/// Cloth back side: orange.
constexpr Rgb kClothBack{0.90f, 0.55f, 0.15f};
/// Sphere colour.
constexpr Rgb kSphereColor{0.75f, 0.72f, 0.68f};
/// Colliders' colour (SimParams::colliders): a wood tone, apart from the sphere's grey.
constexpr Rgb kColliderColor{0.70f, 0.58f, 0.44f};
/// The dragged particle's marker: red.
constexpr Rgb kDragColor{1.0f, 0.15f, 0.15f};
/// Pinned particles' markers: yellow.
constexpr Rgb kPinColor{1.0f, 0.85f, 0.1f};
/// The wind arrow: a pale cyan, apart from the cloth's blue and orange.
constexpr Rgb kWindColor{0.70f, 0.92f, 0.95f};
/// Background (clear) colour; the ground fades into it.
constexpr Rgb kBackgroundColor{0.11f, 0.12f, 0.14f};

/// Colour of pass `index` in the pass view: each color (independent pass) its own hue,
/// every dependent (Jacobi) pass the same warning red-orange, a tiled pass a pale blue (its
/// lines are painted by tile_line_color). Panels use it for the histogram.
Rgb pass_color(const PassPlan& plan, int index);
/// Colour of a tiled pass's line: hue by the tile (each tile a patch), brightness by the tile's
/// color the line is in.
Rgb tile_line_color(int tile, int color);

/// Draws the scene and the UI into the current GL context.
class Renderer {
public:
    /// Nothing registered / created yet.
    Renderer();
    /// Releases what it holds.
    ~Renderer();
    /// Not copyable (owns GL / thread / solver state).
    Renderer(const Renderer&) = delete;
    /// Not copyable.
    Renderer& operator=(const Renderer&) = delete;

    /// Loads GL through `loader` (glad), checks for GL >= 3.3 core, builds shaders and meshes
    /// and initialises the ImGui OpenGL3 backend (an ImGui context must exist). Fails with a
    /// clear message (e.g. "OpenGL 3.3 core needed, context gives 2.1 Mesa ...").
    Status init(GlGetProcAddress loader);
    /// Frees GL objects and the ImGui OpenGL3 backend. Safe to call twice.
    void shutdown();
    /// The GL version string of the context (after init).
    const std::string& gl_version() const;

    /// Takes a cloth's topology (triangles) and, for the pass view, its constraints and pass
    /// plan. Call after (re)building the cloth and after every plan change.
    void set_cloth(const ClothModel& model, const PassPlan& plan);
    /// Host path: uploads positions and normals (both num_particles long).
    void upload_vertices(const std::vector<Vec3>& x, const std::vector<Vec3>& n);
    /// Device path: lets a GPU solver write the vertex buffer directly (CUDA-GL interop).
    /// Returns false, once and for good, when the solver or the GL context cannot do it
    /// (CPU backend, context not on the NVIDIA driver); then use upload_vertices().
    bool upload_from_solver(Solver& solver);
    /// How the last vertices arrived ("host upload" or "CUDA-GL interop"), and why not interop.
    const std::string& vertex_path() const;

    /// 1, or k when a large grid cloth is drawn over every k-th vertex (software GL only).
    int draw_stride() const;

    /// Draws the 3D scene for `sim`'s parameters (sphere, colliders) into a fb_w x fb_h framebuffer.
    void draw(const Simulation& sim, const ViewState& view, int fb_w, int fb_h);
    /// The renderer half of an ImGui frame (builds the font atlas on first use). Call before
    /// ImGui::NewFrame().
    void new_imgui_frame();
    /// Draws ImGui's current draw data (after ImGui::Render()).
    void draw_imgui();
    /// Reads the default framebuffer (rows flipped top-down, alpha 255). Call after drawing,
    /// before the platform presents.
    Image read_pixels(int fb_w, int fb_h) const;

private:
    /// State and GL / CUDA objects, defined in the .cpp.
    struct Impl;
    std::unique_ptr<Impl> impl_;  ///< the state
};

}  // namespace drape
