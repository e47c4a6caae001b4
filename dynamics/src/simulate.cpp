#include <vca/dynamics/simulate.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>
#include <vca/dynamics/controller.hpp>
#include <vca/dynamics/rodas.hpp>

namespace vca::dynamics {

namespace {

using Stepper = Rodas<kStates, kDynamicStates>;

// Counts right-hand-side evaluations for the statistics.
struct CountingSystem {
  ActuatorModel& model;
  long& evals;
  void rhs(double t, const State& y, State& f) {
    ++evals;
    model.rhs(t, y, f);
  }
  void jacobian(double t, const State& y, const State& f0, Stepper::Mat& J, State& ft) {
    evals += kDynamicStates + (model.params().load.time_varying() ? 1 : 0);
    model.jacobian(t, y, f0, J, ft);
  }
};

// Event function of the current mode, negative while no event (docs/theory.md (T6.16)):
//   Free:  max(x - x_max, x_min - x)   (contact when it reaches 0)
//   AtMax: F_net   (leave when the net force points away, F_net < 0: g = -F_net > 0)
//   AtMin: -F_net  (leave when F_net > 0)
double event_function(const ActuatorModel& m, StopMode mode, double t, const State& y) {
  const MechanicalParams& mp = m.params().mech;
  switch (mode) {
    case StopMode::Free: return std::max(y[idx::x] - mp.x_max, mp.x_min - y[idx::x]);
    case StopMode::AtMax: return -m.outputs(t, y).F_net;
    case StopMode::AtMin: return m.outputs(t, y).F_net;
  }
  return -1;
}

class Integrator {
 public:
  Integrator(ActuatorModel& model, SimResult& res, const SimHooks& hooks)
      : model_(model), res_(res), hooks_(hooks), sys_{model, res.stats.rhs_evals} {
    const double rtol = model.params().sim.rtol;
    atol_ = rtol * model.scale();
    h_ = std::min(1e-6, model.params().ctrl.Ts);
    res_.stats.h_min = std::numeric_limits<double>::infinity();
  }

