#include <vca/dynamics/report.hpp>

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <vca/common/csv.hpp>
#include <vca/common/units.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

namespace vca::dynamics {

namespace {
const char* signal_name(SignalKind k) {
  switch (k) {
    case SignalKind::Step: return "step";
    case SignalKind::Ramp: return "ramp";
    case SignalKind::Sine: return "sine";
    case SignalKind::Chirp: return "chirp";
    case SignalKind::Steps: return "steps";
    case SignalKind::Piecewise: return "piecewise";
  }
  return "?";
}

nlohmann::json opt(const std::optional<double>& v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

// sim.json "table_model": which model the tables drive and what it assumes (docs/theory.md 6.3).
nlohmann::json table_model_json(const DynamicsParams& p, const ActuatorTables& tables, const SimResult& r) {
  using nlohmann::json;
  if (const FluxMap* m = tables.map.get()) {
    const bool inside = r.current_min >= m->i_lo() && r.current_max <= m->i_hi();
    return {{"name", "psi_F_map"},
            {"electrical_state", "psi: dpsi/dt = E - R(T) i, i = i(x, psi) by the monotone inverse (T6.26)"},
            {"force", "F = dW/dx of the interpolated co-energy W(x, i), psi = dW/di: energy-consistent by "
                      "construction; at the map's nodes F, psi and L_inc are the FEA's (T6.25), (T6.27)"},
            {"interpolation", "quintic Hermite co-energy surface in x and i (nodal W, psi, L_inc, F exact; "
                              "their other derivatives by three-point differences of F): psi and F C1 in x and "
                              "i, psi monotone in i (checked)"},
            {"emf_model", "not used: the map model is energy-consistent"},
            {"positions", m->x().size()},
            {"x_min_mm", m->x_lo() / common::units::mm},
            {"x_max_mm", m->x_hi() / common::units::mm},
            {"currents_A", m->currents()},
            {"outside_map",
             {{"policy", "continued C1 beyond the end currents (psi linear in i with the end L_inc) and reported"},
              {"current_min_A", r.current_min},
              {"current_max_A", r.current_max},
              {"accepted_steps_outside", r.steps_outside_map},
              {"inside", inside}}}};
  }
  const bool ec = p.emf == EmfModel::EnergyConsistent;
  std::string force, emf;
  if (!ec) {
    force = "F = K(x) I (24), as printed";
    emf = p.mech.k_B ? "k_B v with the constant k_B (22)" : "K(x) v (22), k_B = K (T6.8)";
  } else {
    force = tables.I0 ? "F = K I + (L'/2) I (I - I0): the table's force K I0 at I0, k_B I + L' I^2/2 (T6.7)"
                      : "F = K I + L' I^2/2: the table has no current, its K is taken as the small-signal k_B (T6.7)";
    emf = p.mech.k_B ? "k_B v + L' v I with the constant k_B"
                     : "(K - (I0/2) L') v + L' v I = d psi/dt - L dI/dt (T6.7)";
  }
  return {{"name", "K_L"},
          {"electrical_state", "I: L(x) dI/dt = E - R(T) I - EMF"},
          {"emf_model", ec ? "energy_consistent" : "paper"},
          {"table_current_A", tables.I0 ? json(*tables.I0) : json(nullptr)},
          {"force", force},
          {"back_emf", emf},
          {"exact_when", "the magnetic circuit is linear in the coil current (psi = psi_m(x) + L(x) i: no "
                         "saturation that the current changes); otherwise exact at the table's current only"}};
}
}  // namespace

StepMetrics position_metrics(const DynamicsParams& p, const SimResult& r) {
  std::vector<double> t, x;
  t.reserve(r.samples.size());
  x.reserve(r.samples.size());
  for (const auto& s : r.samples) t.push_back(s.t), x.push_back(s.x);
  const double ref = r.samples.empty() ? 0.0 : (p.ctrl.closed_loop ? r.samples.back().x_ref : x.back());
  StepMetrics m;
  if (p.ctrl.closed_loop && p.input.kind == SignalKind::Step) {
    m = step_metrics(t, x, p.input.t_start, p.x0, ref);
  } else {
    m.final_value = x.empty() ? 0.0 : x.back();
    m.steady_state_error = p.ctrl.closed_loop ? ref - m.final_value : 0.0;
  }
  return m;
}

std::string summary_json(const DynamicsParams& p, const ActuatorTables& tables, const SimResult& r) {
  using nlohmann::json;
  const StepMetrics m = position_metrics(p, r);
  json j;
  j["input_type"] = signal_name(p.input.kind);
  j["loop"] = p.ctrl.closed_loop ? "closed" : "open";
  j["duration_s"] = p.sim.duration;
  j["rise_time_s"] = opt(m.rise_time);
  j["overshoot_pct"] = opt(m.overshoot_pct);
  j["settling_time_s"] = opt(m.settling_time);
  j["final_position_mm"] = m.final_value / common::units::mm;
  j["steady_state_error_mm"] = p.ctrl.closed_loop ? json(m.steady_state_error / common::units::mm) : json(nullptr);
  j["peak_current_A"] = r.peak_current;
  j["peak_amplifier_voltage_V"] = r.peak_amplifier_voltage;
  j["peak_coil_voltage_V"] = r.peak_coil_voltage;
  double peak_cmd = 0;
  for (const auto& s : r.samples) peak_cmd = std::max(peak_cmd, std::abs(s.V_cmd));
  j["peak_command_V"] = peak_cmd;
  j["final_temperature_C"] = r.final_state[idx::T] - common::units::celsius_offset;
  j["max_temperature_C"] = r.max_temperature - common::units::celsius_offset;
  j["final_resistance_ohm"] = coil_resistance(p.thermal, r.final_state[idx::T]);
  const EnergyAccount& e = r.energy;
  // (T6.23): the paper's EMF leaves out L' v I, whose energy is W_rel; the consistent one does not.
  const double elec = e.W_in - e.W_joule - e.W_act - e.dW_mag + (p.emf == EmfModel::Paper ? e.W_rel : 0.0);
  const double mech = e.W_act - e.dW_kin - e.dW_spring - e.W_damp - e.W_load - e.W_impact;
  j["energy_J"] = {{"electrical_input", e.W_in},       {"joule", e.W_joule},
                   {"actuator_work", e.W_act},          {"magnetic_stored_change", e.dW_mag},
                   {"reluctance_defect", e.W_rel},      {"kinetic_change", e.dW_kin},
                   {"spring_change", e.dW_spring},      {"damping", e.W_damp},
                   {"load", e.W_load},                  {"impact_loss", e.W_impact},
                   {"heat_to_air", e.W_conv},           {"coil_heat_change", e.dW_heat},
                   {"electrical_residual", elec},       {"mechanical_residual", mech}};
  j["integrator"] = {{"method", "RODAS (Rosenbrock 4(3), L-stable)"},
                     {"rtol", p.sim.rtol},
                     {"steps", r.stats.steps},
                     {"rejected", r.stats.rejected},
                     {"events", r.stats.events},
                     {"rhs_evaluations", r.stats.rhs_evals},
                     {"h_min_s", r.stats.h_min},
                     {"h_max_s", r.stats.h_max}};
  j["table_model"] = table_model_json(p, tables, r);
  j["tables"] = {{"source", tables.source},
                 {"inductance_column", tables.L_column},
                 {"x_min_mm", tables.x_lo() / common::units::mm},
                 {"x_max_mm", tables.x_hi() / common::units::mm},
                 {"K_min_N_per_A", tables.K_of_x.min_value()},
                 {"K_max_N_per_A", tables.K_of_x.max_value()},
                 {"L_min_mH", tables.L_of_x.min_value() / common::units::mH},
                 {"L_max_mH", tables.L_of_x.max_value() / common::units::mH}};
  if (p.amp.model == AmplifierModel::Circuit) {
    const double R = p.thermal.R0;
    j["amplifier"] = {
        {"model", "circuit"},
        {"dc_gain_A_per_V", p.amp.dc_gain()},
        {"bandwidth_at_L_min_Hz", amplifier_bandwidth_Hz(p.amp, R, tables.L_of_x.min_value())},
        {"bandwidth_at_L_max_Hz", amplifier_bandwidth_Hz(p.amp, R, tables.L_of_x.max_value())}};
  } else {
    j["amplifier"] = {{"model", "ideal"}, {"dc_gain_A_per_V", p.amp.ideal_gain}};
  }
  return j.dump(2) + "\n";
}

void write_simulation(common::OutputDir& out, const DynamicsParams& p, const ActuatorTables& tables,
                      const SimResult& r, const std::string& prefix) {
  common::CsvTable csv;
  csv.columns = {"t_s",     "x_mm",     "v_m_per_s", "I_A",       "V_cmd_V",   "E_V",
                 "T_coil_C", "R_ohm",   "F_N",       "x_ref_mm",  "x_meas_mm", "V_amp_V",
                 "F_load_N", "K_N_per_A", "L_mH",    "at_stop"};
  csv.rows.reserve(r.samples.size());
  for (const auto& s : r.samples)
    csv.rows.push_back({s.t, s.x / common::units::mm, s.v, s.I, s.V_cmd, s.E, s.T - common::units::celsius_offset,
                        s.R, s.F, p.ctrl.closed_loop ? s.x_ref / common::units::mm : 0.0,
                        s.x_meas / common::units::mm, s.V_o, s.F_E, s.K, s.L / common::units::mH,
                        static_cast<double>(s.stop)});
  out.write(prefix + "sim.csv", [&](std::ostream& o) { common::write_csv(o, csv); });
  out.write_text(prefix + "sim.json", summary_json(p, tables, r));

  std::vector<double> t, x, xr, V, I, T;
  for (const auto& s : r.samples) {
    t.push_back(s.t), x.push_back(s.x / common::units::mm), xr.push_back(s.x_ref / common::units::mm);
    V.push_back(s.V_cmd), I.push_back(s.I), T.push_back(s.T - common::units::celsius_offset);
  }
  const std::string loop = p.ctrl.closed_loop ? "closed loop" : "open loop";
  // One 1000 x 600 panel per quantity over time (no margin on the time axis).
  auto emit = [&](const std::string& name, const std::string& title, const std::string& ylabel,
                  std::vector<plot::Series> series) {
    plot::Panel panel{title, "time [s]", ylabel, std::move(series)};
    panel.x_margin = 0;
    const raster::Image img = plot::render(plot::Figure{{std::move(panel)}}).image;
    out.write(prefix + name, [&](std::ostream& o) { raster::write_png(img, o); });
  };
  std::vector<plot::Series> pos{{"x (model)", t, x, {31, 119, 180}, 2.0, plot::Style::Line}};
  if (p.ctrl.closed_loop) pos.push_back({"reference", t, xr, {214, 39, 40}, 1.5, plot::Style::Dashed});
  emit("position.png", fmt::format("Rotor position ({}, {} input)", loop, signal_name(p.input.kind)),
       "position x [mm]", std::move(pos));
  emit("control_effort.png", "Control effort (command voltage to the servo amplifier)", "V_cmd [V]",
       {{"", t, V, {44, 160, 44}, 2.0, plot::Style::Line}});
  emit("current.png", "Coil current", "I [A]", {{"", t, I, {255, 127, 14}, 2.0, plot::Style::Line}});
  emit("temperature.png", "Coil temperature", "T_coil [C]", {{"", t, T, {148, 103, 189}, 2.0, plot::Style::Line}});
}

}  // namespace vca::dynamics
