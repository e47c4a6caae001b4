# vca_design: the paper's analytic CVCA magnetic circuit (section 2.1), its multi-objective
# optimisation by NSGA-II (section 2.2), hypervolume, selection, stator sizing and the outputs of
# `vca optimize` (pareto.csv, optimize.json, pareto.png), front polishing with NLopt (private).
# docs/theory.md section 5.
vca_add_module(design
  SOURCES src/nondominated.cpp src/hypervolume.cpp src/variation.cpp src/nsga2.cpp
          src/test_problems.cpp
          src/circuit.cpp src/cvca_problem.cpp src/cvca_front.cpp src/paper_check.cpp
          src/front_polish.cpp src/candidate.cpp src/candidate_geometry.cpp src/optimize.cpp
          src/pareto_csv.cpp src/verify.cpp src/verdict_bytes.cpp src/verify_report.cpp
          src/model_correction.cpp src/stator_sizing.cpp src/space_mapping.cpp src/refine.cpp
  PUBLIC_DEPS vca::mesh vca::postproc
  PRIVATE_DEPS vca::plot NLopt::nlopt nlohmann_json::nlohmann_json)
