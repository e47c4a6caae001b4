// The vca command line: --help, exit codes and the outputs named in the issues.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <vca/report/sha256.hpp>

#include "cli_fixture.hpp"

using namespace vca::test;

TEST(Cli, HelpListsSubcommands) {
  const auto r = run_vca("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("mesh"), std::string::npos);
  EXPECT_NE(r.output.find("run"), std::string::npos);
}

TEST(Cli, OpenGlIsLoadedOnlyByCommandsThatDrawImages) {
  // issue 14: OSMesa (with LLVM, z3 and ICU) is a module loaded on the first frame. The dynamic
  // loader's trace (LD_DEBUG=files) names every object it maps: --help and solve map none of
  // the back end, render maps it.
  const auto dir = vca::test::fresh_dir("cli_lazy_gl");
  ::setenv("LD_DEBUG", "files", 1);
  const auto help = vca::test::run_vca("--help");
  const auto solve = vca::test::run_vca("solve " + vca::test::source("cases/examples/coaxial_coils.toml") + " -o " + (dir / "solve").string());
  const auto render = vca::test::run_vca("render " + vca::test::source("cases/examples/coaxial_coils.toml") + " --size 640x480 -o " + (dir / "render").string());
  ::unsetenv("LD_DEBUG");
  EXPECT_EQ(help.code, 0);
  EXPECT_EQ(solve.code, 0) << solve.output;
  EXPECT_EQ(render.code, 0) << render.output;
  for (const char* lib : {"libOSMesa", "libLLVM", "libz3", "libvca_render_gl"}) {
    EXPECT_EQ(help.output.find(lib), std::string::npos) << lib;
    EXPECT_EQ(solve.output.find(lib), std::string::npos) << lib;
  }
  EXPECT_NE(render.output.find("libvca_render_gl"), std::string::npos);
  EXPECT_NE(render.output.find("libOSMesa"), std::string::npos);
}

TEST(Cli, UnknownOptionIsInputError) {
  EXPECT_EQ(run_vca("mesh --frobnicate").code, 2);
  EXPECT_EQ(run_vca("").code, 2);
}

TEST(Cli, MeshWritesVtuAndJson) {
  const auto dir = fresh_dir("cli_mesh");
  const auto r = run_vca("mesh " + source("cases/paper_cvca.toml") + " --x 10 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(dir / "mesh.vtu"));
  const auto j = read_json(dir / "mesh.json");
  EXPECT_GT(j["triangles"].get<int>(), 1000);
  EXPECT_GT(j["nodes"].get<int>(), j["triangles"].get<int>());
  EXPECT_GE(j["min_angle_deg"].get<double>(), 20.7 - 1e-6);
  EXPECT_DOUBLE_EQ(j["x_mm"].get<double>(), 10.0);
  bool found_coil = false;
  for (const auto& reg : j["regions"]) {
    EXPECT_TRUE(reg.contains("area_mm2") && reg.contains("volume_mm3") && reg.contains("triangles"));
    if (reg["name"] == "coil") {
      found_coil = true;
      EXPECT_NEAR(reg["area_mm2"].get<double>(), 3.0 * 71.0, 1e-9 * 213);
    }
  }
  EXPECT_TRUE(found_coil);
}

TEST(Cli, BadCaseExitsTwoAndWritesNothing) {
  const auto bad = std::filesystem::path(::testing::TempDir()) / "cli_bad.toml";
  std::ofstream(bad) << "[cvca]\nr_mm = 15\ng_mm = -5\n";
  const auto dir = fresh_dir("cli_bad_out");
  const auto r = run_vca("mesh " + bad.string() + " -o " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("cli_bad.toml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cvca.g_mm"), std::string::npos) << r.output;
  expect_no_output(dir);
  EXPECT_EQ(run_vca("mesh /nonexistent/case.toml -o " + dir.string()).code, 2);
  expect_no_output(dir);
}

TEST(Cli, MainJobWritesEveryStage) {
  const auto dir = fresh_dir("cli_run");
  const auto r = run_vca("run " + source("cases/paper_cvca.toml") + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"mesh/mesh.vtu", "mesh/mesh.json", "solve/solution.vtu", "solve/solve.json",
                        "render/flux_density.png", "render/flux_density_mirror.png", "render/saturation.png",
                        "render/render.json", "sweep/table.csv", "sweep/sweep.json", "simulate/sim.csv",
                        "simulate/sim.json", "simulate/position.png", "simulate/control_effort.png",
                        "simulate/current.png", "simulate/temperature.png", "optimize/pareto.csv",
                        "optimize/optimize.json", "optimize/pareto.png", "run.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto j = read_json(dir / "run.json");
  EXPECT_EQ(j["case"], "paper_cvca");
  // The stage summaries repeat the stage files' numbers.
  const auto s = read_json(dir / "solve/solve.json");
  EXPECT_EQ(j["solve"]["dofs"], s["dofs"]);
  EXPECT_DOUBLE_EQ(j["solve"]["coenergy_J"].get<double>(), s["coenergy_J"].get<double>());
  // The sweep covers the stroke in 0.5 mm steps, and its x = 0 row is the solve stage's position,
  // solved the same way (postproc::solve_at, issue 11.3): the same force to 1e-9 (table.csv
  // prints 10 significant digits).
  EXPECT_EQ(j["sweep"]["positions"], 131);
  const auto sim = read_json(dir / "simulate/sim.json");
  EXPECT_DOUBLE_EQ(j["simulate"]["sim"]["final_position_mm"].get<double>(), sim["final_position_mm"].get<double>());
  std::ifstream table(dir / "sweep/table.csv");
  std::string header, row0;
  std::getline(table, header);
  std::getline(table, row0);
  const double F0 = std::stod(row0.substr(row0.find(',', row0.find(',') + 1) + 1));
  const double F_solve = s["coils"][0]["F_lorentz_N"].get<double>();
  EXPECT_NEAR(F0, F_solve, 1e-9 * std::abs(F_solve));
  EXPECT_EQ(s["driven_coil"]["F_lorentz_N"].get<double>(), F_solve);
  EXPECT_TRUE(s["driven_coil"]["F_virtual_N"].is_null());  // needs neighbouring positions
  // One saturation verdict (T3.16): solve.json, render.json and the sweep's x = 0 row agree.
  const auto rj = read_json(dir / "render/render.json");
  const auto col = [&](const std::string& name) {
    std::stringstream hs(header), rs(row0);
    std::string h, v;
    while (std::getline(hs, h, ',') && std::getline(rs, v, ','))
      if (h == name) return std::stod(v);
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  const bool sat_sweep = col("saturated") != 0;
  const double frac_sweep = col("sat_region_fraction");
  EXPECT_EQ(s["saturation"]["saturated"].get<bool>(), sat_sweep);
  EXPECT_EQ(rj["saturation"]["saturated"].get<bool>(), sat_sweep);
  EXPECT_EQ(rj["saturation"]["verdict"], s["saturation"]["verdict"]);
  EXPECT_NEAR(s["saturation"]["worst_fraction"].get<double>(), frac_sweep, 1e-9);
  EXPECT_NEAR(rj["saturation"]["worst_fraction"].get<double>(), frac_sweep, 1e-9);
  EXPECT_EQ(s["saturation"]["threshold"].get<double>(), 0.1);
  EXPECT_EQ(j["solve"]["saturation"], s["saturation"]["verdict"]);
  // sweep.json's verdict is over the stroke; its threshold and definition are the same.
  const auto sw = read_json(dir / "sweep/sweep.json");
  EXPECT_EQ(sw["saturation"]["verdict"]["threshold"], s["saturation"]["threshold"]);
  EXPECT_EQ(sw["saturation"]["verdict"]["definition"], s["saturation"]["verdict"]["definition"]);
  // Issue 16: the sweep's charts, the images at the sweep's worst position for saturation, the
  // provenance (the case file's SHA-256 as vca report computes it) and report.html last.
  for (const char* f : {"sweep/force.png", "sweep/force_constant.png", "sweep/inductance.png",
                        "sweep/iron_saturation.png", "sweep/magnet.png", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto& wx = sw["saturation"]["verdict"]["worst_x_mm"];
  if (wx.get<double>() != 0.0) {
    const auto wj = read_json(dir / "render/worst/render.json");
    EXPECT_DOUBLE_EQ(wj["x_mm"].get<double>(), wx.get<double>());
    EXPECT_TRUE(std::filesystem::exists(dir / "render/worst/saturation.png"));
    EXPECT_EQ(j["render"]["worst"]["x_mm"], wx);
  }
  EXPECT_EQ(j["provenance"]["case_sha256"], vca::report::sha256_file(source("cases/paper_cvca.toml")));
  EXPECT_EQ(j["report"]["file"], "report.html");
  EXPECT_EQ(j["report"]["bytes"].get<std::size_t>(), std::filesystem::file_size(dir / "report.html"));
  EXPECT_GE(j["report"]["images"].get<int>(), 16);  // render 3 + 2, sweep 5, simulate 4, pareto 2
}

// Issue 13.8: `--set section.key=value` overrides a case-file key for one run (before or after
// the subcommand), with the case's own checks and messages that name the override; -q after the
// subcommand silences the summary.
TEST(Cli, SetOverridesACaseKeyAndQuietAfterTheSubcommand) {
  const auto base = fresh_dir("cli_set_base"), dir = fresh_dir("cli_set");
  ASSERT_EQ(run_vca("solve " + source("cases/paper_cvca.toml") + " --set mesh.size_mm=2 -o " + base.string()).code, 0);
  const auto r = run_vca("solve " + source("cases/paper_cvca.toml") +
                         " --set mesh.size_mm=2 --set cvca.g_mm=6 --set cvca.core_material=steel_1010 -q -o " +
                         dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << r.output;  // -q: nothing on stdout or stderr
  // A wider gap (5 -> 6 mm) with the same magnet changes the force: the override took effect.
  const double F0 = read_json(base / "solve.json")["coils"][0]["F_lorentz_N"].get<double>();
  const double F1 = read_json(dir / "solve.json")["coils"][0]["F_lorentz_N"].get<double>();
  EXPECT_GT(std::abs(F1 - F0), 0.05 * F0) << F0 << " " << F1;
  for (const auto& [set, msg] : std::vector<std::pair<std::string, std::string>>{
           {"cvca.g_mmm=6", "did you mean 'g_mm'? (set on the command line: --set cvca.g_mmm=6)"},
           {"cvca.g_mm=-1", "--set cvca.g_mm=-1"},
           {"cvca.g_mm=[1", "is not a TOML value"},
           {"cvca.r_mm.x=1", "is not a table"},
           {"=1", "expected section.key=value"},
           {"cvca.g_mm=", "no value"}}) {
    const auto bad = fresh_dir("cli_set_bad");
    const auto e = run_vca("--set \"" + set + "\" solve " + source("cases/paper_cvca.toml") + " -o " + bad.string());
    EXPECT_EQ(e.code, 2) << set << ": " << e.output;
    EXPECT_NE(e.output.find(msg), std::string::npos) << set << ": " << e.output;
    expect_no_output(bad);
  }
}
