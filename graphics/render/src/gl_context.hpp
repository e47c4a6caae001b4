#pragma once
// An OSMesa (software OpenGL, llvmpipe) context: no GPU, no display, no X server.
#include <cstdint>
#include <vector>

#include <vca/render/image.hpp>

namespace vca::render::detail {

class GlContext {
 public:
  /// Creates a GL 4.5 compatibility-profile context (RGBA8, no depth, no stencil).
  /// Throws std::runtime_error if OSMesa cannot create it.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Make the context current in the calling thread on the context's own w x h RGBA8 buffer
  /// (row 0 at the TOP: OSMESA_Y_UP = 0), which OSMesa fills on glFinish(). The buffer is kept
  /// across calls: binding the same buffer again reuses OSMesa's internal framebuffer, a new
  /// pointer or size makes it allocate (and first-touch) a new one. Throws std::runtime_error.
  void make_current(int w, int h);
  const std::uint8_t* pixels() const { return buffer_.data(); }
  /// Largest width/height the context accepts [px].
  int max_size() const { return max_size_; }

 private:
  void* ctx_ = nullptr;  // OSMesaContext, kept opaque so that osmesa.h stays in one file
  int max_size_ = 4096;
  std::vector<std::uint8_t, PixelAllocator<std::uint8_t>> buffer_;
};

}  // namespace vca::render::detail
