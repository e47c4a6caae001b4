// [[probe]] and [[line]] -> postproc::ProbeSet (docs/case-format.md, "## [[probe]] and [[line]]").
#include "readers.hpp"

#include <cmath>
#include <set>

#include <vca/common/units.hpp>
#include <vca/postproc/probe.hpp>

#include <fmt/format.h>

namespace vca::casefile {

namespace {
using common::units::mm;

/// A point [r, z] in mm: two finite numbers, r >= 0.
mesh::Point read_point_mm(TomlReader& r, const std::string& key) {
  const std::vector<double> v = r.get_double_array(key);
  if (v.size() != 2) r.fail(key, fmt::format("expected [r, z] in mm (2 numbers), got {} numbers", v.size()));
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) r.fail(key, "must be finite");
  if (v[0] < 0) r.fail(key, fmt::format("r = {} mm is negative: the axisymmetric model is the half plane r >= 0", v[0]));
  return {v[0] * mm, v[1] * mm};
}

std::string read_name(TomlReader& r, std::set<std::string>& seen, const std::string& fallback) {
  const std::string name = r.get_string("name", fallback);
  if (!postproc::valid_probe_name(name))
    r.fail("name", fmt::format("'{}' is not a usable name: 1-64 letters, digits, '_', '-' or '.' (it names output "
                               "files)", name));
  if (!seen.insert(name).second) r.fail("name", fmt::format("a probe or line named '{}' is already defined", name));
  return name;
}
}  // namespace

// [[probe]]: name, at_mm = [r, z].   [[line]]: name, from_mm = [r, z], to_mm = [r, z], points.
postproc::ProbeSet detail::read_probes(TomlReader& top) {
  postproc::ProbeSet set;
  std::set<std::string> seen;
  std::size_t k = 0;
  for (auto& r : top.sub_array("probe")) {
    postproc::ProbePoint p;
    p.name = read_name(r, seen, fmt::format("p{}", ++k));
    p.x = read_point_mm(r, "at_mm");
    r.finish();
    set.points.push_back(std::move(p));
  }
  k = 0;
  for (auto& r : top.sub_array("line")) {
    postproc::ProbeLine l;
    l.name = read_name(r, seen, fmt::format("line{}", ++k));
    l.a = read_point_mm(r, "from_mm");
    l.b = read_point_mm(r, "to_mm");
    const long long n = r.get_int("points", static_cast<long long>(l.points));
    if (n < 2 || n > static_cast<long long>(postproc::kMaxLinePoints))
      r.fail("points", fmt::format("must be in 2..{}", postproc::kMaxLinePoints));
    l.points = static_cast<std::size_t>(n);
    if ((l.b - l.a).norm() == 0) r.fail("to_mm", "the line has zero length (from_mm = to_mm)");
    r.finish();
    set.lines.push_back(std::move(l));
  }
  return set;
}

}  // namespace vca::casefile
