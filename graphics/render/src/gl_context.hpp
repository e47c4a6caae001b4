#pragma once
// The renderer's OpenGL context: the back end (module vca_render_gl, OSMesa) is loaded on the
// first frame, not when a Renderer is made, so that commands that draw nothing never map it.
#include <cstdint>
#include <memory>
#include <vector>

#include <vca/render/image.hpp>

#include "gl_device.hpp"

namespace vca::render::detail {

class GlContext {
 public:
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Starts a w x h frame on the context's own RGBA8 buffer (row 0 at the TOP), which the back
  /// end fills on GlCanvas::finish(). The first call loads the module (once per process) and
  /// creates the OpenGL context. The buffer is kept across calls: the same size again reuses
  /// OSMesa's internal framebuffer, a new size makes it allocate (and first-touch) a new one.
  /// Throws std::runtime_error (module not found or not loadable, naming every path tried;
  /// OSMesa cannot create the context or bind the buffer).
  std::unique_ptr<GlCanvas> begin(int w, int h);
  const std::uint8_t* pixels() const { return buffer_.data(); }

 private:
  std::vector<std::uint8_t, PixelAllocator<std::uint8_t>> buffer_;
  std::unique_ptr<GlDevice> device_;  // after buffer_: destroyed first, it may reference it
};

}  // namespace vca::render::detail
