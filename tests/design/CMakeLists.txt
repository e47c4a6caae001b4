# tests for design: the analytic circuit, hypervolume, non-dominated sorting, NSGA-II validation
# (ZDT1-3, BNH, SRN), the CVCA problem against its exact front, settings, outputs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # stb_image decodes pareto.png in the test
vca_add_gtest(test_design
  SOURCES test_hypervolume.cpp test_nondominated.cpp test_variation.cpp test_nsga2.cpp
          test_circuit.cpp test_cvca_problem.cpp test_candidate.cpp
          test_optimize.cpp test_candidate_geometry.cpp test_pareto_csv.cpp test_front_polish.cpp test_verdict_bytes.cpp
  DEPS vca::design vca::casefile PkgConfig::STB nlohmann_json::nlohmann_json)

# vca verify (issue 12): FEA screening sweeps of constructed candidates (~10 s): label case.
vca_add_gtest(test_verify SOURCES test_verify.cpp DEPS vca::design vca::casefile vca::test_support LABEL case)

# vca refine (issue 17): space mapping with a stand-in fine model, the correction, the iron volume.
vca_add_gtest(test_refine SOURCES test_refine.cpp DEPS vca::design vca::casefile vca::test_support)
# Stator sizing by FEA on the paper design against a coarse grid (~1-2 min): label slow.
vca_add_gtest(test_stator_sizing SOURCES test_stator_sizing.cpp DEPS vca::design vca::casefile vca::test_support LABEL slow)
