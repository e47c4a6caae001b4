#include "mesh_report.hpp"

#include <vca/common/units.hpp>
#include <vca/mesh/region_measure.hpp>

namespace vca::app {

nlohmann::ordered_json mesh_report(const casefile::Case& c, const mesh::Problem& pb, const mesh::TriMesh& m,
                                   const mesh::MeshStats& stats, double x) {
  nlohmann::ordered_json j;
  j["case"] = c.model.name;
  j["x_mm"] = x / common::units::mm;
  j["triangles"] = stats.triangles;
  j["nodes"] = stats.nodes;
  j["vertices"] = stats.vertices;
  j["element_order"] = m.order;
  j["min_angle_deg"] = stats.min_angle_deg;
  j["mesh_seconds"] = stats.seconds;
  const auto measures = mesh::measure_regions(m);
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < m.regions.size(); ++k) {
    nlohmann::ordered_json r;
    r["name"] = m.regions[k].name;
    r["material"] = m.regions[k].material;
    r["triangles"] = measures[k].triangles;
    r["area_mm2"] = measures[k].area / common::units::mm2;
    r["volume_mm3"] = measures[k].volume / common::units::mm3;
    if (k < pb.regions.size()) {
      // The exact value of the described polygon, for comparison (equal for straight edges).
      r["exact_area_mm2"] = pb.regions[k].boundary.signed_area() / common::units::mm2;
      r["exact_volume_mm3"] = 2 * std::numbers::pi * pb.regions[k].boundary.moment_r() / common::units::mm3;
    }
    regions.push_back(r);
  }
  j["regions"] = regions;
  return j;
}

}  // namespace vca::app
