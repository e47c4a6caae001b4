// mesh::Model: the problem at coil position x (a CVCA rebuilt, a generic problem shifted).
#include <vca/mesh/model.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>
#include <vca/mesh/mesh_bounds.hpp>

namespace vca::mesh {

namespace {

using common::units::mm;

/// Automatic domain: the semicircle centre and radius (or the box) are fixed once from the
/// model's extent over the whole sweep, so that every position uses the same domain.
void complete_boundary(BoundarySpec& b, const Box& model, const std::string& file) {
  const double zc = b.center_z.value_or(0.5 * (model.z0 + model.z1));
  const double padding = b.padding_factor > 0 ? b.padding_factor : padding_factor_default(b.kind);
  const double far = std::max({std::hypot(model.r1, model.z0 - zc), std::hypot(model.r1, model.z1 - zc)});
  if (b.shape == DomainShape::Semicircle) {
    b.center_z = zc;
    const double needed = far;
    if (b.radius == 0) b.radius = padding * needed;
    if (b.radius < needed * (1 + 1e-9))
      throw common::InputError(file, "boundary.radius_mm", 0,
                       fmt::format("the domain (radius {} mm about z = {} mm) does not enclose the model "
                                   "(needs more than {:.6g} mm): a region or coil lies outside the domain",
                                   b.radius / mm, zc / mm, needed / mm));
  } else {
    if (!b.box) {
      const double pad = (padding - 1) * std::max(model.r1, model.z1 - model.z0);
      b.box = Box{0, model.r1 + pad, model.z0 - pad, model.z1 + pad};
    }
    const Box& d = *b.box;
    if (model.r1 > d.r1 || model.z0 < d.z0 || model.z1 > d.z1)
      throw common::InputError(file, "boundary.box_mm", 0, "a region or coil lies outside the domain box");
  }
}

/// The semicircle (centre and radius set) or box of @p b contains the box @p model.
bool domain_encloses(const BoundarySpec& b, const Box& model) {
  if (b.shape == DomainShape::Semicircle) {
    const double zc = *b.center_z;
    return std::max(std::hypot(model.r1, model.z0 - zc), std::hypot(model.r1, model.z1 - zc)) < b.radius;
  }
  const Box& d = *b.box;
  return model.r1 <= d.r1 && model.z0 >= d.z0 && model.z1 <= d.z1;
}

void apply_mesh_defaults(MeshControls& m, const Box& model, const BoundarySpec& b) {
  const double L = std::max(model.r1 - model.r0, model.z1 - model.z0);
  if (m.size == 0) m.size = L / 30;  // about 30 elements across the model
  if (m.max_size == 0) {
    const double extent = b.shape == DomainShape::Semicircle ? b.radius : std::max(b.box->r1, b.box->z1 - b.box->z0);
    m.max_size = std::max(m.size, extent / 8);
  }
}

}  // namespace

void complete_domain(Problem& pb, const Box& extent, const std::string& source) {
  complete_boundary(pb.boundary, extent, source);
  apply_mesh_defaults(pb.mesh, extent, pb.boundary);
  pb.finalise(source);
  check_mesh_bounds(pb, source);
}

Model cvca_model(const CvcaParams& p, const std::map<std::string, MaterialSpec>& materials,
                 const MeshControls& user_mesh, const BoundarySpec& boundary, const std::string& name,
                 const std::string& source) {
  p.validate(source);
  Model c;
  c.name = name;
  c.source = source;
  c.cvca = p;
  Problem pb = build_cvca(p, p.x);
  const MeshControls defaults = pb.mesh;
  pb.materials = materials;
  // User controls override the CVCA defaults key by key.
  pb.mesh = user_mesh;
  for (const auto& [k, v] : defaults.region_size) pb.mesh.region_size.try_emplace(k, v);
  if (user_mesh.size == 0) pb.mesh.size = defaults.size;
  if (user_mesh.refine.empty()) pb.mesh.refine = defaults.refine;
  pb.name = name;
  pb.boundary = boundary;
  // The domain covers the coil's whole travel band, so every position uses the same domain.
  complete_domain(pb, build_cvca(p, 0.0, CoilModel::Band).model_box(), source);
  c.base = std::move(pb);
  return c;
}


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
  if (cvca) {
    check_in_stroke(x, cvca->s, source, key);
    return;
  }
  if (!std::isfinite(x))
    throw common::InputError(source, key, 0, fmt::format("coil position {} is not a finite number of mm", x / common::units::mm));
  // A generic case: the moving regions at x must stay inside the domain fixed for the case
  // (issue 13: `--x 1000` solved with the coil a metre outside it). Checked once the domain is
  // complete; before that (load_case's own positions) the domain is made to enclose them.
  const BoundarySpec& b = base.boundary;
  const bool complete = b.shape == DomainShape::Semicircle ? (b.radius > 0 && b.center_z.has_value()) : b.box.has_value();
  if (!complete || x == default_x()) return;
  if (!domain_encloses(b, problem_at(x).model_box()))
    throw common::InputError(source, key, 0,
                             fmt::format("coil position {} mm moves a region outside the domain (give positions within "
                                         "the case's sweep, or a larger [boundary] radius_mm)", x / mm));
}

}  // namespace vca::mesh
