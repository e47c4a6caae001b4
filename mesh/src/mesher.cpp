// CGAL constrained Delaunay meshing (docs/theory.md, section 1).
//
// 1. The region boundaries (not coil windows) and the domain boundary (axis + semicircle or rectangle, plus the
//    inner shell arc for an open boundary) become a planar straight-line graph: every edge is
//    split at the vertices that lie on it, so shared edges and T-junctions between regions are
//    identical constraint segments (no intersecting constraints reach CGAL).
// 2. CGAL's Delaunay refinement (Ruppert/Shewchuk, CGAL Mesh_2) with a standalone criteria class:
//    squared minimum sine >= sin^2(min_angle) (0.125 <=> 20.7 deg) and longest edge <= h(p) at the
//    triangle's centroid, h(p) = min over sources s of (h_s + grading * dist(p, box_s)), with
//    sources = regions (their size), refinement boxes, capped by max_size in the air.
// 3. Triangles get their region by a point-in-polygon test of the centroid; the background air and
//    the shell are the remaining faces. Boundary edges are tagged Axis (r = 0) or Outer.
#include <vca/mesh/mesher.hpp>

#include <vca/common/error.hpp>
#include <vca/common/log.hpp>

#include <vca/mesh/mesh_bounds.hpp>
#include "size_field.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

#include <fmt/format.h>

namespace vca::mesh {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using CPoint = K::Point_2;

using detail::SizeField;

/// Standalone criteria (NOTES-deps.md: deriving from Delaunay_mesh_size_criteria_2, a virtual
/// base, silently resets the angle bound). Quality = (squared min sine, squared size ratio).
class Criteria {
 public:
  using Face_handle = CDT::Face_handle;
  struct Quality {
    double sine = 1, size = 0;
    // Faces with larger priority are refined first: oversize first (largest first), then
    // the worst angles.
    bool operator<(const Quality& q) const {
      if (size > 1) return q.size > 1 ? size > q.size : true;
      if (q.size > 1) return false;
      return sine < q.sine;
    }
  };
  class Is_bad {
   public:
    Is_bad(double B, const SizeField* h) : B_(B), h_(h) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine < B_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const Face_handle& fh, Quality& q) const {
      const CPoint& pa = fh->vertex(0)->point();
      const CPoint& pb = fh->vertex(1)->point();
      const CPoint& pc = fh->vertex(2)->point();
      const double a = CGAL::to_double(CGAL::squared_distance(pb, pc));
      const double b = CGAL::to_double(CGAL::squared_distance(pc, pa));
      const double c = CGAL::to_double(CGAL::squared_distance(pa, pb));
      const double area2 = CGAL::to_double(CGAL::area(pa, pb, pc)) * 2;
      // sin(alpha_min) = 2 A / (product of the two longer edges).
      const double mx = std::max({a, b, c});
      const double mn = std::min({a, b, c});
      const double mid = a + b + c - mx - mn;
      q.sine = area2 * area2 / (mx * mid);
      const double r = (CGAL::to_double(pa.x()) + CGAL::to_double(pb.x()) + CGAL::to_double(pc.x())) / 3;
      const double z = (CGAL::to_double(pa.y()) + CGAL::to_double(pb.y()) + CGAL::to_double(pc.y())) / 3;
      const double h = (*h_)(r, z);
      q.size = mx / (h * h);
      return operator()(q);
    }

   private:
    double B_;
    const SizeField* h_;
  };
  Criteria(double min_angle_deg, const SizeField* h)
      : B_(std::pow(std::sin(min_angle_deg * std::numbers::pi / 180), 2)), h_(h) {}
  Is_bad is_bad_object() const { return Is_bad(B_, h_); }

 private:
  double B_;
  const SizeField* h_;
};

