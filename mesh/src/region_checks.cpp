// Geometric validity of the region description: simple polygons, disjoint interiors, everything
// inside the domain. Shared (collinear) boundaries and T-junctions between regions are allowed.
#include <vca/mesh/problem.hpp>

#include <vca/common/error.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace vca::mesh {

namespace {

double cross(const Point& a, const Point& b, const Point& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Segments ab and cd cross at a point interior to both (a proper crossing). Collinear overlaps
/// and touching at an end point are not crossings. @p eps is a length tolerance [m].
bool proper_crossing(const Point& a, const Point& b, const Point& c, const Point& d, double eps) {
  const double lab = (b - a).norm(), lcd = (d - c).norm();
  const double d1 = cross(a, b, c) / lab, d2 = cross(a, b, d) / lab;
  const double d3 = cross(c, d, a) / lcd, d4 = cross(c, d, b) / lcd;
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
         ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

bool boxes_overlap(const Box& a, const Box& b, double eps) {
  return a.r0 < b.r1 - eps && b.r0 < a.r1 - eps && a.z0 < b.z1 - eps && b.z0 < a.z1 - eps;
}

/// Points just inside polygon @p p: each edge midpoint moved inwards by @p offset.
std::vector<Point> interior_probes(const Polygon& p, double offset) {
  std::vector<Point> out;
  const std::size_t n = p.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = p.vertices[i];
    const Point& b = p.vertices[(i + 1) % n];
    const Point t = (b - a).normalized();
    out.push_back(0.5 * (a + b) + offset * Point(-t.y(), t.x()));  // left of a->b = inside (CCW)
  }
  return out;
}

}  // namespace

void check_region_geometry(const Problem& pb, const std::string& file) {
  const Box mb = pb.model_box();
  const double diag = std::hypot(mb.r1 - mb.r0, mb.z1 - mb.z0);
  const double eps = 1e-9 * diag;  // geometric tolerance relative to the model size
  for (const auto& reg : pb.regions) {
    const auto& v = reg.boundary.vertices;
    const std::size_t n = v.size();
    const std::string key = fmt::format("region '{}'", reg.name);
    for (std::size_t i = 0; i < n; ++i)
      if ((v[(i + 1) % n] - v[i]).norm() < eps)
        throw common::InputError(file, key, 0, fmt::format("repeated vertex {} (zero-length edge)", i + 1));
    // A zero-width spike: the boundary runs out to vertex i and straight back along itself
    // (edges collinear and opposite). The polygon is then not simple, though no edges cross.
    for (std::size_t i = 0; i < n; ++i) {
      const Point e1 = v[i] - v[(i + n - 1) % n], e2 = v[(i + 1) % n] - v[i];
      const double c = e1.x() * e2.y() - e1.y() * e2.x();
      if (e1.dot(e2) < 0 && std::abs(c) <= eps * std::max(e1.norm(), e2.norm()))
        throw common::InputError(file, key, 0,
                                 fmt::format("zero-width spike at vertex {}: the boundary turns back along itself", i + 1));
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
        if (proper_crossing(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n], eps))
          throw common::InputError(file, key, 0,
                           fmt::format("polygon is self-intersecting (edges {} and {} cross)", i + 1, j + 1));
      }
  }
  for (std::size_t i = 0; i < pb.regions.size(); ++i)
    for (std::size_t j = i + 1; j < pb.regions.size(); ++j) {
      const Polygon& P = pb.regions[i].boundary;
      const Polygon& Q = pb.regions[j].boundary;
      if (!boxes_overlap(P.bounding_box(), Q.bounding_box(), eps)) continue;
      auto overlap = [&] {
        throw common::InputError(file, fmt::format("region '{}'", pb.regions[j].name), 0,
                         fmt::format("overlaps region '{}' (regions must not share interior area)",
                                     pb.regions[i].name));
      };
      const std::size_t np = P.vertices.size(), nq = Q.vertices.size();
      for (std::size_t a = 0; a < np; ++a)
        for (std::size_t b = 0; b < nq; ++b)
          if (proper_crossing(P.vertices[a], P.vertices[(a + 1) % np], Q.vertices[b], Q.vertices[(b + 1) % nq], eps))
            overlap();
      const double off = 1e-6 * diag;
      for (const Point& p : interior_probes(Q, off))
        if (P.contains(p)) overlap();
      for (const Point& p : interior_probes(P, off))
        if (Q.contains(p)) overlap();
    }
}

}  // namespace vca::mesh
