# vca_mesh: problem description, case files, CVCA geometry, CGAL meshing, VTU output.
# CGAL stays PRIVATE here: it adds -frounding-math to whatever links it (NOTES-deps.md).
find_package(CGAL REQUIRED)

# The material library is compiled in from cases/materials/ so that the binary needs no data path.

vca_add_module(mesh
  SOURCES src/geometry.cpp src/tri_mesh.cpp src/material_spec.cpp src/problem.cpp
          src/cvca.cpp

  PUBLIC_DEPS vca::common
  PRIVATE_DEPS CGAL::CGAL)
