// [render] -> RenderSettings (docs/case-format.md, "## [render]").
#include "readers.hpp"

#include <cmath>

#include <vca/common/units.hpp>

namespace vca::casefile {

// [render]: size_px, window_mm, mirror, flux_lines, flux_per_line_Wb, B_max_T,
// flux_lines_on_saturation.
RenderSettings detail::read_render(const toml::table& root, const std::string& file) {
  RenderSettings s;
  const toml::table* table = section(root, file, "render");
  if (table == nullptr) return s;
  TomlReader r(file, *table, "render");
  auto& o = s.options;
  if (r.has("size_px")) {
    const auto v = r.get_double_array("size_px");
    if (v.size() != 2 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || v[0] < 64 || v[1] < 64 ||
        v[0] > 8192 || v[1] > 8192)
      r.fail("size_px", "must be [width, height] in pixels, each an integer in 64..8192");
    o.width = static_cast<int>(v[0]);
    o.height = static_cast<int>(v[1]);
  }
  if (r.has("window_mm")) {
    const auto v = r.get_double_array("window_mm");
    if (v.size() != 4 || !(v[1] > v[0]) || !(v[3] > v[2]))
      r.fail("window_mm", "must be [r0, r1, z0, z1] in mm with r1 > r0 and z1 > z0");
    o.window = mesh::Box{v[0] * common::units::mm, v[1] * common::units::mm, v[2] * common::units::mm, v[3] * common::units::mm};
  }
  s.mirror_image = r.get_bool("mirror", s.mirror_image);
  o.flux_lines = static_cast<int>(r.get_int("flux_lines", o.flux_lines));
  if (o.flux_lines < 1 || o.flux_lines > 500) r.fail("flux_lines", "must be in 1..500");
  if (r.has("flux_per_line_Wb")) o.flux_per_line = r.get_positive("flux_per_line_Wb");
  if (r.has("B_max_T")) o.B_max = r.get_positive("B_max_T");
  o.flux_lines_on_saturation = r.get_bool("flux_lines_on_saturation", o.flux_lines_on_saturation);
  r.finish();
  return s;
}

}  // namespace vca::casefile
