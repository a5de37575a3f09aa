#include "sim/camera/gl_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>

namespace sim {
namespace {
// MuJoCo renders into its own off-screen framebuffer object (sized by the
// model's visual/global offwidth, offheight); the OSMesa window buffer only
// has to exist.
constexpr int kWindowSize = 64;  // px
}  // namespace

OffscreenGlContext& OffscreenGlContext::instance() {
  static OffscreenGlContext context;
  return context;
}

OffscreenGlContext::OffscreenGlContext() {
  // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer.
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context");
  context_ = ctx;
  buffer_ = std::calloc(size_t(kWindowSize) * kWindowSize * 4, 1);
  make_current();
}

OffscreenGlContext::~OffscreenGlContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
  std::free(buffer_);
}

void OffscreenGlContext::make_current() {
  OSMesaContext ctx = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() == ctx) return;
  if (!OSMesaMakeCurrent(ctx, buffer_, GL_UNSIGNED_BYTE, kWindowSize, kWindowSize)) {
    throw std::runtime_error("OSMesa: cannot make the off-screen context current");
  }
}

}  // namespace sim
