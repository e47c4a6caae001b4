#include <vca/raster/draw.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vca::raster {

namespace {
std::uint8_t to_alpha(double a) { return static_cast<std::uint8_t>(std::lround(std::clamp(a, 0.0, 1.0) * 255.0)); }
}  // namespace

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb8 c, double alpha) {
  const std::uint8_t a = to_alpha(alpha);
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, img.width), y1 = std::min(y1, img.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(img, x, y, c, a);
}

Coverage::Coverage(int width, int height)
    : w_(width), h_(height), clip_{0, 0, width, height}, cov_(static_cast<std::size_t>(width) * height, 0.0f),
      bx0_(width), by0_(height), bx1_(0), by1_(0) {
  if (width < 0 || height < 0) throw std::invalid_argument("Coverage: negative size");
}

void Coverage::set_clip(Clip clip) {
  clip_ = {std::max(clip.x0, 0), std::max(clip.y0, 0), std::min(clip.x1, w_), std::min(clip.y1, h_)};
}

void Coverage::cover(int x, int y, double a) {
  if (a <= 0 || !clip_.contains(x, y)) return;
  float& v = cov_[static_cast<std::size_t>(y) * w_ + x];
  v = std::max(v, static_cast<float>(std::min(a, 1.0)));
  bx0_ = std::min(bx0_, x), by0_ = std::min(by0_, y), bx1_ = std::max(bx1_, x + 1), by1_ = std::max(by1_, y + 1);
}

void Coverage::segment(double xa, double ya, double xb, double yb, double width) {
  const double h = 0.5 * width;
  const int x0 = std::max(clip_.x0, static_cast<int>(std::floor(std::min(xa, xb) - h - 1)));
  const int x1 = std::min(clip_.x1 - 1, static_cast<int>(std::ceil(std::max(xa, xb) + h + 1)));
  const int y0 = std::max(clip_.y0, static_cast<int>(std::floor(std::min(ya, yb) - h - 1)));
  const int y1 = std::min(clip_.y1 - 1, static_cast<int>(std::ceil(std::max(ya, yb) + h + 1)));
  const double dx = xb - xa, dy = yb - ya, L2 = dx * dx + dy * dy;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double s = L2 > 0 ? std::clamp(((px - xa) * dx + (py - ya) * dy) / L2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - (xa + s * dx), py - (ya + s * dy));
      cover(x, y, h + 0.5 - d);
    }
}

void Coverage::disc(double cx, double cy, double radius) {
  const int x0 = std::max(clip_.x0, static_cast<int>(std::floor(cx - radius - 1)));
  const int x1 = std::min(clip_.x1 - 1, static_cast<int>(std::ceil(cx + radius + 1)));
  const int y0 = std::max(clip_.y0, static_cast<int>(std::floor(cy - radius - 1)));
  const int y1 = std::min(clip_.y1 - 1, static_cast<int>(std::ceil(cy + radius + 1)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) cover(x, y, radius + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
}

void Coverage::box(double x0, double y0, double x1, double y1) {
  const int i0 = std::max(clip_.x0, static_cast<int>(std::floor(x0)));
  const int i1 = std::min(clip_.x1 - 1, static_cast<int>(std::ceil(x1)));
  const int j0 = std::max(clip_.y0, static_cast<int>(std::floor(y0)));
  const int j1 = std::min(clip_.y1 - 1, static_cast<int>(std::ceil(y1)));
  for (int y = j0; y <= j1; ++y) {
    const double fy = std::clamp(std::min(y + 1.0, y1) - std::max(static_cast<double>(y), y0), 0.0, 1.0);
    for (int x = i0; x <= i1; ++x)
      cover(x, y, fy * std::clamp(std::min(x + 1.0, x1) - std::max(static_cast<double>(x), x0), 0.0, 1.0));
  }
}

void Coverage::composite(Image& img, Rgb8 c, double alpha) {
  if (img.width != w_ || img.height != h_) throw std::invalid_argument("Coverage::composite: image size differs");
  for (int y = by0_; y < by1_; ++y)
    for (int x = bx0_; x < bx1_; ++x) {
      float& v = cov_[static_cast<std::size_t>(y) * w_ + x];
      if (v > 0) blend(img, x, y, c, to_alpha(alpha * v));
      v = 0;
    }
  bx0_ = w_, by0_ = h_, bx1_ = 0, by1_ = 0;
}

}  // namespace vca::raster
