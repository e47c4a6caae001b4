# vca_render: off-screen images of the flux density and of iron saturation (issue 5).
# OSMesa is software OpenGL (llvmpipe): no GPU, no display. Link OSMesa ONLY: adding -lGL or
# OpenGL::GL sends gl* calls to glvnd and gives a blank image without an error (NOTES-deps.md).
# Image, text (DejaVu Sans, fonts-dejavu-core), PNG and ticks come from vca_raster.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

vca_add_module(render
  SOURCES src/colormap.cpp src/viridis_data.cpp src/gl_context.cpp
          src/tessellate.cpp src/layout.cpp src/canvas.cpp src/plot_common.cpp src/flux_density_plot.cpp
          src/saturation_plot.cpp src/renderer.cpp src/series.cpp
  PUBLIC_DEPS vca::mesh vca::raster
  PRIVATE_DEPS PkgConfig::OSMESA)
