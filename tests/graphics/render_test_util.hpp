#pragma once
// Shared helpers of the rendering tests: analytic fields on structured meshes, pixel access.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <vca/mesh/tri_mesh.hpp>
#include <vca/render/colormap.hpp>
#include <vca/render/image.hpp>
#include <vca/render/plot.hpp>

namespace vca::render::test {

struct BoxField {
  mesh::TriMesh mesh;
  std::vector<double> psi, B;
};

/// Structured mesh of the box r in [0, 40] mm, z in [0, 30] mm (cells 2 mm), order 1 or 2,
/// with psi and |B| sampled at every node.
inline BoxField box_field(int order, const std::function<double(double, double)>& psi,
                          const std::function<double(double, double)>& B, int nr = 20, int nz = 15) {
  BoxField f;
  f.mesh = mesh::structured_rectangle({0.0, 0.04, 0.0, 0.03}, nr, nz);
  if (order == 2) mesh::make_order2(f.mesh);
  for (const auto& p : f.mesh.nodes) {
    f.psi.push_back(psi(p.x(), p.y()));
    f.B.push_back(B(p.x(), p.y()));
  }
  return f;
}

inline int channel_diff(Rgb8 a, Rgb8 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}
inline double luma(Rgb8 c) { return (c.r + c.g + c.b) / 3.0; }

/// With VCA_TEST_IMAGE_DIR set, keep the image a test checks (for a human look on failure;
/// docs/images/test_*.png were made this way).
inline void save_if_asked(const Image& img, const std::string& name) {
  if (const char* dir = std::getenv("VCA_TEST_IMAGE_DIR")) write_png(img, std::filesystem::path(dir) / (name + ".png"));
}

/// One OSMesa context for all tests of a suite (ctest runs each test in its own process).
class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<Renderer>(); }
  static void TearDownTestSuite() { renderer_.reset(); }
  static Renderer& renderer() { return *renderer_; }

 private:
  static inline std::unique_ptr<Renderer> renderer_;
};

}  // namespace vca::render::test
