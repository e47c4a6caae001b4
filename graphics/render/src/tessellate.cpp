#include <vca/render/tessellate.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vca::render {

using mesh::Point;

EdgeTable build_edges(const mesh::TriMesh& mesh) {
  const std::size_t nt = mesh.num_triangles();
  const bool p2 = mesh.order == 2;
  if (p2 && mesh.tri_mid.size() != nt) throw std::invalid_argument("render: order-2 mesh without mid-nodes");
  struct Item {
    int a, b, t, k;
  };
  std::vector<Item> items;
  items.reserve(3 * nt);
  const int nn = static_cast<int>(mesh.nodes.size());
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.tri[t][k], b = mesh.tri[t][(k + 1) % 3];
      if (a < 0 || b < 0 || a >= nn || b >= nn || a == b)
        throw std::invalid_argument("render: triangle " + std::to_string(t) + " has an invalid vertex id");
      items.push_back({std::min(a, b), std::max(a, b), static_cast<int>(t), k});
    }
  std::sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.t < y.t;
  });
  EdgeTable e;
  e.of_tri.assign(nt, {-1, -1, -1});
  for (std::size_t i = 0; i < items.size();) {
    std::size_t j = i + 1;
    while (j < items.size() && items[j].a == items[i].a && items[j].b == items[i].b) ++j;
    if (j - i > 2)
      throw std::invalid_argument("render: mesh edge (" + std::to_string(items[i].a) + ", " +
                                  std::to_string(items[i].b) + ") has more than two triangles");
    const int id = static_cast<int>(e.v.size());
    e.v.push_back({items[i].a, items[i].b});
    e.tri.push_back({items[i].t, j - i == 2 ? items[i + 1].t : -1});
    e.mid.push_back(p2 ? mesh.tri_mid[items[i].t][items[i].k] : -1);
    for (std::size_t q = i; q < j; ++q) e.of_tri[items[q].t][items[q].k] = id;
    i = j;
  }
  return e;
}

namespace {

// Shape functions in barycentric coordinates (l0, l1, l2) (docs/theory.md (T4.1)):
//   P1: N_k = l_k.  P2 (nodes v0 v1 v2 m01 m12 m20): N_k = l_k (2 l_k - 1) at the vertices,
//   4 l0 l1, 4 l1 l2, 4 l2 l0 at the mid-nodes. Positions use the same functions (isoparametric).
struct Evaluator {
  const mesh::TriMesh& mesh;
  const std::vector<std::span<const double>>& fields;
  bool p2;

  void at_triangle(std::size_t t, double l1, double l2, Point& x, std::vector<double>& v) const {
    const double l0 = 1.0 - l1 - l2;
    std::array<double, 6> N{};
    std::array<int, 6> id{};
    int n = 3;
    if (p2) {
      N = {l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), 4 * l0 * l1, 4 * l1 * l2, 4 * l2 * l0};
      id = mesh.tri6(t);
      n = 6;
    } else {
      N = {l0, l1, l2, 0, 0, 0};
      id = {mesh.tri[t][0], mesh.tri[t][1], mesh.tri[t][2], 0, 0, 0};
    }
    combine(N, id, n, x, v);
  }
  // Point at parameter s from node a to node b (mid-node m if P2), the edge's own formula, so
  // both triangles of the edge get bit-identical points.
  void at_edge(int a, int b, int m, double s, Point& x, std::vector<double>& v) const {
    std::array<double, 6> N{};
    std::array<int, 6> id{};
    int n = 2;
    if (p2) {
      N = {(1 - s) * (1 - 2 * s), s * (2 * s - 1), 4 * s * (1 - s), 0, 0, 0};
      id = {a, b, m, 0, 0, 0};
      n = 3;
    } else {
      N = {1 - s, s, 0, 0, 0, 0};
      id = {a, b, 0, 0, 0, 0};
    }
    combine(N, id, n, x, v);
  }
  void combine(const std::array<double, 6>& N, const std::array<int, 6>& id, int n, Point& x,
               std::vector<double>& v) const {
    x.setZero();
    for (int k = 0; k < n; ++k) x += N[k] * mesh.nodes[id[k]];
    for (std::size_t f = 0; f < fields.size(); ++f) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += N[k] * fields[f][id[k]];
      v[f] = s;
    }
  }
};

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

}  // namespace

