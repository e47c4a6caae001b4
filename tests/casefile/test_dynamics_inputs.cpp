// Input validation: tables and the [dynamics] section (file, key/column, line in every error);
// PCHIP; step metrics; plot rasteriser.
#include <gtest/gtest.h>

#include <string>

#include <cmath>
#include <fstream>

#include <vca/common/error.hpp>
#include <vca/dynamics/metrics.hpp>
#include <vca/dynamics/params.hpp>
#include <vca/dynamics/pchip.hpp>
#include <vca/dynamics/tables.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>
#include <vca/raster/ticks.hpp>

#include "readers.hpp"

using namespace vca::dynamics;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + "/" + name;
  std::ofstream(p) << text;
  return p;
}
vca::common::InputError table_error(const std::string& text) {
  try {
    read_tables(write("t.csv", text));
  } catch (const vca::common::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return vca::common::InputError("", "", 0, "");
}
vca::common::InputError case_error(const std::string& text) {
  const std::string f = write("c.toml", text);
  try {
    vca::casefile::detail::read_dynamics(toml::parse_file(f), f, nullptr);
  } catch (const vca::common::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return vca::common::InputError("", "", 0, "");
}
}  // namespace

TEST(Tables, ValidationNamesColumnAndLine) {
  auto e = table_error("# sweep\nx_mm,K_N_per_A,L_inc_mH\n0,5,10\n2,5,10\n1,5,10\n");
  EXPECT_EQ(e.key(), "x_mm");
  EXPECT_EQ(e.line(), 5);
  e = table_error("x_mm,K_N_per_A,L_app_mH\n0,5,10\n1,5,0\n");
  EXPECT_EQ(e.key(), "L_app_mH");
  EXPECT_EQ(e.line(), 3);
  e = table_error("x_mm,K_N_per_A\n0,5\n1,5\n");
  EXPECT_EQ(e.key(), "L_inc_mH");
  e = table_error("x_mm,L_inc_mH\n0,5\n1,5\n");
  EXPECT_EQ(e.key(), "K_N_per_A");
  const auto t = read_tables(write("ok.csv", "x_mm,K_N_per_A,L_inc_mH,L_app_mH\n0,5,10,12\n65,6,11,13\n"),
                             InductanceKind::Apparent);
  EXPECT_EQ(t.L_column, "L_app_mH");
  EXPECT_DOUBLE_EQ(t.L_of_x(0.0), 12e-3);
  EXPECT_DOUBLE_EQ(t.x_hi(), 65e-3);
}

// Issue 13.3: a sweep's table marks an undefined value (F_stress_N where the coil touches iron) and
// a failed position (every value but x and I) with NaN. vca simulate reads such a table, skips the
// rows without K or L and keeps the rest; infinities and NaN positions stay errors.
TEST(Tables, NaNCellsAndFailedRows) {
  const auto t = read_tables(write("nan.csv", "x_mm,I_A,F_stress_N,K_N_per_A,L_inc_mH,status\n0,1,nan,5,10,0\n"
                                              "1,1,nan,nan,nan,1\n2,1,3,5.5,10.5,0\n"));
  EXPECT_DOUBLE_EQ(t.x_hi(), 2e-3);
  EXPECT_NEAR(t.L_of_x(1e-3), 10.25e-3, 1e-6);  // the failed row is not a knot
  auto e = table_error("x_mm,K_N_per_A,L_inc_mH\n0,5,10\nnan,5,10\n");
  EXPECT_EQ(e.key(), "x_mm");
  EXPECT_EQ(e.line(), 3);
  e = table_error("x_mm,K_N_per_A,L_inc_mH\n0,5,10\n1,inf,10\n");
  EXPECT_EQ(e.key(), "K_N_per_A");
  e = table_error("x_mm,K_N_per_A,L_inc_mH\n0,5,10\n1,nan,10\n");  // one usable row left
  EXPECT_EQ(e.key(), "x_mm");
  EXPECT_NE(std::string(e.what()).find("1 skipped"), std::string::npos) << e.what();
}

TEST(Params, StrictKeysAndChecks) {
  auto e = case_error("[dynamics]\nm_g = 500\nmass = 3\n[dynamics.thermal]\ncoil_diameter_mm = 38\n");
  EXPECT_EQ(e.key(), "dynamics.mass");
  EXPECT_EQ(e.line(), 3);
  e = case_error("[dynamics]\nx_min_mm = 10\nx_max_mm = 5\n[dynamics.thermal]\ncoil_diameter_mm = 38\n");
  EXPECT_EQ(e.key(), "dynamics.x_max_mm");
  e = case_error("[dynamics]\n[dynamics.controller]\npole = 1.5\n[dynamics.thermal]\ncoil_diameter_mm = 38\n");
  EXPECT_EQ(e.key(), "dynamics.controller.pole");
  e = case_error("[dynamics]\n[dynamics.amplifier]\nC2_pF = -1\n[dynamics.thermal]\ncoil_diameter_mm = 38\n");
  EXPECT_EQ(e.key(), "dynamics.amplifier.C2_pF");
  e = case_error("[dynamics]\nduration_s = 1\n");  // no [cvca], no coil diameter
  EXPECT_EQ(e.key(), "dynamics.thermal");
  e = case_error("[dynamics]\n[dynamics.input]\ntype = \"square\"\n[dynamics.thermal]\ncoil_diameter_mm = 38\n");
  EXPECT_EQ(e.key(), "dynamics.input.type");
}

TEST(Params, UnitsConvertedOnceAtParse) {
  const std::string f = write("u.toml",
                              "[dynamics]\nm_g = 500\nx_max_mm = 60\nk_B_V_s_per_m = 3\n"
                              "[dynamics.controller]\nTs_ms = 2\nnoise_mm = 0.01\n"
                              "[dynamics.amplifier]\nC7_nF = 4.7\n"
                              "[dynamics.thermal]\nT0_C = 40\ncoil_diameter_mm = 40\n"
                              "[dynamics.input]\ntype = \"sine\"\noffset_mm = 30\namplitude_mm = 5\nfrequency_Hz = 2\n");
  const DynamicsParams p = vca::casefile::detail::read_dynamics(toml::parse_file(f), f, nullptr);
  EXPECT_DOUBLE_EQ(p.mech.m, 0.5);
  EXPECT_DOUBLE_EQ(p.mech.x_max, 0.06);
  EXPECT_DOUBLE_EQ(*p.mech.k_B, 3.0);
  EXPECT_DOUBLE_EQ(p.ctrl.Ts, 2e-3);
  EXPECT_DOUBLE_EQ(p.ctrl.noise_sigma, 1e-5);
  EXPECT_NEAR(p.amp.C7, 4.7e-9, 1e-22);
  EXPECT_DOUBLE_EQ(p.T0, 313.15);
  EXPECT_DOUBLE_EQ(p.thermal.T_ref, 313.15);
  EXPECT_DOUBLE_EQ(p.thermal.D, 0.04);
  EXPECT_NEAR(p.input(0.125), 0.035, 1e-15);  // 30 + 5 sin(pi/2) mm
}

// PCHIP reproduces cubics? No (it is shape preserving); it reproduces linear data exactly, keeps
// monotone data monotone, and is C^1 at the nodes.
TEST(Pchip, LinearExactMonotoneAndC1) {
  Pchip lin({0, 1, 3, 4}, {1, 3, 7, 9});
  for (double x : {0.0, 0.3, 1.0, 2.2, 3.9, 4.0}) EXPECT_NEAR(lin(x), 1 + 2 * x, 1e-14);
  EXPECT_NEAR(lin.derivative(4.0), 2.0, 1e-14);  // one-sided slope at the end node
  Pchip mono({0, 1, 2, 3, 4}, {0, 0.1, 0.9, 1.0, 1.0});
  double prev = -1;
  for (double x = 0; x <= 4; x += 0.01) {
    EXPECT_GE(mono(x), prev - 1e-15);
    prev = mono(x);
  }
  for (double xn : {1.0, 2.0, 3.0}) {
    EXPECT_NEAR(mono(xn - 1e-9), mono(xn + 1e-9), 1e-8);
    EXPECT_NEAR(mono.derivative(xn - 1e-9), mono.derivative(xn + 1e-9), 1e-7);
  }
}

// eval_pair (one interval search for K and L, with the previous interval as a hint) gives the
// same bits as two eval() calls, for any hint, at nodes, between them, at and beyond the ends.
TEST(Pchip, PairEvaluationIsBitIdentical) {
  Pchip a({0, 1, 2, 3.5, 4}, {0, 0.1, 0.9, 1.0, 1.0}), b({0, 1, 2, 3.5, 4}, {2, -1, 3, 5, 4});
  std::size_t hint = 0;
  for (double x : {-0.5, 0.0, 0.3, 1.0, 0.999999, 2.0, 3.7, 3.5, 4.0, 0.2, 4.5, 2.5}) {
    for (std::size_t h0 : {hint, std::size_t{0}, std::size_t{3}, std::size_t{99}}) {
      double ya, da, yb, db, ra, rda, rb, rdb;
      std::size_t h = h0;
      Pchip::eval_pair(a, b, x, ya, da, yb, db, h);
      a.eval(x, ra, rda);
      b.eval(x, rb, rdb);
      EXPECT_EQ(ya, ra) << x;
      EXPECT_EQ(da, rda) << x;
      EXPECT_EQ(yb, rb) << x;
      EXPECT_EQ(db, rdb) << x;
      hint = h;
    }
  }
}

// First-order step y = 1 - exp(-t/tau): rise time tau ln 9, settling (2 %) tau ln 50, no overshoot.
TEST(Metrics, FirstOrderStepClosedForm) {
  const double tau = 0.1;
  std::vector<double> t, y;
  for (int k = 0; k <= 20000; ++k) t.push_back(k * 1e-4), y.push_back(1 - std::exp(-k * 1e-4 / tau));
  const StepMetrics m = step_metrics(t, y, 0.0, 0.0, 1.0);
  const double yf = y.back();  // 1 - e^-20
  EXPECT_NEAR(*m.rise_time, tau * std::log(9.0), 1e-6);
  EXPECT_NEAR(*m.settling_time, tau * std::log(50.0), 1e-6);
  EXPECT_NEAR(*m.overshoot_pct, 0.0, 1e-12);
  EXPECT_NEAR(m.steady_state_error, 1.0 - yf, 1e-15);
}

TEST(PlotPng, TicksAndPixels) {
  const auto t = vca::raster::nice_ticks(0.0, 1.0, 5).values;
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[1], 0.2);
  vca::plot::Panel lp{"Title", "time [s]", "x [mm]", {}};
  lp.x_margin = 0;
  lp.series.push_back({"flat", {0.0, 1.0}, {0.5, 0.5}, {200, 0, 0}, 3.0, vca::plot::Style::Line});
  lp.series.push_back({"", {0.0, 1.0}, {0.0, 1.0}, {0, 0, 200}, 3.0, vca::plot::Style::Line});
  const auto fig = vca::plot::render(vca::plot::Figure{{lp}});
  const vca::plot::PlotFrame f = fig.frames[0];
  const auto& img = fig.image;
  EXPECT_EQ(img.width, 1000);
  EXPECT_EQ(img.height, 600);
  // The red line crosses the plot area at y = 0.5 away from the blue diagonal.
  const int xq = f.to_px_x(0.8), yq = f.to_px_y(0.5);
  const auto c = img.at(xq, yq);
  EXPECT_GT(c.r, 150);
  EXPECT_LT(c.g, 80);
  const auto b = img.at(f.to_px_x(0.25), f.to_px_y(0.25));  // on the diagonal
  EXPECT_GT(b.b, 150);
  EXPECT_LT(b.r, 80);
  const auto w = img.at(f.to_px_x(0.75), f.to_px_y(0.2));   // empty plot area: white or grid
  EXPECT_GT(w.r, 200);
  // The title band has dark (text) pixels.
  int dark = 0;
  for (int x = 0; x < img.width; ++x)
    for (int y = 0; y < f.top - 2; ++y) dark += img.at(x, y).r < 100;
  EXPECT_GT(dark, 20);
  EXPECT_EQ(vca::raster::encode_png(img)[1], 'P');
}
