# vca_mesh: problem description, case files, CVCA geometry, CGAL meshing, VTU output.
# CGAL stays PRIVATE here: it adds -frounding-math to whatever links it (NOTES-deps.md).
find_package(CGAL REQUIRED)

# The material library is compiled in from cases/materials/ so that the binary needs no data path.
set(VCA_MATERIALS_DIR ${PROJECT_SOURCE_DIR}/cases/materials)
file(READ ${VCA_MATERIALS_DIR}/library.toml VCA_MATERIAL_LIBRARY_TOML)
file(READ ${VCA_MATERIALS_DIR}/steel_1010_bh.csv VCA_STEEL_1010_CSV)
configure_file(src/material_library_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/material_library_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${VCA_MATERIALS_DIR}/library.toml ${VCA_MATERIALS_DIR}/steel_1010_bh.csv)

vca_add_module(mesh
  SOURCES src/geometry.cpp src/tri_mesh.cpp src/material_spec.cpp src/problem.cpp
          src/cvca.cpp src/region_checks.cpp src/case_file.cpp src/materials.cpp src/mesher.cpp src/vtu.cpp src/region_measure.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/material_library_data.cpp
  PUBLIC_DEPS vca::common
  PRIVATE_DEPS CGAL::CGAL)
