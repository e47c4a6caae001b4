# tests for design: the analytic circuit, hypervolume, non-dominated sorting, NSGA-II validation
# (ZDT1-3, BNH, SRN), the CVCA problem against its exact front, settings, outputs.
vca_add_gtest(test_design
  SOURCES test_hypervolume.cpp test_nondominated.cpp test_variation.cpp test_nsga2.cpp
          test_circuit.cpp
  DEPS vca::design)
