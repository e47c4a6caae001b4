#pragma once
// The coupled actuator model: servo amplifier + coil (electrical) + mover (mechanical, with end
// stops) + coil temperature, as one ODE y' = f(t, y; V, mode) between controller samples.
//                                                          docs/theory.md (T6.2)-(T6.17)
// State (SI): y = [V1, v_C7, I, x, v, T_c | W_in, W_J, W_d, W_load, W_conv, W_rel, W_act]
//   V1, v_C7  amplifier capacitor voltages [V] (T6.3)
//   I         coil current [A] (22); with a psi(x, i) map the flux linkage psi [Wb] instead
//             (dpsi/dt = E - R i, i = i(x, psi), (T6.26)): current(y) gives the current
//   x, v      position [m], velocity [m/s] (23)
//   T_c       coil temperature [K] (25)
//   W_*       energy quadratures [J] that feed nothing back (energy-balance checks):
//             W_in = int E I (electrical energy into the coil terminals), W_J = int R I^2,
//             W_d = int c v^2, W_load = int F_E v, W_conv = int q_conv, W_rel = int L'(x) v I^2/2,
//             W_act = int F_A v.
#include <limits>

#include <Eigen/Dense>

#include <vca/dynamics/params.hpp>
#include <vca/dynamics/tables.hpp>

namespace vca::dynamics {

inline constexpr int kStates = 13;
inline constexpr int kDynamicStates = 6;  // columns of the Jacobian that are not zero
using State = Eigen::Matrix<double, kStates, 1>;

namespace idx {
inline constexpr int V1 = 0, vC7 = 1, I = 2, x = 3, v = 4, T = 5;
inline constexpr int psi = 2;  ///< the electrical state's slot when a map drives the model
inline constexpr int W_in = 6, W_J = 7, W_d = 8, W_load = 9, W_conv = 10, W_rel = 11, W_act = 12;
}  // namespace idx

/// Where the mover is: free, or resting against a stop (velocity 0, acceleration held at 0 while
/// the net force pushes into the stop; paper section 5.3).
enum class StopMode { Free, AtMin, AtMax };

/// Everything derived from a state (for output and events).
struct ModelOutputs {
  double I;       ///< coil current [A]
  double E;       ///< coil terminal voltage [V] (22)
  double V_o;     ///< power amplifier output [V]
  double F_A;     ///< actuator force [N] (24)
  double F_E;     ///< load force [N]
  double F_net;   ///< F_A - k_s x - c v - F_E [N]
  double R;       ///< coil resistance [ohm] (34)
  double K, L, dLdx;  ///< table values at x [N/A], [H], [H/m]; map: dF/di, L_inc, dL_inc/dx at (x, i)
  double q_conv;  ///< convective heat flow [W]
  double k_B;     ///< back-EMF constant in use [V s/m]
};

class ActuatorModel {
 public:
  ActuatorModel(const DynamicsParams& p, const ActuatorTables& tables);

  /// Right-hand side for command voltage V_cmd [V] held (ZOH) and stop mode @p mode.
  void rhs(double t, const State& y, State& f) const;
  ModelOutputs outputs(double t, const State& y) const;
  /// Coil terminal voltage E [V] and amplifier output V_o [V] only (cheap; for peak tracking).
  void terminal_voltages(const State& y, double& E, double& V_o) const;

  void set_command(double V) { V_cmd_ = V; }
  double command() const { return V_cmd_; }
  void set_mode(StopMode m) { mode_ = m; }
  StopMode mode() const { return mode_; }

  /// Analytic Jacobian df/dy (quadrature columns are zero) and df/dt.
  void jacobian(double t, const State& y, const State& f0, Eigen::Matrix<double, kStates, kStates>& J,
                State& ft) const;
  /// The same by forward differences (the test reference for jacobian()).
  void jacobian_fd(double t, const State& y, const State& f0, Eigen::Matrix<double, kStates, kStates>& J,
                State& ft) const;
  /// Absolute error scales per state (atol_i = rtol * scale_i), see docs/theory.md (T6.21).
  const State& scale() const { return scale_; }
  /// Factors of rtol per state in the error norm: 1, except 0 for a map's psi (psi carries the
  /// magnet's linkage, ~0.6 Wb, so rtol |psi| would allow current errors of rtol 0.6 Wb / L;
  /// its absolute scale L_min x 1 A keeps the current's accuracy that of the K/L model).
  const State& rtol_weights() const { return rtol_weights_; }

  /// The psi(x, i) map drives the model (the electrical state is psi).
  bool uses_map() const { return map_ != nullptr; }
  /// Coil current [A] of state @p y (the state itself, or i(x, psi) of the map).
  double current(const State& y) const;
  /// @p y with the electrical state set for coil current @p I [A] (psi(x, I) with a map).
  void set_current(State& y, double I) const;
  /// Magnetic energy stored in the coil's field [J]: L I^2 / 2 (K/L; with k_B = K - (I0/2) L' as
  /// well), psi i - W(x, i) with a map (the co-energy's Legendre transform, (T6.27)).
  double stored_energy(const State& y) const;
  /// The table current I0 the energy-consistent K/L model uses (T6.7): the table's, or 0.
  double table_current() const { return I0_; }

  const DynamicsParams& params() const { return p_; }
  const ActuatorTables& tables() const { return tables_; }
  /// Initial state: amplifier and current at rest, x = x0, T = T0, energies 0.
  State initial_state() const;

 private:
  ModelOutputs evaluate(double t, const State& y, AmplifierNodes& n) const;
  void table_values(double x, double& K, double& L, double& dLdx) const;
  double heat_flow(double T, double x) const;

  const DynamicsParams& p_;
  const ActuatorTables& tables_;
  bool same_nodes_;  // K and L on the same abscissae: one interval search for both
  const FluxMap* map_;  // the map, or nullptr
  double I0_;           // table current of the energy-consistent K/L model [A] (T6.7), else 0
  // Single-entry caches (one model per simulation, used by one thread).
  mutable double memo_x_ = std::numeric_limits<double>::quiet_NaN(), memo_K_ = 0, memo_L_ = 0,
                 memo_dLdx_ = 0;
  mutable double memo_T_ = std::numeric_limits<double>::quiet_NaN(), memo_h_ = 0;
  mutable ConvectionMemo convection_memo_;
  mutable std::size_t memo_interval_ = 0;  // table interval of the last look-up (a hint)
  mutable FluxMap::Slice memo_slice_;      // the map at the last x (memo_slice_.x; NaN: none)
  mutable double memo_cx_ = std::numeric_limits<double>::quiet_NaN(), memo_cpsi_ = 0, memo_cI_ = 0;
  double V_cmd_ = 0;
  StopMode mode_ = StopMode::Free;
  State scale_, rtol_weights_;
};

}  // namespace vca::dynamics
