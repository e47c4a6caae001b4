# vca_postproc (issue 4): force three ways, flux linkage, inductance, saturation, the K(x)/L(x)
# sweep. docs/theory.md section 3.
vca_add_module(postproc
  SOURCES src/force.cpp src/field_sampler.cpp src/saturation.cpp
          src/nodal_field.cpp src/solve_at.cpp src/sweep.cpp src/sweep_report.cpp
  PUBLIC_DEPS vca::solver
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# vca_raster (Image, Font, PNG, ticks) and vca_plot (2-D charts): shared CPU raster pieces of
# render, design and dynamics. Self-contained in postproc/raster/ and postproc/plot/.
add_subdirectory(raster)
add_subdirectory(plot)

# vca_render (issue 5): off-screen PNG images of the field (on vca_raster); OSMesa stays private to
# it. Self-contained in postproc/render/.
add_subdirectory(render)
