// Build without CUDA: interop always declines, the renderer uploads from the host.
#include "render/gl_interop.h"

namespace drape {

struct GlInterop::Impl {};

GlInterop::GlInterop() = default;
GlInterop::~GlInterop() = default;

bool GlInterop::attach(unsigned, std::string* why) {
    if (why) *why = "built without CUDA";
    return false;
}
void GlInterop::detach() {}
bool GlInterop::attached() const { return false; }
bool GlInterop::write(Solver&, std::string* why) {
    if (why) *why = "built without CUDA";
    return false;
}

}  // namespace drape
