# vca_mesh: problem description (Model, Problem), CVCA geometry, CGAL meshing, VTU output.
# CGAL stays PRIVATE here: it adds -frounding-math to whatever links it (NOTES-deps.md).
find_package(CGAL REQUIRED)

vca_add_module(mesh
  SOURCES src/geometry.cpp src/tri_mesh.cpp src/material_spec.cpp src/problem.cpp
          src/cvca.cpp src/region_checks.cpp src/model.cpp src/mesher.cpp src/mesh_bounds.cpp src/vtu.cpp src/region_measure.cpp
  PUBLIC_DEPS vca::common
  PRIVATE_DEPS CGAL::CGAL)
