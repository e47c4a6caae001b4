// The psi(x, i), F(x, i) map model (issue 15, docs/theory.md (T6.25)-(T6.28)) on analytic maps
// written as maps.csv, and the one-current K/L model's reluctance term (T6.7).
//
// Analytic magnetic circuits (SI), u = (x - 32.5 mm)/32.5 mm:
//   k_B(x) = 5.77 (1 - 0.2 u^2) N/A,  psi_m(x) = int k_B dx,  L(x) = 10 mH + 5 mH x/65 mm
//   linear:      psi = psi_m + L i,                W = psi_m i + L i^2/2
//   saturating:  psi = psi_m + L I_s tanh(i/I_s),  W = psi_m i + L I_s^2 ln cosh(i/I_s)
//   F = dW/dx, L_inc = dpsi/di; the written co-energy W' = W + 1 J (any i-independent part is
//   removed by the reader).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <vca/common/error.hpp>
#include <vca/dynamics/flux_map.hpp>
#include <vca/dynamics/model.hpp>
#include <vca/dynamics/report.hpp>
#include <vca/dynamics/simulate.hpp>

#include "helpers.hpp"

using namespace vca::dynamics;

namespace {

struct Circuit {
  double I_s = 0;  // 0: linear
  double kB(double x) const {
    const double u = (x - 0.0325) / 0.0325;
    return 5.77 * (1 - 0.2 * u * u);
  }
  double kB_x(double x) const { return -5.77 * 0.4 * (x - 0.0325) / (0.0325 * 0.0325); }
  double psi_m(double x) const {
    const double u = (x - 0.0325) / 0.0325;
    return 5.77 * (x - 0.2 * 0.0325 * (u * u * u + 1) / 3);
  }
  double Lx(double x) const { return 10e-3 + 5e-3 * x / 0.065; }  // L(x) [H]
  static constexpr double dLdx = 5e-3 / 0.065;
  // g(i) = i^2/2 (linear) or I_s^2 ln cosh(i/I_s); g' and g''.
  double g(double i) const { return I_s == 0 ? 0.5 * i * i : I_s * I_s * std::log(std::cosh(i / I_s)); }
  double g1(double i) const { return I_s == 0 ? i : I_s * std::tanh(i / I_s); }
  double g2(double i) const { return I_s == 0 ? 1.0 : 1.0 / (std::cosh(i / I_s) * std::cosh(i / I_s)); }
  double W(double x, double i) const { return psi_m(x) * i + Lx(x) * g(i); }
  double psi(double x, double i) const { return psi_m(x) + Lx(x) * g1(i); }
  double F(double x, double i) const { return kB(x) * i + dLdx * g(i); }
  double L_inc(double x, double i) const { return Lx(x) * g2(i); }
};

std::filesystem::path write_map(const std::string& name, const Circuit& c, int nx, const std::vector<double>& I,
                                bool with_kB = true) {
  const auto file = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream os(file);
  os << "x_mm,I_A,psi_Wb,F_N,L_inc_mH,coenergy_J" << (with_kB ? ",kB_exact_Vs_per_m" : "") << ",status\n";
  for (int j = 0; j < nx; ++j) {
    const double x = 0.065 * j / (nx - 1);
    for (double i : I) {
      os << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", x * 1e3, i, c.psi(x, i), c.F(x, i),
                        c.L_inc(x, i) * 1e3, c.W(x, i) + 1.0);
      if (with_kB) os << fmt::format(",{:.17g}", c.kB(x));
      os << ",0\n";
    }
  }
  return file;
}

const std::vector<double> kCurrents = {-2.4, -1.2, 0.0, 1.2, 2.4};

}  // namespace

// At the nodes the surface reproduces the data (Hermite interpolation), and where the data are a
// polynomial the scheme holds exactly (W cubic in x and quadratic in i: the linear circuit) it is
// exact everywhere to round-off: psi, F, L_inc at off-grid points to 1e-12 relative.
TEST(FluxMap, ReproducesNodesAndTheLinearCircuitExactly) {
  const Circuit c;
  const FluxMap m = read_flux_map(write_map("map_linear.csv", c, 14, kCurrents));
  ASSERT_EQ(m.x().size(), 14u);
  ASSERT_EQ(m.currents().size(), 5u);
  for (double x : {0.0, 0.0123, 0.0325, 0.0611, 0.065})
    for (double i : {-2.4, -1.7, -0.3, 0.0, 0.9, 2.2, 2.4}) {
      const MapPoint p = m.at(x, i);
      EXPECT_NEAR(p.Wi, c.psi(x, i), 1e-12 * std::abs(c.psi_m(0.065)) + 1e-15) << x << " " << i;
      EXPECT_NEAR(p.Wx, c.F(x, i), 1e-11 * 15.0) << x << " " << i;
      EXPECT_NEAR(p.Wii, c.L_inc(x, i), 1e-11 * 15e-3) << x << " " << i;
      EXPECT_NEAR(p.Wxi, c.kB(x) + Circuit::dLdx * i, 1e-10 * 6.0) << x << " " << i;
      EXPECT_FALSE(p.outside);
      // The monotone inverse: i(x, psi(x, i)) = i.
      EXPECT_NEAR(m.current(x, p.Wi), i, 1e-10) << x << " " << i;
    }
  // Outside: psi continued linearly in i with the end L_inc, F held beyond the end position.
  const MapPoint o = m.at(0.0325, 3.0);
  EXPECT_TRUE(o.outside);
  EXPECT_NEAR(o.Wi, c.psi(0.0325, 2.4) + 0.6 * c.L_inc(0.0325, 2.4), 1e-12);
  EXPECT_NEAR(m.current(0.0325, o.Wi), 3.0, 1e-10);
  EXPECT_NEAR(m.at(0.07, 1.0).Wx, m.at(0.065, 1.0).Wx, 1e-12);
}

