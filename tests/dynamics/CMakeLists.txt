# Tests of the time-domain model (issue 7). Everything here runs in a few seconds.
vca_add_gtest(test_dynamics
  SOURCES test_rodas.cpp
  DEPS vca::dynamics)
