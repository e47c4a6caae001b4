#include <vca/mesh/problem.hpp>

#include <vca/common/error.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace vca::mesh {

int Problem::region_index(const std::string& n) const {
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (regions[i].name == n) return static_cast<int>(i);
  return -1;
}

Box Problem::model_box() const {
  Box b{1e300, -1e300, 1e300, -1e300};
  for (const auto& r : regions) {
    const Box rb = r.boundary.bounding_box();
    b.r0 = std::min(b.r0, rb.r0);
    b.r1 = std::max(b.r1, rb.r1);
    b.z0 = std::min(b.z0, rb.z0);
    b.z1 = std::max(b.z1, rb.z1);
  }
  for (const auto& c : coils)
    if (c.window) {
      b.r0 = std::min(b.r0, c.window->r0);
      b.r1 = std::max(b.r1, c.window->r1);
      b.z0 = std::min(b.z0, c.window->z0);
      b.z1 = std::max(b.z1, c.window->z1);
    }
  return b;
}

namespace {
/// "unknown material 'x' (known: 'air', 'copper', ...)": the names a user can choose from.
std::string unknown_material(const std::string& name, const std::map<std::string, MaterialSpec>& materials) {
  std::string known;
  for (const auto& [k, m] : materials) {
    (void)m;
    known += known.empty() ? fmt::format("'{}'", k) : fmt::format(", '{}'", k);
  }
  return fmt::format("unknown material '{}' (known: {})", common::clip(name), common::clip(known, 400));
}
}  // namespace

void check_coil_current(const Coil& coil, double I, const std::string& file, const std::string& key) {
  if (!std::isfinite(I))
    throw common::InputError(file, key, 0, fmt::format("current {} A of coil '{}' is not a finite number", I, coil.name));
  const double J = coil.turns * I / coil.area;
  if (!(std::abs(J) <= max_current_density))
    throw common::InputError(file, key, 0,
                             fmt::format("current {:.4g} A per turn gives a current density of {:.4g} A/mm^2 in coil "
                                         "'{}', above the physical limit {:g} A/mm^2",
                                         I, J / 1e6, coil.name, max_current_density / 1e6));
}

void Problem::finalise(const std::string& file) {
  if (regions.empty()) throw common::InputError(file, "region", 0, "the problem has no regions");
  check_region_geometry(*this, file);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Region& r = regions[i];
    const std::string key = fmt::format("region '{}'", r.name);
    if (!materials.count(r.material))
      throw common::InputError(file, key, 0, unknown_material(r.material, materials));
    if (r.boundary.vertices.size() < 3) throw common::InputError(file, key, 0, "polygon has fewer than 3 vertices");
    if (r.boundary.signed_area() <= 0) throw common::InputError(file, key, 0, "polygon is not counter-clockwise or has zero area");
    for (const auto& v : r.boundary.vertices)
      if (v.x() < -1e-12)
        throw common::InputError(file, key, 0, fmt::format("vertex at r = {} mm lies left of the axis (r < 0)", v.x() * 1e3));
    for (std::size_t j = 0; j < i; ++j)
      if (regions[j].name == r.name) throw common::InputError(file, key, 0, "duplicate region name");
  }
  if (!materials.count(background_material))
    throw common::InputError(file, "background_material", 0, unknown_material(background_material, materials));
  for (auto& c : coils) {
    const std::string key = fmt::format("coil '{}'", c.name);
    if (c.region < 0 || c.region >= static_cast<int>(regions.size()))
      throw common::InputError(file, key, 0, "coil refers to no region");
    if (!(c.turns > 0)) throw common::InputError(file, key, 0, "turns must be positive");
    if (!(c.turns <= max_turns))
      throw common::InputError(file, key, 0, fmt::format("{:g} turns exceed the limit of {:g}", c.turns, max_turns));
    const Region& r = regions[static_cast<std::size_t>(c.region)];
    if (materials.at(r.material).is_magnetic() || materials.at(r.material).kind == MaterialKind::PermanentMagnet)
      throw common::InputError(file, key, 0,
                       fmt::format("coil region '{}' has magnetic material '{}'; coils must be non-magnetic", r.name, r.material));
    if (c.window) {
      const Box rb = r.boundary.bounding_box();
      const double tol = 1e-9 * std::max(rb.r1 - rb.r0, rb.z1 - rb.z0);
      if (!(c.window->r1 > c.window->r0 && c.window->z1 > c.window->z0))
        throw common::InputError(file, key, 0, "coil window is empty");
      if (!rb.contains({c.window->r0, c.window->z0}, tol) || !rb.contains({c.window->r1, c.window->z1}, tol))
        throw common::InputError(file, key, 0, fmt::format("coil window lies outside its band region '{}'", r.name));
      c.area = c.window->area();
    } else {
      c.area = r.boundary.signed_area();
    }
    check_coil_current(c, c.current, file, key);
  }
  for (std::size_t k = 0; k < magnets.size(); ++k) {
    const Magnet& m = magnets[k];
    if (m.region < 0 || m.region >= static_cast<int>(regions.size()))
      throw common::InputError(file, "magnet", 0, "magnet refers to no region");
    for (std::size_t j = 0; j < k; ++j)
      if (magnets[j].region == m.region)
        throw common::InputError(file, fmt::format("magnet[{}]", k), 0,
                                 fmt::format("region '{}' already has a [[magnet]] table (magnet[{}]): give one "
                                             "direction per magnet region", regions[static_cast<std::size_t>(m.region)].name, j));
    const Region& r = regions[static_cast<std::size_t>(m.region)];
    if (materials.at(r.material).kind != MaterialKind::PermanentMagnet)
      throw common::InputError(file, fmt::format("magnet '{}'", r.name), 0,
                       fmt::format("material '{}' is not a permanent magnet", r.material));
  }
  for (const auto& [name, mat] : materials) {
    (void)name;
    if (mat.kind == MaterialKind::PermanentMagnet) {
      bool used_as_magnet = false;
      for (const auto& m : magnets) used_as_magnet |= regions[static_cast<std::size_t>(m.region)].material == mat.name;
      for (std::size_t i = 0; i < regions.size(); ++i)
        if (regions[i].material == mat.name && !used_as_magnet)
          throw common::InputError(file, fmt::format("region '{}'", regions[i].name), 0,
                           fmt::format("region of magnet material '{}' has no [[magnet]] entry (direction)", mat.name));
    }
  }
}

}  // namespace vca::mesh