Tessellation tessellate(const mesh::TriMesh& mesh, const EdgeTable& edges,
                        const std::vector<std::span<const double>>& fields, const std::vector<int>& level,
                        bool with_bary) {
  const std::size_t nt = mesh.num_triangles();
  if (level.size() != nt) throw std::invalid_argument("render: one subdivision level per triangle needed");
  for (const auto& f : fields)
    if (f.size() != mesh.nodes.size())
      throw std::invalid_argument("render: a nodal field has " + std::to_string(f.size()) +
                                  " values for " + std::to_string(mesh.nodes.size()) + " nodes");
  for (int n : level)
    if (n != 0 && !power_of_two(n)) throw std::invalid_argument("render: subdivision levels must be powers of two");
  const Evaluator ev{mesh, fields, mesh.order == 2};

  Tessellation out;
  out.values.assign(fields.size(), {});
  std::vector<double> val(fields.size());
  auto add_point = [&](const Point& x) {
    out.points.push_back(x);
    for (std::size_t f = 0; f < fields.size(); ++f) out.values[f].push_back(val[f]);
    return static_cast<int>(out.points.size()) - 1;
  };

  // Corners: the vertices of kept triangles.
  std::vector<int> corner(mesh.nodes.size(), -1);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!level[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.tri[t][k];
      if (corner[v] >= 0) continue;
      for (std::size_t f = 0; f < fields.size(); ++f) val[f] = fields[f][v];
      corner[v] = add_point(mesh.nodes[v]);
    }
  }
  // Edge points: an edge takes the finer level of its kept triangles; its le - 1 interior points
  // run from the lower vertex id v[0] to v[1].
  const std::size_t ne = edges.v.size();
  std::vector<int> edge_level(ne, 0), edge_base(ne, -1);
  for (std::size_t e = 0; e < ne; ++e) {
    for (int t : edges.tri[e])
      if (t >= 0) edge_level[e] = std::max(edge_level[e], level[t]);
    if (edge_level[e] < 2) continue;
    edge_base[e] = static_cast<int>(out.points.size());
    Point x;
    for (int s = 1; s < edge_level[e]; ++s) {
      ev.at_edge(edges.v[e][0], edges.v[e][1], edges.mid[e], static_cast<double>(s) / edge_level[e], x, val);
      add_point(x);
    }
  }
  // Capacity up front (each push_back doubling would touch twice the memory).
  {
    std::size_t pts = out.points.size(), tris = 0;
    for (std::size_t t = 0; t < nt; ++t) {
      const auto n = static_cast<std::size_t>(level[t]);
      if (!n) continue;
      pts += (n > 1 ? (n - 1) * (n - 2) / 2 : 0) + 1;  // interior points, one fan centre at most
      tris += n * n + 3 * static_cast<std::size_t>(std::max(0, 16 / level[t]));
    }
    out.points.reserve(pts);
    for (auto& v : out.values) v.reserve(pts);
    out.tri.reserve(tris);
    out.parent.reserve(tris);
    if (with_bary) out.bary.reserve(tris);
  }
  // Point of edge e at canonical step s in [0, le]: a corner at both ends.
  auto edge_point = [&](std::size_t e, int s) {
    if (s == 0) return corner[edges.v[e][0]];
    if (s == edge_level[e]) return corner[edges.v[e][1]];
    return edge_base[e] + s - 1;
  };

  using Bary = std::array<float, 2>;  // (l1, l2) in the parent triangle
  std::vector<int> lattice;
  std::vector<int> poly;
  std::vector<Bary> poly_b;
  for (std::size_t t = 0; t < nt; ++t) {
    const int n = level[t];
    if (!n) continue;
    const auto& tv = mesh.tri[t];
    // Canonical step on local edge k (from tv[k] to tv[k+1]) of the lattice step q in [0, n].
    auto step_on = [&](int k, int q) {
      const std::size_t e = static_cast<std::size_t>(edges.of_tri[t][k]);
      const int f = edge_level[e] / n;
      return tv[k] == edges.v[e][0] ? q * f : (n - q) * f;
    };
    // Lattice point (i, j) <-> barycentric (l1, l2) = (i/n, j/n).
    auto idx = [n](int i, int j) { return j * (n + 1) - j * (j - 1) / 2 + i; };
    lattice.assign(static_cast<std::size_t>((n + 1) * (n + 2) / 2), -1);
    Point x;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i) {
        int id;
        if (j == 0) id = edge_point(edges.of_tri[t][0], step_on(0, i));
        else if (i + j == n) id = edge_point(edges.of_tri[t][1], step_on(1, j));
        else if (i == 0) id = edge_point(edges.of_tri[t][2], step_on(2, n - j));
        else {
          ev.at_triangle(t, static_cast<double>(i) / n, static_cast<double>(j) / n, x, val);
          id = add_point(x);
        }
        lattice[idx(i, j)] = id;
      }
    auto emit = [&](int a, int b, int c, const Bary& ba, const Bary& bb, const Bary& bc) {
      out.tri.push_back({a, b, c});
      out.parent.push_back(static_cast<int>(t));
      if (with_bary) out.bary.push_back({ba, bb, bc});
    };
    auto lb = [n](int i, int j) { return Bary{static_cast<float>(i) / n, static_cast<float>(j) / n}; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + j < n; ++i) {
        // "Up" sub-triangle (i,j) (i+1,j) (i,j+1); its sub-edges may lie on the triangle's
        // edges 0 (j == 0), 1 (i + j + 1 == n) and 2 (i == 0).
        const std::array<std::array<int, 2>, 3> L = {{{i, j}, {i + 1, j}, {i, j + 1}}};
        const std::array<int, 3> on_edge = {j == 0 ? 0 : -1, i + j + 1 == n ? 1 : -1, i == 0 ? 2 : -1};
        poly.clear();
        poly_b.clear();
        int refined = 0;
        for (int s = 0; s < 3; ++s) {
          const auto& P = L[s];
          const auto& Q = L[(s + 1) % 3];
          poly.push_back(lattice[idx(P[0], P[1])]);
          poly_b.push_back(lb(P[0], P[1]));
          const int k = on_edge[s];
          if (k < 0) continue;
          const std::size_t e = static_cast<std::size_t>(edges.of_tri[t][k]);
          if (edge_level[e] == n) continue;
          // Lattice step along local edge k of P and Q, then the canonical steps between them.
          auto q_of = [&](const std::array<int, 2>& R) { return k == 0 ? R[0] : k == 1 ? R[1] : n - R[1]; };
          const int sp = step_on(k, q_of(P)), sq = step_on(k, q_of(Q));
          const int dir = sq > sp ? 1 : -1;
          const int le = edge_level[e];
          for (int c = sp + dir; c != sq; c += dir) {
            poly.push_back(edge_point(e, c));
            // Parameter along local edge k from tv[k], then barycentrics on that edge.
            const float u = static_cast<float>(tv[k] == edges.v[e][0] ? c : le - c) / static_cast<float>(le);
            poly_b.push_back(k == 0 ? Bary{u, 0.0f} : k == 1 ? Bary{1.0f - u, u} : Bary{0.0f, 1.0f - u});
          }
          ++refined;
        }
        const int a = lattice[idx(i, j)], b = lattice[idx(i + 1, j)], c = lattice[idx(i, j + 1)];
        if (refined == 0) {
          emit(a, b, c, lb(i, j), lb(i + 1, j), lb(i, j + 1));
        } else if (refined == 1) {
          // Fan from the vertex opposite the refined sub-edge.
          std::size_t apex = 0;
          for (int s = 0; s < 3; ++s)
            if (on_edge[s] >= 0 && edge_level[static_cast<std::size_t>(edges.of_tri[t][on_edge[s]])] != n)
              apex = static_cast<std::size_t>(std::find(poly.begin(), poly.end(), lattice[idx(L[(s + 2) % 3][0], L[(s + 2) % 3][1])]) - poly.begin());
          const std::size_t m = poly.size();
          for (std::size_t q = 1; q + 1 < m; ++q)
            emit(poly[apex], poly[(apex + q) % m], poly[(apex + q + 1) % m], poly_b[apex], poly_b[(apex + q) % m],
                 poly_b[(apex + q + 1) % m]);
        } else {
          // Fan from the sub-triangle's centroid (a point of its own).
          const double c1 = (3.0 * i + 1) / (3.0 * n), c2 = (3.0 * j + 1) / (3.0 * n);
          ev.at_triangle(t, c1, c2, x, val);
          const int centre = add_point(x);
          const Bary cb{static_cast<float>(c1), static_cast<float>(c2)};
          for (std::size_t q = 0; q < poly.size(); ++q)
            emit(centre, poly[q], poly[(q + 1) % poly.size()], cb, poly_b[q], poly_b[(q + 1) % poly.size()]);
        }
        // "Down" sub-triangle (i+1,j) (i+1,j+1) (i,j+1): interior, never on an edge.
        if (i + j + 1 < n) emit(b, lattice[idx(i + 1, j + 1)], c, lb(i + 1, j), lb(i + 1, j + 1), lb(i, j + 1));
      }
  }
  return out;
}

