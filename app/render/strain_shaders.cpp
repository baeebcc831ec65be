// GLSL 330 core sources of the strain view (declared in shaders.h). The positions come from the
// cloth's vertex buffer as every cloth draw's do, so the view works on the CUDA-GL interop path,
// where they exist only in that buffer.
#include "render/shaders.h"

namespace drape {

const char* const kStrainVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
out vec3 v_pos;
void main() { v_pos = a_pos; }
)";

// gl_PrimitiveIDIn counts the triangles of the draw call: the index of the triangle in the
// element buffer, whose rest lengths are texels 3i .. 3i + 2.
const char* const kStrainGeometryShader = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 v_pos[];
uniform samplerBuffer u_rest;  // rest length of edges 0-1, 1-2, 2-0 of each triangle (m)
uniform mat4 u_viewproj;
uniform float u_range;         // strain at the top of the scale (fraction)
uniform vec3 u_stops[5];       // the scale (strain_view.h), evenly spaced over 0 .. u_range
flat out vec3 g_color;
vec3 ramp(float t) {
    float s = clamp(isnan(t) ? 1.0 : t, 0.0, 1.0) * 4.0;
    int i = min(int(s), 3);
    return mix(u_stops[i], u_stops[i + 1], s - float(i));
}
void main() {
    float strain = 0.0;
    for (int k = 0; k < 3; ++k) {
        float l0 = texelFetch(u_rest, 3 * gl_PrimitiveIDIn + k).r;
        float l = length(v_pos[(k + 1) % 3] - v_pos[k]);
        if (l0 > 0.0) strain = max(strain, abs(l - l0) / l0);
    }
    vec3 c = ramp(strain / u_range);
    for (int k = 0; k < 3; ++k) {
        g_color = c;
        gl_Position = u_viewproj * vec4(v_pos[k], 1.0);
        EmitVertex();
    }
    EndPrimitive();
}
)";

const char* const kStrainFragmentShader = R"(#version 330 core
flat in vec3 g_color;
out vec4 o_color;
void main() { o_color = vec4(g_color, 1.0); }
)";

}  // namespace drape
