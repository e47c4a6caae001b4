# vca_dynamics: the time-domain multi-physics actuator model of the paper's section 5 (servo
# amplifier, coil, mover with end stops, coil temperature, digital lead controller), its RODAS
# integrator, step metrics, G(s) identification (NLopt, private) and PNG line plots (vca_plot).

vca_add_module(dynamics
  SOURCES src/pchip.cpp src/flux_map.cpp src/tables.cpp src/thermal.cpp src/amplifier.cpp src/signal.cpp
          src/params.cpp src/model.cpp src/controller.cpp src/simulate.cpp src/metrics.cpp
          src/report.cpp src/identify.cpp
  PUBLIC_DEPS vca::common vca::mesh
  PRIVATE_DEPS vca::plot NLopt::nlopt nlohmann_json::nlohmann_json)