// Saturating circuit: off-grid F (cell centres in x and i) against the analytic F. The error is
// that of the interpolation: the quintic in i is exact to O(h_i^6), the cubic in x has its
// F_i, F_ii slopes from three-point differences of F along i, O(h_i^2); asserted: the error at
// the coarse grid is < 1 % of the largest force, and halving both spacings reduces it by more
// than 3 (order >= 1.6; 4 expected).
TEST(FluxMap, SaturatingMapForceAtOffGridPointsConvergesWithTheGrid) {
  Circuit c;
  c.I_s = 2.0;
  auto max_err = [&](int nx, int ni, double& F_max) {
    std::vector<double> I;
    for (int k = 0; k < ni; ++k) I.push_back(-4.0 + 8.0 * k / (ni - 1));
    const FluxMap m = read_flux_map(write_map(fmt::format("map_sat_{}.csv", nx), c, nx, I));
    double e = 0;
    F_max = 0;
    for (std::size_t j = 0; j + 1 < m.x().size(); ++j)
      for (std::size_t k = 0; k + 1 < I.size(); ++k) {
        const double x = 0.5 * (m.x()[j] + m.x()[j + 1]), i = 0.5 * (I[k] + I[k + 1]);
        e = std::max(e, std::abs(m.at(x, i).Wx - c.F(x, i)));
        F_max = std::max(F_max, std::abs(c.F(x, i)));
        // psi increases with i, and the inverse returns i.
        EXPECT_NEAR(m.current(x, m.at(x, i).Wi), i, 1e-9);
      }
    return e;
  };
  double F1 = 0, F2 = 0;
  const double e1 = max_err(14, 9, F1), e2 = max_err(27, 17, F2);
  std::printf("  off-grid |F_map - F|: %.3e N (5 mm x 1 A), %.3e N (2.5 mm x 0.5 A); F_max %.2f N\n", e1, e2, F1);
  EXPECT_LT(e1, 1e-2 * F1);
  EXPECT_GT(e1 / e2, 3.0);
}

// Linear (unsaturated) circuit: the map model and the energy-consistent K/L model on the same
// magnetics (K = F(x, I0)/I0 at I0 = 1.2 A with its I_A, L = L(x)) agree on the 50 mm step to
// the interpolation error. The map is exact here (previous test); the K/L table interpolates
// K(x) by PCHIP on 1 mm nodes, whose largest relative error e_K is measured on a fine grid. The
// position responds to a relative force error e_K by at most ~e_K of the step (linear closed
// loop with static gain, no integrator): asserted |x_map - x_KL| < 3 e_K 50 mm + 2e-6 m (the
// integrator's rtol 1e-8 on both).
TEST(FluxMapModel, LinearCaseAgreesWithTheKLModel) {
  const Circuit c;
  const auto map = std::make_shared<const FluxMap>(read_flux_map(write_map("map_lin_sim.csv", c, 14, kCurrents)));
  const ActuatorTables tm = ActuatorTables::from_map(map);
  std::vector<double> x, K, L;
  const double I0 = 1.2;
  for (int j = 0; j <= 65; ++j) {
    const double xm = j * 1e-3;
    x.push_back(xm);
    K.push_back(c.F(xm, I0) / I0);
    L.push_back(c.Lx(xm));
  }
  ActuatorTables tk = ActuatorTables::from_columns("kl", x, K, L, "L_inc_mH");
  tk.I0 = I0;
  double eK = 0;
  for (int q = 0; q <= 6500; ++q) {
    const double xm = q * 1e-5, Ke = c.F(xm, I0) / I0;
    eK = std::max(eK, std::abs(tk.K_of_x(xm) - Ke) / std::abs(Ke));
  }
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.emf = EmfModel::EnergyConsistent;
  p.sim.duration = 1.0;
  p.sim.rtol = 1e-8;
  const SimResult rm = simulate(p, tm), rk = simulate(p, tk);
  ASSERT_EQ(rm.samples.size(), rk.samples.size());
  double dx = 0, dI = 0;
  for (std::size_t k = 0; k < rm.samples.size(); ++k) {
    dx = std::max(dx, std::abs(rm.samples[k].x - rk.samples[k].x));
    dI = std::max(dI, std::abs(rm.samples[k].I - rk.samples[k].I));
  }
  std::printf("  PCHIP e_K %.2e; max |dx| %.3e mm, max |dI| %.3e A; peak I %.3f A (map %ld steps)\n", eK, dx * 1e3, dI,
              rm.peak_current, rm.stats.steps);
  EXPECT_LT(dx, 3 * eK * 0.05 + 2e-6);
  EXPECT_EQ(rm.steps_outside_map, 0);
  // The sim.json states the model.
  const auto j = nlohmann::json::parse(summary_json(p, tm, rm));
  EXPECT_EQ(j["table_model"]["name"], "psi_F_map");
  EXPECT_TRUE(j["table_model"]["outside_map"]["inside"].get<bool>());
  EXPECT_EQ(nlohmann::json::parse(summary_json(p, tk, rk))["table_model"]["name"], "K_L");
}

