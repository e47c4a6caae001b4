# vca_render: off-screen images of the flux density and of iron saturation (issue 5).
# OSMesa is software OpenGL (llvmpipe): no GPU, no display. Link OSMesa ONLY: adding -lGL or
# OpenGL::GL sends gl* calls to glvnd and gives a blank image without an error (NOTES-deps.md).
# stb: Debian ships a compiled libstb, so no STB_*_IMPLEMENTATION anywhere.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)

vca_add_module(render
  SOURCES src/colormap.cpp src/viridis_data.cpp src/png_io.cpp src/font.cpp src/gl_context.cpp
          src/tessellate.cpp src/layout.cpp src/canvas.cpp src/plot_common.cpp src/flux_density_plot.cpp
          src/saturation_plot.cpp src/renderer.cpp
  PUBLIC_DEPS vca::mesh
  PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::STB PNG::PNG)
# The Debian font the labels use (fonts-dejavu-core, scripts/install-deps).
target_compile_definitions(vca_render PRIVATE
  VCA_FONT_REGULAR="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
  VCA_FONT_BOLD="/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf")
