# tests for uncertainty (issue 18): the Latin hypercube and the normal quantile, the statistics,
# the built actuator of a sample; a study with a known answer (linear iron, 3 positions: ~1.5 s).
vca_add_gtest(test_uncertainty SOURCES test_sampler.cpp test_statistics.cpp test_perturb.cpp
              DEPS vca::uncertainty vca::casefile vca::test_support)
vca_add_gtest(test_tolerance SOURCES test_tolerance.cpp DEPS vca::uncertainty vca::casefile vca::test_support)
