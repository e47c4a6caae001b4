// CGAL meshing: quality, exact areas and volumes, region tags, boundary tags, P2 nodes, size
// control, determinism (issue 2).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <vca/mesh/mesher.hpp>
#include <vca/mesh/region_measure.hpp>
#include <vca/mesh/vtu.hpp>

#include "case_fixture.hpp"

using namespace vca;
using namespace vca::mesh;

namespace {
TriMesh paper_mesh(double x = 0, MeshStats* st = nullptr) {
  static const casefile::Case c = casefile::load_case(test::paper_case_path());
  return generate_mesh(c.model.problem_at(x), st);
}
}  // namespace

TEST(Mesher, PaperCaseQuality) {
  MeshStats st;
  const TriMesh m = paper_mesh(0, &st);
  EXPECT_GT(st.triangles, 1000u);
  EXPECT_EQ(m.order, 2);
  // CGAL's refinement guarantees the bound away from small input angles; the CVCA has none
  // (all input angles are 90 or 180 degrees).
  EXPECT_GE(st.min_angle_deg, 20.7 - 1e-6);
  EXPECT_DOUBLE_EQ(st.min_angle_deg, min_angle_deg(m));
  for (std::size_t t = 0; t < m.num_triangles(); ++t) ASSERT_GT(m.area(t), 0.0) << "triangle " << t;
}

TEST(Mesher, StraightRegionsHaveExactAreaAndVolume) {
  const casefile::Case c = casefile::load_case(test::paper_case_path());
  for (double x : {0.0, 12.5e-3, 65e-3}) {
    const Problem pb = c.model.problem_at(x);
    const TriMesh m = generate_mesh(pb);
    const auto meas = measure_regions(m);
    for (std::size_t k = 0; k < pb.regions.size(); ++k) {
      const Polygon& poly = pb.regions[k].boundary;
      const double A = poly.signed_area();
      const double V = 2 * std::numbers::pi * poly.moment_r();
      EXPECT_NEAR(meas[k].area, A, 1e-9 * A) << pb.regions[k].name;
      EXPECT_NEAR(meas[k].volume, V, 1e-9 * V) << pb.regions[k].name;
      EXPECT_GT(meas[k].triangles, 0u);
    }
    // Independent check of the coil volume: pi (r1^2 - r0^2) L_c = pi (19^2 - 16^2) 71 mm^3.
    const int coil = pb.region_index("coil");
    EXPECT_NEAR(meas[static_cast<std::size_t>(coil)].volume, std::numbers::pi * (19. * 19 - 16 * 16) * 71e-9, 1e-9 * 2.34e-5);
  }
}

TEST(Mesher, RegionsTileTheDomain) {
  const casefile::Case c = casefile::load_case(test::paper_case_path());
  const Problem pb = c.model.problem_at(0);
  const TriMesh m = generate_mesh(pb);
  double total = 0;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) total += m.area(t);
  // The domain is the half disc discretised by the mesher's polygon: n >= pi / 5 deg segments;
  // with the open boundary (the default) the shell's outer radius.
  const double R = pb.boundary.kind == BoundaryKind::Open ? pb.boundary.radius * pb.boundary.shell_ratio : pb.boundary.radius;
  // The polygon is star-shaped about its centre (0, zc) on the axis: its area is the sum over
  // the outer edges of the triangles (centre, a, b). CGAL may split an outer chord (it did with
  // the open boundary's finer far field): the pieces then lie on the chord, inside the circle
  // by at most R (1 - cos(5 deg / 2)), and the sum still holds.
  const double zc = *pb.boundary.center_z;
  const Point centre(0.0, zc);
  double poly_area = 0;
  for (const auto& e : m.boundary)
    if (e.tag == BoundaryTag::Outer) {
      const Point a = m.nodes[e.v[0]] - centre;
      const Point b = m.nodes[e.v[1]] - centre;
      EXPECT_LE(a.norm(), R * (1 + 1e-9));
      EXPECT_GE(a.norm(), R * std::cos(2.5 * std::numbers::pi / 180) * (1 - 1e-9));
      poly_area += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
    }
  EXPECT_NEAR(total, poly_area, 1e-9 * R * R);
  EXPECT_LT(poly_area, 0.5 * std::numbers::pi * R * R);
  EXPECT_GT(poly_area, 0.5 * std::numbers::pi * R * R * (1 - 2e-3));  // 5 deg chords: 1 - sin(t)/t = 1.3e-3
}

