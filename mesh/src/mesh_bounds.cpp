// Checks before meshing and the triangle-count estimate (mesh_bounds.hpp; docs/theory.md,
// section 1 "Mesh", "Bounded cost").
#include <vca/mesh/mesh_bounds.hpp>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "size_field.hpp"

namespace vca::mesh {

namespace {

using common::units::mm;

/// Calibration of the estimate (docs/case-format.md, "[mesh]"; MeshBounds.* in tests/mesh):
/// CGAL's count / the integral with c = 1 is 1.53 - 1.64 on the five bundled cases (CGAL refines
/// until every triangle meets the bound, so its triangles are smaller than h); c = 2 gives
/// estimate / actual = 0.91 - 0.98 including the boundary term.
constexpr double calibration = 2.0;
constexpr double equilateral = 0.4330127018922193;  // sqrt(3)/4: area of the unit equilateral triangle

std::string human_bytes(double b) {
  const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int k = 0;
  while (b >= 1000 && k < 5) {
    b /= 1000;
    ++k;
  }
  return fmt::format("{:.3g} {}", b, unit[k]);
}

/// Thickness 2A/P of a region [m]: the width of a strip, the diameter of a disc.
double thickness(const Polygon& p) {
  double perimeter = 0;
  const std::size_t n = p.vertices.size();
  for (std::size_t i = 0; i < n; ++i) perimeter += (p.vertices[(i + 1) % n] - p.vertices[i]).norm();
  return perimeter > 0 ? 2 * std::abs(p.signed_area()) / perimeter : 0.0;
}

bool boxes_touch(const Box& a, const Box& b) { return a.r0 <= b.r1 && b.r0 <= a.r1 && a.z0 <= b.z1 && b.z0 <= a.z1; }

/// The quadtree integration of estimate_mesh().
class Estimator {
 public:
  Estimator(const Problem& pb, const Domain& d, double limit)
      : pb_(pb), d_(d), h_(detail::make_size_field(pb)), limit_(limit) {
    for (const auto& r : pb.regions) thin_.push_back({r.boundary.bounding_box(), thickness(r.boundary)});
    shell_w_ = d.R_out - d.R_in;
    floor_ = d.extent();
    for (const auto& s : h_.sources()) floor_ = std::min(floor_, s.h);
    for (const auto& t : thin_) floor_ = std::min(floor_, t.t);
    if (shell_w_ > 0) floor_ = std::min(floor_, shell_w_);
    floor_ = std::max(floor_, min_relative_length * d.extent());
  }

  double run(bool& exceeded) {
    const Box root = d_.shape == DomainShape::Semicircle ? Box{0, d_.R_out, d_.zc - d_.R_out, d_.zc + d_.R_out} : d_.box;
    visit(root);
    exceeded = count_ > limit_ || cells_ > limit_;
    return count_;
  }

 private:
  struct Thin {
    Box bb;
    double t;
  };

  bool in_shell(double rho) const { return shell_w_ > 0 && rho >= d_.R_in && rho <= d_.R_out; }

  /// h_eff at a point [m].
  double h_eff(const Point& p) const {
    double h = h_(p.x(), p.y());
    for (std::size_t k = 0; k < thin_.size(); ++k)
      if (thin_[k].bb.contains(p) && pb_.regions[k].boundary.contains(p)) {
        h = std::min(h, thin_[k].t);
        break;
      }
    if (in_shell(std::hypot(p.x(), p.y() - d_.zc))) h = std::min(h, shell_w_);
    return h;
  }

  /// Distance range [near, far] from the semicircle centre to the cell.
  std::pair<double, double> radial_range(const Box& c) const {
    const double dr = std::max({c.r0, 0.0, -c.r1});
    const double dz = std::max({c.z0 - d_.zc, 0.0, d_.zc - c.z1});
    const double fr = std::max(std::abs(c.r0), std::abs(c.r1));
    const double fz = std::max(std::abs(c.z0 - d_.zc), std::abs(c.z1 - d_.zc));
    return {std::hypot(dr, dz), std::hypot(fr, fz)};
  }

