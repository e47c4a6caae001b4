// [[body]] -> postproc::BodySpec (docs/case-format.md, "## [[body]]").
#include "readers.hpp"

#include <set>

#include <vca/postproc/probe.hpp>

#include <fmt/format.h>

namespace vca::casefile {

// [[body]]: name, regions (region or coil names of the model).
std::vector<postproc::BodySpec> detail::read_bodies(TomlReader& top, const mesh::Problem& pb) {
  std::vector<postproc::BodySpec> out;
  std::set<std::string> seen;
  std::size_t k = 0;
  for (auto& r : top.sub_array("body")) {
    postproc::BodySpec b;
    b.name = r.get_string("name", fmt::format("body{}", ++k));
    if (!postproc::valid_probe_name(b.name))
      r.fail("name", fmt::format("'{}' is not a usable name: 1-64 letters, digits, '_', '-' or '.'", b.name));
    if (!seen.insert(b.name).second) r.fail("name", fmt::format("a body named '{}' is already defined", b.name));
    b.parts = r.get_string_array("regions");
    if (b.parts.empty()) r.fail("regions", "give at least one region or coil name");
    std::set<std::string> parts;
    for (const auto& p : b.parts) {
      bool coil = false;
      for (const auto& c : pb.coils) coil = coil || c.name == p;
      if (pb.region_index(p) < 0 && !coil) {
        std::string names;
        for (const auto& reg : pb.regions) names += (names.empty() ? "" : ", ") + reg.name;
        for (const auto& c : pb.coils) names += ", coil " + c.name;
        r.fail("regions", fmt::format("no region or coil named '{}' (the model has: {})", p, names));
      }
      if (!parts.insert(p).second) r.fail("regions", fmt::format("'{}' is listed twice", p));
    }
    r.finish();
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace vca::casefile
