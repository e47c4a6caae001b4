# vca_postproc (issue 4): force three ways, flux linkage, inductance, saturation, the K(x)/L(x)
# sweep. docs/theory.md section 3. The image libraries (raster, plot, render) are in graphics/.
vca_add_module(postproc
  SOURCES src/force.cpp src/field_sampler.cpp src/saturation.cpp
          src/nodal_field.cpp src/solve_at.cpp src/sweep.cpp src/sweep_row_bytes.cpp src/sweep_report.cpp src/sweep_plots.cpp
          src/flux_map_table.cpp src/error_estimate.cpp src/probe.cpp src/body_force.cpp src/moving_sweep.cpp
  PUBLIC_DEPS vca::solver
  PRIVATE_DEPS nlohmann_json::nlohmann_json vca::plot)  # vca_plot: the sweep charts (sweep_plots.cpp)