  bool inside_domain(const Point& p) const {
    if (d_.shape == DomainShape::Rectangle) return d_.box.contains(p);
    return p.x() >= 0 && std::hypot(p.x(), p.y() - d_.zc) <= d_.R_out;
  }

  void visit(const Box& c) {
    if (count_ > limit_ || cells_ > limit_) return;
    ++cells_;
    std::pair<double, double> rr{0, 0};
    if (d_.shape == DomainShape::Semicircle) {
      rr = radial_range(c);
      if (rr.first > d_.R_out) return;  // wholly outside the domain
    }
    const Point centre(0.5 * (c.r0 + c.r1), 0.5 * (c.z0 + c.z1));
    const double side = std::max(c.r1 - c.r0, c.z1 - c.z0);
    // Lower bound of h_eff over the cell: h is Lipschitz with constant `grading`; thin regions
    // and the shell that touch the cell bound it by their thickness.
    double lo = h_(centre.x(), centre.y()) - h_.grading() * 0.5 * std::hypot(c.r1 - c.r0, c.z1 - c.z0);
    for (const auto& t : thin_)
      if (boxes_touch(t.bb, c)) lo = std::min(lo, t.t);
    if (d_.shape == DomainShape::Semicircle && shell_w_ > 0 && rr.second >= d_.R_in && rr.first <= d_.R_out)
      lo = std::min(lo, shell_w_);
    lo = std::max(lo, floor_);
    if (side <= 2 * lo) {
      if (inside_domain(centre)) {
        const double h = std::max(h_eff(centre), floor_);
        count_ += calibration * c.area() / (equilateral * h * h);
      }
      return;
    }
    const double rm = centre.x(), zm = centre.y();
    visit({c.r0, rm, c.z0, zm});
    visit({rm, c.r1, c.z0, zm});
    visit({c.r0, rm, zm, c.z1});
    visit({rm, c.r1, zm, c.z1});
  }

