#include <glad/gl.h>

#include "render/shaders.h"

#include <vector>

namespace drape {

const char* const kLitVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_viewproj;
uniform mat4 u_model;
uniform vec3 u_eye;
uniform float u_depth_push;  // m: moved this far away from the eye along its own ray (depth only)
out vec3 v_world;
out vec3 v_normal;
void main() {
    vec4 w = u_model * vec4(a_pos, 1.0);
    v_world = w.xyz;
    v_normal = mat3(u_model) * a_normal;  // uniform scale only: no inverse-transpose needed
    // Along the ray from the eye a point keeps its pixel: only its depth changes, so a collider
    // pushed back keeps its outline and loses the depth test to cloth this close in front of it.
    vec3 ray = w.xyz - u_eye;
    float len = length(ray);
    vec3 pushed = len > 0.0 ? w.xyz + ray * (u_depth_push / len) : w.xyz;
    gl_Position = u_viewproj * vec4(pushed, 1.0);
}
)";

const char* const kLitFragmentShader = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_front;
uniform vec3 u_back;
uniform vec3 u_eye;
uniform vec3 u_light;   // direction towards the light, normalised
uniform int u_flat;
out vec4 o_color;
void main() {
    if (u_flat != 0) { o_color = vec4(u_front, 1.0); return; }
    vec3 base = gl_FrontFacing ? u_front : u_back;
    vec3 v = normalize(u_eye - v_world);
    // The side seen: the triangle's own normal turned towards the eye (one choice per
    // triangle, so a fold never flips within one).
    vec3 face = cross(dFdx(v_world), dFdy(v_world));
    face = dot(face, face) > 0.0 ? normalize(face) : v;
    if (dot(face, v) < 0.0) face = -face;
    // The smooth normal on that side; where it is degenerate (folds cancel it) or turned away
    // from the face, the face's own: no dark pixels from a normal that points the other way.
    float l = length(v_normal);
    vec3 n = l > 1e-6 ? v_normal / l : face;
    if (dot(n, face) < 0.0) n = -n;
    n = normalize(mix(face, n, smoothstep(0.0, 0.3, dot(n, face))));
    float diff = max(dot(n, u_light), 0.0);
    vec3 h = normalize(u_light + v);
    float spec = pow(max(dot(n, h), 0.0), 32.0) * 0.25;
    vec3 sky = vec3(0.55, 0.6, 0.7);
    vec3 c = base * (0.28 * mix(vec3(0.6), sky, 0.5 + 0.5 * n.y) + 0.85 * diff) + vec3(spec);
    o_color = vec4(pow(c, vec3(1.0 / 1.1)), 1.0);
}
)";

const char* const kGroundVertexShader = R"(#version 330 core
layout(location = 0) in vec2 a_xz;
uniform mat4 u_viewproj;
out vec2 v_xz;
void main() {
    v_xz = a_xz;
    gl_Position = u_viewproj * vec4(a_xz.x, 0.0, a_xz.y, 1.0);
}
)";

const char* const kGroundFragmentShader = R"(#version 330 core
in vec2 v_xz;
uniform float u_cell;     // checker square size (m)
uniform float u_fade;     // distance (m) from the centre at which the ground is gone
uniform vec3 u_background;
uniform vec3 u_light;
out vec4 o_color;
void main() {
    vec2 c = floor(v_xz / u_cell);
    float k = mod(c.x + c.y, 2.0);
    vec3 col = mix(vec3(0.42, 0.44, 0.47), vec3(0.62, 0.64, 0.66), k) * (0.45 + 0.55 * max(u_light.y, 0.0));
    float d = length(v_xz) / u_fade;
    float a = clamp(1.0 - d * d, 0.0, 1.0);
    o_color = vec4(mix(u_background, col, a), 1.0);
}
)";

const char* const kPassVertexShader = R"(#version 330 core
layout(location = 0) in ivec2 a_ends;
layout(location = 1) in vec3 a_color;
uniform samplerBuffer u_vertices;  // x y z nx ny nz per particle
uniform mat4 u_viewproj;
uniform vec3 u_eye;
out vec3 v_color;
vec3 fetch(int p) {
    return vec3(texelFetch(u_vertices, 6 * p).r, texelFetch(u_vertices, 6 * p + 1).r,
                texelFetch(u_vertices, 6 * p + 2).r);
}
void main() {
    int p = gl_VertexID == 0 ? a_ends.x : a_ends.y;
    vec3 x = fetch(p);
    vec3 n = vec3(texelFetch(u_vertices, 6 * p + 3).r, texelFetch(u_vertices, 6 * p + 4).r,
                  texelFetch(u_vertices, 6 * p + 5).r);
    // Lift the line a hair off the surface towards the viewer so the cloth never hides it.
    vec3 toward = dot(n, u_eye - x) >= 0.0 ? n : -n;
    v_color = a_color;
    gl_Position = u_viewproj * vec4(x + toward * 0.002, 1.0);
}
)";

const char* const kPassFragmentShader = R"(#version 330 core
in vec3 v_color;
out vec4 o_color;
void main() { o_color = vec4(v_color, 1.0); }
)";

namespace {
GLuint compile(GLenum type, const char* src, std::string* error) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint n = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
        std::vector<char> log(static_cast<size_t>(n > 1 ? n : 1), '\0');
        glGetShaderInfoLog(s, n, nullptr, log.data());
        if (error) *error = std::string("shader compile failed: ") + log.data();
        glDeleteShader(s);
        return 0;
    }
    return s;
}
}  // namespace

unsigned build_program(const char* vertex, const char* fragment, std::string* error) {
    return build_program(vertex, nullptr, fragment, error);
}

unsigned build_program(const char* vertex, const char* geometry, const char* fragment, std::string* error) {
    GLuint stages[3] = {0, 0, 0};
    const GLenum types[3] = {GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER};
    const char* sources[3] = {vertex, geometry, fragment};
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k)
        if (sources[k]) ok = (stages[k] = compile(types[k], sources[k], error)) != 0;
    GLuint p = ok ? glCreateProgram() : 0;
    for (GLuint s : stages)
        if (s) {
            if (p) glAttachShader(p, s);
            glDeleteShader(s);  // freed with the program
        }
    if (!p) return 0;
    glLinkProgram(p);
    GLint linked = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &linked);
    if (!linked) {
        GLint n = 0;
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
        std::vector<char> log(static_cast<size_t>(n > 1 ? n : 1), '\0');
        glGetProgramInfoLog(p, n, nullptr, log.data());
        if (error) *error = std::string("shader link failed: ") + log.data();
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

}  // namespace drape