double element_value(std::span<const double> values, int order, std::size_t t, float l1f, float l2f) {
  const double l1 = l1f, l2 = l2f, l0 = 1.0 - l1 - l2;
  if (order == 2) {
    const double* v = values.data() + 6 * t;
    return v[0] * l0 * (2 * l0 - 1) + v[1] * l1 * (2 * l1 - 1) + v[2] * l2 * (2 * l2 - 1) + v[3] * 4 * l0 * l1 +
           v[4] * 4 * l1 * l2 + v[5] * 4 * l2 * l0;
  }
  const double* v = values.data() + 3 * t;
  return v[0] * l0 + v[1] * l1 + v[2] * l2;
}

std::vector<std::vector<Segment>> contour_segments(const Tessellation& tess, int field,
                                                   const std::vector<double>& levels) {
  std::vector<std::vector<Segment>> out(levels.size());
  if (!std::is_sorted(levels.begin(), levels.end()))
    throw std::invalid_argument("render: contour levels must be ascending");
  const auto& f = tess.values.at(static_cast<std::size_t>(field));
  // Crossing point on the edge (p, q), computed from the lower point id so that both triangles
  // of the edge produce the same point.
  auto cross = [&](int p, int q, double c) {
    if (p > q) std::swap(p, q);
    const double t = (c - f[p]) / (f[q] - f[p]);
    return Point(tess.points[p] + t * (tess.points[q] - tess.points[p]));
  };
  for (const auto& tr : tess.tri) {
    const double f0 = f[tr[0]], f1 = f[tr[1]], f2 = f[tr[2]];
    const double lo = std::min({f0, f1, f2}), hi = std::max({f0, f1, f2});
    // A vertex is "above" c when f > c: the triangle is cut iff lo <= c < hi.
    auto first = std::lower_bound(levels.begin(), levels.end(), lo);
    auto last = std::lower_bound(levels.begin(), levels.end(), hi);
    for (auto it = first; it != last; ++it) {
      const double c = *it;
      const bool a0 = f0 > c, a1 = f1 > c, a2 = f2 > c;
      std::array<Point, 2> pts;
      int n = 0;
      if (a0 != a1) pts[n++] = cross(tr[0], tr[1], c);
      if (a1 != a2) pts[n++] = cross(tr[1], tr[2], c);
      if (a2 != a0 && n < 2) pts[n++] = cross(tr[2], tr[0], c);
      if (n == 2) out[static_cast<std::size_t>(it - levels.begin())].push_back({pts[0], pts[1]});
    }
  }
  return out;
}

