# vca_raster: the CPU raster pieces the renderer and the charts share: RGBA8 Image, TrueType text
# (stb_truetype), PNG (libpng), anti-aliased strokes and marks, 1-2-5 ticks. stb and libpng stay
# private. stb: Debian ships a compiled libstb, so no STB_*_IMPLEMENTATION anywhere.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)

vca_add_module(raster
  SOURCES src/image.cpp src/draw.cpp src/font.cpp src/png.cpp src/ticks.cpp
  PUBLIC_DEPS vca::common
  PRIVATE_DEPS PkgConfig::STB PNG::PNG)