  // Integrate y from t0 to t1 with the command held; steps end exactly on t1.
  void advance(double t0, double t1, State& y) {
    double t = t0;
    int events_here = 0;
    const double rtol = model_.params().sim.rtol;
    const double h_floor = 1e-14 * std::max(1.0, std::abs(t1));
    // Restart policy at the sample instant t0 (docs/theory.md (T6.22)):
    //  - the held command is bit-for-bit the previous one (e.g. saturated at +-u_max): the
    //    right-hand side is the same function on both sides of t0, there is no discontinuity,
    //    and the step-size sequence simply continues;
    //  - it jumped by dV: the first step is predicted from the first step after the previous
    //    jump (h_ref, accepted with error norm err_ref after a jump dV_ref). The transient a jump
    //    excites is linear in dV and the error estimate is O(h^4), so err(h) ~ err_ref
    //    (dV/dV_ref) (h/h_ref)^4 and h = 0.9 h_ref (err_ref dV/dV_ref)^(-1/4) aims at err = 0.66,
    //    never above the step the smooth solution allowed before t0.
    const double V = model_.command();
    const bool jump = !(V == V_held_);
    const double dV = std::abs(V - V_held_);
    if (jump && dV_ref_ > 0) {
      const double e = std::max(err_ref_, 1e-12) * dV / dV_ref_;
      h_ = std::min(h_, 0.9 * h_ref_ * std::pow(e, -0.25));
    }
    V_held_ = V;
    bool first = jump && std::isfinite(dV);
    if (jump) first_step_ = true;
    while (t < t1) {
      double h = std::min(h_, t1 - t);
      if (t1 - (t + h) < 1e-3 * h) h = t1 - t;  // no sliver steps before the sample instant
      State f0;
      sys_.rhs(t, y, f0);
      bool rejected = false;
      double err = 0;
      for (;;) {
        stepper_.step(sys_, t, y, f0, h, rejected);
        err = stepper_.error_norm(atol_, rtol, model_.rtol_weights());
        if (err <= 1.0 && std::isfinite(err)) break;
        ++res_.stats.rejected;
        h = std::isfinite(err) ? next_step(h, err, true) : 0.25 * h;
        rejected = true;
        if (h < h_floor)
          throw common::SolverError(fmt::format(
              "time integration failed at t = {:.9g} s: step size {:.3g} s below the floor "
              "(error norm {:.3g}; x = {:.6g} mm, v = {:.6g} m/s, I = {:.6g} A, T = {:.6g} C, "
              "command {:.6g} V)",
              t, h, err, y[idx::x] / common::units::mm, y[idx::v], model_.current(y),
              y[idx::T] - common::units::celsius_offset, model_.command()));
      }
      const double h_taken = h;
      State y1 = stepper_.result();
      const StopMode mode = model_.mode();
      const double g0 = event_function(model_, mode, t, y);
      const double g1 = event_function(model_, mode, t + h, y1);
      double t_new = t + h;
      if (g0 <= 0 && g1 > 0) {
        // Locate the event on the integrated solution itself: g(step(t, y, s)) = 0 by the
        // Illinois variant of regula falsi on s in (0, h]. The right end of the final bracket
        // (where g > 0) is taken, so the event has certainly happened there.
        double a = 0, b = h, ga = g0, gb = g1;
        State yb = y1;
        int side = 0;
        for (int it = 0; it < 100 && (b - a) > 1e-12 * std::max(h, 1e-9) + 1e-15; ++it) {
          double s = (a * gb - b * ga) / (gb - ga);
          if (!(s > a && s < b)) s = 0.5 * (a + b);
          stepper_.step(sys_, t, y, f0, s, true);
          const State ys = stepper_.result();
          const double gs = event_function(model_, mode, t + s, ys);
          if (gs > 0) {
            b = s, gb = gs, yb = ys;
            if (side == 1) ga *= 0.5;
            side = 1;
          } else {
            a = s, ga = gs;
            if (side == -1) gb *= 0.5;
            side = -1;
          }
        }
        t_new = t + b;
        y1 = yb;
        apply_event(t_new, y1);
        if (++events_here > 1000)
          throw common::SolverError(fmt::format(
              "end-stop chattering at t = {:.9g} s: more than 1000 contact events in one sample "
              "interval (net force {:.6g} N)",
              t_new, model_.outputs(t_new, y1).F_net));
      }
      y = y1;
      accept(t_new, y, t_new - t);
      if (first) h_ref_ = h_taken, err_ref_ = err, dV_ref_ = dV;
      first = false;
      t = t_new;
      h_ = next_step(h_taken, err, rejected);
      if (!first_step_ && !rejected && h_prev_ > 0 && err > 0) {
        const double gus = 0.9 * h_taken * (h_taken / h_prev_) *
                           std::pow(std::max(err_prev_, 1e-2) / (err * err), 0.25);
        h_ = std::max(h_, std::min(gus, 6.0 * h_taken));
      }
      h_prev_ = h_taken, err_prev_ = std::max(err, 1e-2), first_step_ = false;
      h_ = std::min(h_, model_.params().ctrl.Ts);
    }
  }

 private:
  // Contact: inelastic impact (v -> 0, kinetic energy booked as W_impact), x on the stop;
  // if the net force already points away the mover stays free. Leaving: back to Free.
  void apply_event(double t, State& y) {
    ++res_.stats.events;
    const MechanicalParams& mp = model_.params().mech;
    if (model_.mode() == StopMode::Free) {
      const bool upper = y[idx::x] >= mp.x_max;
      res_.energy.W_impact += 0.5 * mp.m * y[idx::v] * y[idx::v];
      const double v_before = y[idx::v];
      y[idx::x] = upper ? mp.x_max : mp.x_min;
      y[idx::v] = 0;
      const double F = model_.outputs(t, y).F_net;
      res_.events.push_back({t, upper, true, v_before, F});
      const bool pushes_in = upper ? F >= 0 : F <= 0;
      model_.set_mode(pushes_in ? (upper ? StopMode::AtMax : StopMode::AtMin) : StopMode::Free);
    } else {
      res_.events.push_back({t, model_.mode() == StopMode::AtMax, false, 0.0, model_.outputs(t, y).F_net});
      model_.set_mode(StopMode::Free);
    }
  }