TEST(Mesher, BoundaryTags) {
  const TriMesh m = paper_mesh();
  std::size_t axis = 0;
  for (const auto& e : m.boundary) {
    if (e.tag == BoundaryTag::Axis) {
      ++axis;
      EXPECT_EQ(m.nodes[e.v[0]].x(), 0.0);
      EXPECT_EQ(m.nodes[e.v[1]].x(), 0.0);
      EXPECT_EQ(m.nodes[e.mid].x(), 0.0);
    } else {
      EXPECT_GT(std::max(m.nodes[e.v[0]].x(), m.nodes[e.v[1]].x()), 0.0);
    }
  }
  EXPECT_GT(axis, 10u);
  // Boundary edges form closed chains: each boundary vertex is in exactly two boundary edges.
  std::map<int, int> degree;
  for (const auto& e : m.boundary) {
    degree[e.v[0]]++;
    degree[e.v[1]]++;
  }
  for (const auto& [v, d] : degree) EXPECT_EQ(d, 2) << "vertex " << v;
}

TEST(Mesher, SecondOrderNodesAreSharedEdgeMidpoints) {
  const TriMesh m = paper_mesh();
  std::map<std::pair<int, int>, int> edge_mid;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const auto v = m.tri6(t);
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3], mid = v[3 + k];
      EXPECT_LT((m.nodes[mid] - 0.5 * (m.nodes[a] + m.nodes[b])).norm(), 1e-15);
      auto [it, inserted] = edge_mid.emplace(std::minmax(a, b), mid);
      if (!inserted) {
        EXPECT_EQ(it->second, mid);
      }
    }
  }
  // Euler for a triangulated disc: E = V + F - 1, one mid node per edge.
  EXPECT_EQ(edge_mid.size(), m.num_vertices + m.num_triangles() - 1);
  EXPECT_EQ(m.nodes.size(), m.num_vertices + edge_mid.size());
}

TEST(Mesher, LocalSizeControlAndGrading) {
  const casefile::Case c = casefile::load_case(test::paper_case_path());
  const Problem pb = c.model.problem_at(0);
  const TriMesh m = generate_mesh(pb);
  const int coil = pb.region_index("coil");
  const double h_coil = pb.mesh.region_size.at("coil");
  double longest_coil = 0, longest_air = 0;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    double l = 0;
    for (int k = 0; k < 3; ++k) l = std::max(l, (m.nodes[m.tri[t][k]] - m.nodes[m.tri[t][(k + 1) % 3]]).norm());
    if (m.tri_region[t] == coil) longest_coil = std::max(longest_coil, l);
    if (m.regions[static_cast<std::size_t>(m.tri_region[t])].kind == RegionKind::Background)
      longest_air = std::max(longest_air, l);
  }
  EXPECT_LE(longest_coil, h_coil * (1 + 1e-9));
  EXPECT_LE(longest_air, pb.mesh.max_size * (1 + 1e-9));
  EXPECT_GT(longest_air, 5 * h_coil);  // graded coarser towards the far boundary
}

TEST(Mesher, Deterministic) {
  const TriMesh a = paper_mesh(20e-3), b = paper_mesh(20e-3);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.tri.size(), b.tri.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) ASSERT_EQ(a.nodes[i], b.nodes[i]);
  for (std::size_t t = 0; t < a.tri.size(); ++t) ASSERT_EQ(a.tri[t], b.tri[t]);
}