// Sutherland-Hodgman against the half-plane f >= c of the linear interpolant.
std::vector<Point> clip_above(const std::array<Point, 3>& p, const std::array<double, 3>& f, double c) {
  std::vector<Point> out;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const bool in_i = f[i] >= c, in_j = f[j] >= c;
    if (in_i) out.push_back(p[i]);
    if (in_i != in_j) {
      const double t = (c - f[i]) / (f[j] - f[i]);
      out.push_back(p[i] + t * (p[j] - p[i]));
    }
  }
  return out;
}

std::vector<Segment> region_outlines(const mesh::TriMesh& mesh, const EdgeTable& edges,
                                     const std::vector<char>& keep, const std::vector<char>& hidden) {
  std::vector<Segment> out;
  auto kept = [&](int t) { return t >= 0 && (keep.empty() || keep[static_cast<std::size_t>(t)]); };
  auto hide = [&](int t) {
    return t >= 0 && !hidden.empty() && hidden[static_cast<std::size_t>(mesh.tri_region[static_cast<std::size_t>(t)])];
  };
  for (std::size_t e = 0; e < edges.v.size(); ++e) {
    const int t0 = edges.tri[e][0], t1 = edges.tri[e][1];
    if (!kept(t0) && !kept(t1)) continue;
    if (hide(t0) || hide(t1)) continue;
    if (t1 >= 0 && mesh.tri_region[static_cast<std::size_t>(t0)] == mesh.tri_region[static_cast<std::size_t>(t1)]) continue;
    const Point& a = mesh.nodes[edges.v[e][0]];
    const Point& b = mesh.nodes[edges.v[e][1]];
    if (t1 < 0 && a.x() == 0.0 && b.x() == 0.0) continue;  // the symmetry axis is no outline
    const int m = edges.mid[e];
    const bool straight = m < 0 || (mesh.nodes[m] - 0.5 * (a + b)).norm() <= 1e-9 * (b - a).norm();
    if (straight) {
      out.push_back({a, b});
      continue;
    }
    // Curved P2 edge: x(s) = a (1-s)(1-2s) + b s(2s-1) + m 4s(1-s), eight straight pieces.
    auto at = [&](double s) { return Point((1 - s) * (1 - 2 * s) * a + s * (2 * s - 1) * b + 4 * s * (1 - s) * mesh.nodes[m]); };
    for (int k = 0; k < 8; ++k) out.push_back({at(k / 8.0), at((k + 1) / 8.0)});
  }
  return out;
}

}  // namespace vca::render
