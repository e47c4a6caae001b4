#include "gl_context.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <GL/osmesa.h>

namespace vca::render::detail {

GlContext::GlContext() {
  // Compatibility profile: immediate client arrays, glLineWidth > 1 and polygon stipple.
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context (libosmesa6)");
  ctx_ = ctx;
}

GlContext::~GlContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void GlContext::make_current(int w, int h) {
  const std::size_t n = static_cast<std::size_t>(w) * h * 4;
  if (buffer_.size() != n) {
    buffer_.clear();
    buffer_.shrink_to_fit();
    buffer_.resize(n);
  }
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, w, h))
    throw std::runtime_error("OSMesa: cannot bind a " + std::to_string(w) + "x" + std::to_string(h) +
                             " buffer");
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 = top, the image convention
  GLint dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  max_size_ = std::min(dims[0], dims[1]);
}

}  // namespace vca::render::detail
