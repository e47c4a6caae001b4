#pragma once
// mesh.json: counts, quality and per-region area/volume (mm^2, mm^3).
#include <nlohmann/json.hpp>

#include <vca/casefile/case.hpp>
#include <vca/mesh/mesher.hpp>

namespace vca::app {
nlohmann::ordered_json mesh_report(const casefile::Case& c, const mesh::Problem& pb, const mesh::TriMesh& m,
                                   const mesh::MeshStats& stats, double x);
}  // namespace vca::app
