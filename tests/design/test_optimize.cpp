// `vca optimize` outputs: pareto.csv rows satisfy the model they come from, optimize.json has
// the contract keys with consistent values, pareto.png decodes to a picture with the front in
// it, a run is reproducible, and an impossible problem writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <stb_image.h>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/design/optimize.hpp>
#include <vca/casefile/case.hpp>
#include <vca/design/pareto_csv.hpp>

using namespace vca::design;
namespace fs = std::filesystem;

namespace {
DesignSettings small_settings() {
  DesignSettings s;
  const auto wp = max_energy_point(s.line);
  s.spec.H_m = wp.H_m;
  s.spec.B_m = wp.B_m;
  s.nsga.population = 100;
  s.nsga.max_generations = 120;
  s.nsga.hv_reference = {50e-3, 50e-3, 50e-3};
  s.nsga.threads = 1;
  return s;
}
const OptimizeResult& result() {
  static const OptimizeResult r = run_optimize(small_settings());
  return r;
}
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vca_test_design_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(OptimizeOutputs, ParetoCsvRowsSatisfyTheModel) {
  const auto dir = temp_dir("csv");
  {
    vca::common::OutputDir out(dir);
    write_optimize_outputs(result(), out);
    out.commit();
  }
  const auto t = vca::common::read_csv(dir / "pareto.csv");
  for (const char* c : {"B_g_T", "J_A_per_mm2", "l_m_mm", "l_mm", "r_mm", "g_mm", "r_m_mm", "F_N", "P_W",
                        "i_w_A", "V_V", "R_ohm", "g6_P_minus_P_max_W", "g7_r_m_minus_r_mm", "g8_c_minus_g_mm",
                        "x1_mm", "x2_mm", "x3_mm", "selected"})
    ASSERT_GE(t.column(c), 0) << c;
  ASSERT_EQ(t.rows.size(), result().front.size());
  const auto& s = result().settings;
  const double pi = 3.14159265358979323846, mm = 1e-3;
  int selected = 0;
  std::set<std::vector<double>> distinct;
  for (const auto& row : t.rows) {
    auto v = [&](const char* c) { return row[static_cast<std::size_t>(t.column(c))]; };
    const double r = v("r_mm") * mm, g = v("g_mm") * mm, l = v("l_mm") * mm, J = v("J_A_per_mm2") * 1e6;
    // (T5.4) from the printed columns (10 significant digits) gives F = 15 N.
    EXPECT_NEAR(2 * pi * (r + g / 2) * l * (g - s.spec.c) * J * v("B_g_T"), s.spec.F, 1e-7 * s.spec.F);
    EXPECT_NEAR(v("F_N"), s.spec.F, 1e-8);
    EXPECT_NEAR(v("P_W"), v("i_w_A") * v("i_w_A") * v("R_ohm"), 1e-7 * v("P_W"));
    EXPECT_NEAR(v("V_V"), v("i_w_A") * v("R_ohm"), 1e-7 * v("V_V"));
    // Feasible: g6, g7, g8 within the constraint tolerance; inside the region of interest.
    EXPECT_LE(v("g6_P_minus_P_max_W"), 1e-6 * s.spec.P_max);
    EXPECT_LE(v("g7_r_m_minus_r_mm"), 1e-6);
    EXPECT_LT(v("g8_c_minus_g_mm"), 0.0);
    EXPECT_LE(v("r_mm"), 50.0 + 1e-6);
    // (T5.5): g = -mu0 H_m l_m / B_g.
    EXPECT_NEAR(g, -4e-7 * pi * s.spec.H_m * v("l_m_mm") * mm / v("B_g_T"), 1e-8 * g);
    selected += v("selected") == 1.0;
    distinct.insert({v("r_mm"), v("g_mm"), v("r_m_mm")});
  }
  EXPECT_EQ(selected, 1);
  EXPECT_EQ(distinct.size(), t.rows.size());  // one row per distinct design
  fs::remove_all(dir);
}

TEST(OptimizeOutputs, JsonHasTheContractKeys) {
  const auto j = nlohmann::json::parse(optimize_json_text(result()));
  for (const char* k : {"generations", "evaluations", "hypervolume", "hypervolume_history", "seed", "wall_s",
                        "selected", "selected_rounded", "cvca", "cvca_toml", "table3", "working_point"})
    EXPECT_TRUE(j.contains(k)) << k;
  const auto& r = result();
  EXPECT_EQ(j["generations"].get<std::size_t>(), r.nsga.generations);
  EXPECT_EQ(j["hypervolume_history"].size(), r.nsga.generations + 1);
  EXPECT_EQ(j["evaluations"].get<std::size_t>(), (r.nsga.generations + 1) * r.settings.nsga.population);
  EXPECT_DOUBLE_EQ(j["hypervolume"].get<double>(), j["hypervolume_history"].back().get<double>());
  EXPECT_DOUBLE_EQ(j["hypervolume"].get<double>(), r.nsga.hv_history.back() / 1e-9);  // mm^3
  EXPECT_LE(j["hypervolume"].get<double>(), j["hypervolume_analytic_front"].get<double>() * (1 + 1e-4));
  // The [cvca] geometry is whole millimetres (round_to_mm) and equals the rounded design.
  for (const char* k : {"r_mm", "g_mm", "r_m_mm", "l_m_mm", "l_mm", "x1_mm", "x2_mm", "x3_mm"})
    EXPECT_NEAR(j["cvca"][k].get<double>(), std::round(j["cvca"][k].get<double>()), 1e-9) << k;
  EXPECT_DOUBLE_EQ(j["cvca"]["r_mm"].get<double>(), j["selected_rounded"]["geometry"]["r_mm"].get<double>());
  EXPECT_NE(j["cvca_toml"].get<std::string>().find("[cvca]\nr_mm = "), std::string::npos);
  EXPECT_NEAR(j["working_point"]["H_m_kA_per_m"].get<double>(), -477.48, 0.01);
  EXPECT_NEAR(j["table3"]["B_g_T_from_ampere_eq5"].get<double>(), 7.2, 0.01);
}

// Polishing on (T5.39): pareto.csv rows come from the polished set; optimize.json keeps NSGA-II's
// own hypervolume under its contract keys and adds the written front's and the polish counts.
TEST(OptimizeOutputs, PolishedFrontIsReportedBesideNsga) {
  DesignSettings s = small_settings();
  s.polish = true;
  s.polish_options.evaluations_per_solve = 200;
  const auto r = run_optimize(s);
  ASSERT_TRUE(r.polish);
  const auto j = nlohmann::json::parse(optimize_json_text(r));
  EXPECT_DOUBLE_EQ(j["hypervolume"].get<double>(), r.nsga.hv_history.back() / 1e-9);
  EXPECT_DOUBLE_EQ(j["front_hypervolume"].get<double>(), r.hv_front / 1e-9);
  EXPECT_GE(j["front_hypervolume"].get<double>(), j["hypervolume"].get<double>());
  EXPECT_LE(j["front_hypervolume"].get<double>(), j["hypervolume_analytic_front"].get<double>() * (1 + 1e-4));
  EXPECT_NEAR(j["front_hypervolume_ratio_to_analytic"].get<double>(), r.hv_front / r.hv_analytic, 1e-12);
  for (const char* k : {"method", "solves", "evaluations", "improved", "extended", "inserted", "failed",
                        "evaluations_per_solve", "wall_s"})
    EXPECT_TRUE(j["polish"].contains(k)) << k;
  EXPECT_EQ(j["polish"]["evaluations_per_solve"].get<std::size_t>(), 200u);
  // Every row is feasible and the rows are the polished points (distinct objective vectors).
  EXPECT_GT(r.front.size(), 0u);
  EXPECT_LE(r.front.size(), r.polish->f.size() / 3);
  for (const auto& row : r.front) EXPECT_LE(row.design.violation, 1e-6);
  // Without polishing the written front is NSGA-II's.
  const auto j0 = nlohmann::json::parse(optimize_json_text(result()));
  EXPECT_FALSE(j0.contains("polish"));
  EXPECT_DOUBLE_EQ(j0["front_hypervolume"].get<double>(), j0["hypervolume"].get<double>());
}

TEST(OptimizeOutputs, PngShowsTheFront) {
  const auto png = pareto_png(result());
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 3);
  ASSERT_NE(px, nullptr);
  EXPECT_EQ(w, 1400);
  EXPECT_EQ(h, 620);
  std::size_t blue = 0, red = 0, dark = 0;
  for (int i = 0; i < w * h; ++i) {
    const unsigned char* p = px + 3 * i;
    blue += p[0] < 80 && p[1] > 90 && p[1] < 150 && p[2] > 150;  // front dots (31, 119, 180)
    red += p[0] > 190 && p[1] < 70 && p[2] < 70;                 // selected marker (214, 39, 40)
    dark += p[0] < 60 && p[1] < 60 && p[2] < 60;                 // text, axes, exact front
  }
  stbi_image_free(px);
  EXPECT_GT(blue, 500u);
  EXPECT_GT(red, 50u);
  EXPECT_GT(dark, 2000u);
}

