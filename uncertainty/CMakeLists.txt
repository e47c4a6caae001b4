# vca_uncertainty: tolerance analysis of one design (`vca tolerance`, docs/theory.md 7): seeded
# Latin-hypercube samples of the [tolerance] deviations, the built actuator of each sample, its
# FEA verdict through design::verify_candidates, quantiles, yield, sensitivities (SRC, Spearman)
# and the outputs tolerance.csv, tolerance.json, histograms.png, tornado.png.
vca_add_module(uncertainty
  SOURCES src/tolerance_spec.cpp src/latin_hypercube.cpp src/perturb.cpp src/statistics.cpp
          src/tolerance.cpp src/tolerance_report.cpp src/tolerance_plots.cpp
  PUBLIC_DEPS vca::design
  PRIVATE_DEPS vca::plot nlohmann_json::nlohmann_json)
