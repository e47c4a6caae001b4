# vca_solver: nonlinear axisymmetric magnetostatic FE solver (P1/P2 Lagrange, Newton, CHOLMOD).
# CHOLMOD stays PRIVATE here (only src/sparse_cholesky.cpp includes cholmod.h). Debian 12 ships no
# CMake config or .pc for SuiteSparse 5.12 (NOTES-deps.md), hence the imported target below.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
if(NOT TARGET SuiteSparse::cholmod)
  add_library(SuiteSparse::cholmod UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::cholmod PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SUITESPARSE_CONFIG_LIBRARY}")
endif()

vca_add_module(solver
  SOURCES src/quadrature.cpp src/shape.cpp src/bh_curve.cpp src/material_law.cpp
          src/element_geometry.cpp src/element_kernels.cpp src/coil_quadrature.cpp
          src/sparse_cholesky.cpp src/blas_info.cpp src/newton.cpp src/dof_map.cpp
          src/assembler.cpp src/magnetostatic_solver.cpp src/field.cpp src/solver_options.cpp
          src/shell_map.cpp
  PUBLIC_DEPS vca::mesh Eigen3::Eigen
  PRIVATE_DEPS SuiteSparse::cholmod ${CMAKE_DL_LIBS})
