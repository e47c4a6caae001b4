// The [refine] section (issue 17): defaults, mm converted once, every count bounded, strict keys.
#include <gtest/gtest.h>

#include <string>

#include <toml++/toml.h>

#include <vca/common/error.hpp>
#include <vca/design/refine.hpp>

#include "readers.hpp"

namespace {
vca::design::RefineOptions read(const std::string& text) {
  const toml::table root = toml::parse(text);
  return vca::casefile::detail::read_refine(root, "case.toml");
}
}  // namespace

TEST(RefineOptions, DefaultsAndConversion) {
  const auto d = read("");
  EXPECT_TRUE(d.space_mapping);
  EXPECT_TRUE(d.stator_sizing);
  EXPECT_FALSE(d.stage_in_run);
  EXPECT_EQ(d.screening_positions, 8u);
  EXPECT_EQ(d.mapping.max_iterations, 10u);
  EXPECT_EQ(d.stator.max_evaluations, 40u);
  EXPECT_DOUBLE_EQ(d.mapping.m_min, 0.5);
  EXPECT_DOUBLE_EQ(d.mapping.q_min, 0.0);
  const auto o = read("[refine]\nstator_evaluations = 12\nmin_thickness_mm = 2\nmax_thickness_mm = 20\n"
                      "R_A_max_mm = 30\nl_over_g_min = 1\nl_m_over_s_min = 0\nstage_in_run = true\n"
                      "space_mapping = false\nforce_margin = 0.05\nscreening_positions = 4\n");
  EXPECT_EQ(o.stator.max_evaluations, 12u);
  EXPECT_DOUBLE_EQ(o.stator.min_thickness, 2e-3);
  EXPECT_DOUBLE_EQ(o.stator.max_thickness, 20e-3);
  EXPECT_DOUBLE_EQ(o.stator.R_A_max, 30e-3);
  EXPECT_DOUBLE_EQ(o.mapping.q_min, 1.0);
  EXPECT_DOUBLE_EQ(o.mapping.m_min, 0.0);
  EXPECT_DOUBLE_EQ(o.mapping.force_margin, 0.05);
  EXPECT_EQ(o.screening_positions, 4u);
  EXPECT_TRUE(o.stage_in_run);
  EXPECT_FALSE(o.space_mapping);
}

TEST(RefineOptions, OutOfBoundsAndUnknownKeysNameTheKey) {
  for (const char* bad : {"stator_evaluations = 501", "stator_evaluations = 0", "mapping_iterations = 51",
                          "screening_positions = 201", "force_tolerance = 1", "l_over_g_min = -1",
                          "saturation_margin = 1.5", "min_thickness_mm = 5\nmax_thickness_mm = 4", "nope = 1"}) {
    try {
      std::string text = "[refine]\n";
      text += bad;
      text += "\n";
      read(text);
      ADD_FAILURE() << bad;
    } catch (const vca::common::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("refine."), std::string::npos) << e.what();
    }
  }
}
