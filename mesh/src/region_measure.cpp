#include <vca/mesh/region_measure.hpp>

namespace vca::mesh {

std::vector<RegionMeasure> measure_regions(const TriMesh& mesh) {
  std::vector<RegionMeasure> out(mesh.regions.size());
  for (std::size_t t = 0; t < mesh.tri.size(); ++t) {
    auto& m = out[static_cast<std::size_t>(mesh.tri_region[t])];
    const double a = mesh.area(t);
    m.triangles += 1;
    m.area += a;
    m.volume += mesh.volume(t);
  }
  return out;
}

}  // namespace vca::mesh
