// `vca sweep` (issue 4): table.csv and sweep.json on a reduced paper case, read back by
// `vca simulate --tables` (the dynamics stage consumes the sweep's table); strict [postproc].
// `vca sweep --render` (issue 5): one frame per position on common scales, frames.json.
// The charts (issue 16) and `vca report` on a sweep directory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <vca/render/colormap.hpp>
#include <vca/render/image.hpp>

#include "cli_fixture.hpp"

using namespace vca::test;

namespace {
// The paper case with 5 positions over the whole stroke (16.25 mm apart, or @p step_mm) and
// extra text appended.
std::filesystem::path reduced_case(const std::string& name, const std::string& extra = "",
                                   const std::string& step_mm = "16.25") {
  std::ifstream in(source("cases/paper_cvca.toml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string step = "x_step_mm = 0.5";
  const auto pos = text.find(step);
  EXPECT_NE(pos, std::string::npos);
  text.replace(pos, step.size(), "x_step_mm = " + step_mm);
  const auto file = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(file) << text << extra;
  return file;
}
}  // namespace

TEST(CliSweep, WritesTableAndJsonThatSimulateReads) {
  const auto file = reduced_case("cli_sweep.toml");
  const auto dir = fresh_dir("cli_sweep");
  const auto r = run_vca("sweep " + file.string() + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream t(dir / "table.csv");
  std::string header;
  std::getline(t, header);
  for (const char* col : {"x_mm", "I_A", "F_lorentz_N", "F_stress_N", "F_virtual_N", "K_N_per_A", "psi_Wb", "L_inc_mH",
                          "L_app_mH", "kB_Vs_per_m", "B_max_iron_T", "B_avg_max_iron_T", "sat_fraction"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  int rows = 0;
  for (std::string line; std::getline(t, line);) rows += !line.empty();
  EXPECT_EQ(rows, 5);
  const auto j = read_json(dir / "sweep.json");
  EXPECT_EQ(j["positions"].get<int>(), 5);
  EXPECT_EQ(j["newton_iterations"][0].size(), 5u);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
  EXPECT_FALSE(std::filesystem::exists(dir / "frames")) << "frames only with --render";
  // The dynamics stage reads x_mm, K_N_per_A and L_inc_mH from it.
  const auto sim = fresh_dir("cli_sweep_sim");
  const auto s = run_vca("simulate " + file.string() + " --tables " + (dir / "table.csv").string() + " -o " +
                         sim.string());
  EXPECT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(std::filesystem::exists(sim / "sim.json")) << s.output;
}

// Issue 13.3: with s = x3 + l_m (66 mm, allowed) the coil rests on the bottom plate at x = 0: no
// air band for the stress tensor there, so F_stress_N is NaN in that row (with a warning saying
// where and why), and vca simulate still reads the table (it needs x, K and L only).
TEST(CliSweep, CoilRestingOnThePlateGivesNaNStressAndSimulateStillRuns) {
  std::ifstream in(source("cases/paper_cvca.toml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"s_mm = 65          # stroke", "s_mm = 66          # stroke"},
           {"x_start_mm = 0\nx_stop_mm = 65\nx_step_mm = 0.5", "x_mm = [0, 33, 66]"}}) {
    const auto pos = text.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
  }
  const auto file = std::filesystem::path(::testing::TempDir()) / "cli_sweep_s66.toml";
  std::ofstream(file) << text << "\n";
  const auto dir = fresh_dir("cli_sweep_s66");
  const auto r = run_vca("sweep " + file.string() + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("touches non-air material"), std::string::npos) << r.output;
  std::ifstream t(dir / "table.csv");
  std::string header, first;
  std::getline(t, header);
  std::getline(t, first);
  EXPECT_NE(first.find("nan"), std::string::npos) << first;
  const auto sim = fresh_dir("cli_sweep_s66_sim");
  const auto s = run_vca("simulate " + file.string() + " --tables " + (dir / "table.csv").string() + " -o " +
                         sim.string());
  EXPECT_EQ(s.code, 0) << s.output;
}

// `vca sweep --currents` (issue 15): besides table.csv and table_I<k>.csv, the maps maps.csv
// (long format, sorted by x then I, every position at every current) and maps.json; `vca
// simulate --tables maps.csv` runs the psi(x, i)/F(x, i) model (sim.json table_model), and the
// multi-current table.csv is refused (exit 2) with the files to use instead.
TEST(CliSweep, CurrentsWriteMapsThatSimulateRunsOn) {
  const auto file = reduced_case("cli_sweep_map.toml");
  const auto dir = fresh_dir("cli_sweep_map");
  const auto r = run_vca("sweep " + file.string() + " --currents -2,-1,0,1,2 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"table.csv", "table_I1.csv", "table_I5.csv", "sweep.json", "maps.csv", "maps.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream t(dir / "maps.csv");
  std::string header;
  std::getline(t, header);
  EXPECT_EQ(header.rfind("x_mm,I_A,psi_Wb,F_N,L_inc_mH,coenergy_J", 0), 0u) << header;
  std::vector<std::pair<double, double>> xi;
  for (std::string line; std::getline(t, line);)
    if (!line.empty()) xi.emplace_back(std::stod(line), std::stod(line.substr(line.find(',') + 1)));
  ASSERT_EQ(xi.size(), 25u);
  EXPECT_TRUE(std::is_sorted(xi.begin(), xi.end()));
  const auto mj = read_json(dir / "maps.json");
  EXPECT_EQ(mj["grid"]["positions"].get<int>(), 5);
  EXPECT_EQ(mj["grid"]["currents"].get<int>(), 5);
  EXPECT_TRUE(mj["currents_symmetric_about_0"].get<bool>());
  EXPECT_TRUE(mj["complete"].get<bool>());
  EXPECT_EQ(mj["units"]["psi_Wb"], "Wb");
  for (const char* key : {"file", "format", "units", "columns", "how_made", "use"}) EXPECT_TRUE(mj.contains(key)) << key;
  const auto sim = fresh_dir("cli_sweep_map_sim");
  const auto s = run_vca("simulate " + file.string() + " --tables " + (dir / "maps.csv").string() + " -o " +
                         sim.string());
  ASSERT_EQ(s.code, 0) << s.output;
  const auto sj = read_json(sim / "sim.json");
  EXPECT_EQ(sj["table_model"]["name"], "psi_F_map");
  EXPECT_EQ(sj["table_model"]["currents_A"].size(), 5u);
  EXPECT_LT(sj["peak_current_A"].get<double>(), 2.0);
  EXPECT_TRUE(sj["table_model"]["outside_map"]["inside"].get<bool>());
  const auto bad = fresh_dir("cli_sweep_map_bad");
  const auto b = run_vca("simulate " + file.string() + " --tables " + (dir / "table.csv").string() + " -o " +
                         bad.string());
  EXPECT_EQ(b.code, 2) << b.output;
  EXPECT_NE(b.output.find("table_I"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("maps.csv"), std::string::npos) << b.output;
  EXPECT_FALSE(std::filesystem::exists(bad / "sim.json"));
}

TEST(CliSweep, UnknownPostprocKeyExitsTwoAndWritesNothing) {
  const auto file = reduced_case("cli_sweep_bad.toml", "\n[postproc]\ndisc_mm = 1\n");
  const auto dir = fresh_dir("cli_sweep_bad_out");
  const auto r = run_vca("sweep " + file.string() + " -o " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("postproc.disc_mm"), std::string::npos) << r.output;
  expect_no_output(dir);
}

namespace {
int channel_diff(vca::render::Rgb8 a, vca::render::Rgb8 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}
void expect_near(const std::vector<double>& got, const std::vector<double>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "entry " << i;
}
// Best match to @p c of the pixels within 1 px of (x, y).
int near_colour(const vca::render::Image& img, double x, double y, vca::render::Rgb8 c) {
  int best = 255;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      best = std::min(best, channel_diff(img.at(static_cast<int>(x) + dx, static_cast<int>(y) + dy), c));
  return best;
}
}  // namespace

// 5 positions 0, 16.25, ..., 65 mm at I = 1.8 A, frames of 320x240 px, automatic window.
TEST(CliSweep, RenderWritesOneFramePerPositionOnCommonScales) {
  const auto file = reduced_case("cli_sweep_render.toml");
  const auto dir = fresh_dir("cli_sweep_render");
  const auto r = run_vca("sweep " + file.string() + " --render --size 320x240 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = read_json(dir / "frames" / "frames.json");
  ASSERT_EQ(j["count"].get<int>(), 5);
  ASSERT_EQ(j["frames"].size(), 5u);
  EXPECT_EQ(j["width_px"].get<int>(), 320);
  EXPECT_EQ(j["height_px"].get<int>(), 240);
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_0005.png"));
  const double hi = j["colorbar_T"][1].get<double>(), flux = j["flux_per_line_Wb"].get<double>();
  double max_in_view = 0;
  for (int i = 0; i < 5; ++i) {
    const auto& f = j["frames"][i];
    const std::string name = "frame_000" + std::to_string(i) + ".png";
    EXPECT_EQ(f["file"].get<std::string>(), name);
    EXPECT_NEAR(f["x_mm"].get<double>(), 16.25 * i, 1e-9);  // table.csv's row i
    EXPECT_NEAR(f["I_A"].get<double>(), 6.0 * 3 * 71 / 710, 1e-12);
    // The same colour bar and flux per line in every frame, as reported by the renderer itself.
    EXPECT_EQ(f["colorbar_T"][0].get<double>(), 0.0);
    EXPECT_EQ(f["colorbar_T"][1].get<double>(), hi) << name;
    EXPECT_EQ(f["flux_per_line_Wb"].get<double>(), flux) << name;
    EXPECT_GT(f["flux_lines"].get<int>(), 5);
    EXPECT_LE(f["B_max_in_view_T"].get<double>(), hi);
    max_in_view = std::max(max_in_view, f["B_max_in_view_T"].get<double>());
    const auto img = vca::render::read_png(dir / "frames" / name);
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
  }
  // No [render] B_max_T: the colour bar tops at the largest |B| in view of any frame (what a
  // single image of that frame would use), > 0.5 T (gap and iron).
  EXPECT_EQ(hi, max_in_view);
  EXPECT_GT(hi, 0.5);
  // Flux per line: a 1-2-5 multiple of a power of ten [Wb].
  const double mant = flux / std::pow(10.0, std::floor(std::log10(flux) + 1e-12));
  EXPECT_TRUE(std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 || std::abs(mant - 5) < 1e-9) << flux;

  // Pixels: the colour bar with its tick labels is identical in the first and the last frame,
  // and runs from viridis(0) at the bottom to viridis(1) at the top.
  const auto first = vca::render::read_png(dir / "frames" / "frame_0000.png");
  const auto last = vca::render::read_png(dir / "frames" / "frame_0004.png");
  const std::vector<double> cb = j["colorbar_px"];
  int differing = 0;
  for (int y = static_cast<int>(cb[1]) - 8; y < static_cast<int>(cb[3]) + 8; ++y)
    for (int x = static_cast<int>(cb[0]) - 2; x < 320; ++x) differing += !(first.at(x, y) == last.at(x, y));
  EXPECT_EQ(differing, 0);
  const int xc = static_cast<int>(0.5 * (cb[0] + cb[2]));
  EXPECT_LE(channel_diff(first.at(xc, static_cast<int>(cb[3]) - 2), vca::render::viridis(0.0)), 6);
  EXPECT_LE(channel_diff(first.at(xc, static_cast<int>(cb[1]) + 1), vca::render::viridis(1.0)), 6);
  for (int i = 0; i < 5; ++i)  // the coil window at x_i: z0 = x1 + c/2 + x = 7 mm + x, length l + s
    expect_near(j["frames"][i]["coil_window_mm"], {16, 19, 7 + 16.25 * i, 78 + 16.25 * i}, 1e-9);
}

// [render] fixes the colour bar, the flux per line and the window: every frame uses them. Here
// 1 Wb per line (more than the whole flux: no lines) and the window r 10..25 mm, z 60..90 mm
// around the pole face (z 72..78 mm) and the gap, where the coil (r 16..19 mm, 71 mm long) ends:
// its top edge at z = 78 mm for x = 0, its bottom edge at z = 72 mm for x = 65 mm.
TEST(CliSweep, RenderUsesTheCaseRenderSectionAndTheCoilMoves) {
  const auto file = reduced_case("cli_sweep_render_section.toml",
                                 "\n[render]\nsize_px = [320, 240]\nB_max_T = 2.5\nflux_per_line_Wb = 1\n"
                                 "window_mm = [10, 25, 60, 90]\n",
                                 "65");
  const auto dir = fresh_dir("cli_sweep_render_section");
  const auto r = run_vca("sweep " + file.string() + " --render -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = read_json(dir / "frames" / "frames.json");
  ASSERT_EQ(j["count"].get<int>(), 2);  // x = 0 and 65 mm
  EXPECT_EQ(j["colorbar_max_from"].get<std::string>(), "[render] B_max_T");
  for (const auto& f : j["frames"]) {
    EXPECT_EQ(f["colorbar_T"][1].get<double>(), 2.5);
    EXPECT_NEAR(f["flux_per_line_Wb"].get<double>(), 1.0, 1e-15);
    EXPECT_EQ(f["flux_lines"].get<int>(), 0);
  }
  const std::vector<double> w = j["window_mm"], plot = j["plot_px"];
  expect_near(w, {10, 25, 60, 90}, 1e-9);
  const auto first = vca::render::read_png(dir / "frames" / "frame_0000.png");
  const auto last = vca::render::read_png(dir / "frames" / "frame_0001.png");
  EXPECT_EQ(last.width, 320);
  EXPECT_EQ(last.height, 240);

  // The coil moves: its outline (the region-outline colour (235, 235, 235)) lies on its top edge
  // in frame 0 and on its bottom edge in frame 1, 5 points each on the middle third of the edge
  // (r 17..18 mm; > 5 px/mm here, the coil's sides >= 5 px away); in the other frame those pixels
  // are inside the coil and show the field (viridis: >= 130 from that grey in some channel). The
  // outline is 1.4 px wide: the pixel nearest its centre is >= 70 % line colour, so within
  // 0.3 x 235 of it (+ 5 for the rasteriser).
  const double px_per_mm = (plot[2] - plot[0]) / (w[1] - w[0]);
  EXPECT_GT(px_per_mm, 5.0);
  const vca::render::Rgb8 outline{235, 235, 235};
  for (int k : {0, 1}) {
    const auto& img = k == 0 ? first : last;
    const auto& other = k == 0 ? last : first;
    const std::vector<double> c = j["frames"][k]["coil_window_mm"];
    expect_near(c, {16, 19, 7 + 65.0 * k, 78 + 65.0 * k}, 1e-9);
    const double z_edge = k == 0 ? c[3] : c[2];
    for (int q = 0; q < 5; ++q) {
      const double r_mm = 17.0 + 0.25 * q;
      const double x = plot[0] + (r_mm - w[0]) * px_per_mm, y = plot[1] + (w[3] - z_edge) * px_per_mm;
      EXPECT_LE(near_colour(img, x, y, outline), 76) << "frame " << k << ": coil edge z = " << z_edge << " mm, r = " << r_mm;
      EXPECT_GE(near_colour(other, x, y, outline), 100) << "frame " << 1 - k << " at frame " << k << "'s coil edge, r = " << r_mm;
    }
  }
}

TEST(CliSweep, BadRenderOptionsExitTwoAndWriteNothing) {
  const auto file = reduced_case("cli_sweep_render_bad.toml");
  for (const std::string opt : {"--render --size 10x10", "--render --size 640", "--render --window 0,30,-5",
                                "--size 640x480", "--window 0,30,-5,85"}) {
    const auto dir = fresh_dir("cli_sweep_render_bad");
    const auto r = run_vca("sweep " + file.string() + " " + opt + " -o " + dir.string());
    EXPECT_EQ(r.code, 2) << opt << ": " << r.output;
    const std::string named = opt.rfind("--render ", 0) == 0 ? opt.substr(9, opt.find(' ', 9) - 9) : "--render";
    EXPECT_NE(r.output.find(named), std::string::npos) << opt << ": " << r.output;
    expect_no_output(dir);
  }
}

// Issue 16: the sweep's charts beside table.csv, and `vca report` on a sweep directory alone.
TEST(CliSweep, WritesChartsAndVcaReportReadsTheDirectory) {
  const auto file = reduced_case("cli_sweep_report.toml");
  const auto dir = fresh_dir("cli_sweep_report");
  const auto r = run_vca("sweep " + file.string() + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* png : {"force.png", "force_constant.png", "inductance.png", "iron_saturation.png", "magnet.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / png)) << png;
  const auto rep = run_vca("report " + dir.string());
  ASSERT_EQ(rep.code, 0) << rep.output;
  std::ifstream in(dir / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  for (const char* png : {"force.png", "force_constant.png", "inductance.png", "iron_saturation.png", "magnet.png"})
    EXPECT_NE(html.find(std::string("data-src=\"") + png + "\""), std::string::npos) << png;
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(CliSweep, VcaReportOnADirectoryWithoutOutputsExitsTwoAndWritesNothing) {
  const auto dir = fresh_dir("cli_report_empty");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "not a vca output\n";
  const auto r = run_vca("report " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no vca output found"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "report.html"));
  const auto m = run_vca("report " + (dir / "missing").string());
  EXPECT_EQ(m.code, 2) << m.output;
}
