// CUDA-OpenGL interop for the cloth's vertex buffer: a GPU solver writes positions and
// normals straight into the mapped GL buffer. Built against CUDA where DRAPE_CUDA is on
// (gl_interop_cuda.cpp), else a stub that always declines (gl_interop_none.cpp).
// Include glad/gl.h before nothing here: the interface names no GL or CUDA types.
#pragma once

#include <memory>
#include <string>

#include "drape/solver.h"

namespace drape {

/// One registered GL buffer.
class GlInterop {
public:
    /// Nothing registered / created yet.
    GlInterop();
    /// Releases what it holds.
    ~GlInterop();
    /// Not copyable (owns GL / thread / solver state).
    GlInterop(const GlInterop&) = delete;
    /// Not copyable.
    GlInterop& operator=(const GlInterop&) = delete;

    /// Registers GL buffer `vbo` with CUDA (write-discard). False with the reason in `why`
    /// (no CUDA in this build, a GL context not on the NVIDIA driver, ...).
    bool attach(unsigned vbo, std::string* why);
    /// Unregisters (before the buffer is deleted or resized).
    void detach();
    /// True while a buffer is registered.
    bool attached() const;
    /// Maps the buffer, has `solver` write its vertices into it, unmaps. False with `why`
    /// when the solver has no device vertices (CPU backend) or a CUDA call fails.
    bool write(Solver& solver, std::string* why);

private:
    /// State and GL / CUDA objects, defined in the .cpp.
    struct Impl;
    std::unique_ptr<Impl> impl_;  ///< the state
};

}  // namespace drape
