# Post-processing tests (issue 4): label unit (fast, also run under ASan+UBSan) unless stated.
vca_add_gtest(test_postproc
  SOURCES test_force.cpp test_inductance.cpp test_saturation.cpp test_nodal.cpp test_sweep.cpp test_solve_at.cpp
  DEPS vca::postproc vca::casefile vca::test_support nlohmann_json::nlohmann_json)
vca_add_gtest(test_postproc_slow
  SOURCES test_convergence.cpp
  DEPS vca::postproc vca::casefile vca::test_support
  LABEL slow)

# Rendering (issue 5): vca_render. demo_field.cpp (bench/) is the analytic demo field, checked
# here too because the example images in docs/ are made from it.
find_package(Boost 1.74 REQUIRED)
vca_add_gtest(test_render
  SOURCES test_render_tessellate.cpp test_render_colormap.cpp test_render_images.cpp
          test_render_saturation.cpp test_render_demo_field.cpp test_render_series.cpp lsan_osmesa.cpp
          ${PROJECT_SOURCE_DIR}/bench/demo_field.cpp
  DEPS vca::render vca::mesh vca::common Boost::headers)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/bench)
