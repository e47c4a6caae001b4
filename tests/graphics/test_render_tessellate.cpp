// Tessellation, contours, clipping and outlines of vca_render (docs/theory.md (T4.1)-(T4.3)).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include <vca/mesh/tri_mesh.hpp>
#include <vca/render/tessellate.hpp>

namespace {

using vca::mesh::Point;
using vca::render::EdgeTable;
using vca::render::Tessellation;

vca::mesh::TriMesh box_mesh(int nr, int nz, int order) {
  auto m = vca::mesh::structured_rectangle({0.0, 0.04, 0.0, 0.03}, nr, nz);
  if (order == 2) vca::mesh::make_order2(m);
  return m;
}

// A full quadratic in (r, z) [arbitrary units]: P2 reproduces it exactly.
double quad(const Point& p) {
  const double r = p.x() / 0.04, z = p.y() / 0.03;
  return 0.3 + 1.1 * r - 0.7 * z + 2.0 * r * r - 1.3 * r * z + 0.9 * z * z;
}

std::vector<double> sample(const vca::mesh::TriMesh& m, double (*f)(const Point&)) {
  std::vector<double> v;
  for (const auto& p : m.nodes) v.push_back(f(p));
  return v;
}

double tri_area(const Tessellation& t, const std::array<int, 3>& s) {
  const Point a = t.points[s[0]], b = t.points[s[1]], c = t.points[s[2]];
  return 0.5 * ((b - a).x() * (c - a).y() - (c - a).x() * (b - a).y());
}

// Every sub-edge is shared by two sub-triangles in opposite directions, except on the domain
// boundary: the refinement is conforming (no T-junction, no crack). Returns the boundary length.
double check_conforming(const Tessellation& t) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& s : t.tri)
    for (int k = 0; k < 3; ++k) ++count[{s[k], s[(k + 1) % 3]}];
  double boundary = 0;
  for (const auto& [e, n] : count) {
    EXPECT_EQ(n, 1) << "sub-edge used twice in the same direction";
    if (!count.count({e.second, e.first})) boundary += (t.points[e.first] - t.points[e.second]).norm();
  }
  return boundary;
}

TEST(RenderTessellate, EdgeTableOfStructuredMesh) {
  const auto m = box_mesh(5, 4, 2);
  const EdgeTable e = vca::render::build_edges(m);
  // nr (nz+1) horizontal + nz (nr+1) vertical + nr nz diagonal edges; 2 (nr + nz) on the boundary.
  EXPECT_EQ(e.v.size(), 5u * 5 + 4u * 6 + 5u * 4);
  int boundary = 0;
  for (const auto& t : e.tri) boundary += t[1] < 0;
  EXPECT_EQ(boundary, 2 * (5 + 4));
  for (std::size_t i = 0; i < e.v.size(); ++i) {
    EXPECT_LT(e.v[i][0], e.v[i][1]);
    EXPECT_NEAR((m.nodes[e.mid[i]] - 0.5 * (m.nodes[e.v[i][0]] + m.nodes[e.v[i][1]])).norm(), 0.0, 1e-15);
  }
}

// (T4.1): on every lattice level and on mixed levels the sub-triangles tile the mesh exactly
// (areas sum to the domain area, all positive), conformingly, and carry the P2 interpolant: a
// quadratic field is reproduced at every point to round-off.
TEST(RenderTessellate, P2QuadraticExactAndConformingOnMixedLevels) {
  const auto m = box_mesh(6, 5, 2);
  const auto f = sample(m, quad);
  const EdgeTable e = vca::render::build_edges(m);
  std::mt19937 rng(12345);
  for (int variant = 0; variant < 5; ++variant) {
    std::vector<int> level(m.num_triangles());
    for (auto& l : level) l = variant < 4 ? (1 << variant) : (1 << std::uniform_int_distribution<int>(0, 3)(rng));
    const Tessellation t = vca::render::tessellate(m, e, {f}, level);
    double area = 0;
    for (const auto& s : t.tri) {
      const double a = tri_area(t, s);
      EXPECT_GT(a, 0.0);
      area += a;
    }
    EXPECT_NEAR(area, 0.04 * 0.03, 1e-15) << "variant " << variant;
    EXPECT_NEAR(check_conforming(t), 2 * (0.04 + 0.03), 1e-12) << "variant " << variant;
    for (std::size_t i = 0; i < t.points.size(); ++i) ASSERT_NEAR(t.values[0][i], quad(t.points[i]), 1e-13);
    if (variant < 4) {
      const std::size_t n = static_cast<std::size_t>(1) << variant;
      EXPECT_EQ(t.tri.size(), m.num_triangles() * n * n);
    }
  }
}

