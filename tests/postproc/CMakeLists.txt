# Post-processing tests (issue 4): label unit (fast, also run under ASan+UBSan) unless stated.
vca_add_gtest(test_postproc
  SOURCES test_force.cpp test_inductance.cpp test_saturation.cpp test_nodal.cpp test_sweep.cpp test_solve_at.cpp
          test_sweep_plots.cpp test_error_estimate.cpp test_probe.cpp test_body_force.cpp test_moving_sweep.cpp
  DEPS vca::postproc vca::casefile vca::test_support vca::raster nlohmann_json::nlohmann_json)
vca_add_gtest(test_postproc_slow
  SOURCES test_convergence.cpp
  DEPS vca::postproc vca::casefile vca::test_support
  LABEL slow)

