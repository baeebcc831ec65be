// The strain view's drawing: the cloth's own vertex array and element buffer through a geometry
// shader that measures each triangle against its rest lengths (strain_shaders.cpp). Nothing is
// read back or computed on the host per frame, so it costs the same on the interop path.
#include "render/renderer_impl.h"
#include "render/shaders.h"

namespace drape {

void Renderer::Impl::make_strain_buffers() {
    glGenBuffers(1, &strain_buf);
    glGenTextures(1, &strain_tbo);
}

void Renderer::Impl::upload_rest_lengths(const std::vector<Vec3>& rest, const std::vector<Triangle>& tris) {
    const std::vector<float> lengths = triangle_rest_lengths(rest, tris);
    glBindBuffer(GL_TEXTURE_BUFFER, strain_buf);
    // A texture buffer of no bytes is an error on some drivers: one texel at least.
    const float none = 0.0f;
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(lengths.size(), 1) * sizeof(float)),
                 lengths.empty() ? &none : lengths.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_BUFFER, strain_tbo);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, strain_buf);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

void Renderer::Impl::draw_strain(const Frame& f, const ViewState& view) {
    glUseProgram(strain);
    glUniformMatrix4fv(glGetUniformLocation(strain, "u_viewproj"), 1, GL_FALSE, f.viewproj.m);
    const float range = std::max(view.strain_range, kMinStrainRange);
    glUniform1f(glGetUniformLocation(strain, "u_range"), range);
    float stops[kStrainStops * 3];
    for (int k = 0; k < kStrainStops; ++k)
        for (int c = 0; c < 3; ++c) stops[k * 3 + c] = kStrainStopRgb[k][c];
    glUniform3fv(glGetUniformLocation(strain, "u_stops"), kStrainStops, stops);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, strain_tbo);
    glUniform1i(glGetUniformLocation(strain, "u_rest"), 0);
    glBindVertexArray(cloth_vao);
    // Under the pass view's lines the cloth is pushed back so they win the depth test.
    if (view.pass_view) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    glDrawElements(GL_TRIANGLES, cloth_indices, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glUseProgram(lit);
}

}  // namespace drape
