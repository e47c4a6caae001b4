#pragma once
// Sampled-data simulation: the digital controller runs at the sample instants t_k = k Ts, its
// output is held (ZOH) and the plant ODE is integrated exactly from one instant to the next with
// adaptive RODAS steps; end-stop contacts are located as events by root finding on the
// integrated solution.                                     docs/theory.md (T6.18)-(T6.22)
#include <functional>
#include <string>
#include <vector>

#include <vca/dynamics/model.hpp>
#include <vca/dynamics/params.hpp>
#include <vca/dynamics/tables.hpp>

namespace vca::dynamics {

/// One output row (at a sample instant, after the controller has updated the command).
struct SimSample {
  double t;        ///< [s]
  double x, v, I;  ///< [m], [m/s], [A]
  double V_cmd;    ///< command voltage held from t on [V]
  double E;        ///< coil terminal voltage [V]
  double V_o;      ///< amplifier output voltage [V]
  double T;        ///< coil temperature [K]
  double R;        ///< coil resistance [ohm]
  double F;        ///< actuator force [N]
  double F_E;      ///< load force [N]
  double x_ref;    ///< reference [m] (closed loop) or command input (open loop, [V])
  double x_meas;   ///< measured position after noise/ADC [m]
  double K, L;     ///< table values at x [N/A], [H]
  int stop;        ///< -1 at the lower stop, +1 at the upper, 0 free
};

struct EnergyAccount {
  double W_in = 0;      ///< int E I dt [J]
  double W_joule = 0;   ///< int R I^2 dt
  double W_damp = 0;    ///< int c v^2 dt
  double W_load = 0;    ///< int F_E v dt
  double W_conv = 0;    ///< heat to the air
  double W_rel = 0;     ///< int (1/2) L'(x) v I^2 dt (the paper model's energy defect)
  double W_act = 0;     ///< int F_A v dt
  double W_impact = 0;  ///< kinetic energy lost in the (inelastic) stop impacts
  double dW_kin = 0, dW_spring = 0, dW_mag = 0, dW_heat = 0;  ///< changes of stored energies
};

struct SimStats {
  long steps = 0, rejected = 0, events = 0, rhs_evals = 0;
  double h_min = 0, h_max = 0;  ///< smallest/largest accepted step [s]
};

/// An end-stop event: contact (the mover reaches a stop) or release (it leaves).
struct StopEvent {
  double t;         ///< [s]
  bool upper;       ///< the upper (x_max) stop
  bool contact;     ///< true: contact, false: release
  double v_before;  ///< velocity just before contact [m/s] (0 for a release)
  double F_net;     ///< net force on the mover at the event [N] (without the stop reaction)
};

struct SimResult {
  std::vector<SimSample> samples;
  std::vector<StopEvent> events;
  double peak_current = 0;           ///< max |I| over all accepted steps [A]
  double peak_amplifier_voltage = 0; ///< max |V_o| [V]
  double peak_coil_voltage = 0;      ///< max |E| [V]
  double max_temperature = 0;        ///< [K]
  double current_min = 0, current_max = 0;  ///< range of the coil current over accepted steps [A]
  long steps_outside_map = 0;        ///< accepted steps with the current outside the map's currents
  EnergyAccount energy;
  SimStats stats;
  State final_state;
};

/// Options for tests: hooks into the loop.
struct SimHooks {
  /// Called after each accepted step with (t_end, y_end).
  std::function<void(double, const State&)> on_step;
  /// Called at each sample instant k of n (progress reporting).
  std::function<void(long, long)> on_sample;
};

/// Run the model. Throws SolverError with diagnostics if the step size collapses.
SimResult simulate(const DynamicsParams& p, const ActuatorTables& tables,
                   const SimHooks& hooks = {});

}  // namespace vca::dynamics
