// The OpenGL back end (the module vca_render_gl: OSMesa, LLVM, z3, ICU) is loaded on the first
// frame only (issue 14): making a Renderer and laying out a window map none of it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "render_test_util.hpp"

namespace {

// True if a file whose name contains @p name is mapped into this process.
bool mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(name) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(LazyBackEnd, OsMesaIsMappedOnlyWhenTheFirstImageIsDrawn) {
  // ctest runs each test in its own process: nothing has drawn before this test.
  using namespace vca::render;
  EXPECT_FALSE(mapped("libOSMesa")) << "linked, not loaded on demand";
  EXPECT_FALSE(mapped("libLLVM"));
  EXPECT_FALSE(mapped("libvca_render_gl"));
  const auto f = test::box_field(2, [](double r, double) { return r * r; }, [](double, double) { return 0.5; });
  PlotOptions o;
  o.width = 640;
  o.height = 480;
  o.title = "lazy back end";
  Renderer renderer;
  (void)renderer.view_window(f.mesh, o);
  EXPECT_FALSE(mapped("libOSMesa")) << "a Renderer and a layout must not load the back end";
  const FluxDensityImage img = renderer.flux_density(f.mesh, f.psi, f.B, o);
  EXPECT_EQ(img.image.width, 640);
  EXPECT_TRUE(mapped("libvca_render_gl"));
  EXPECT_TRUE(mapped("libOSMesa"));
}