  void accept(double t, const State& y, double h) {
    ++res_.stats.steps;
    res_.stats.h_min = std::min(res_.stats.h_min, h);
    res_.stats.h_max = std::max(res_.stats.h_max, h);
    double E = 0, V_o = 0;
    model_.terminal_voltages(y, E, V_o);
    const double I = model_.current(y);
    res_.peak_current = std::max(res_.peak_current, std::abs(I));
    res_.current_min = std::min(res_.current_min, I);
    res_.current_max = std::max(res_.current_max, I);
    if (const FluxMap* map = model_.tables().map.get())
      if (I < map->i_lo() || I > map->i_hi()) ++res_.steps_outside_map;
    res_.peak_amplifier_voltage = std::max(res_.peak_amplifier_voltage, std::abs(V_o));
    res_.peak_coil_voltage = std::max(res_.peak_coil_voltage, std::abs(E));
    res_.max_temperature = std::max(res_.max_temperature, y[idx::T]);
    if (hooks_.on_step) hooks_.on_step(t, y);
  }

  ActuatorModel& model_;
  SimResult& res_;
  const SimHooks& hooks_;
  CountingSystem sys_;
  Stepper stepper_;
  State atol_;
  double h_;
  double V_held_ = std::numeric_limits<double>::quiet_NaN();  // command of the last interval
  double h_prev_ = 0, err_prev_ = 0;
  bool first_step_ = true;
  double h_ref_ = 0, err_ref_ = 0, dV_ref_ = 0;  // first step after the last jump (see advance)
};

StopMode initial_mode(const ActuatorModel& m, const State& y) {
  const MechanicalParams& mp = m.params().mech;
  const double F = m.outputs(0.0, y).F_net;
  if (y[idx::x] <= mp.x_min && F <= 0) return StopMode::AtMin;
  if (y[idx::x] >= mp.x_max && F >= 0) return StopMode::AtMax;
  return StopMode::Free;
}

}  // namespace

SimResult simulate(const DynamicsParams& p, const ActuatorTables& tables, const SimHooks& hooks) {
  SimResult res;
  ActuatorModel model(p, tables);
  State y = model.initial_state();
  if (p.x0 < p.mech.x_min || p.x0 > p.mech.x_max)
    throw common::InputError("", "dynamics.x0_mm", 0,
                     fmt::format("initial position {} mm is outside the stops [{}, {}] mm",
                                 p.x0 / common::units::mm, p.mech.x_min / common::units::mm, p.mech.x_max / common::units::mm));
  const double tol = 1e-9;
  if (tables.x_lo() > p.mech.x_min + tol || tables.x_hi() < p.mech.x_max - tol)
    throw common::InputError(tables.source, "x_mm", 0,
                     fmt::format("the table covers [{}, {}] mm but the stroke between the end stops "
                                 "is [{}, {}] mm: the table must cover the whole stroke",
                                 tables.x_lo() / common::units::mm, tables.x_hi() / common::units::mm,
                                 p.mech.x_min / common::units::mm, p.mech.x_max / common::units::mm));
  model.set_mode(initial_mode(model, y));
  res.max_temperature = y[idx::T];
  res.current_min = res.current_max = model.current(y);
  const State y_start = y;

  const ControllerParams& cp = p.ctrl;
  LeadController ctrl(cp);
  GaussianNoise noise(cp.seed);
  Integrator integ(model, res, hooks);
  const long n_samples = static_cast<long>(std::floor(p.sim.duration / cp.Ts + 1e-9));
  const int every = std::max(1, p.sim.output_every);
  res.samples.reserve(static_cast<std::size_t>(n_samples / every + 2));

  auto record = [&](double t, double ref, double meas) {
    const ModelOutputs o = model.outputs(t, y);
    const StopMode md = model.mode();
    res.samples.push_back({t, y[idx::x], y[idx::v], o.I, model.command(), o.E, o.V_o,
                           y[idx::T], o.R, o.F_A, o.F_E, ref, meas, o.K, o.L,
                           md == StopMode::AtMin ? -1 : (md == StopMode::AtMax ? 1 : 0)});
  };

  for (long k = 0; k <= n_samples; ++k) {
    const double t = static_cast<double>(k) * cp.Ts;
    const double ref = p.input(t);
    double meas = y[idx::x];
    double V = 0;
    if (cp.closed_loop) {
      // Sensor: noise, then the ADC of the 100 mm potentiometer (T6.19).
      if (cp.noise_sigma > 0) meas += cp.noise_sigma * noise.next();
      meas = cp.adc_bits > 0 ? quantize(meas, cp.adc_bits, 0.0, cp.adc_range) : meas;
      const double u = ctrl.update((ref - meas) / common::units::mm);
      V = quantize(u, cp.dac_bits, -cp.dac_full_scale, cp.dac_full_scale);
      V = std::clamp(V, -cp.u_max, cp.u_max);
    } else {
      V = std::clamp(quantize(ref, cp.dac_bits, -cp.dac_full_scale, cp.dac_full_scale), -cp.u_max,
                     cp.u_max);
    }
    model.set_command(V);
    if (p.amp.model == AmplifierModel::Ideal) {
      model.set_current(y, p.amp.ideal_gain * V);
      // The held current jumps at the sample, and the stop's event function -+F_net with it:
      // it jumps across 0 instead of crossing it inside a step, so a stop the new force pulls
      // away from is left here (before, a mover resting on a stop stayed there for good).
      const StopMode md = model.mode();
      if (md != StopMode::Free) {
        const double F = model.outputs(t, y).F_net;
        if (md == StopMode::AtMin ? F > 0 : F < 0) {
          res.events.push_back({t, md == StopMode::AtMax, false, 0.0, F});
          ++res.stats.events;
          model.set_mode(StopMode::Free);
        }
      }
    }
    if (k % every == 0 || k == n_samples) record(t, ref, meas);
    if (k == n_samples) break;
    if (hooks.on_sample) hooks.on_sample(k, n_samples);
    integ.advance(t, static_cast<double>(k + 1) * cp.Ts, y);
  }

  res.final_state = y;
  EnergyAccount& e = res.energy;
  e.W_in = y[idx::W_in];
  e.W_joule = y[idx::W_J];
  e.W_damp = y[idx::W_d];
  e.W_load = y[idx::W_load];
  e.W_conv = y[idx::W_conv];
  e.W_rel = y[idx::W_rel];
  e.W_act = y[idx::W_act];
  const MechanicalParams& mp = p.mech;
  e.dW_kin = 0.5 * mp.m * (y[idx::v] * y[idx::v] - y_start[idx::v] * y_start[idx::v]);
  e.dW_spring = 0.5 * mp.k_s * (y[idx::x] * y[idx::x] - y_start[idx::x] * y_start[idx::x]);
  if (model.uses_map()) {
    e.dW_mag = model.stored_energy(y) - model.stored_energy(y_start);
  } else {
    const double L1 = tables.L_of_x(y[idx::x]), L0 = tables.L_of_x(y_start[idx::x]);
    e.dW_mag = 0.5 * (L1 * y[idx::I] * y[idx::I] - L0 * y_start[idx::I] * y_start[idx::I]);
  }
  e.dW_heat = p.thermal.C_T * (y[idx::T] - y_start[idx::T]);
  return res;
}

}  // namespace vca::dynamics
