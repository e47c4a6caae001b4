# vca_render: off-screen images of the flux density and of iron saturation (issue 5).
# OSMesa is software OpenGL (llvmpipe): no GPU, no display. Link OSMesa ONLY: adding -lGL or
# OpenGL::GL sends gl* calls to glvnd and gives a blank image without an error (NOTES-deps.md).
# Image, text (DejaVu Sans, fonts-dejavu-core), PNG and ticks come from vca_raster.
#
# OSMesa pulls in LLVM, z3 and ICU (~40 MiB mapped, ~0.1 s of relocation at start-up), so it is
# not linked into anything: every gl*/OSMesa call is in the MODULE library vca_render_gl
# (src/osmesa_device.cpp), which vca_render loads with dlopen on the first frame
# (src/gl_context.cpp: $VCA_RENDER_GL_MODULE, next to the executable, ../lib/vca/ from it, the
# build tree). Commands that draw nothing never map it (docs/performance.md, "Start-up").
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(vca_render_gl MODULE src/osmesa_device.cpp)
target_include_directories(vca_render_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                 $<TARGET_PROPERTY:vca_raster,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(vca_render_gl PRIVATE PkgConfig::OSMESA)
# Only vca_render_gl_create_device is exported; no vca symbol may be left to resolve at load
# time (the module uses headers and OSMesa only). The sanitizer runtimes resolve from the executable.
set_target_properties(vca_render_gl PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(NOT VCA_SANITIZE)
  target_link_options(vca_render_gl PRIVATE -Wl,--no-undefined)
endif()
vca_set_warnings(vca_render_gl)
install(TARGETS vca_render_gl LIBRARY DESTINATION lib/vca)

vca_add_module(render
  SOURCES src/colormap.cpp src/viridis_data.cpp src/gl_context.cpp
          src/tessellate.cpp src/layout.cpp src/canvas.cpp src/plot_common.cpp src/flux_density_plot.cpp
          src/saturation_plot.cpp src/renderer.cpp src/series.cpp
  PUBLIC_DEPS vca::mesh vca::raster
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
target_compile_definitions(vca_render PRIVATE VCA_RENDER_GL_BUILD_PATH="$<TARGET_FILE:vca_render_gl>")
# Whatever links vca_render gets the module built too (it is loaded, not linked).
add_dependencies(vca_render vca_render_gl)
