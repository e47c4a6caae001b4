# vca_raster: ticks, PNG round trip, font metrics and glyph placement at known pixels, coverage
# of strokes and marks. stb_truetype is linked here only as the reference for glyph boxes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
vca_add_gtest(test_raster
  SOURCES test_ticks.cpp test_png.cpp test_font.cpp test_draw.cpp
  DEPS vca::raster PkgConfig::STB)
