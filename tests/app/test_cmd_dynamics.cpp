// `vca simulate` and `vca identify` end to end through CLI11, in-process (the executable itself is
// enabled by the app issue): files written atomically, JSON keys as named in issue 7, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/casefile/case.hpp>
#include <vca/dynamics/identify.hpp>
#include <vca/dynamics/params.hpp>
#include <vca/dynamics/simulate.hpp>

#include "commands.hpp"

namespace fs = std::filesystem;

namespace {
int run_cli(std::vector<std::string> args) {
  CLI::App app;
  vca::app::Action action;
  vca::app::register_simulate(app, action);
  vca::app::register_identify(app, action);
  std::vector<const char*> argv{"vca"};
  for (auto& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  return action ? action() : -1;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("vca_cmd_dyn_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_table(const fs::path& file) {
  vca::common::CsvTable t;
  t.columns = {"x_mm", "F_N", "K_N_per_A", "L_inc_mH", "L_app_mH"};
  for (int i = 0; i <= 65; ++i) {
    const double u = (i - 32.5) / 32.5, K = 5.77 * (1 - 0.2 * u * u);
    t.rows.push_back({double(i), 1.8 * K, K, 10 + 5 * i / 65.0, 11 + 5 * i / 65.0});
  }
  std::ofstream o(file);
  vca::common::write_csv(o, t);
}
}  // namespace

TEST(CmdSimulate, WritesAllOutputsWithTheIssueKeys) {
  const fs::path d = scratch("sim");
  write_table(d / "table.csv");
  {
    std::ofstream c(d / "case.toml");
    // The paper's case (geometry through load_case) with its [dynamics] replaced by a short run.
    std::ifstream paper(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
    std::string text((std::istreambuf_iterator<char>(paper)), std::istreambuf_iterator<char>());
    text = text.substr(0, text.find("[dynamics]"));
    c << text << "\n[dynamics]\ntables_csv = \"table.csv\"\n"
         "duration_s = 0.5\n[dynamics.input]\ntype = \"step\"\namplitude_mm = 50\n";
  }
  ASSERT_EQ(run_cli({"simulate", (d / "case.toml").string(), "-o", (d / "out").string()}), 0);
  for (const char* f : {"sim.csv", "sim.json", "position.png", "control_effort.png", "current.png", "temperature.png"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  std::ifstream js(d / "out" / "sim.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  for (const char* k : {"rise_time_s", "overshoot_pct", "settling_time_s", "final_position_mm",
                        "steady_state_error_mm", "peak_current_A", "peak_amplifier_voltage_V", "final_temperature_C"})
    EXPECT_TRUE(j.contains(k)) << k;
  const auto csv = vca::common::read_csv(d / "out" / "sim.csv");
  for (const char* c : {"t_s", "x_mm", "v_m_per_s", "I_A", "V_cmd_V", "E_V", "T_coil_C", "R_ohm", "F_N"})
    EXPECT_GE(csv.column(c), 0) << c;
  // Same numbers as a direct library run of the same parameters.
  const auto p = vca::casefile::read_dynamics_file(d / "case.toml");  // D from the [cvca]
  const auto r = vca::dynamics::simulate(p, vca::dynamics::read_tables(d / "table.csv"));
  EXPECT_NEAR(j["final_position_mm"].get<double>(), r.samples.back().x * 1e3, 1e-9);
  EXPECT_NEAR(j["peak_current_A"].get<double>(), r.peak_current, 1e-12);
  EXPECT_NEAR(p.thermal.D, 38e-3, 1e-15);  // 2 x the coil's outer radius r + g - c/2 = 19 mm
  // PNG signature.
  std::ifstream png(d / "out" / "position.png", std::ios::binary);
  char sig[8];
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
}

TEST(CmdSimulate, BadInputWritesNothing) {
  const fs::path d = scratch("bad");
  write_table(d / "table.csv");
  {
    std::ofstream c(d / "case.toml");
    c << "[dynamics]\ntables_csv = \"table.csv\"\nm_kg = 0.5\n[dynamics.thermal]\ncoil_diameter_mm = 38\n";
  }
  try {
    run_cli({"simulate", (d / "case.toml").string(), "-o", (d / "out").string()});
    FAIL() << "expected InputError";
  } catch (const vca::common::InputError& e) {
    EXPECT_EQ(e.key(), "dynamics.m_kg");
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_FALSE(fs::exists(d / "out"));
  // No table anywhere.
  {
    std::ofstream c(d / "case2.toml");
    c << "[dynamics]\n[dynamics.thermal]\ncoil_diameter_mm = 38\n";
  }
  EXPECT_THROW(run_cli({"simulate", (d / "case2.toml").string(), "-o", (d / "out").string()}), vca::common::InputError);
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(CmdIdentify, FitsChirpData) {
  const fs::path d = scratch("ident");
  vca::common::CsvTable t;
  t.columns = {"t_s", "V_cmd_V", "x_mm"};
  std::vector<double> V;
  for (int k = 0; k < 4000; ++k) {
    const double tt = k * 1e-3;
    V.push_back(0.15 + 0.05 * std::sin(2 * M_PI * (0.3 * tt + (10.0 - 0.3) * tt * tt / 8.0)));
  }
  const auto x = vca::dynamics::simulate_second_order(18726.56, 18.3664, 103.1781, 0.0, V, 1e-3);
  for (int k = 0; k < 4000; ++k) t.rows.push_back({k * 1e-3, V[k], x[k]});
  {
    std::ofstream o(d / "data.csv");
    vca::common::write_csv(o, t);
  }
  ASSERT_EQ(run_cli({"identify", (d / "data.csv").string(), "-o", (d / "out").string(), "--mass-g", "523.8"}), 0);
  std::ifstream js(d / "out" / "identify.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  // Noise-free data written with 10 significant digits: recovered to ~1e-7 relative.
  EXPECT_NEAR(j["K_mm_per_V_s2"].get<double>(), 18726.56, 1e-3);
  EXPECT_NEAR(j["a1_per_s"].get<double>(), 18.3664, 1e-5);
  EXPECT_NEAR(j["a0_per_s2"].get<double>(), 103.1781, 1e-5);
  EXPECT_NEAR(j["c_N_s_per_m"].get<double>(), 18.3664 * 0.5238, 1e-5);
  EXPECT_TRUE(fs::exists(d / "out" / "fit.png"));
  EXPECT_TRUE(fs::exists(d / "out" / "fit.csv"));
}

// Issue 13: identify on data without an excitation reported "fit 100 %"; --gain-A-per-V and
// --mass-g accepted 0, negative and nan. Each is now exit 2 with nothing written.
TEST(CmdIdentify, NoExcitationAndBadOptionsAreInputErrors) {
  const fs::path d = scratch("ident_bad");
  vca::common::CsvTable t;
  t.columns = {"t_s", "V_cmd_V", "x_mm"};
  for (int k = 0; k < 100; ++k) t.rows.push_back({k * 1e-3, 0.0, 1.0});
  {
    std::ofstream o(d / "flat.csv");
    vca::common::write_csv(o, t);
  }
  EXPECT_THROW(run_cli({"identify", (d / "flat.csv").string(), "-o", (d / "out").string()}), vca::common::InputError);
  // A command that never moves the actuator: no response.
  for (auto& row : t.rows) row[1] = 0.1 * std::sin(row[0] * 100);
  {
    std::ofstream o(d / "still.csv");
    vca::common::write_csv(o, t);
  }
  EXPECT_THROW(run_cli({"identify", (d / "still.csv").string(), "-o", (d / "out").string()}), vca::common::InputError);
  for (const char* g : {"0", "-1.7", "nan"})
    EXPECT_THROW(run_cli({"identify", (d / "still.csv").string(), "-o", (d / "out").string(), "--gain-A-per-V", g}),
                 vca::common::InputError) << g;
  EXPECT_THROW(run_cli({"identify", (d / "still.csv").string(), "-o", (d / "out").string(), "--mass-g", "nan"}),
               vca::common::InputError);
  EXPECT_FALSE(fs::exists(d / "out"));
}
