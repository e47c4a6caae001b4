// The [postproc] section: defaults, every key, strictness (docs/case-format.md, "## [postproc]").
#include <gtest/gtest.h>

#include <vca/common/error.hpp>
#include <vca/postproc/postproc_options.hpp>

#include "readers.hpp"

using namespace vca;
using postproc::PostprocOptions;

namespace {
PostprocOptions read(const std::string& text) {
  return casefile::detail::read_postproc(toml::parse(text), "inline.toml");
}
}  // namespace

TEST(PostprocOptions, DefaultsKeysAndStrictness) {
  const PostprocOptions d = read(("name = 'x'\n"));
  EXPECT_FALSE(d.B_knee.has_value());
  EXPECT_DOUBLE_EQ(d.disc_diameter, 1e-3);
  EXPECT_DOUBLE_EQ(d.spacing(), 0.125e-3);
  EXPECT_DOUBLE_EQ(d.stress_band, 3e-3);
  EXPECT_EQ(d.block_positions, 8u);
  EXPECT_DOUBLE_EQ(d.sat_threshold, 0.1);  // (T3.16)
  const PostprocOptions o = read((
      "[postproc]\nB_knee_T = 1.6\ndisc_diameter_mm = 2\nsample_spacing_mm = 0.2\nstress_band_mm = 0\n"
      "demag_margin = 0.2\nsat_threshold = 0.25\ncoil = 'c2'\nblock_positions = 4\nextrapolate = false\nthreads = 1\n"));
  EXPECT_DOUBLE_EQ(*o.B_knee, 1.6);
  EXPECT_DOUBLE_EQ(o.disc_diameter, 2e-3);
  EXPECT_DOUBLE_EQ(o.spacing(), 0.2e-3);
  EXPECT_DOUBLE_EQ(o.stress_band, 0.0);
  EXPECT_DOUBLE_EQ(o.demag_margin, 0.2);
  EXPECT_DOUBLE_EQ(o.sat_threshold, 0.25);
  EXPECT_EQ(o.coil, "c2");
  EXPECT_EQ(o.block_positions, 4u);
  EXPECT_FALSE(o.extrapolate);
  EXPECT_EQ(o.threads, 1u);
  auto fails = [](const std::string& text, const std::string& key) {
    try {
      read((text));
    } catch (const common::InputError& e) {
      EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "no error for " << text;
  };
  fails("[postproc]\nknee_T = 1.5\n", "postproc.knee_T");
  fails("[postproc]\nB_knee_T = -1\n", "postproc.B_knee_T");
  fails("[postproc]\ndisc_diameter_mm = 1\nsample_spacing_mm = 0.6\n", "postproc.sample_spacing_mm");
  fails("[postproc]\ndemag_margin = 1.5\n", "postproc.demag_margin");
  fails("[postproc]\nblock_positions = 0\n", "postproc.block_positions");
  for (const char* t : {"0", "1", "-0.1", "1.5", "nan", "'a'"})
    fails(std::string("[postproc]\nsat_threshold = ") + t + "\n", "postproc.sat_threshold");
  fails("postproc = 3\n", "postproc");
}