/// Planar straight-line graph with vertices merged within a tolerance.
class Pslg {
 public:
  explicit Pslg(double tol) : tol_(tol) {}
  int vertex(const Point& p) {
    const auto key = std::make_pair(std::llround(p.x() / tol_), std::llround(p.y() / tol_));
    // Look in neighbouring cells too, so points within tol merge across cell borders.
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find({key.first + dx, key.second + dy});
        if (it != cells_.end())
          for (int id : it->second)
            if ((pts_[static_cast<std::size_t>(id)] - p).norm() <= tol_) return id;
      }
    const int id = static_cast<int>(pts_.size());
    pts_.push_back(p);
    cells_[key].push_back(id);
    return id;
  }
  void edge(int a, int b) {
    if (a != b) edges_.emplace_back(std::min(a, b), std::max(a, b));
  }
  /// Split every edge at the vertices lying on it, then remove duplicates. Candidates are found
  /// in the vertices sorted by r, between the edge's r-range (+- tol): O(E log V + hits), not
  /// O(E V), so fine arcs (thousands of vertices) cost no more than a coarse geometry.
  std::vector<std::pair<int, int>> split_edges() const {
    std::vector<int> by_r(pts_.size());
    for (std::size_t k = 0; k < pts_.size(); ++k) by_r[k] = static_cast<int>(k);
    std::sort(by_r.begin(), by_r.end(), [&](int a, int b) {
      const double ra = pts_[static_cast<std::size_t>(a)].x(), rb = pts_[static_cast<std::size_t>(b)].x();
      return ra != rb ? ra < rb : a < b;
    });
    std::vector<double> r_sorted;
    for (int k : by_r) r_sorted.push_back(pts_[static_cast<std::size_t>(k)].x());
    std::vector<std::pair<int, int>> out;
    for (const auto& [a, b] : edges_) {
      const Point& pa = pts_[static_cast<std::size_t>(a)];
      const Point& pb = pts_[static_cast<std::size_t>(b)];
      const Point d = pb - pa;
      const double len2 = d.squaredNorm();
      std::vector<std::pair<double, int>> on;
      const Box bb{std::min(pa.x(), pb.x()) - tol_, std::max(pa.x(), pb.x()) + tol_,
                   std::min(pa.y(), pb.y()) - tol_, std::max(pa.y(), pb.y()) + tol_};
      const auto first = std::lower_bound(r_sorted.begin(), r_sorted.end(), bb.r0);
      for (auto it = first; it != r_sorted.end() && *it <= bb.r1; ++it) {
        const int k = by_r[static_cast<std::size_t>(it - r_sorted.begin())];
        if (k == a || k == b) continue;
        const Point& p = pts_[static_cast<std::size_t>(k)];
        if (!bb.contains(p)) continue;
        const double t = (p - pa).dot(d) / len2;
        if (t <= 0 || t >= 1) continue;
        if ((pa + t * d - p).norm() <= tol_) on.emplace_back(t, k);
      }
      std::sort(on.begin(), on.end());
      int prev = a;
      for (const auto& [t, k] : on) {
        out.emplace_back(std::min(prev, k), std::max(prev, k));
        prev = k;
      }
      out.emplace_back(std::min(prev, b), std::max(prev, b));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  const std::vector<Point>& points() const { return pts_; }

 private:
  double tol_;
  std::vector<Point> pts_;
  std::vector<std::pair<int, int>> edges_;
  std::map<std::pair<long long, long long>, std::vector<int>> cells_;
};

/// Points of the arc of radius R about (0, zc) from angle -pi/2 (bottom of the axis) to +pi/2.
std::vector<Point> half_circle(double zc, double R, double max_seg) {
  const int n = std::max(8, static_cast<int>(std::ceil(std::numbers::pi / max_seg)));
  std::vector<Point> pts;
  for (int k = 0; k <= n; ++k) {
    const double t = -std::numbers::pi / 2 + std::numbers::pi * k / n;
    pts.emplace_back(k == 0 || k == n ? 0.0 : R * std::cos(t), zc + R * std::sin(t));
  }
  return pts;
}

}  // namespace