// The barycentrics recorded for element-wise fields map back to the sub-triangle vertices, and a
// quadratic given per element node is evaluated exactly there (float barycentrics: 1e-7).
TEST(RenderTessellate, BarycentricsOfSubTriangleVerticesForElementFields) {
  const auto m = box_mesh(6, 5, 2);
  const EdgeTable e = vca::render::build_edges(m);
  std::mt19937 rng(7);
  std::vector<int> level(m.num_triangles());
  for (auto& l : level) l = 1 << std::uniform_int_distribution<int>(1, 3)(rng);
  const std::vector<double> zero(m.nodes.size(), 0.0);
  const Tessellation t = vca::render::tessellate(m, e, {zero}, level, true);
  ASSERT_EQ(t.bary.size(), t.tri.size());
  std::vector<double> elem(m.num_triangles() * 6);
  for (std::size_t k = 0; k < m.num_triangles(); ++k) {
    const auto id = m.tri6(k);
    for (int j = 0; j < 6; ++j) elem[6 * k + j] = quad(m.nodes[id[j]]);
  }
  for (std::size_t s = 0; s < t.tri.size(); ++s) {
    const auto tt = static_cast<std::size_t>(t.parent[s]);
    const auto& v = m.tri[tt];
    for (int k = 0; k < 3; ++k) {
      const auto& b = t.bary[s][k];
      const Point x = (1.0 - b[0] - b[1]) * m.nodes[v[0]] + b[0] * m.nodes[v[1]] + b[1] * m.nodes[v[2]];  // straight
      ASSERT_NEAR((x - t.points[t.tri[s][k]]).norm(), 0.0, 1e-8);
      ASSERT_NEAR(vca::render::element_value(elem, 2, tt, b[0], b[1]), quad(t.points[t.tri[s][k]]), 1e-6);
    }
  }
}

TEST(RenderTessellate, P1IsTheMeshItselfAtLevelOne) {
  const auto m = box_mesh(4, 3, 1);
  const EdgeTable e = vca::render::build_edges(m);
  auto lin = [](const Point& p) { return 2.0 + 3.0 * p.x() - 5.0 * p.y(); };
  std::vector<double> f;
  for (const auto& p : m.nodes) f.push_back(lin(p));
  const Tessellation t1 = vca::render::tessellate(m, e, {f}, std::vector<int>(m.num_triangles(), 1));
  EXPECT_EQ(t1.tri.size(), m.num_triangles());
  EXPECT_EQ(t1.points.size(), m.nodes.size());
  const Tessellation t4 = vca::render::tessellate(m, e, {f}, std::vector<int>(m.num_triangles(), 4));
  for (std::size_t i = 0; i < t4.points.size(); ++i) ASSERT_NEAR(t4.values[0][i], lin(t4.points[i]), 1e-13);
}

// A curved (isoparametric) P2 boundary edge: the tessellation follows the parabola through the
// moved mid-node, and the outline is drawn through it.
TEST(RenderTessellate, CurvedEdgeFollowsTheMidNode) {
  auto m = box_mesh(1, 1, 2);
  const EdgeTable e = vca::render::build_edges(m);
  // Bottom edge z = 0: push its mid-node down by 2 mm.
  int bottom = -1;
  for (std::size_t i = 0; i < e.v.size(); ++i)
    if (m.nodes[e.v[i][0]].y() == 0 && m.nodes[e.v[i][1]].y() == 0) bottom = static_cast<int>(i);
  ASSERT_GE(bottom, 0);
  m.nodes[e.mid[bottom]].y() = -0.002;
  const std::vector<double> zero(m.nodes.size(), 0.0);
  const Tessellation t = vca::render::tessellate(m, e, {zero}, std::vector<int>(m.num_triangles(), 8));
  // Points with s = r / 0.04 on that edge lie on z(s) = -0.002 * 4 s (1 - s).
  int on_edge = 0;
  for (const auto& p : t.points) {
    const double s = p.x() / 0.04;
    if (p.y() <= 0 && std::abs(p.y() + 0.008 * s * (1 - s)) < 1e-15) ++on_edge;
  }
  EXPECT_EQ(on_edge, 9);
  const auto out = vca::render::region_outlines(m, e);
  double min_z = 0;
  for (const auto& seg : out) min_z = std::min(min_z, seg.a.y());
  EXPECT_NEAR(min_z, -0.002, 1e-15);  // the outline passes through the mid-node (s = 1/2)
}

