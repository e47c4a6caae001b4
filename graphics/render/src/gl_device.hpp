#pragma once
// The interface between vca_render and its OpenGL back end, the module vca_render_gl
// (graphics/render/src/osmesa_device.cpp, OSMesa = software OpenGL, llvmpipe). The module is
// loaded with dlopen the first time an image is drawn (gl_context.cpp), so that `vca --help` and
// the commands that draw nothing do not map OSMesa, LLVM, z3 and ICU (docs/performance.md,
// "Start-up"). Only abstract classes and plain types cross it: no vca code is compiled into the
// module, and nothing of the module is linked into vca.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <vca/render/image.hpp>

namespace vca::render::detail {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

/// One frame being drawn into a caller-owned w x h RGBA8 buffer; see Canvas (canvas.hpp) for
/// the meaning of each call (Canvas forwards to it).
class GlCanvas {
 public:
  virtual ~GlCanvas() = default;
  virtual void set_colormap(const std::array<Rgb8, 256>& lut) = 0;
  virtual void clip(double x0, double y0, double x1, double y1) = 0;
  virtual void no_clip() = 0;
  virtual void mirror(bool on, double axis) = 0;
  virtual void map_triangles(std::size_t n_tri, const std::function<void(std::size_t, std::size_t, float*)>& fill) = 0;
  virtual void triangles(const std::vector<float>& xy, Rgba c) = 0;
  virtual void hatched_triangles(const std::vector<float>& xy, Rgba c, int period, int width) = 0;
  virtual void lines(const std::vector<float>& xy, Rgba c, float width) = 0;
  /// Finish rendering: the frame is then in the buffer (row 0 at the top).
  virtual void finish() = 0;
};

/// One OpenGL context. Not thread-safe: one per Renderer.
class GlDevice {
 public:
  virtual ~GlDevice() = default;
  /// Makes the context current on @p buffer (w x h x 4 bytes, kept alive by the caller until
  /// the canvas is gone; the same pointer and size again reuses OSMesa's framebuffer), clears
  /// it to white and sets a pixel-coordinate projection (x right, y down) with alpha blending.
  /// Throws std::runtime_error.
  virtual std::unique_ptr<GlCanvas> begin(std::uint8_t* buffer, int w, int h) = 0;
};

/// The module's one exported symbol: creates a device (the caller owns it). Throws
/// std::runtime_error if OSMesa cannot create a context.
using CreateGlDevice = GlDevice* (*)();
inline constexpr const char* kCreateGlDeviceSymbol = "vca_render_gl_create_device";

}  // namespace vca::render::detail
