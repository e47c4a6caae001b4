#pragma once
// Thin drawing layer over the OpenGL context: pixel coordinates (x right, y down), 2-D only.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <vca/render/image.hpp>

#include "gl_context.hpp"

namespace vca::render::detail {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

class Canvas {
 public:
  /// Makes @p gl current on a w x h frame, clears it to white, sets a pixel-coordinate
  /// projection and alpha blending.
  Canvas(GlContext& gl, int w, int h);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void set_colormap(const std::array<Rgb8, 256>& lut);
  /// Restrict drawing to a rectangle [px] (none: whole image).
  void clip(double x0, double y0, double x1, double y1);
  void no_clip();
  /// Mirror the following drawing about the vertical line x = axis [px].
  void mirror(bool on, double axis = 0);

  /// Triangles coloured by the colour map: 9 floats per triangle, (x, y, t) for each vertex:
  /// pixel coordinates and the colour-map coordinate t in [0, 1], interpolated across it.
  void map_triangles(const std::vector<float>& xyt);
  /// Same, streamed: @p fill(first, n, out) writes the 9 n floats of triangles [first, first+n)
  /// into out; batches of kBatch triangles share one small buffer (GL reads client arrays
  /// during the draw call, so the buffer may be refilled right after it).
  void map_triangles(std::size_t n_tri, const std::function<void(std::size_t, std::size_t, float*)>& fill);
  /// Flat-coloured triangles (xy: 6 floats per triangle).
  void triangles(const std::vector<float>& xy, Rgba c);
  /// Same, through a 32x32 diagonal-hatch stipple of period @p period (8 or 16) and @p width px.
  void hatched_triangles(const std::vector<float>& xy, Rgba c, int period, int width);
  /// Line segments (xy: 4 floats per segment), anti-aliased, @p width [px].
  void lines(const std::vector<float>& xy, Rgba c, float width);
  void rect(double x0, double y0, double x1, double y1, Rgba c);
  void rect_outline(double x0, double y0, double x1, double y1, Rgba c, float width);
  /// A vertical colour-map ramp in [x0, x1] x [y0, y1]: t0 at y1 (bottom), t1 at y0 (top).
  void map_ramp(double x0, double y0, double x1, double y1, float t0, float t1);

  /// Finish rendering and return a copy of the frame (row 0 at the top).
  Image read();

 private:
  GlContext& gl_;
  int w_, h_;
  unsigned texture_ = 0;
  std::vector<float> batch_;
};

}  // namespace vca::render::detail