// (T4.2): the contours of psi = r^2 / 2 (uniform B_z = 1 T) are the vertical lines r_k = sqrt(2 c).
// Piecewise-linear interpolation on sub-triangles of size h_s moves them by at most
// h_s^2 / (8 r_k) (interpolation error of r^2/2 over h_s, divided by d psi/dr = r).
TEST(RenderTessellate, ContoursOfQuadraticPsiAreExactCircles) {
  const auto m = box_mesh(10, 6, 2);
  auto psi_f = [](const Point& p) { return 0.5 * p.x() * p.x(); };
  std::vector<double> psi;
  for (const auto& p : m.nodes) psi.push_back(psi_f(p));
  const EdgeTable e = vca::render::build_edges(m);
  const int n = 2;
  const Tessellation t = vca::render::tessellate(m, e, {psi}, std::vector<int>(m.num_triangles(), n));
  const std::vector<double> levels = {0.5 * 0.005 * 0.005, 0.5 * 0.013 * 0.013, 0.5 * 0.0317 * 0.0317};
  const auto segs = vca::render::contour_segments(t, 0, levels);
  ASSERT_EQ(segs.size(), levels.size());
  const double hs = 0.004 / n;  // r-extent of a sub-triangle
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double rk = std::sqrt(2 * levels[k]);
    double length = 0;
    for (const auto& s : segs[k]) {
      EXPECT_NEAR(s.a.x(), rk, hs * hs / (8 * rk) * (1 + 1e-9));  // sharp: reached at sub-edge midpoints
      EXPECT_NEAR(s.b.x(), rk, hs * hs / (8 * rk) * (1 + 1e-9));
      length += (s.b - s.a).norm();
    }
    // Without gaps the pieces span the whole height 30 mm (a missing piece would cost >= 2.5 mm);
    // their slope |dr/dz| <= 2 * 0.1 mm / 2.5 mm lengthens the line by < 1 %.
    EXPECT_GT(length, 0.03 - 1e-12) << "contour " << k;
    EXPECT_LT(length, 0.03 * 1.01) << "contour " << k;
  }
}

TEST(RenderTessellate, ClipAboveCutsTheExactArea) {
  const std::array<Point, 3> p = {Point(0, 0), Point(1, 0), Point(0, 1)};
  const std::array<double, 3> f = {0.0, 1.0, 0.0};  // f = x
  for (double c : {-0.5, 0.0, 0.25, 0.5, 0.9, 1.0, 1.5}) {
    const auto poly = vca::render::clip_above(p, f, c);
    double a = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Point& u = poly[i];
      const Point& v = poly[(i + 1) % poly.size()];
      a += 0.5 * (u.x() * v.y() - v.x() * u.y());
    }
    const double cc = std::clamp(c, 0.0, 1.0);
    EXPECT_NEAR(a, 0.5 * (1 - cc) * (1 - cc), 1e-15) << "c = " << c;  // {x >= c}: (1-c)^2/2
  }
}

TEST(RenderTessellate, OutlinesAreInterfacesAndBoundaryWithoutAxis) {
  auto m = box_mesh(8, 6, 1);
  m.regions.push_back({"iron", "steel", vca::mesh::RegionKind::Normal});
  for (std::size_t t = 0; t < m.num_triangles(); ++t) m.tri_region[t] = m.centroid(t).x() < 0.02 ? 1 : 0;
  const EdgeTable e = vca::render::build_edges(m);
  double length = 0;
  for (const auto& s : vca::render::region_outlines(m, e)) length += (s.b - s.a).norm();
  // Bottom + top + right boundary, plus the interface r = 20 mm; the axis r = 0 is left out.
  EXPECT_NEAR(length, 0.04 + 0.04 + 0.03 + 0.03, 1e-12);
}

TEST(RenderTessellate, RejectsBadInput) {
  const auto m = box_mesh(2, 2, 2);
  const EdgeTable e = vca::render::build_edges(m);
  const std::vector<double> short_field(3, 0.0);
  EXPECT_THROW(vca::render::tessellate(m, e, {short_field}, std::vector<int>(m.num_triangles(), 2)), std::invalid_argument);
  const std::vector<double> f(m.nodes.size(), 0.0);
  EXPECT_THROW(vca::render::tessellate(m, e, {f}, std::vector<int>(m.num_triangles(), 3)), std::invalid_argument);
  EXPECT_THROW(vca::render::tessellate(m, e, {f}, std::vector<int>(2, 2)), std::invalid_argument);
}

}  // namespace
