// GLSL 330 core sources, embedded so the program finds them from any working directory,
// and the helper that compiles and links them. Include glad/gl.h before this header.
#pragma once

#include <string>

namespace drape {

/// Lit surfaces (cloth, sphere, marker): two-sided, front/back colours, directional light.
extern const char* const kLitVertexShader;
/// Fragment shader of the lit surfaces (u_flat = 1 draws one unlit colour, for wireframes).
extern const char* const kLitFragmentShader;
/// Checkered ground plane y = 0 that fades into the background with distance.
extern const char* const kGroundVertexShader;
/// Fragment shader of the ground.
extern const char* const kGroundFragmentShader;
/// Pass view: one line per constraint (instanced), ends fetched from the vertex buffer.
extern const char* const kPassVertexShader;
/// Fragment shader of the pass view.
extern const char* const kPassFragmentShader;

/// Strain view (strain_shaders.cpp): world positions through to the geometry shader.
extern const char* const kStrainVertexShader;
/// Strain view: each triangle's strain from its corners and its rest lengths (a texture
/// buffer, by gl_PrimitiveIDIn), one flat colour on the scale of strain_view.h.
extern const char* const kStrainGeometryShader;
/// Fragment shader of the strain view.
extern const char* const kStrainFragmentShader;

/// Compiles and links a program; 0 with the GL info log in `error` on failure.
unsigned build_program(const char* vertex, const char* fragment, std::string* error);
/// The same with a geometry shader between the two.
unsigned build_program(const char* vertex, const char* geometry, const char* fragment, std::string* error);

}  // namespace drape