TriMesh generate_mesh(const Problem& pb, MeshStats* stats) {
  const auto t_start = std::chrono::steady_clock::now();
  const BoundarySpec& bc = pb.boundary;
  const Box model = pb.model_box();
  const double diag = std::hypot(model.r1 - model.r0, model.z1 - model.z0);
  const double tol = 1e-9 * diag;  // vertex merge tolerance, relative to the model size
  const MeshControls& mc = pb.mesh;
  if (!(mc.size > 0) || !(mc.max_size > 0))
    throw common::InputError(pb.name, "mesh.size_mm", 0, "mesh size not set (load the problem through load_case)");
  check_mesh_bounds(pb, pb.name);  // load_case checked it already; a Problem built in code is checked here
  const double max_seg = mc.max_segment_deg * std::numbers::pi / 180;

  // --- 1. Planar straight-line graph.
  Pslg g(tol);
  auto add_polyline = [&](const std::vector<Point>& pts, bool closed) {
    std::vector<int> ids;
    for (const auto& p : pts) ids.push_back(g.vertex(p));
    for (std::size_t i = 0; i + 1 < ids.size(); ++i) g.edge(ids[i], ids[i + 1]);
    if (closed) g.edge(ids.back(), ids.front());
  };
  // Coil windows are not constraints: a band region is meshed independently of where the coil
  // sits in it, so one mesh serves every position of a sweep (the solver clips elements).
  for (const auto& r : pb.regions) add_polyline(r.boundary.vertices, true);
  double zc = 0, R_outer = 0, R_shell_in = 0;
  std::vector<Point> axis_ends;
  if (bc.shape == DomainShape::Semicircle) {
    zc = bc.center_z.value_or(0.5 * (model.z0 + model.z1));
    R_outer = bc.kind == BoundaryKind::Open ? bc.radius * bc.shell_ratio : bc.radius;
    if (!(R_outer > 0)) throw common::InputError(pb.name, "boundary.radius_mm", 0, "domain radius not set");
    const auto arc = half_circle(zc, R_outer, max_seg);
    add_polyline(arc, false);
    if (bc.kind == BoundaryKind::Open) {
      R_shell_in = bc.radius;
      add_polyline(half_circle(zc, R_shell_in, max_seg), false);
    }
    axis_ends = {arc.front(), arc.back()};
  } else {
    const Box d = *bc.box;
    add_polyline({{d.r1, d.z0}, {d.r1, d.z1}, {0, d.z1}}, false);
    add_polyline({{0, d.z0}, {d.r1, d.z0}}, false);
    axis_ends = {{0, d.z0}, {0, d.z1}};
  }
  g.edge(g.vertex(axis_ends[0]), g.vertex(axis_ends[1]));  // the axis, split at region vertices

  // --- 2. Constrained Delaunay triangulation and refinement.
  CDT cdt;
  std::vector<CDT::Vertex_handle> vh;
  for (const auto& p : g.points()) vh.push_back(cdt.insert(CPoint(p.x(), p.y())));
  for (const auto& [a, b] : g.split_edges())
    cdt.insert_constraint(vh[static_cast<std::size_t>(a)], vh[static_cast<std::size_t>(b)]);

  const SizeField h = detail::make_size_field(pb);
  const Criteria criteria(mc.min_angle_deg, &h);
  {
    CGAL::Delaunay_mesher_2<CDT, Criteria> mesher(cdt, criteria);
    mesher.init(false);  // domain = convex hull minus the outside (our boundary is closed and convex)
    mesher.refine_mesh();
  }

  // --- 3. Extract, tag regions and boundary.
  TriMesh m;
  std::unordered_map<CDT::Vertex_handle, int> vid;
  auto id_of = [&](CDT::Vertex_handle v) {
    auto [it, inserted] = vid.try_emplace(v, static_cast<int>(m.nodes.size()));
    if (inserted) m.nodes.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()));
    return it->second;
  };
  for (const auto& r : pb.regions) m.regions.push_back({r.name, r.material, RegionKind::Normal});
  const int background = static_cast<int>(m.regions.size());
  m.regions.push_back({"air", pb.background_material, RegionKind::Background});
  int shell = -1;
  if (bc.kind == BoundaryKind::Open) {
    shell = static_cast<int>(m.regions.size());
    m.regions.push_back({"shell", pb.background_material, RegionKind::Shell});
    m.shell = {true, zc, R_shell_in, bc.radius * bc.shell_ratio};
  }
  std::vector<Box> boxes;
  for (const auto& r : pb.regions) boxes.push_back(r.boundary.bounding_box());

  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    const std::array<int, 3> t{id_of(f->vertex(0)), id_of(f->vertex(1)), id_of(f->vertex(2))};
    const Point c = (m.nodes[t[0]] + m.nodes[t[1]] + m.nodes[t[2]]) / 3.0;
    int region = -1;
    for (std::size_t k = 0; k < pb.regions.size(); ++k) {
      if (!boxes[k].contains(c) || !pb.regions[k].boundary.contains(c)) continue;
      if (region >= 0)
        throw common::InputError(pb.name, fmt::format("region '{}'", pb.regions[k].name), 0,
                         fmt::format("overlaps region '{}'", pb.regions[static_cast<std::size_t>(region)].name));
      region = static_cast<int>(k);
    }
    if (region < 0) region = (shell >= 0 && std::hypot(c.x(), c.y() - zc) > R_shell_in) ? shell : background;
    m.tri.push_back(t);
    m.tri_region.push_back(region);
  }
  m.num_vertices = m.nodes.size();
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    for (int k = 0; k < 3; ++k) {
      const auto nb = f->neighbor(k);
      if (!cdt.is_infinite(nb) && nb->is_in_domain()) continue;
      const int a = vid.at(f->vertex(CDT::ccw(k))), b = vid.at(f->vertex(CDT::cw(k)));
      const bool on_axis = std::abs(m.nodes[a].x()) <= tol && std::abs(m.nodes[b].x()) <= tol;
      m.boundary.push_back({{a, b}, -1, on_axis ? BoundaryTag::Axis : BoundaryTag::Outer});
    }
  }
  // Nodes on the axis are exactly at r = 0 (the solver imposes A = 0 there).
  for (auto& p : m.nodes)
    if (std::abs(p.x()) <= tol) p.x() = 0.0;
  for (std::size_t t = 0; t < m.tri.size(); ++t)
    if (!(m.area(t) > 0))
      throw common::SolverError(fmt::format("mesher produced an inverted or degenerate triangle {} (area {:.3g} m^2)", t, m.area(t)));

  if (mc.order == 2) make_order2(m);
  if (stats) {
    stats->triangles = m.tri.size();
    stats->nodes = m.nodes.size();
    stats->vertices = m.num_vertices;
    stats->min_angle_deg = min_angle_deg(m);
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  }
  common::log::debug("mesh: {} triangles, {} nodes", m.tri.size(), m.nodes.size());
  return m;
}

}  // namespace vca::mesh
