#include <vca/render/colormap.hpp>

#include <algorithm>
#include <cmath>

namespace vca::render {

std::array<Rgb8, 256> viridis_rgb8() {
  std::array<Rgb8, 256> out{};
  const auto& t = viridis_table();
  auto q = [](float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); };
  for (std::size_t i = 0; i < t.size(); ++i) out[i] = {q(t[i][0]), q(t[i][1]), q(t[i][2])};
  return out;
}

// Piecewise-linear between the 8-bit entries at t_i = i/255: the value a linearly filtered 1-D
// texture of 256 texels returns for texture coordinate s = (0.5 + 255 t) / 256.
Rgb8 viridis(double t) {
  static const std::array<Rgb8, 256> lut = viridis_rgb8();
  const double u = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 255.0;
  const int i = std::min(static_cast<int>(u), 254);
  const double f = u - i;
  auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (static_cast<double>(b) - a) * f));
  };
  return {mix(lut[i].r, lut[i + 1].r), mix(lut[i].g, lut[i + 1].g), mix(lut[i].b, lut[i + 1].b)};
}

}  // namespace vca::render
