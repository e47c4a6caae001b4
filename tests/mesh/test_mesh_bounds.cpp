// The cost estimate made before meshing (mesh_bounds.hpp, issue 13): the predicted triangle count
// against CGAL's actual count on the bundled cases, and the refusal of inputs whose mesh would be
// out of proportion.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <vca/mesh/mesh_bounds.hpp>
#include <vca/mesh/mesher.hpp>

#include "case_fixture.hpp"

using namespace vca;
using namespace vca::mesh;

namespace {
std::string case_path(const std::string& rel) { return std::string(VCA_SOURCE_DIR) + "/cases/" + rel; }
constexpr double tolerance = 1.25;  // estimate / actual within [1/1.25, 1.25] (see below)
}  // namespace

// N_est = c * int dA / (sqrt(3)/4 h_eff^2) + 2 boundary vertices. CGAL refines until every
// triangle meets the size bound, so its triangles are smaller than h by a factor that depends on
// the grading and the quality bound; c = 2 centres the ratio actual / integral on these cases
// (estimate / actual 0.91 - 0.98, 0.92 at sizes / 2). The estimate guards against inputs off by orders of magnitude
// (max_elements = 2e6 against 1e3 - 1e4 for the bundled cases): 25 % either way is the tolerance.
TEST(MeshBounds, EstimateIsWithinAFactorOfTheActualCountOnTheBundledCases) {
  for (const char* rel : {"paper_cvca.toml", "examples/iron_sphere.toml", "examples/magnet_sphere.toml",
                          "examples/solenoid_air.toml", "examples/coaxial_coils.toml"}) {
    const casefile::Case c = casefile::load_case(case_path(rel));
    const Problem pb = c.model.problem_at(c.default_x());
    const MeshEstimate e = estimate_mesh(pb, 1e9);
    MeshStats st;
    generate_mesh(pb, &st);
    const double ratio = e.triangles / static_cast<double>(st.triangles);
    std::printf("%-28s estimate %8.0f actual %8zu ratio %.3f\n", rel, e.triangles, st.triangles, ratio);
    EXPECT_FALSE(e.exceeded) << rel;
    EXPECT_GT(ratio, 1 / tolerance) << rel;
    EXPECT_LT(ratio, tolerance) << rel;
    EXPECT_NEAR(e.bytes, e.triangles * bytes_per_triangle, 1e-6 * e.bytes);
  }
}

TEST(MeshBounds, EstimateTracksTheActualCountUnderRefinement) {
  // Every size halved: CGAL's count grows by 2.5 - 4 (the graded air grows less than the regions);
  // the estimate follows it within the same tolerance as at the default sizes.
  casefile::Case c = casefile::load_case(case_path("examples/solenoid_air.toml"));
  Problem pb = c.model.base;
  pb.mesh.size /= 2;
  pb.mesh.max_size /= 2;
  for (auto& f : pb.mesh.refine) f.size /= 2;
  MeshStats st;
  generate_mesh(pb, &st);
  const double ratio = estimate_mesh(pb, 1e9).triangles / static_cast<double>(st.triangles);
  std::printf("solenoid_air sizes / 2: actual %zu ratio %.3f\n", st.triangles, ratio);
  EXPECT_GT(ratio, 1 / tolerance);
  EXPECT_LT(ratio, tolerance);
}

TEST(MeshBounds, EstimateStopsEarlyAboveTheLimit) {
  // 1e-4 mm in a 30 mm actuator is ~1e12 triangles: the estimate must stop at the limit, not
  // integrate them all (it then reports `exceeded` with a count just past the limit).
  casefile::Case c = casefile::load_case(test::paper_case_path());
  Problem pb = c.model.problem_at(0);
  pb.mesh.size = 1e-7;
  for (auto& [name, h] : pb.mesh.region_size) h = 1e-7;
  const MeshEstimate e = estimate_mesh(pb, 2e6);
  EXPECT_TRUE(e.exceeded);
  EXPECT_LT(e.triangles, 1e8);
  EXPECT_THROW(check_mesh_bounds(pb, "fine"), common::InputError);
}

TEST(MeshBounds, GenerateMeshRefusesAProblemBuiltInCode) {
  // A Problem that never went through load_case is checked by generate_mesh itself.
  casefile::Case c = casefile::load_case(test::paper_case_path());
  Problem pb = c.model.problem_at(0);
  pb.mesh.size = 1e-300;
  try {
    generate_mesh(pb);
    ADD_FAILURE() << "a 1e-300 m mesh size reached CGAL";
  } catch (const common::InputError& e) {
    EXPECT_EQ(e.key(), "mesh.size_mm") << e.what();
  }
}
