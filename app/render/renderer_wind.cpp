// The wind's arrow in the scene (wind_arrow.h): the air's velocity now (gusts included), drawn
// upwind of the cloth and pointing at it, as long as the wind is fast.
#include "render/renderer_impl.h"
#include "render/wind_arrow.h"

namespace drape {

void Renderer::Impl::draw_wind_arrow(const Simulation& sim) {
    const SimParams& prm = sim.params();
    if (!prm.air.on) return;
    const Vec3 wind = wind_at(prm.air, static_cast<double>(sim.frame()) * prm.frame_dt);  // as the air stage takes it
    const std::vector<float> mesh = wind_arrow_mesh(wind_arrow(wind, cloth_center, scene_size), scene_size);
    if (mesh.empty()) return;
    if (!arrow_vao) {
        glGenVertexArrays(1, &arrow_vao);
        glGenBuffers(1, &arrow_vbo);
        glBindVertexArray(arrow_vao);
        glBindBuffer(GL_ARRAY_BUFFER, arrow_vbo);
        set_position_normal_layout();
    }
    glBindVertexArray(arrow_vao);
    glBindBuffer(GL_ARRAY_BUFFER, arrow_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(float)), mesh.data(), GL_STREAM_DRAW);
    Mat4 identity;
    glUniformMatrix4fv(u_model, 1, GL_FALSE, identity.m);
    set_colors(kWindColor, kWindColor);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.size() / 6));
}

}  // namespace drape
