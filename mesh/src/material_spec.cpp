#include <vca/mesh/material_spec.hpp>

#include <vca/common/error.hpp>

#include <cmath>
#include <fmt/format.h>

namespace vca::mesh {

void validate_bh_table(const std::vector<double>& H, const std::vector<double>& B,
                       const std::string& file, const std::string& key, int line) {
  // Five points are the least for which a monotone cubic through the knee is meaningful.
  constexpr std::size_t min_points = 5;
  if (H.size() != B.size())
    throw common::InputError(file, key, line, fmt::format("H and B have different lengths ({} and {})", H.size(), B.size()));
  if (H.size() < min_points)
    throw common::InputError(file, key, line,
                     fmt::format("B-H table needs at least {} points, has {}", min_points, H.size()));
  if (H[0] != 0.0 || B[0] != 0.0)
    throw common::InputError(file, key, line,
                     fmt::format("B-H table must start at H = 0, B = 0 (starts at H = {}, B = {})", H[0], B[0]));
  for (std::size_t i = 1; i < H.size(); ++i) {
    if (!std::isfinite(H[i]) || !std::isfinite(B[i]))
      throw common::InputError(file, key, line, fmt::format("point {} is not finite", i + 1));
    if (!(H[i] > H[i - 1]))
      throw common::InputError(file, key, line,
                       fmt::format("H is not strictly increasing at point {} (H = {} after {})", i + 1, H[i], H[i - 1]));
    if (!(B[i] > B[i - 1]))
      throw common::InputError(file, key, line,
                       fmt::format("B is not strictly increasing at point {} (B = {} after {})", i + 1, B[i], B[i - 1]));
  }
}

}  // namespace vca::mesh