  const Problem& pb_;
  const Domain& d_;
  const detail::SizeField h_;
  std::vector<Thin> thin_;
  double shell_w_ = 0, floor_ = 0, limit_, count_ = 0, cells_ = 0;
};

double arc_vertices(double max_segment_deg) {
  return std::max(8.0, std::ceil(180.0 / max_segment_deg)) + 1;
}

}  // namespace

double Domain::extent() const {
  return shape == DomainShape::Semicircle ? R_out : std::max(box.r1 - box.r0, box.z1 - box.z0);
}

Domain domain_of(const Problem& pb) {
  const BoundarySpec& bc = pb.boundary;
  Domain d;
  d.shape = bc.shape;
  if (bc.shape == DomainShape::Semicircle) {
    const Box model = pb.model_box();
    d.zc = bc.center_z.value_or(0.5 * (model.z0 + model.z1));
    d.R_in = bc.radius;
    d.R_out = bc.kind == BoundaryKind::Open ? bc.radius * bc.shell_ratio : bc.radius;
  } else if (bc.box) {
    d.box = *bc.box;
  }
  return d;
}

MeshEstimate estimate_mesh(const Problem& pb, double limit) {
  const Domain d = domain_of(pb);
  MeshEstimate e;
  for (const auto& r : pb.regions) e.boundary_vertices += static_cast<double>(r.boundary.vertices.size());
  if (d.shape == DomainShape::Semicircle)
    e.boundary_vertices += arc_vertices(pb.mesh.max_segment_deg) * (pb.boundary.kind == BoundaryKind::Open ? 2 : 1);
  else
    e.boundary_vertices += 4;
  Estimator est(pb, d, limit);
  e.triangles = est.run(e.exceeded) + 2 * e.boundary_vertices;
  e.exceeded = e.exceeded || e.triangles > limit;
  e.bytes = e.triangles * bytes_per_triangle;
  return e;
}

void check_mesh_bounds(const Problem& pb, const std::string& file) {
  const Domain d = domain_of(pb);
  const double D = d.extent();
  const bool semi = d.shape == DomainShape::Semicircle;
  const std::string domain_key = semi ? "boundary.radius_mm" : "boundary.box_mm";
  if (!std::isfinite(D) || !(D > 0))
    throw common::InputError(file, semi && pb.boundary.kind == BoundaryKind::Open ? "boundary.shell_ratio" : domain_key, 0,
                             fmt::format("the domain's extent {} mm is not a finite positive length", D / mm));
  const double lmin = min_relative_length * D;
  const Box mb = pb.model_box();
  const double L = std::max(mb.r1 - mb.r0, mb.z1 - mb.z0);
  if (!(L >= lmin))
    throw common::InputError(file, domain_key, 0,
                             fmt::format("the model ({:.3g} mm across) is smaller than {:g} of the domain ({:.3g} mm): "
                                         "the domain or a region is out of proportion (a tiny region, or a huge radius, "
                                         "padding_factor or shell_ratio)", L / mm, min_relative_length, D / mm));
  if (semi && pb.boundary.kind == BoundaryKind::Open && !(d.R_out - d.R_in >= lmin))
    throw common::InputError(file, "boundary.shell_ratio", 0,
                             fmt::format("shell_ratio = {} makes a shell {:.3g} mm thick, below {:g} of the domain "
                                         "({:.3g} mm); use a ratio such as 1.5", pb.boundary.shell_ratio,
                                         (d.R_out - d.R_in) / mm, min_relative_length, D / mm));
  auto check_size = [&](double h, const std::string& key) {
    if (!std::isfinite(h) || !(h >= lmin))
      throw common::InputError(file, key, 0,
                               fmt::format("mesh size {:.3g} mm is below the smallest allowed, {:g} of the domain "
                                           "({:.3g} mm)", h / mm, min_relative_length, lmin / mm));
    if (h > D)
      throw common::InputError(file, key, 0,
                               fmt::format("mesh size {:.3g} mm exceeds the domain itself ({:.3g} mm)", h / mm, D / mm));
  };
  check_size(pb.mesh.size, "mesh.size_mm");
  check_size(pb.mesh.max_size, "mesh.max_size_mm");
  for (const auto& [name, h] : pb.mesh.region_size) check_size(h, fmt::format("mesh.region_size_mm.{}", name));
  for (std::size_t i = 0; i < pb.mesh.refine.size(); ++i)
    check_size(pb.mesh.refine[i].size, fmt::format("mesh.refine[{}].size_mm", i));
  if (!(pb.mesh.grading > 0) || !std::isfinite(pb.mesh.grading))
    throw common::InputError(file, "mesh.grading", 0, fmt::format("must be a finite positive number (got {})", pb.mesh.grading));
  for (const auto& r : pb.regions) {
    const auto& v = r.boundary.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double e = (v[(i + 1) % v.size()] - v[i]).norm();
      if (!(e >= lmin))
        throw common::InputError(file, fmt::format("region '{}'", r.name), 0,
                                 fmt::format("edge {} is {:.3g} mm long, below {:g} of the domain ({:.3g} mm)", i + 1,
                                             e / mm, min_relative_length, D / mm));
    }
  }
  const double limit = pb.mesh.max_elements;
  const MeshEstimate e = estimate_mesh(pb, limit);
  if (e.boundary_vertices > max_boundary_vertices)
    throw common::InputError(file, "mesh.max_segment_deg", 0,
                             fmt::format("the boundaries would have {:.3g} vertices (more than {:g}): raise "
                                         "max_segment_deg (now {} deg) or simplify the polygons",
                                         e.boundary_vertices, max_boundary_vertices, pb.mesh.max_segment_deg));
  if (e.exceeded)
    throw common::InputError(file, "mesh.max_elements", 0,
                             fmt::format("the mesh would have an estimated {:.3g} or more triangles (about {} of memory), "
                                         "above the limit of {:.3g}: coarsen mesh.size_mm (now {:.3g} mm) or the region "
                                         "sizes, or raise [mesh] max_elements", e.triangles, human_bytes(e.bytes), limit, pb.mesh.size / mm));
}

}  // namespace vca::mesh
