// VTK XML UnstructuredGrid writer (ASCII). Cell types: 5 = VTK_TRIANGLE, 22 = VTK_QUADRATIC_TRIANGLE
// (node order v0 v1 v2 m01 m12 m20, which is TriMesh's tri6 order).
#include <vca/mesh/vtu.hpp>

#include <vca/common/units.hpp>

#include <stdexcept>

#include <fmt/format.h>

namespace vca::mesh {

namespace {
void write_field(std::ostream& out, const VtuField& f) {
  out << fmt::format("        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
                     f.name, f.components);
  for (std::size_t i = 0; i < f.values.size(); ++i)
    out << fmt::format("{:.9g}", f.values[i]) << ((i + 1) % 6 == 0 ? "\n" : " ");
  out << "\n        </DataArray>\n";
}
}  // namespace

void write_vtu(std::ostream& out, const TriMesh& mesh, const std::vector<VtuField>& point_fields,
               const std::vector<VtuField>& cell_fields) {
  const std::size_t np = mesh.nodes.size(), nc = mesh.tri.size();
  for (const auto& f : point_fields)
    if (f.values.size() != np * static_cast<std::size_t>(f.components))
      throw std::invalid_argument(fmt::format("vtu point field '{}' has {} values for {} nodes", f.name, f.values.size(), np));
  for (const auto& f : cell_fields)
    if (f.values.size() != nc * static_cast<std::size_t>(f.components))
      throw std::invalid_argument(fmt::format("vtu cell field '{}' has {} values for {} cells", f.name, f.values.size(), nc));
  const bool quad = mesh.order == 2;
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n";
  out << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", np, nc);
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  // Coordinates in millimetres: r -> x, z -> y (ParaView shows the r-z half plane as users draw it).
  for (const auto& p : mesh.nodes) out << fmt::format("{:.9g} {:.9g} 0\n", p.x() / common::units::mm, p.y() / common::units::mm);
  out << "        </DataArray>\n      </Points>\n      <Cells>\n";
  out << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < nc; ++t) {
    if (quad) {
      const auto v = mesh.tri6(t);
      out << fmt::format("{} {} {} {} {} {}\n", v[0], v[1], v[2], v[3], v[4], v[5]);
    } else {
      out << fmt::format("{} {} {}\n", mesh.tri[t][0], mesh.tri[t][1], mesh.tri[t][2]);
    }
  }
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < nc; ++t) out << (t + 1) * (quad ? 6 : 3) << ((t + 1) % 12 == 0 ? "\n" : " ");
  out << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < nc; ++t) out << (quad ? 22 : 5) << ((t + 1) % 24 == 0 ? "\n" : " ");
  out << "\n        </DataArray>\n      </Cells>\n";
  if (!point_fields.empty()) {
    out << "      <PointData>\n";
    for (const auto& f : point_fields) write_field(out, f);
    out << "      </PointData>\n";
  }
  out << "      <CellData Scalars=\"region\">\n";
  out << "        <DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
  for (std::size_t t = 0; t < nc; ++t) out << mesh.tri_region[t] << ((t + 1) % 24 == 0 ? "\n" : " ");
  out << "\n        </DataArray>\n";
  for (const auto& f : cell_fields) write_field(out, f);
  out << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace vca::mesh
