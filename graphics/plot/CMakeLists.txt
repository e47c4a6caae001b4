# vca_plot: 2-D charts (line and scatter panels with legend) on vca_raster; used by design
# (pareto.png) and dynamics (position.png, ..., fit.png).
vca_add_module(plot
  SOURCES src/chart.cpp
  PUBLIC_DEPS vca::raster)
