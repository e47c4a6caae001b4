# Tests of the time-domain model (issue 7). Everything here runs in a few seconds.
vca_add_gtest(test_dynamics
  SOURCES test_rodas.cpp test_amplifier.cpp test_model.cpp test_closed_loop.cpp test_physics.cpp test_identify.cpp
          test_flux_map.cpp
  DEPS vca::dynamics vca::plot nlohmann_json::nlohmann_json)
# The map model on a real FEA sweep (issue 15): about 50 solves of the paper case, a few seconds.
vca_add_gtest(test_dynamics_fea
  SOURCES test_flux_map_fea.cpp
  DEPS vca::dynamics vca::postproc vca::casefile)
