// CUDA-GL interop through the runtime API (host code, compiled by the C++ compiler).
#include <glad/gl.h>

#include <cuda_gl_interop.h>
#include <cuda_runtime_api.h>

#include <cstdlib>
#include <cstring>

#include "render/gl_interop.h"

namespace drape {

struct GlInterop::Impl {
    cudaGraphicsResource* resource = nullptr;
};

GlInterop::GlInterop() : impl_(new Impl) {}
GlInterop::~GlInterop() { detach(); }

bool GlInterop::attach(unsigned vbo, std::string* why) {
    detach();
    // DRAPE_GL_INTEROP=off forces the host-upload path, to compare the two on one machine.
    const char* env = std::getenv("DRAPE_GL_INTEROP");
    if (env != nullptr && std::strcmp(env, "off") == 0) {
        if (why) *why = "DRAPE_GL_INTEROP=off";
        return false;
    }
    cudaError_t e = cudaGraphicsGLRegisterBuffer(&impl_->resource, vbo,
                                                 cudaGraphicsRegisterFlagsWriteDiscard);
    if (e != cudaSuccess) {
        impl_->resource = nullptr;
        (void)cudaGetLastError();  // clear the sticky-free error so later CUDA calls work
        if (why) *why = std::string("GL buffer not registrable with CUDA (") + cudaGetErrorString(e) + ")";
        return false;
    }
    return true;
}

void GlInterop::detach() {
    if (impl_ && impl_->resource) {
        cudaGraphicsUnregisterResource(impl_->resource);
        impl_->resource = nullptr;
    }
}

bool GlInterop::attached() const { return impl_->resource != nullptr; }

bool GlInterop::write(Solver& solver, std::string* why) {
    if (!impl_->resource) {
        if (why) *why = "no registered buffer";
        return false;
    }
    cudaError_t e = cudaGraphicsMapResources(1, &impl_->resource, nullptr);
    if (e != cudaSuccess) {
        (void)cudaGetLastError();
        if (why) *why = std::string("map failed (") + cudaGetErrorString(e) + ")";
        return false;
    }
    void* ptr = nullptr;
    size_t bytes = 0;
    e = cudaGraphicsResourceGetMappedPointer(&ptr, &bytes, impl_->resource);
    bool ok = e == cudaSuccess && solver.write_vertices_to_device(ptr);
    if (!ok && why) {
        *why = e != cudaSuccess ? std::string("mapped pointer failed (") + cudaGetErrorString(e) + ")"
                                : std::string("backend has no device vertices");
    }
    cudaGraphicsUnmapResources(1, &impl_->resource, nullptr);
    return ok;
}

}  // namespace drape
