# Case files (vca_casefile): every section's reader, strictness, errors with file/key/line. The
# readers' private header (casefile/src) is visible here so that one section can be read alone.
vca_add_gtest(test_casefile
  SOURCES test_toml_reader.cpp test_case_file.cpp test_solver_options.cpp test_postproc_options.cpp test_design_settings.cpp
          test_dynamics_inputs.cpp test_hostile_inputs.cpp test_refine_options.cpp
  DEPS vca::casefile vca::plot tomlplusplus::tomlplusplus)
target_include_directories(test_casefile PRIVATE ${PROJECT_SOURCE_DIR}/casefile/src ${PROJECT_SOURCE_DIR}/tests/mesh)