TEST(OptimizeOutputs, ReproducibleForASeed) {
  const auto again = run_optimize(small_settings());
  EXPECT_EQ(pareto_csv_text(again), pareto_csv_text(result()));
  auto other = small_settings();
  other.nsga.seed = 2;
  EXPECT_NE(pareto_csv_text(run_optimize(other)), pareto_csv_text(result()));
}

TEST(OptimizeOutputs, ImpossibleProblemThrowsAndWritesNothing) {
  auto s = small_settings();
  s.spec.P_max = 0.01;  // P = rho J F (l + s)/(l B_g) > 0.01 W for every design in the ranges
  s.nsga.max_generations = 10;
  const auto dir = temp_dir("none");
  EXPECT_THROW(
      {
        vca::common::OutputDir out(dir);
        const auto r = run_optimize(s);
        write_optimize_outputs(r, out);
        out.commit();
      },
      vca::common::SolverError);
  EXPECT_FALSE(fs::exists(dir / "pareto.csv"));
}

TEST(OptimizeOutputs, CvcaSectionLoadsAsACase) {
  // The [cvca] text of optimize.json is a valid case for `vca mesh`/`vca run`: load_case reads it
  // back to the same geometry (and its own checks, e.g. x3 + l_m >= s, pass).
  const auto& r = result();
  const auto dir = temp_dir("case");
  fs::create_directories(dir);
  const fs::path file = dir / "selected.toml";
  {
    std::ofstream out(file);
    out << "[case]\nname = \"selected\"\n\n" << cvca_toml_text(r.cvca);
  }
  const auto c = vca::casefile::load_case(file);
  ASSERT_TRUE(c.model.cvca);
  const auto& p = *c.model.cvca;
  for (auto [a, b] : {std::pair{p.r, r.cvca.r}, {p.g, r.cvca.g}, {p.r_m, r.cvca.r_m}, {p.l_m, r.cvca.l_m},
                      {p.l, r.cvca.l}, {p.c, r.cvca.c}, {p.s, r.cvca.s}, {p.x1, r.cvca.x1}, {p.x2, r.cvca.x2},
                      {p.x3, r.cvca.x3}, {p.J, r.cvca.J}, {p.N, r.cvca.N}, {p.c_in, r.cvca.c_in},
                      {p.x, r.cvca.x}, {p.direction, r.cvca.direction}, {p.coil_sign, r.cvca.coil_sign}})
    EXPECT_NEAR(a, b, 1e-12 * std::abs(b));
  // The coil current of the loaded case is the rounded design's (T5.11).
  EXPECT_NEAR(p.current(), r.rounded.at_required_J.i_w, 1e-6 * r.rounded.at_required_J.i_w);
  fs::remove_all(dir);
}

