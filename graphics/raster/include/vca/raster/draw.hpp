#pragma once
// Anti-aliased 2-D drawing on the CPU: filled pixel rectangles and a coverage mask for strokes
// and marks. Continuous pixel coordinates: pixel (i, j) covers [i, i+1) x [j, j+1), its centre
// is (i + 0.5, j + 0.5).
#include <vector>

#include <vca/raster/image.hpp>

namespace vca::raster {

/// The pixels [x0, x1) x [y0, y1) drawing is limited to.
struct Clip {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  static Clip of(const Image& img) { return {0, 0, img.width, img.height}; }
  bool contains(int x, int y) const { return x >= x0 && y >= y0 && x < x1 && y < y1; }
};

/// Blend @p c with opacity @p alpha in [0, 1] onto the pixels [x0, x1) x [y0, y1).
void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 c, double alpha = 1.0);

/// Coverage in [0, 1] per pixel of one mark (a polyline, a marker): shapes added to it combine
/// by max(), so the joints of a polyline and the overlap of a cross's arms are blended once.
/// composite() blends the mark onto an image in one colour and clears the mask; only the
/// bounding box touched since the last composite() is visited.
///
/// Coverage of a pixel is a box-filter estimate from the distance d of its centre to the shape:
/// clamp(h + 1/2 - d, 0, 1) for a stroke of half-width h (d to the segment, round caps) and for
/// a disc of radius h (d to the centre); exact area overlap for an axis-aligned box.
class Coverage {
 public:
  Coverage(int width, int height);
  /// Restrict the shapes added afterwards to @p clip (default: the whole mask).
  void set_clip(Clip clip);

  void segment(double xa, double ya, double xb, double yb, double width);
  void disc(double cx, double cy, double radius);
  /// The box [x0, x1] x [y0, y1].
  void box(double x0, double y0, double x1, double y1);

  /// Blend colour @p c with opacity alpha * coverage onto @p img (same size), then clear.
  void composite(Image& img, Rgb8 c, double alpha = 1.0);
  float at(int x, int y) const { return cov_[static_cast<std::size_t>(y) * w_ + x]; }

 private:
  void cover(int x, int y, double a);
  int w_, h_;
  Clip clip_;
  std::vector<float> cov_;
  int bx0_, by0_, bx1_, by1_;  // touched pixels [bx0, bx1) x [by0, by1)
};

}  // namespace vca::raster
