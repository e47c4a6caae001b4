#pragma once
// Piecewise-linear refinement of P1/P2 triangle meshes for drawing, contours of nodal fields and
// region outlines. Pure geometry on a TriMesh: no OpenGL here (docs/theory.md section 4).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <vca/mesh/tri_mesh.hpp>

namespace vca::render {

/// Mesh edges (of the vertex triangles), each with its one or two adjacent triangles.
struct EdgeTable {
  std::vector<std::array<int, 2>> v;     ///< vertex ids, v[0] < v[1]
  std::vector<std::array<int, 2>> tri;   ///< adjacent triangles, tri[1] = -1 on the boundary
  std::vector<int> mid;                  ///< mid-node id (order 2), else -1
  std::vector<std::array<int, 3>> of_tri;  ///< of_tri[t][k]: edge of local edge k (v_k -> v_{k+1})
};
/// Throws std::invalid_argument if an edge has more than two triangles or ids are out of range.
EdgeTable build_edges(const mesh::TriMesh& mesh);

/// A conforming piecewise-linear refinement of the mesh (T-rendering, docs/theory.md (T4.1)).
/// Triangle t is cut into level(t)^2 sub-triangles on the barycentric lattice of step 1/level(t);
/// positions and fields are interpolated with the element's own shape functions (P1 linear, P2
/// quadratic and isoparametric). Levels are powers of two; an edge takes the larger level of its
/// two triangles and the coarser triangle fans its sub-triangles on that edge to the finer edge
/// points, so neighbouring triangles share every vertex on their common edge (no cracks).
struct Tessellation {
  std::vector<mesh::Point> points;          ///< (r, z) [m]
  std::vector<std::vector<double>> values;  ///< values[f][i]: field f at point i
  std::vector<std::array<int, 3>> tri;      ///< sub-triangles, counter-clockwise
  std::vector<int> parent;                  ///< mesh triangle of each sub-triangle
  /// Barycentric (l1, l2) of each sub-triangle vertex in its parent (only if requested): to
  /// evaluate element-wise (discontinuous) fields on the sub-triangles.
  std::vector<std::array<std::array<float, 2>, 3>> bary;
};

/// @param fields  nodal fields, each of size mesh.nodes.size()
/// @param level   level per mesh triangle: a power of two >= 1, or 0 to skip the triangle.
///                Order-1 fields are linear per triangle, so level 1 is already exact for them.
/// @param with_bary fill Tessellation::bary
Tessellation tessellate(const mesh::TriMesh& mesh, const EdgeTable& edges,
                        const std::vector<std::span<const double>>& fields,
                        const std::vector<int>& level, bool with_bary = false);

/// Element-wise field: value k of triangle t at index t * n + k, n = 3 (P1) or 6 (P2, local order
/// v0 v1 v2 m01 m12 m20 of TriMesh::tri6), interpolated with the element's shape functions (T4.1)
/// at barycentric (l1, l2). Discontinuous across elements (e.g. |B| recovered per region).
double element_value(std::span<const double> values, int order, std::size_t t, float l1, float l2);

/// A straight piece of a contour or outline [m].
struct Segment {
  mesh::Point a, b;
};

/// Level set {f = c} of the piecewise-linear field @p field of @p tess, for each c in @p levels
/// (marching triangles; a vertex counts as above c when f > c, so a contour through a vertex
/// is drawn once). Returns one list of segments per level.
std::vector<std::vector<Segment>> contour_segments(const Tessellation& tess, int field,
                                                   const std::vector<double>& levels);

/// The part of triangle (p, f) where the linear interpolant of f is >= c: 0, 3 or 4 points
/// (a convex polygon, counter-clockwise if the triangle is).
std::vector<mesh::Point> clip_above(const std::array<mesh::Point, 3>& p,
                                    const std::array<double, 3>& f, double c);

/// Region outlines: every edge between triangles of different regions and every edge on the
/// boundary of the meshed domain except the symmetry axis r = 0, as polylines through the P2 edge geometry (straight pieces
/// at parameter steps 1/8 along curved edges, one piece along straight ones).
/// @param keep per-triangle mask (empty = all)
/// @param hidden per-region mask (empty = none): no edge of a triangle of such a region is drawn
std::vector<Segment> region_outlines(const mesh::TriMesh& mesh, const EdgeTable& edges,
                                     const std::vector<char>& keep = {}, const std::vector<char>& hidden = {});

}  // namespace vca::render
