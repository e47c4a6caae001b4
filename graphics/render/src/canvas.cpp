#include "canvas.hpp"

#include <algorithm>
#include <cstring>

namespace vca::render::detail {

Canvas::Canvas(GlContext& gl, int w, int h) : gl_(gl), w_(w), h_(h), gl_canvas_(gl.begin(w, h)) {}

Canvas::~Canvas() = default;

void Canvas::map_triangles(const std::vector<float>& xyt) {
  map_triangles(xyt.size() / 9, [&](std::size_t first, std::size_t n, float* out) {
    std::copy_n(xyt.data() + 9 * first, 9 * n, out);
  });
}

void Canvas::map_ramp(double x0, double y0, double x1, double y1, float t0, float t1) {
  const auto X0 = static_cast<float>(x0), X1 = static_cast<float>(x1), Y0 = static_cast<float>(y0),
             Y1 = static_cast<float>(y1);
  map_triangles({X0, Y1, t0, X1, Y1, t0, X1, Y0, t1, X0, Y1, t0, X1, Y0, t1, X0, Y0, t1});
}

void Canvas::rect(double x0, double y0, double x1, double y1, Rgba c) {
  const std::vector<float> xy = {float(x0), float(y0), float(x1), float(y0), float(x1), float(y1),
                                 float(x0), float(y0), float(x1), float(y1), float(x0), float(y1)};
  triangles(xy, c);
}

// Outline as four filled bands (crisp, no line-joint gaps): the band is centred on the edge.
void Canvas::rect_outline(double x0, double y0, double x1, double y1, Rgba c, float width) {
  const double h = width / 2.0;
  rect(x0 - h, y0 - h, x1 + h, y0 + h, c);
  rect(x0 - h, y1 - h, x1 + h, y1 + h, c);
  rect(x0 - h, y0 + h, x0 + h, y1 - h, c);
  rect(x1 - h, y0 + h, x1 + h, y1 - h, c);
}

Image Canvas::read() {
  gl_canvas_->finish();  // the back end copies the frame into the context's buffer (top row first)
  Image img;
  img.width = w_;
  img.height = h_;
  const std::size_t n = static_cast<std::size_t>(w_) * h_ * 4;
  img.rgba.resize(n);  // not zeroed (PixelAllocator), overwritten next
  std::memcpy(img.rgba.data(), gl_.pixels(), n);
  return img;
}

}  // namespace vca::render::detail
