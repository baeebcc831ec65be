// OSMesa context creation. glad's gl.h must come before GL/osmesa.h (which would otherwise pull
// in the system GL header and clash with the loader).
#include "osmesa_context.h"

#include <glad/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>

namespace drape {

Result<std::pair<int, int>> parse_size(const std::string& text) {
    using R = Result<std::pair<int, int>>;
    const std::string why = "--size must be WxH with each side 1.." +
                            std::to_string(kMaxShotSize) + " (got '" + text + "')";
    const size_t x = text.find_first_of("xX");
    if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return R::failure(why);
    long v[2] = {0, 0};
    const std::string parts[2] = {text.substr(0, x), text.substr(x + 1)};
    for (int i = 0; i < 2; ++i) {
        if (parts[i].size() > 6) return R::failure(why);
        for (char c : parts[i])
            if (c < '0' || c > '9') return R::failure(why);
        v[i] = std::strtol(parts[i].c_str(), nullptr, 10);
        if (v[i] < 1 || v[i] > kMaxShotSize) return R::failure(why);
    }
    return std::make_pair(static_cast<int>(v[0]), static_cast<int>(v[1]));
}

Result<std::unique_ptr<OsmesaContext>> OsmesaContext::create(int width, int height) {
    using R = Result<std::unique_ptr<OsmesaContext>>;
    if (width < 1 || height < 1 || width > kMaxShotSize || height > kMaxShotSize)
        return R::failure("off-screen size " + std::to_string(width) + "x" + std::to_string(height) +
                          " is outside 1.." + std::to_string(kMaxShotSize));
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,
                           OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx)
        return R::failure("no off-screen OpenGL 3.3 core context: OSMesa refused "
                          "(is Mesa's libosmesa6 with llvmpipe installed?)");
    std::unique_ptr<OsmesaContext> self(new OsmesaContext());
    self->ctx_ = ctx;
    self->width_ = width;
    self->height_ = height;
    self->buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
    if (!self->make_current())
        return R::failure("no off-screen OpenGL context: OSMesaMakeCurrent failed for " +
                          std::to_string(width) + "x" + std::to_string(height));
    GLint max_w = 0, max_h = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
    if ((max_w > 0 && width > max_w) || (max_h > 0 && height > max_h))
        return R::failure("off-screen size exceeds OSMesa's limit " + std::to_string(max_w) + "x" +
                          std::to_string(max_h));
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress));
    if (version == 0)
        return R::failure("no off-screen OpenGL context: glad could not load GL through OSMesa");
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
        return R::failure("off-screen OpenGL is " + std::to_string(GLAD_VERSION_MAJOR(version)) +
                          "." + std::to_string(GLAD_VERSION_MINOR(version)) + ", need 3.3 core");
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* gl_version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    self->description_ = std::string(renderer ? renderer : "?") + ", " + (gl_version ? gl_version : "?");
    glViewport(0, 0, width, height);
    return R(std::move(self));
}

OsmesaContext::~OsmesaContext() {
    if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

bool OsmesaContext::make_current() {
    return OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE,
                             width_, height_) == GL_TRUE;
}

Image OsmesaContext::read_pixels() const {
    Image img;
    img.width = width_;
    img.height = height_;
    img.rgba.resize(static_cast<size_t>(width_) * height_ * 4);
    glFinish();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    flip_rows(img);  // GL rows are bottom-up, PNG rows top-down
    // Alpha in the framebuffer is whatever blending left there; a screenshot is opaque.
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}

}  // namespace drape
