#include <vca/dynamics/model.hpp>

#include <cmath>

#include <vca/common/constants.hpp>

#include <vca/dynamics/rodas.hpp>

namespace vca::dynamics {

ActuatorModel::ActuatorModel(const DynamicsParams& p, const ActuatorTables& tables)
    : p_(p),
      tables_(tables),
      same_nodes_(tables.K_of_x.x() == tables.L_of_x.x()),
      map_(tables.map.get()),
      I0_(p.emf == EmfModel::EnergyConsistent && !tables.map ? tables.I0.value_or(0.0) : 0.0) {
  // Typical magnitudes: volts, amperes, the stroke, 1 m/s, 1 K, and the energy of a 2 s step.
  scale_ << 1.0, 1.0, 1.0, 0.065, 1.0, 1.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0;
  rtol_weights_.setOnes();
  if (map_) {
    scale_[idx::psi] = tables.L_of_x.min_value() * 1.0;  // [Wb]: L_min x 1 A
    rtol_weights_[idx::psi] = 0.0;
  }
}

State ActuatorModel::initial_state() const {
  State y = State::Zero();
  y[idx::x] = p_.x0;
  y[idx::T] = p_.T0;
  set_current(y, 0.0);
  return y;
}

// Memoised on the exact (x, psi): the slice of the map at x and the inverse (T6.26).
double ActuatorModel::current(const State& y) const {
  if (!map_) return y[idx::I];
  const double x = y[idx::x], psi = y[idx::psi];
  if (x == memo_cx_ && psi == memo_cpsi_) return memo_cI_;
  if (!(x == memo_slice_.x)) map_->slice(x, memo_slice_);
  memo_cI_ = map_->current(memo_slice_, psi);
  memo_cx_ = x, memo_cpsi_ = psi;
  return memo_cI_;
}

void ActuatorModel::set_current(State& y, double I) const {
  y[idx::I] = map_ ? map_->at(y[idx::x], I).Wi : I;
}

double ActuatorModel::stored_energy(const State& y) const {
  const double I = current(y);
  if (map_) {
    const MapPoint m = map_->at(y[idx::x], I);
    return m.Wi * I - m.W;
  }
  return 0.5 * tables_.L_of_x(y[idx::x]) * I * I;
}

// Memoised on the exact argument: the finite-difference Jacobian perturbs one state at a time,
// so most of its evaluations repeat the table look-up and the convection correlation at the
// same x and T. The cache returns bit-identical values, so results do not change.
void ActuatorModel::table_values(double x, double& K, double& L, double& dLdx) const {
  if (x != memo_x_) {
    double dK = 0;
    if (same_nodes_) {
      Pchip::eval_pair(tables_.K_of_x, tables_.L_of_x, x, memo_K_, dK, memo_L_, memo_dLdx_,
                        memo_interval_);
    } else {
      tables_.K_of_x.eval(x, memo_K_, dK);
      tables_.L_of_x.eval(x, memo_L_, memo_dLdx_);
    }
    memo_x_ = x;
  }
  K = memo_K_;
  L = memo_L_;
  dLdx = memo_dLdx_;
}

double ActuatorModel::heat_flow(double T, double x) const {
  if (!p_.thermal.enabled) return 0.0;
  if (T != memo_T_) {
    memo_h_ = convection_coefficient(p_.thermal, T, convection_memo_);
    memo_T_ = T;
  }
  const double A = common::constants::pi * p_.thermal.D * std::max(0.0, x + p_.thermal.x_offset);
  return memo_h_ * A * (T - p_.thermal.T_inf);
}

void ActuatorModel::terminal_voltages(const State& y, double& E, double& V_o) const {
  if (p_.amp.model == AmplifierModel::Circuit) {
    const AmplifierNodes n = solve_amplifier(p_.amp, y[idx::V1], y[idx::vC7], current(y));
    V_o = n.V_o;
    E = n.V_o - n.V_A;
  } else {
    const ModelOutputs o = outputs(0.0, y);
    E = o.E;
    V_o = o.V_o;
  }
}

ModelOutputs ActuatorModel::outputs(double t, const State& y) const {
  AmplifierNodes n{};
  return evaluate(t, y, n);
}

ModelOutputs ActuatorModel::evaluate(double t, const State& y, AmplifierNodes& n) const {
  ModelOutputs o{};
  const double x = y[idx::x], v = y[idx::v], T = y[idx::T];
  const double I = current(y);
  o.I = I;
  o.R = coil_resistance(p_.thermal, T);
  const bool ec = p_.emf == EmfModel::EnergyConsistent;
  double emf_motional = 0;  // the EMF of the motion [V]: dpsi/dt - L dI/dt
  if (map_) {
    // (T6.26)-(T6.27): F = dW/dx, EMF of the motion dpsi/dx v, the incremental k_B = dF/di.
    const MapPoint m = map_->at(x, I);
    o.K = o.k_B = m.Wxi, o.L = m.Wii, o.dLdx = m.Wxii;
    o.F_A = m.Wx;
    emf_motional = m.Wxi * v;
  } else {
    table_values(x, o.K, o.L, o.dLdx);
    // (T6.7), (T6.8): the table's K = F(x, I0)/I0 holds the reluctance part (I0/2) L'; the
    // energy-consistent model takes k_B = K - (I0/2) L' and F = k_B I + L' I^2/2
    // = K I + (L'/2) I (I - I0), the table's force at I0 (I0 = 0 if the table has no current).
    o.k_B = p_.mech.k_B ? *p_.mech.k_B : o.K - 0.5 * I0_ * o.dLdx;
    // (24), plus the reluctance force in the energy-consistent model.
    o.F_A = o.K * I + (ec ? 0.5 * o.dLdx * I * (I - I0_) : 0.0);
    emf_motional = o.k_B * v + (ec ? o.dLdx * v * I : 0.0);
  }
  o.F_E = p_.load(t);
  o.F_net = o.F_A - p_.mech.k_s * x - p_.mech.c * v - o.F_E;
  if (p_.amp.model == AmplifierModel::Circuit) {
    n = solve_amplifier(p_.amp, y[idx::V1], y[idx::vC7], I);
    o.V_o = n.V_o;
    o.E = n.V_o - n.V_A;
  } else {
    // Ideal current source: the terminal voltage without the L dI/dt impulses at the jumps.
    o.E = o.R * I + emf_motional;
    o.V_o = o.E;
  }
  o.q_conv = heat_flow(T, x);
  return o;
}

// (T6.3) amplifier, (T6.6) coil, (T6.16) mechanics with stops, (T6.9) thermal.
void ActuatorModel::rhs(double t, const State& y, State& f) const {
  AmplifierNodes n{};
  const ModelOutputs o = evaluate(t, y, n);
  const double v = y[idx::v], I = o.I;
  const bool ec = p_.emf == EmfModel::EnergyConsistent;
  if (p_.amp.model == AmplifierModel::Circuit) {
    f[idx::V1] = stage1_rate(p_.amp, V_cmd_, y[idx::V1]);
    f[idx::vC7] = n.i_f / p_.amp.C7;
    if (map_) {
      f[idx::psi] = o.E - o.R * I;  // (T6.26)
    } else {
      const double emf = o.k_B * v + (ec ? o.dLdx * v * I : 0.0);
      f[idx::I] = (o.E - o.R * I - emf) / o.L;
    }
  } else {
    // I is set at each sample (I = gain V) and held: with a map psi follows x, dpsi/dt = dpsi/dx v.
    f[idx::V1] = f[idx::vC7] = 0.0;
    f[idx::I] = map_ ? o.K * v : 0.0;
  }
  if (mode_ == StopMode::Free) {
    f[idx::x] = v;
    f[idx::v] = o.F_net / p_.mech.m;
  } else {
    f[idx::x] = f[idx::v] = 0.0;
  }
  const double P_J = o.R * I * I;
  f[idx::T] = p_.thermal.enabled ? (P_J - o.q_conv) / p_.thermal.C_T : 0.0;
  f[idx::W_in] = o.E * I;
  f[idx::W_J] = P_J;
  f[idx::W_d] = p_.mech.c * v * v;
  f[idx::W_load] = o.F_E * v;
  f[idx::W_conv] = o.q_conv;
  f[idx::W_rel] = map_ ? 0.0 : 0.5 * o.dLdx * v * I * I;
  f[idx::W_act] = o.F_A * v;
}

void ActuatorModel::jacobian_fd(double t, const State& y, const State& f0,
                                Eigen::Matrix<double, kStates, kStates>& J, State& ft) const {
  fd_jacobian<kStates>(*this, t, y, f0, J, ft, scale_, kDynamicStates, !p_.load.time_varying());
}

// Analytic Jacobian of (T6.3)-(T6.16) (derivation in docs/theory.md section 6.7), including
// dq/dT of the convection correlation. The time derivative (load tables only) is differenced.
void ActuatorModel::jacobian(double t, const State& y, const State& f0,
                             Eigen::Matrix<double, kStates, kStates>& J, State& ft) const {
  using namespace idx;
  J.setZero();
  const double V1 = y[idx::V1], C = y[vC7], x = y[idx::x], v = y[idx::v], T = y[idx::T];
  // Partials are taken with the current I as a variable; with a map the columns of psi and x
  // follow by the chain rule at the end (I = i(x, psi)).
  const double I = current(y);
  const bool ec = p_.emf == EmfModel::EnergyConsistent;
  const AmplifierParams& a = p_.amp;
  double K = 0, dK = 0, L = 0, dL = 0, d2L = 0, d2K = 0, kB = 0, dkB = 0;
  double F_A = 0, dFA_dI = 0, dFA_dx = 0;
  MapPoint mp;
  if (map_) {
    mp = map_->at(x, I);  // F = W_x (T6.27)
    F_A = mp.Wx, dFA_dI = mp.Wxi, dFA_dx = mp.Wxx;
  } else {
    tables_.K_of_x.eval2(x, K, dK, d2K);
    tables_.L_of_x.eval2(x, L, dL, d2L);
    const bool kB_table = !p_.mech.k_B.has_value();
    kB = kB_table ? K - 0.5 * I0_ * dL : *p_.mech.k_B;
    dkB = kB_table ? dK - 0.5 * I0_ * d2L : 0.0;
    // F_A = K I + [ec] (L'/2) I (I - I0)   (T6.7)
    F_A = K * I + (ec ? 0.5 * dL * I * (I - I0_) : 0.0);
    dFA_dI = K + (ec ? dL * (I - 0.5 * I0_) : 0.0);
    dFA_dx = dK * I + (ec ? 0.5 * d2L * I * (I - I0_) : 0.0);
  }
  const double R = coil_resistance(p_.thermal, T), dR = p_.thermal.R0 * p_.thermal.alpha_R;
  const double F_E = p_.load(t);

  // Terminal voltage E and its partial derivatives (index order V1, vC7, I, x, v, T).
  double E = 0, dE[kDynamicStates] = {0, 0, 0, 0, 0, 0};
  if (a.model == AmplifierModel::Circuit) {
    const AmplifierNodes n = solve_amplifier(a, V1, C, I);
    const double GA = 1.0 / a.R8 + 1.0 / a.R7;
    double dVA[3], dif[3], dV2[3];  // w.r.t. V1, vC7, I
    if (!n.stage2_saturated) {
      dVA[0] = 0, dVA[1] = 0, dVA[2] = 1.0 / GA;
      dif[0] = -1.0 / a.R5, dif[1] = 0, dif[2] = -dVA[2] / a.R7;
      dV2[0] = a.R6 * dif[0], dV2[1] = 1.0, dV2[2] = a.R6 * dif[2];
    } else {
      const double coef = -1.0 / a.R5 + 1.0 / (a.R7 * a.R7 * GA) - 1.0 / a.R7 - 1.0 / a.R6;
      const double dVn[3] = {-(1.0 / a.R5) / coef, (1.0 / a.R6) / coef, -(1.0 / (a.R7 * GA)) / coef};
      for (int k = 0; k < 3; ++k) {
        dVA[k] = ((k == 2 ? 1.0 : 0.0) + dVn[k] / a.R7) / GA;
        dif[k] = (-dVn[k] - (k == 1 ? 1.0 : 0.0)) / a.R6;
        dV2[k] = 0;
      }
    }
    E = n.V_o - n.V_A;
    for (int k = 0; k < 3; ++k) dE[k] = (n.power_saturated ? 0.0 : a.G() * dV2[k]) - dVA[k];
    J(idx::V1, idx::V1) = -1.0 / (a.R3 * a.C2);
    for (int k = 0; k < 3; ++k) J(vC7, k) = dif[k] / a.C7;
    if (map_) {
      // f_psi = E - R I  (T6.26)
      J(idx::psi, idx::V1) = dE[0];
      J(idx::psi, vC7) = dE[1];
      J(idx::psi, idx::I) = dE[2] - R;
      J(idx::psi, idx::T) = -dR * I;
    }
  }
  if (a.model == AmplifierModel::Circuit && !map_) {
    // f_I = (E - R I - emf)/L,  emf = k_B v + [ec] L' v I
    const double emf = kB * v + (ec ? dL * v * I : 0.0);
    const double fI = (E - R * I - emf) / L;
    J(idx::I, idx::V1) = dE[0] / L;
    J(idx::I, vC7) = dE[1] / L;
    J(idx::I, idx::I) = (dE[2] - R - (ec ? dL * v : 0.0)) / L;
    J(idx::I, idx::x) = -(dkB * v + (ec ? d2L * v * I : 0.0)) / L - fI * dL / L;
    J(idx::I, idx::v) = -(kB + (ec ? dL * I : 0.0)) / L;
    J(idx::I, idx::T) = -dR * I / L;
  } else if (a.model == AmplifierModel::Ideal && map_) {
    // I held: E = R I + dpsi/dx v, f_psi = dpsi/dx v = W_xi v.
    E = R * I + mp.Wxi * v;
    dE[2] = R + mp.Wxii * v;
    dE[3] = mp.Wxxi * v;
    dE[4] = mp.Wxi;
    dE[5] = dR * I;
    J(idx::psi, idx::I) = mp.Wxii * v;
    J(idx::psi, idx::x) = mp.Wxxi * v;
    J(idx::psi, idx::v) = mp.Wxi;
  } else if (a.model == AmplifierModel::Ideal) {
    E = R * I + kB * v + (ec ? dL * v * I : 0.0);
    dE[2] = R + (ec ? dL * v : 0.0);
    dE[3] = dkB * v + (ec ? d2L * v * I : 0.0);
    dE[4] = kB + (ec ? dL * I : 0.0);
    dE[5] = dR * I;
  }
  if (mode_ == StopMode::Free) {
    J(idx::x, idx::v) = 1.0;
    J(idx::v, idx::I) = dFA_dI / p_.mech.m;
    J(idx::v, idx::x) = (dFA_dx - p_.mech.k_s) / p_.mech.m;
    J(idx::v, idx::v) = -p_.mech.c / p_.mech.m;
  }
  // Thermal: f_T = (R I^2 - q(T, x)) / C_T.
  double dq_dT = 0, dq_dx = 0;
  if (p_.thermal.enabled) {
    // q = h(T) A(x) (T - T_inf): dq/dT = A (h + (T - T_inf) dh/dT), (T - T_inf) dh/dT
    // analytic (thermal.cpp). Written this way the derivative stays right at T = T_inf, where
    // h ~ |T - T_inf|^(1/6) has an infinite slope but (T - T_inf) dh/dT -> 0.
    double DT_dh = 0;
    const double h = convection_coefficient(p_.thermal, T, DT_dh);
    const double A = common::constants::pi * p_.thermal.D * std::max(0.0, x + p_.thermal.x_offset);
    const double DT = T - p_.thermal.T_inf;
    dq_dT = A * (h + DT_dh);
    if (x + p_.thermal.x_offset > 0) dq_dx = h * common::constants::pi * p_.thermal.D * DT;
    J(idx::T, idx::I) = 2 * R * I / p_.thermal.C_T;
    J(idx::T, idx::T) = (dR * I * I - dq_dT) / p_.thermal.C_T;
    J(idx::T, idx::x) = -dq_dx / p_.thermal.C_T;
  }
  // Quadratures.
  for (int k = 0; k < kDynamicStates; ++k) J(W_in, k) = I * dE[k];
  J(W_in, idx::I) += E;
  J(W_J, idx::I) = 2 * R * I;
  J(W_J, idx::T) = dR * I * I;
  J(W_d, idx::v) = 2 * p_.mech.c * v;
  J(W_load, idx::v) = F_E;
  J(W_conv, idx::T) = dq_dT;
  J(W_conv, idx::x) = dq_dx;
  if (!map_) {
    J(W_rel, idx::x) = 0.5 * d2L * v * I * I;
    J(W_rel, idx::v) = 0.5 * dL * I * I;
    J(W_rel, idx::I) = dL * v * I;
  }
  J(W_act, idx::I) = dFA_dI * v;
  J(W_act, idx::x) = dFA_dx * v;
  J(W_act, idx::v) = F_A;
  if (map_) {
    // Chain rule for I = i(x, psi): dI/dpsi = 1/L_inc, dI/dx = -(dpsi/dx)/L_inc.
    const double dI_dpsi = 1.0 / mp.Wii, dI_dx = -mp.Wxi / mp.Wii;
    for (int r = 0; r < kStates; ++r) {
      J(r, idx::x) += J(r, idx::I) * dI_dx;
      J(r, idx::I) *= dI_dpsi;
    }
  }
  if (p_.load.time_varying()) {
    const double dt = 1.4901161193847656e-08 * std::max(std::abs(t), 1e-3);
    State fp;
    rhs(t + dt, y, fp);
    ft = (fp - f0) / dt;
  } else {
    ft.setZero();
  }
}

}  // namespace vca::dynamics
