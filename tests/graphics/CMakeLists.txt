# Tests of graphics/: vca_raster, vca_plot, vca_render (label unit, also run under ASan+UBSan).

# vca_raster: ticks, PNG round trip, font metrics and glyph placement at known pixels, coverage
# of strokes and marks. stb_truetype is linked here only as the reference for glyph boxes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
vca_add_gtest(test_raster
  SOURCES test_ticks.cpp test_png.cpp test_font.cpp test_draw.cpp
  DEPS vca::raster PkgConfig::STB)

# vca_plot: charts at known pixels (lines, dashes, markers, legend, ranges, panels, text).
vca_add_gtest(test_plot SOURCES test_chart.cpp DEPS vca::plot)

# Rendering (issue 5): vca_render. demo_field.cpp (bench/) is the analytic demo field, checked
# here too because the example images in docs/ are made from it.
find_package(Boost 1.74 REQUIRED)
vca_add_gtest(test_render
  SOURCES test_render_tessellate.cpp test_render_colormap.cpp test_render_images.cpp
          test_render_saturation.cpp test_render_demo_field.cpp test_render_series.cpp test_render_lazy.cpp lsan_osmesa.cpp
          ${PROJECT_SOURCE_DIR}/bench/demo_field.cpp
  DEPS vca::render vca::mesh vca::common Boost::headers)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/bench)
