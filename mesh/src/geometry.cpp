#include <vca/mesh/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vca::mesh {

double Box::volume() const { return std::numbers::pi * (r1 * r1 - r0 * r0) * (z1 - z0); }

bool Box::contains(const Point& p, double tol) const {
  return p.x() >= r0 - tol && p.x() <= r1 + tol && p.y() >= z0 - tol && p.y() <= z1 + tol;
}

// Shoelace formula: A = 1/2 sum (r_i z_{i+1} - r_{i+1} z_i).
double Polygon::signed_area() const {
  double a = 0;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = vertices[i];
    const Point& q = vertices[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

// First moment int r dA by Green's theorem: int r dA = 1/6 sum (r_i + r_{i+1}) cross_i, with
// cross_i = r_i z_{i+1} - r_{i+1} z_i (exact for straight edges).
double Polygon::moment_r() const {
  double m = 0;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = vertices[i];
    const Point& q = vertices[(i + 1) % n];
    m += (p.x() + q.x()) * (p.x() * q.y() - q.x() * p.y());
  }
  return m / 6.0;
}

Box Polygon::bounding_box() const {
  Box b{1e300, -1e300, 1e300, -1e300};
  for (const auto& v : vertices) {
    b.r0 = std::min(b.r0, v.x());
    b.r1 = std::max(b.r1, v.x());
    b.z0 = std::min(b.z0, v.y());
    b.z1 = std::max(b.z1, v.y());
  }
  return b;
}

// Crossing-number test; points on the boundary are not strictly inside.
bool Polygon::contains(const Point& p) const {
  bool inside = false;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = vertices[i];
    const Point& b = vertices[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double r = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < r) inside = !inside;
    }
  }
  return inside;
}

Polygon Polygon::rectangle(const Box& b) {
  Polygon p;
  p.vertices = {Point(b.r0, b.z0), Point(b.r1, b.z0), Point(b.r1, b.z1), Point(b.r0, b.z1)};
  return p;
}

// An arc of included angle theta through chord ab: radius R = |ab| / (2 sin(theta/2)), centre on
// the perpendicular bisector at distance |ab| / (2 tan(theta/2)) to the left of a->b for theta > 0.
std::vector<Point> discretise_arc(const Point& a, const Point& b, double angle,
                                  double max_segment_angle) {
  std::vector<Point> pts;
  if (std::abs(angle) < 1e-12) return pts;
  const Point chord = b - a;
  const double len = chord.norm();
  const Point mid = 0.5 * (a + b);
  const Point left(-chord.y() / len, chord.x() / len);
  const double d = len / (2.0 * std::tan(angle / 2.0));
  const Point centre = mid + d * left;
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / max_segment_angle - 1e-9)));
  const Point ra = a - centre;
  const double a0 = std::atan2(ra.y(), ra.x());
  const double R = ra.norm();
  for (int k = 1; k < n; ++k) {
    const double t = a0 + angle * k / n;
    pts.emplace_back(centre.x() + R * std::cos(t), centre.y() + R * std::sin(t));
  }
  return pts;
}

}  // namespace vca::mesh
