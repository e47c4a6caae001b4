#pragma once
// Thin drawing layer over the OpenGL context: pixel coordinates (x right, y down), 2-D only.
// Each call goes to the back end's GlCanvas (gl_device.hpp), loaded on the first frame.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <vca/render/image.hpp>

#include "gl_context.hpp"

namespace vca::render::detail {

class Canvas {
 public:
  /// Makes @p gl current on a w x h frame, clears it to white, sets a pixel-coordinate
  /// projection and alpha blending.
  Canvas(GlContext& gl, int w, int h);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void set_colormap(const std::array<Rgb8, 256>& lut) { gl_canvas_->set_colormap(lut); }
  /// Restrict drawing to a rectangle [px] (none: whole image).
  void clip(double x0, double y0, double x1, double y1) { gl_canvas_->clip(x0, y0, x1, y1); }
  void no_clip() { gl_canvas_->no_clip(); }
  /// Mirror the following drawing about the vertical line x = axis [px].
  void mirror(bool on, double axis = 0) { gl_canvas_->mirror(on, axis); }

  /// Triangles coloured by the colour map: 9 floats per triangle, (x, y, t) for each vertex:
  /// pixel coordinates and the colour-map coordinate t in [0, 1], interpolated across it.
  void map_triangles(const std::vector<float>& xyt);
  /// Same, streamed: @p fill(first, n, out) writes the 9 n floats of triangles [first, first+n)
  /// into out; batches of 8192 triangles share one small buffer (GL reads client arrays
  /// during the draw call, so the buffer may be refilled right after it).
  void map_triangles(std::size_t n_tri, const std::function<void(std::size_t, std::size_t, float*)>& fill) {
    gl_canvas_->map_triangles(n_tri, fill);
  }
  /// Flat-coloured triangles (xy: 6 floats per triangle).
  void triangles(const std::vector<float>& xy, Rgba c) { gl_canvas_->triangles(xy, c); }
  /// Same, through a 32x32 diagonal-hatch stipple of period @p period (8 or 16) and @p width px.
  void hatched_triangles(const std::vector<float>& xy, Rgba c, int period, int width) {
    gl_canvas_->hatched_triangles(xy, c, period, width);
  }
  /// Line segments (xy: 4 floats per segment), anti-aliased, @p width [px].
  void lines(const std::vector<float>& xy, Rgba c, float width) { gl_canvas_->lines(xy, c, width); }
  void rect(double x0, double y0, double x1, double y1, Rgba c);
  void rect_outline(double x0, double y0, double x1, double y1, Rgba c, float width);
  /// A vertical colour-map ramp in [x0, x1] x [y0, y1]: t0 at y1 (bottom), t1 at y0 (top).
  void map_ramp(double x0, double y0, double x1, double y1, float t0, float t1);

  /// Finish rendering and return a copy of the frame (row 0 at the top).
  Image read();

 private:
  GlContext& gl_;
  int w_, h_;
  std::unique_ptr<GlCanvas> gl_canvas_;
};

}  // namespace vca::render::detail
