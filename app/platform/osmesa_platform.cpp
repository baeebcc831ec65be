// OSMesa context creation. glad's gl.h must come before GL/osmesa.h (which would otherwise pull
// in the system GL header and clash with the loader).
#include "platform/osmesa_platform.h"

#include <glad/gl.h>
#include <GL/osmesa.h>

namespace drape {

namespace {

using R = Result<std::unique_ptr<OsmesaPlatform>>;

OSMesaContext create_core_context() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,
                           OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    return OSMesaCreateContextAttribs(attribs, nullptr);
}

// "" when the current context is OpenGL 3.3 or later and its entry points load.
std::string check_gl_version() {
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress));
    if (version == 0) return "no off-screen OpenGL context: glad could not load GL through OSMesa";
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
        return "off-screen OpenGL is " + std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
               std::to_string(GLAD_VERSION_MINOR(version)) + ", need 3.3 core";
    return "";
}

}  // namespace

R OsmesaPlatform::create(int width, int height) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 1 || height < 1 || width > kMaxOffscreenSize || height > kMaxOffscreenSize)
        return R::failure("off-screen size " + size + " is outside 1.." + std::to_string(kMaxOffscreenSize));
    OSMesaContext ctx = create_core_context();
    if (!ctx)
        return R::failure("no off-screen OpenGL 3.3 core context: OSMesa refused "
                          "(is Mesa's libosmesa6 with llvmpipe installed?)");
    std::unique_ptr<OsmesaPlatform> p(new OsmesaPlatform());
    p->ctx_ = ctx;
    p->buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
    if (OSMesaMakeCurrent(ctx, p->buffer_.data(), GL_UNSIGNED_BYTE, width, height) != GL_TRUE)
        return R::failure("no off-screen OpenGL context: OSMesaMakeCurrent failed for " + size);
    GLint max_w = 0, max_h = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
    if ((max_w > 0 && width > max_w) || (max_h > 0 && height > max_h))
        return R::failure("off-screen size exceeds OSMesa's limit " + std::to_string(max_w) + "x" +
                          std::to_string(max_h));
    const std::string bad = check_gl_version();
    if (!bad.empty()) return R::failure(bad);
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* gl_version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    p->description_ = std::string(renderer ? renderer : "?") + ", " + (gl_version ? gl_version : "?");
    glViewport(0, 0, width, height);
    for (InputState* s : {&p->input_, &p->pending_}) {
        s->window_w = s->fb_w = width;
        s->window_h = s->fb_h = height;
    }
    p->set_mouse(-1.0f, -1.0f, false);  // no pointer yet: off the buffer
    p->input_ = p->pending_;
    return R(std::move(p));
}

OsmesaPlatform::~OsmesaPlatform() {
    if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

GlGetProcAddress OsmesaPlatform::gl_loader() const { return OSMesaGetProcAddress; }

bool OsmesaPlatform::poll() {
    input_ = pending_;
    pending_.keys_pressed.clear();
    return true;
}

void OsmesaPlatform::new_imgui_frame() { feed_imgui_input(input_, 1.0f / 60.0f); }

void OsmesaPlatform::present() {
    glFinish();
    ++frames_;
}

void OsmesaPlatform::set_mouse(float x, float y, bool left, bool right, bool middle) {
    pending_.mouse_x = x;
    pending_.mouse_y = y;
    pending_.mouse_down[kMouseLeft] = left;
    pending_.mouse_down[kMouseRight] = right;
    pending_.mouse_down[kMouseMiddle] = middle;
}

}  // namespace drape