// Energy: with psi as the state, (E - R i) i = dpsi/dt i = F v + d(psi i - W)/dt holds exactly in
// the ODE (T6.28), so the integrated balance closes to the integration error, as for the K/L
// model's energy-consistent EMF (test_physics, Energy.*): asserted 1e-7 of the input energy at
// rtol 1e-9 (the quadratures and the stored energies are each accurate to ~rtol), on the
// saturating map, with an upper-stop contact and a 2 N load. With the ideal amplifier the current
// jumps at the samples (its L di impulses are not in W_in, as for K/L): the mechanical balance only.
TEST(FluxMapModel, EnergyBalanceClosesOnASaturatingMap) {
  Circuit c;
  c.I_s = 1.5;
  const auto map = std::make_shared<const FluxMap>(read_flux_map(write_map("map_sat_sim.csv", c, 27, kCurrents)));
  const ActuatorTables tm = ActuatorTables::from_map(map);
  for (const AmplifierModel am : {AmplifierModel::Circuit, AmplifierModel::Ideal}) {
    DynamicsParams p = DynamicsParams::paper_defaults();
    p.amp.model = am;
    p.input.amplitude = 80e-3;  // into the upper stop
    p.load.constant = 2.0;
    p.sim.duration = 0.6;
    p.sim.rtol = 1e-9;
    const SimResult r = simulate(p, tm);
    const EnergyAccount& e = r.energy;
    const double el = e.W_in - e.W_joule - e.W_act - e.dW_mag;
    const double me = e.W_act - e.dW_kin - e.dW_spring - e.W_damp - e.W_load - e.W_impact;
    std::printf("  %s: W_in %.6f J, residuals %.3e / %.3e J, W_rel %.1e, peak I %.3f A\n",
                am == AmplifierModel::Circuit ? "circuit" : "ideal", e.W_in, el, me, e.W_rel, r.peak_current);
    ASSERT_GE(r.events.size(), 1u);
    EXPECT_EQ(e.W_rel, 0.0);
    if (am == AmplifierModel::Circuit) {
      EXPECT_LT(std::abs(el), 1e-7 * e.W_in);
    }
    EXPECT_LT(std::abs(me), 1e-7 * std::abs(e.W_in));
  }
}

// The analytic Jacobian of the map model (psi the state; the current's partials by the chain
// rule through i(x, psi)) against finite differences, as Model.AnalyticJacobian* for K/L.
TEST(FluxMapModel, AnalyticJacobianMatchesFiniteDifferences) {
  Circuit c;
  c.I_s = 1.5;
  const auto map = std::make_shared<const FluxMap>(read_flux_map(write_map("map_jac.csv", c, 27, kCurrents)));
  const ActuatorTables tm = ActuatorTables::from_map(map);
  for (const AmplifierModel am : {AmplifierModel::Circuit, AmplifierModel::Ideal})
    for (const StopMode mode : {StopMode::Free, StopMode::AtMax}) {
      DynamicsParams p = DynamicsParams::paper_defaults();
      p.amp.model = am;
      ActuatorModel m(p, tm);
      m.set_mode(mode);
      for (const double I : {-1.9, -0.4, 0.7, 2.1})
        for (const double x : {0.0071, 0.0333, 0.0589}) {
          State y = m.initial_state();
          y[idx::V1] = 0.3;
          y[idx::vC7] = -0.2;
          y[idx::x] = x;
          m.set_current(y, I);
          y[idx::v] = 0.25;
          y[idx::T] = 315;
          m.set_command(0.4);
          ASSERT_NEAR(m.current(y), I, 1e-10);
          State f0, ft1, ft2;
          m.rhs(0.1, y, f0);
          Eigen::Matrix<double, kStates, kStates> Ja, Jf;
          m.jacobian(0.1, y, f0, Ja, ft1);
          m.jacobian_fd(0.1, y, f0, Jf, ft2);
          for (int jc = 0; jc < kDynamicStates; ++jc) {
            const double colmax = std::max(Ja.col(jc).cwiseAbs().maxCoeff(), 1e-300);
            for (int ir = 0; ir < kStates; ++ir)
              EXPECT_NEAR(Ja(ir, jc), Jf(ir, jc), 2e-5 * colmax + 1e-9) << "row " << ir << " col " << jc;
          }
        }
    }
}

