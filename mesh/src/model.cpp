// mesh::Model: the problem at coil position x (a CVCA rebuilt, a generic problem shifted).
#include <vca/mesh/model.hpp>

#include <cmath>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

#include <fmt/format.h>

namespace vca::mesh {

Problem Model::problem_at(double x, CoilModel model) const {
  Problem p;
  if (cvca) {
    p = build_cvca(*cvca, x, model);
    p.materials = base.materials;
    p.mesh = base.mesh;
  } else {
    p = base;
    const double dx = x - default_x();
    for (auto& r : p.regions)
      if (r.moves)
        for (auto& v : r.boundary.vertices) v.y() += dx;
    for (auto& cl : p.coils)
      if (cl.moves && cl.window) {
        cl.window->z0 += dx;
        cl.window->z1 += dx;
      }
  }
  p.name = base.name;
  p.boundary = base.boundary;
  p.background_material = base.background_material;
  if (base.boundary.radius > 0 || base.boundary.box) p.finalise(source);
  return p;
}

void Model::check_position(double x, const std::string& key) const {
  if (cvca) check_in_stroke(x, cvca->s, source, key);
  else if (!std::isfinite(x))
    throw InputError(source, key, 0, fmt::format("coil position {} is not a finite number of mm", x / units::mm));
}

}  // namespace vca::mesh
