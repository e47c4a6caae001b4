// `vca probe` and the case's [[probe]]/[[line]] tables (issue 19): outputs and columns, the flux
// function against the integrated B_z (2 pi r A_phi(r, z) = int_0^r 2 pi s B_z(s, z) ds: the flux
// through the disc), and bad input (exit 2 naming the option or key, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <vca/common/csv.hpp>

#include "cli_fixture.hpp"

using namespace vca::test;

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}
/// A probe CSV as rows of cells (strings), header first.
std::vector<std::vector<std::string>> read_cells(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(split(line));
  return rows;
}
std::size_t col(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  ADD_FAILURE() << "no column " << name;
  return 0;
}
std::filesystem::path case_with(const std::string& name, const std::string& extra) {
  const auto p = std::filesystem::path(::testing::TempDir()) / (name + ".toml");
  std::ifstream in(source("cases/examples/solenoid_air.toml"));
  std::ofstream out(p);
  out << in.rdbuf() << "\n" << extra << "\n";
  return p;
}
}  // namespace

TEST(CliProbe, PointsAndLinesWithFluxFunctionConsistentWithBz) {
  const auto dir = fresh_dir("cli_probe");
  // The solenoid (a = 10, b = 20 mm, |z| <= 20 mm): a radial line at z = 5 mm through the winding,
  // and the point at its end.
  const auto r = run_vca("probe " + source("cases/examples/solenoid_air.toml") +
                         " --point 25,5 --point 0,0 --line 0,5,25,5,2001 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"probes.csv", "line_line1.csv", "line_line1.png", "probe.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto pts = read_cells(dir / "probes.csv");
  ASSERT_EQ(pts.size(), 3u);
  const std::vector<std::string> want{"name",  "r_mm",        "z_mm",        "region",    "status",        "B_r_T",
                                      "B_z_T", "B_T",         "H_r_A_per_m", "H_z_A_per_m", "H_A_per_m", "A_phi_Wb_per_m"};
  EXPECT_EQ(pts[0], want);
  EXPECT_EQ(pts[1][0], "p1");
  EXPECT_EQ(pts[1][4], "ok");
  EXPECT_EQ(pts[2][3], "air");
  const auto line = read_cells(dir / "line_line1.csv");
  ASSERT_EQ(line.size(), 2002u);
  EXPECT_EQ(line[0][0], "s_mm");
  const std::size_t ir = col(line[0], "r_mm"), ibz = col(line[0], "B_z_T");
  // Trapezoid rule over 2000 intervals of the (element-wise smooth) B_z: the kinks at element
  // edges leave O(h_line^2 / h_elem) relative error, far below 1e-4.
  double flux = 0;
  for (std::size_t k = 2; k < line.size(); ++k) {
    const double r0 = std::stod(line[k - 1][ir]) * 1e-3, r1 = std::stod(line[k][ir]) * 1e-3;
    flux += 0.5 * (r1 - r0) * 2 * std::numbers::pi * (r0 * std::stod(line[k - 1][ibz]) + r1 * std::stod(line[k][ibz]));
  }
  const double A_end = std::stod(pts[1][col(pts[0], "A_phi_Wb_per_m")]);
  const double flux_A = 2 * std::numbers::pi * 0.025 * A_end;
  std::printf("solenoid: flux through r = 25 mm at z = 5 mm: 2 pi r A = %.6e Wb, int 2 pi r B_z dr = %.6e Wb\n",
              flux_A, flux);
  EXPECT_NEAR(flux, flux_A, 1e-4 * std::abs(flux_A));
  // H = nu0 B in air.
  const double Bz = std::stod(pts[2][col(pts[0], "B_z_T")]), Hz = std::stod(pts[2][col(pts[0], "H_z_A_per_m")]);
  EXPECT_NEAR(Hz, Bz / (4e-7 * std::numbers::pi), 1e-6 * std::abs(Hz));
  const auto j = read_json(dir / "probe.json");
  EXPECT_EQ(j["probes"]["points"].get<int>(), 2);
  EXPECT_EQ(j["probes"]["samples_outside"].get<int>(), 0);
}

TEST(CliProbe, CaseTablesAreWrittenBySolveToo) {
  const auto file = case_with("cli_probe_case", "[[probe]]\nname = \"centre\"\nat_mm = [0, 0]\n\n"
                                                "[[line]]\nname = \"axis\"\nfrom_mm = [0, -30]\nto_mm = [0, 30]\npoints = 61\n");
  const auto dir = fresh_dir("cli_probe_case_out");
  const auto r = run_vca("solve " + file.string() + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"probes.csv", "line_axis.csv", "line_axis.png", "solution.vtu"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto j = read_json(dir / "solve.json");
  EXPECT_EQ(j["probes"]["values"][0]["name"], "centre");
  EXPECT_EQ(read_cells(dir / "line_axis.csv").size(), 62u);
  // solution.vtu carries the recovered nodal B (issue 19).
  std::ifstream vtu(dir / "solution.vtu");
  std::stringstream ss;
  ss << vtu.rdbuf();
  EXPECT_NE(ss.str().find("Name=\"B_nodal_T\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(ss.str().find("Name=\"B_nodal_abs_T\""), std::string::npos);
}

TEST(CliProbe, BadProbesAreInputErrors) {
  const std::string sol = source("cases/examples/solenoid_air.toml");
  const std::vector<std::pair<std::string, std::string>> cli{
      {"", "nothing to probe"},
      {"--point 1", "--point"},
      {"--point -1,0", "--point"},
      {"--point 1,nan", "--point"},
      {"--line 0,0,0,0,10", "--line"},
      {"--line 0,0,1,1,1", "--line"},
      {"--line 0,0,1,1,2.5", "--line"},
      {"--line 0,0,1,1,1e9", "--line"},
  };
  for (const auto& [args, key] : cli) {
    const auto dir = fresh_dir("cli_probe_bad");
    const auto r = run_vca("probe " + sol + " " + args + " -o " + dir.string());
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << args << ": " << r.output;
    expect_no_output(dir);
  }
  const std::vector<std::pair<std::string, std::string>> tables{
      {"[[line]]\nfrom_mm = [0, 0]\nto_mm = [1, 1]\npoints = 1\n", "line[0].points"},
      {"[[line]]\nfrom_mm = [0, 0]\nto_mm = [0, 0]\n", "line[0].to_mm"},
      {"[[line]]\nname = \"../x\"\nfrom_mm = [0, 0]\nto_mm = [1, 0]\n", "line[0].name"},
      {"[[probe]]\nname = \"a\"\nat_mm = [0, 0]\n[[line]]\nname = \"a\"\nfrom_mm = [0, 0]\nto_mm = [1, 0]\n", "line[0].name"},
      {"[[probe]]\nat_mm = [-1, 0]\n", "probe[0].at_mm"},
      {"[[probe]]\nat_mm = [1, 0, 2]\n", "probe[0].at_mm"},
      {"[[probe]]\nat = [1, 0]\n", "probe[0].at"},
  };
  for (const auto& [extra, key] : tables) {
    const auto file = case_with("cli_probe_bad_case", extra);
    const auto dir = fresh_dir("cli_probe_bad_case_out");
    const auto r = run_vca("solve " + file.string() + " -o " + dir.string());
    EXPECT_EQ(r.code, 2) << extra << ": " << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << extra << ": " << r.output;
    expect_no_output(dir);
  }
}
