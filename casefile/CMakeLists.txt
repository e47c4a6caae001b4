# vca_casefile: TOML case files (docs/case-format.md). The only reader of case files: load_case()
# reads every section and hands out the option structs of the libraries below it. toml++ stays
# PRIVATE here; the material library is compiled in from cases/materials/ so that the binary
# needs no data path.
set(VCA_MATERIALS_DIR ${PROJECT_SOURCE_DIR}/cases/materials)
file(READ ${VCA_MATERIALS_DIR}/library.toml VCA_MATERIAL_LIBRARY_TOML)
file(READ ${VCA_MATERIALS_DIR}/steel_1010_bh.csv VCA_STEEL_1010_CSV)
configure_file(src/material_library_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/material_library_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${VCA_MATERIALS_DIR}/library.toml ${VCA_MATERIALS_DIR}/steel_1010_bh.csv)

vca_add_module(casefile
  SOURCES src/toml_reader.cpp src/load_case.cpp src/read_problem.cpp src/read_materials.cpp
          src/read_solver.cpp src/read_postproc.cpp src/read_render.cpp src/read_design.cpp
          src/read_dynamics.cpp src/read_probes.cpp src/read_bodies.cpp src/overrides.cpp src/read_refine.cpp
          src/read_tolerance.cpp ${CMAKE_CURRENT_BINARY_DIR}/material_library_data.cpp
  PUBLIC_DEPS vca::mesh vca::solver vca::postproc vca::render vca::design vca::uncertainty vca::dynamics
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
