// `vca render` (issue 5): the image files named in the issue and render.json, the image size and
// window asked for on the command line, and strict options and [render] parsing (exit 2,
// nothing written). The pixels themselves are checked in tests/graphics/test_render_*.cpp.
#include <gtest/gtest.h>

#include <fstream>

#include <vca/render/image.hpp>

#include "cli_fixture.hpp"

using namespace vca::test;

TEST(CliRender, WritesTheImagesAndRenderJson) {
  const auto dir = fresh_dir("cli_render");
  const auto r = run_vca("render " + source("cases/paper_cvca.toml") + " --x 20 --size 640x360 --window 0,30,-5,85 -o " +
                         dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* name : {"flux_density.png", "flux_density_mirror.png", "saturation.png"}) {
    const auto img = vca::render::read_png(dir / name);
    EXPECT_EQ(img.width, 640) << name;
    EXPECT_EQ(img.height, 360) << name;
  }
  const auto j = read_json(dir / "render.json");
  EXPECT_DOUBLE_EQ(j["x_mm"].get<double>(), 20.0);
  EXPECT_NEAR(j["I_A"].get<double>(), 6.0 * 3 * 71 / 710, 1e-12);
  EXPECT_EQ(j["width_px"].get<int>(), 640);
  EXPECT_EQ(j["height_px"].get<int>(), 360);
  const std::vector<double> window = j["window_mm"];
  ASSERT_EQ(window.size(), 4u);
  EXPECT_NEAR(window[0], 0.0, 1e-9);
  EXPECT_NEAR(window[1], 30.0, 1e-9);
  EXPECT_NEAR(window[2], -5.0, 1e-9);
  EXPECT_NEAR(window[3], 85.0, 1e-9);
  EXPECT_GT(j["flux_lines"].get<int>(), 5);
  EXPECT_GT(j["flux_per_line_Wb"].get<double>(), 0.0);
  EXPECT_GT(j["B_max_in_view_T"].get<double>(), 0.5);  // the working flux of the gap and the iron
  const auto& s = j["saturation"];
  EXPECT_TRUE(s["iron"].get<bool>());
  EXPECT_NEAR(s["max_ratio"].get<double>(), s["max_B_T"].get<double>() / s["knee_T"].get<double>(), 1e-12);
  // saturated is the one verdict (T3.16, as solve.json); the nodal maximum above the knee
  // anywhere, its meaning before issue 11.3, is above_knee_anywhere.
  EXPECT_EQ(s["above_knee_anywhere"].get<bool>(), s["max_ratio"].get<double>() > 1.0);
  EXPECT_EQ(s["saturated"].get<bool>(), s["verdict"]["saturated"].get<bool>());
  EXPECT_EQ(s["saturated"].get<bool>(), s["worst_fraction"].get<double>() > s["verdict"]["threshold"].get<double>());
  // The band mesh's coil is outlined at x: its window is the conforming coil's box at x = 20 mm.
  const std::vector<double> cw = j["coil_window_mm"];
  ASSERT_EQ(cw.size(), 4u);
  EXPECT_NEAR(cw[0], 16.0, 1e-9);
  EXPECT_NEAR(cw[1], 19.0, 1e-9);
  EXPECT_NEAR(cw[2], 7.0 + 20.0, 1e-9);
  EXPECT_NEAR(cw[3], 78.0 + 20.0, 1e-9);
  EXPECT_EQ(j["files"].size(), 3u);
}

TEST(CliRender, NoMirrorLeavesTheMirrorImageOut) {
  const auto dir = fresh_dir("cli_render_nomirror");
  const auto r = run_vca("render " + source("cases/paper_cvca.toml") + " --size 320x240 --no-mirror -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "flux_density.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "saturation.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "flux_density_mirror.png"));
}

TEST(CliRender, BadOptionsExitTwoAndWriteNothing) {
  for (const std::string opt : {"--size 10x10", "--size 640", "--window 0,30,-5", "--window 30,0,0,10", "--window a,b,c,d"}) {
    const auto dir = fresh_dir("cli_render_bad");
    const auto r = run_vca("render " + source("cases/paper_cvca.toml") + " " + opt + " -o " + dir.string());
    EXPECT_EQ(r.code, 2) << opt << ": " << r.output;
    EXPECT_NE(r.output.find(opt.substr(0, opt.find(' '))), std::string::npos) << r.output;
    expect_no_output(dir);
  }
}

// Requests the renderer itself refuses (thousands of flux lines) are input errors too: exit 2,
// not 4 (internal error), and nothing written. The smallest documented size (64 x 64) is a
// thumbnail without labels (issue 13), not an error.
TEST(CliRender, RequestsTheRendererRefusesExitTwo) {
  const auto dir = fresh_dir("cli_render_tiny");
  const auto r = run_vca("render " + source("cases/paper_cvca.toml") + " --size 64x64 -o " + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "flux_density.png")) << r.output;
  const auto file = std::filesystem::path(::testing::TempDir()) / "cli_render_dense.toml";
  {
    std::ifstream in(source("cases/paper_cvca.toml"));
    std::ofstream out(file);
    out << in.rdbuf() << "\n[render]\nflux_per_line_Wb = 1e-12\n";
  }
  const auto dir2 = fresh_dir("cli_render_dense");
  const auto r2 = run_vca("render " + file.string() + " --size 320x240 -o " + dir2.string());
  EXPECT_EQ(r2.code, 2) << r2.output;
  EXPECT_NE(r2.output.find("more than 2000 flux lines"), std::string::npos) << r2.output;
  expect_no_output(dir2);
}

TEST(CliRender, UnknownRenderKeyExitsTwoAndWritesNothing) {
  const auto bad = std::filesystem::path(::testing::TempDir()) / "cli_render_bad.toml";
  {
    std::ifstream in(source("cases/paper_cvca.toml"));
    std::ofstream out(bad);
    out << in.rdbuf() << "\n[render]\nsize_px = [800, 600]\ncolormap = \"jet\"\n";
  }
  const auto dir = fresh_dir("cli_render_bad_key");
  const auto r = run_vca("render " + bad.string() + " -o " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("render.colormap"), std::string::npos) << r.output;
  expect_no_output(dir);
}

TEST(CliRender, RenderSectionOfTheCase) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "cli_render_section.toml";
  {
    std::ifstream in(source("cases/paper_cvca.toml"));
    std::ofstream out(file);
    out << in.rdbuf()
        << "\n[render]\nsize_px = [400, 300]\nwindow_mm = [0, 40, -10, 90]\nmirror = false\nflux_per_line_Wb = 2e-5\n"
           "B_max_T = 2.5\n";
  }
  const auto dir = fresh_dir("cli_render_section");
  const auto r = run_vca("render " + file.string() + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto img = vca::render::read_png(dir / "flux_density.png");
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
  EXPECT_FALSE(std::filesystem::exists(dir / "flux_density_mirror.png"));
  const auto j = read_json(dir / "render.json");
  EXPECT_NEAR(j["flux_per_line_Wb"].get<double>(), 2e-5, 1e-18);
  EXPECT_DOUBLE_EQ(j["colorbar_max_T"].get<double>(), 2.5);
  EXPECT_NEAR(j["window_mm"][3].get<double>(), 90.0, 1e-9);
  // The command line wins over the case.
  const auto dir2 = fresh_dir("cli_render_section_cli");
  ASSERT_EQ(run_vca("render " + file.string() + " --size 320x200 -o " + dir2.string()).code, 0);
  EXPECT_EQ(vca::render::read_png(dir2 / "flux_density.png").width, 320);
}
