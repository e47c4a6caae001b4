#pragma once
// The local mesh size h(p) [m] the mesher refines to, shared by the mesher (mesher.cpp) and the
// cost estimate made before meshing (mesh_bounds.cpp), so both use one definition:
//   h(p) = min( h_max, min over sources s of (h_s + grading * dist(p, box_s)) )
// with sources = every region (its own size or the global size), coil windows with a size of their
// own, and the refinement boxes. h is Lipschitz with constant `grading` below the cap h_max.
#include <algorithm>
#include <cmath>
#include <vector>

#include <vca/mesh/problem.hpp>

namespace vca::mesh::detail {

class SizeField {
 public:
  struct Source {
    Box box;
    double h;  ///< [m]
  };
  SizeField(std::vector<Source> sources, double h_max, double grading)
      : sources_(std::move(sources)), h_max_(h_max), grading_(grading) {}
  double operator()(double r, double z) const {
    double h = h_max_;
    for (const auto& s : sources_) {
      const double dr = std::max({s.box.r0 - r, 0.0, r - s.box.r1});
      const double dz = std::max({s.box.z0 - z, 0.0, z - s.box.z1});
      h = std::min(h, s.h + grading_ * std::sqrt(dr * dr + dz * dz));
    }
    return h;
  }
  double grading() const { return grading_; }
  const std::vector<Source>& sources() const { return sources_; }

 private:
  std::vector<Source> sources_;
  double h_max_, grading_;
};

/// The size field of @p pb's mesh controls (see the header comment).
inline SizeField make_size_field(const Problem& pb) {
  const MeshControls& mc = pb.mesh;
  std::vector<SizeField::Source> sources;
  for (const auto& r : pb.regions) {
    auto it = mc.region_size.find(r.name);
    sources.push_back({r.boundary.bounding_box(), it != mc.region_size.end() ? it->second : mc.size});
  }
  for (const auto& c : pb.coils) {
    if (!c.window) continue;
    auto it = mc.region_size.find(c.name);
    if (it != mc.region_size.end()) sources.push_back({*c.window, it->second});
  }
  for (const auto& f : mc.refine) sources.push_back({f.box, f.size});
  return SizeField(std::move(sources), mc.max_size, mc.grading);
}

}  // namespace vca::mesh::detail
