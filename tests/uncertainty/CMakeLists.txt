# tests for uncertainty (issue 18): the Latin hypercube and the normal quantile, the statistics,
# the built actuator of a sample (unit); a study with a known answer (FEA screening sweeps on
# linear iron, 3 positions: 2-4 s in Release, label case as test_verify, so that the Debug and
# sanitizer legs of CI, which run `unit`, do not solve it unoptimised).
vca_add_gtest(test_uncertainty SOURCES test_sampler.cpp test_statistics.cpp test_perturb.cpp
              DEPS vca::uncertainty vca::casefile vca::test_support)
vca_add_gtest(test_tolerance SOURCES test_tolerance.cpp DEPS vca::uncertainty vca::casefile vca::test_support LABEL case)