// The double count (issue 15): a design whose inductance falls steeply over the stroke (32.6 ->
// 4.3 mH over 65 mm, as the front design l = 2 mm, g = 11 mm). Its table's K = F(x, I0)/I0 at
// I0 = 1.8 A already holds (I0/2) L'(x); the energy-consistent model takes k_B = K - (I0/2) L',
// so at I0 its force is the table's K I0 exactly (it added L' I0^2/2 = -0.35 x 1.8^2/2 ... N
// before). And a table without I_A keeps the old reading (K is k_B).
TEST(KLModel, TableForceAtItsCurrentIsTakenAsMeasured) {
  std::vector<double> x, K, L;
  for (int j = 0; j <= 65; ++j) {
    x.push_back(j * 1e-3);
    K.push_back(6.0 - 0.01 * j);
    L.push_back((32.6 - (32.6 - 4.3) * j / 65.0) * 1e-3);
  }
  ActuatorTables t = ActuatorTables::from_columns("steep", x, K, L, "L_inc_mH");
  t.I0 = 1.8;
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.emf = EmfModel::EnergyConsistent;
  p.amp.model = AmplifierModel::Ideal;
  const ActuatorModel m(p, t);
  const double dLdx = -(32.6 - 4.3) * 1e-3 / 0.065;  // [H/m]
  for (const double xq : {0.0, 0.0205, 0.065}) {
    State y = m.initial_state();
    y[idx::x] = xq;
    m.set_current(y, 1.8);
    const ModelOutputs o = m.outputs(0.0, y);
    EXPECT_NEAR(o.F_A, t.K_of_x(xq) * 1.8, 1e-12) << xq;
    EXPECT_NEAR(o.k_B, t.K_of_x(xq) - 0.9 * dLdx, 1e-9) << xq;
    // At half the current the linear circuit gives k_B I + L' I^2/2.
    m.set_current(y, 0.9);
    EXPECT_NEAR(m.outputs(0.0, y).F_A, o.k_B * 0.9 + 0.5 * dLdx * 0.81, 1e-9) << xq;
  }
  const double old_extra = 0.5 * dLdx * 1.8 * 1.8;
  std::printf("  removed double count at 1.8 A: %.2f N\n", old_extra);
  EXPECT_LT(old_extra, -0.7);
  t.I0.reset();
  const ActuatorModel m0(p, t);
  State y = m0.initial_state();
  m0.set_current(y, 1.8);
  EXPECT_NEAR(m0.outputs(0.0, y).F_A, t.K_of_x(0.0) * 1.8 + 0.5 * dLdx * 3.24, 1e-9);
}

// A multi-current table.csv is refused with a message that says which files to use; maps.csv is
// recognised by its columns; a map without 0 A or with a hole is refused naming the file.
TEST(Tables, MultiCurrentTableAndBadMapsAreInputErrors) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  {
    std::ofstream os(dir / "multi_table.csv");
    os << "x_mm,I_A,K_N_per_A,L_inc_mH\n0,1,5,10\n65,1,5,10\n0,1.8,5,10\n65,1.8,5,10\n";
  }
  try {
    read_actuator_tables(dir / "multi_table.csv");
    FAIL() << "no error";
  } catch (const vca::common::InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("table_I2.csv"), std::string::npos) << w;
    EXPECT_NE(w.find("maps.csv"), std::string::npos) << w;
    EXPECT_NE(w.find("1.8 A"), std::string::npos) << w;
  }
  const Circuit c;
  EXPECT_TRUE(is_flux_map_csv(write_map("map_ok.csv", c, 3, kCurrents)));
  EXPECT_TRUE(read_actuator_tables(write_map("map_ok2.csv", c, 3, kCurrents)).map != nullptr);
  EXPECT_FALSE(is_flux_map_csv(dir / "multi_table.csv"));
  EXPECT_THROW(read_flux_map(write_map("map_no0.csv", c, 3, {-1.0, 1.0})), vca::common::InputError);
}
