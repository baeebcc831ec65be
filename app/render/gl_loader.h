// The one thing the renderer needs from whoever made the GL context: a way to look up GL entry
// points (glfwGetProcAddress, OSMesaGetProcAddress), handed to the glad loader.
#pragma once

namespace drape {

/// A GL entry point as returned by glfwGetProcAddress / OSMesaGetProcAddress.
using GlProc = void (*)();
/// A GL entry point lookup (handed to the glad loader by Renderer::init).
using GlGetProcAddress = GlProc (*)(const char* name);

}  // namespace drape