TEST(Mesher, ArcRegionIsInscribedPolygon) {
  // A half disc of radius 10 mm on the axis, arc discretised at 5 degrees: 36 segments.
  const auto c = casefile::load_case(test::write_case("sphere.toml", R"(
[[region]]
name = "ball"
material = "steel_1010"
polygon_mm = [[0, 10], [0, -10], [0, 10]]
arcs = [{edge = 2, angle_deg = 180}]
[mesh]
max_segment_deg = 5
)"));
  const Problem& pb = c.model.base;
  ASSERT_EQ(pb.regions[0].boundary.vertices.size(), 37u);
  const TriMesh m = generate_mesh(pb);
  const auto meas = measure_regions(m);
  const double R = 10e-3;
  const int n = 36;
  const double inscribed = 0.5 * n * R * R * std::sin(std::numbers::pi / n);
  EXPECT_NEAR(meas[0].area, inscribed, 1e-9 * inscribed);
  // And within the discretisation error of the true half disc: 1 - sin(x)/x ~ x^2/6 with x = pi/n.
  EXPECT_NEAR(meas[0].area, 0.5 * std::numbers::pi * R * R, 0.5 * std::numbers::pi * R * R * 0.0014);
  EXPECT_GE(min_angle_deg(m), 20.7 - 1e-6);
}

TEST(Mesher, OpenBoundaryShellAndRectangleDomain) {
  const auto c = casefile::load_case(test::write_case("open.toml", std::string(test::generic_case) + R"(
[boundary]
type = "open"
radius_mm = 40
shell_ratio = 1.5
)"));
  const TriMesh m = generate_mesh(c.model.base);
  ASSERT_TRUE(m.shell.present);
  EXPECT_DOUBLE_EQ(m.shell.r_in, 40e-3);
  EXPECT_NEAR(m.shell.r_out, 60e-3, 1e-15);
  const int shell = static_cast<int>(m.regions.size()) - 1;
  EXPECT_EQ(m.regions.back().kind, RegionKind::Shell);
  double shell_area = 0;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const Point cc = m.centroid(t);
    const double rho = std::hypot(cc.x(), cc.y() - m.shell.z_c);
    if (m.tri_region[t] == shell) {
      EXPECT_GT(rho, m.shell.r_in);
      shell_area += m.area(t);
    } else {
      EXPECT_LT(rho, m.shell.r_in);
    }
  }
  // Half annulus pi (r_out^2 - r_in^2) / 2, minus the chord segments (< 0.2 % at 5 deg).
  const double ann = 0.5 * std::numbers::pi * (60e-3 * 60e-3 - 40e-3 * 40e-3);
  EXPECT_NEAR(shell_area, ann, 2e-3 * ann);

  const auto r = casefile::load_case(test::write_case("rect.toml", std::string(test::generic_case) + R"(
[boundary]
type = "uniform_field"
B0_T = 0.1
box_mm = [0, 50, -30, 50]
)"));
  const TriMesh mr = generate_mesh(r.model.base);
  double area = 0;
  for (std::size_t t = 0; t < mr.num_triangles(); ++t) area += mr.area(t);
  EXPECT_NEAR(area, 50e-3 * 80e-3, 1e-9 * 4e-3);
}

TEST(Vtu, WritesCountsAndTypes) {
  const TriMesh m = paper_mesh();
  std::ostringstream s;
  write_vtu(s, m, {{"A", 1, std::vector<double>(m.nodes.size(), 0.5)}}, {});
  const std::string v = s.str();
  EXPECT_NE(v.find("NumberOfPoints=\"" + std::to_string(m.nodes.size()) + "\""), std::string::npos);
  EXPECT_NE(v.find("NumberOfCells=\"" + std::to_string(m.tri.size()) + "\""), std::string::npos);
  EXPECT_NE(v.find("Name=\"region\""), std::string::npos);
  EXPECT_NE(v.find("22 22 22"), std::string::npos);  // quadratic triangles
  EXPECT_THROW(write_vtu(s, m, {{"bad", 1, {1.0}}}), std::invalid_argument);
}