TEST(OptimizeOutputs, ParetoCsvReadsBackAndEveryRowMaps) {
  // read_pareto_csv gives back the front of the run; every row through the candidate mapping is
  // a buildable [cvca] whose stator is the row's (exact) one to within the 1 um snapping.
  const auto& r = result();
  const auto dir = temp_dir("readback");
  {
    vca::common::OutputDir out(dir);
    write_optimize_outputs(r, out);
    out.commit();
  }
  const auto rows = read_pareto_csv(dir / "pareto.csv");
  ASSERT_EQ(rows.size(), r.front.size());
  EXPECT_EQ(selected_row(rows), r.selected);
  const auto& s = r.settings;
  const CandidateTemplate t = candidate_template(s);
  std::size_t closed = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& d = r.front[i].design;
    EXPECT_NEAR(rows[i].r, d.r, 1e-9 * d.r);
    EXPECT_NEAR(rows[i].g, d.g, 1e-9 * d.g);
    EXPECT_NEAR(rows[i].J, d.var.J, 1e-9 * d.var.J);
    const auto cg = candidate_geometry(s, t, rows[i].geometry());
    EXPECT_NO_THROW(cg.cvca.validate("test")) << i;
    // The rule on the snapped geometry then up to the grid: within a few um of the row's exact
    // stator unless a thin ring beside the magnet was closed (r_m = r: more flux, thicker iron).
    EXPECT_GE(cg.cvca.x1, cg.rule.x1 - 1e-15) << i;
    EXPECT_LE(cg.cvca.x1, cg.rule.x1 + 1e-6) << i;
    if (std::abs(cg.cvca.r_m - rows[i].r_m) < 0.5e-6) {
      EXPECT_NEAR(cg.cvca.x1, rows[i].x1, 5e-6) << i;
      EXPECT_NEAR(cg.cvca.x2, rows[i].x2, 5e-6) << i;
    } else {
      EXPECT_EQ(cg.cvca.r_m, cg.cvca.r) << i;
      EXPECT_GT(cg.cvca.x1, rows[i].x1) << i;
      ++closed;
    }
  }
  EXPECT_LT(closed, rows.size());
  fs::remove_all(dir);
}
