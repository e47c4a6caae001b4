// [dynamics] -> dynamics::DynamicsParams (docs/case-format.md, "[dynamics]").
#include "readers.hpp"

#include <cmath>

#include <fmt/format.h>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/units.hpp>
#include <vca/mesh/cvca.hpp>

namespace vca::casefile {

namespace {
constexpr double max_samples = 1e6;  // controller samples of one simulation (see read_dynamics)
}  // namespace

using namespace vca::dynamics;

namespace {

namespace fs = std::filesystem;

fs::path resolve(const fs::path& case_file, const std::string& rel) {
  const fs::path p(rel);
  if (p.is_absolute()) return p;
  return case_file.parent_path() / p;
}

double celsius_to_K(double T_C) { return T_C + common::units::celsius_offset; }

void parse_mechanical(TomlReader& r, MechanicalParams& m) {
  m.m = r.get_positive("m_g", m.m / common::units::gram) * common::units::gram;
  m.c = r.get_nonnegative("c_N_s_per_m", m.c);
  m.k_s = r.get_nonnegative("k_s_N_per_m", m.k_s);
  if (auto kB = r.get_double_opt("k_B_V_s_per_m")) {
    if (*kB < 0) r.fail("k_B_V_s_per_m", fmt::format("must not be negative (got {})", *kB));
    m.k_B = *kB;
  }
  m.x_min = r.get_double("x_min_mm", m.x_min / common::units::mm) * common::units::mm;
  m.x_max = r.get_double("x_max_mm", m.x_max / common::units::mm) * common::units::mm;
  if (!(m.x_max > m.x_min))
    r.fail("x_max_mm", fmt::format("x_max ({} mm) must be above x_min ({} mm)", m.x_max / common::units::mm,
                                   m.x_min / common::units::mm));
}

void parse_thermal(TomlReader& r, ThermalParams& th, double& T0, const mesh::CvcaParams* cvca) {
  th.enabled = r.get_bool("enabled", true);
  th.C_T = r.get_positive("C_T_J_per_K", th.C_T);
  th.R0 = r.get_positive("R0_ohm", th.R0);
  th.alpha_R = r.get_double("alpha_R_per_K", th.alpha_R);
  const double T0_C = r.get_double("T0_C", 25.0);
  const double Tinf_C = r.get_double("T_ambient_C", 25.0);
  const double Tref_C = r.get_double("T_ref_C", T0_C);
  for (const auto& [key, v] : {std::pair{"T0_C", T0_C}, std::pair{"T_ambient_C", Tinf_C}})
    if (v < -20.0 || v > 200.0)
      r.fail(key, fmt::format("{} C is outside the range the air-property table covers "
                              "(-20 C to 200 C for the coil and the ambient)", v));
  T0 = celsius_to_K(T0_C);
  th.T_inf = celsius_to_K(Tinf_C);
  th.T_ref = celsius_to_K(Tref_C);
  th.x_offset = r.get_double("exposed_offset_mm", 0.0) * common::units::mm;
  if (r.has("coil_diameter_mm")) {
    th.D = r.get_positive("coil_diameter_mm") * common::units::mm;
  } else if (cvca != nullptr) {
    th.D = 2.0 * cvca->coil_r1();
  } else {
    r.fail("coil_diameter_mm", "needed when the case has no [cvca] section (the coil's outer "
                               "diameter for the convection model)");
  }
}

void parse_amplifier(TomlReader& r, AmplifierParams& a) {
  const std::string model = r.get_choice("model", {"circuit", "ideal"}, "circuit");
  a.model = model == "ideal" ? AmplifierModel::Ideal : AmplifierModel::Circuit;
  a.R1 = r.get_positive("R1_ohm", a.R1);
  a.R3 = r.get_positive("R3_ohm", a.R3);
  a.C2 = r.get_positive("C2_pF", a.C2 * 1e12) * 1e-12;
  a.R5 = r.get_positive("R5_ohm", a.R5);
  a.R6 = r.get_positive("R6_ohm", a.R6);
  a.C7 = r.get_positive("C7_nF", a.C7 * 1e9) * 1e-9;
  a.R7 = r.get_positive("R7_ohm", a.R7);
  a.R8 = r.get_positive("R8_ohm", a.R8);
  a.R9 = r.get_positive("R9_ohm", a.R9);
  a.R10 = r.get_nonnegative("R10_ohm", a.R10);
  a.opamp_rail = r.get_positive("opamp_rail_V", a.opamp_rail);
  a.power_rail = r.get_positive("power_rail_V", a.power_rail);
  a.ideal_gain = r.get_positive("ideal_gain_A_per_V", a.ideal_gain);
}

int get_bits(TomlReader& r, const std::string& key) {
  const long long b = r.get_int(key, 0);
  if (b < 0 || b > 24) r.fail(key, fmt::format("must be 0 (ideal) to 24 bits (got {})", b));
  return static_cast<int>(b);
}

void parse_controller(TomlReader& r, ControllerParams& c) {
  c.closed_loop = r.get_choice("loop", {"closed", "open"}, "closed") == "closed";
  c.gain = r.get_double("gain_V_per_mm", c.gain);
  c.zero = r.get_double("zero", c.zero);
  c.pole = r.get_double("pole", c.pole);
  if (std::abs(c.pole) >= 1.0)
    r.fail("pole", fmt::format("|pole| = {} >= 1: the controller itself would be unstable", c.pole));
  c.Ts = r.get_positive("Ts_ms", c.Ts * 1e3) * 1e-3;
  c.u_max = r.get_positive("u_max_V", c.u_max);
  c.adc_bits = get_bits(r, "adc_bits");
  c.adc_range = r.get_positive("adc_range_mm", c.adc_range / common::units::mm) * common::units::mm;
  c.dac_bits = get_bits(r, "dac_bits");
  c.dac_full_scale = r.get_positive("dac_full_scale_V", c.dac_full_scale);
  c.noise_sigma = r.get_nonnegative("noise_mm", 0.0) * common::units::mm;
  const long long seed = r.get_int("seed", 1);
  if (seed < 0) r.fail("seed", "must not be negative");
  c.seed = static_cast<std::uint64_t>(seed);
}

// Two-column CSV (t_s plus @p col) -> breakpoints, t strictly increasing.
void read_series(const fs::path& file, const std::string& col, double scale, std::vector<double>& t,
                 std::vector<double>& v) {
  const common::CsvTable csv = common::read_csv(file);
  t = csv.values("t_s", file.string());
  v = csv.values(col, file.string());
  if (t.empty()) throw common::InputError(file.string(), "t_s", 0, "no data rows");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw common::InputError(file.string(), "t_s", 0,
                       fmt::format("time must be strictly increasing (row {}: {} s after {} s)",
                                   i + 1, t[i], t[i - 1]));
  for (double& x : v) x *= scale;
}

void parse_input(TomlReader& r, Signal& s, bool closed_loop, const fs::path& case_file) {
  const std::string u = closed_loop ? "mm" : "V";
  const double sc = closed_loop ? common::units::mm : 1.0;
  const std::string type =
      r.get_choice("type", {"step", "ramp", "sine", "chirp", "steps", "piecewise"}, "step");
  s.t_start = r.get_nonnegative("t_start_s", 0.0);
  auto val = [&](const std::string& key, double fallback) { return r.get_double(key, fallback) * sc; };
  if (type == "step") {
    s.kind = SignalKind::Step;
    s.initial = val("initial_" + u, 0.0);
    s.amplitude = val("amplitude_" + u, closed_loop ? 50.0 : 0.5);
  } else if (type == "ramp") {
    s.kind = SignalKind::Ramp;
    s.initial = val("initial_" + u, 0.0);
    s.rate = val("rate_" + u + "_per_s", closed_loop ? 50.0 : 0.5);
    s.final = val("final_" + u, closed_loop ? 50.0 : 0.5);
  } else if (type == "sine" || type == "chirp") {
    s.kind = type == "sine" ? SignalKind::Sine : SignalKind::Chirp;
    s.offset = val("offset_" + u, closed_loop ? 30.0 : 0.0);
    s.amplitude = val("amplitude_" + u, closed_loop ? 10.0 : 0.1);
    if (type == "sine") {
      s.f0 = r.get_positive("frequency_Hz", 1.0);
    } else {
      s.f0 = r.get_positive("f0_Hz", 0.5);
      s.f1 = r.get_positive("f1_Hz", 20.0);
      s.t_chirp = r.get_positive("sweep_s", 10.0);
    }
  } else if (type == "steps") {
    s.kind = SignalKind::Steps;
    s.initial = val("low_" + u, closed_loop ? 0.0 : 0.0);
    s.amplitude = val("high_" + u, closed_loop ? 50.0 : 0.5) - s.initial;
    s.period = r.get_positive("period_s", 4.0);
  } else {
    s.kind = SignalKind::Piecewise;
    const fs::path f = resolve(case_file, r.get_string("csv"));
    read_series(f, closed_loop ? "x_ref_mm" : "V_cmd_V", sc, s.t, s.v);
  }
}

}  // namespace

dynamics::DynamicsParams detail::read_dynamics(const toml::table& root, const fs::path& case_file,
                                               const mesh::CvcaParams* cvca) {
  DynamicsParams p = DynamicsParams::paper_defaults();
  const std::string file = case_file.string();
  if (cvca != nullptr) p.thermal.D = 2.0 * cvca->coil_r1();
  const toml::table* dt = section(root, file, "dynamics");
  if (dt == nullptr) {
    if (cvca == nullptr)
      throw common::InputError(file, "dynamics", 0,
                       "the case has neither a [dynamics] nor a [cvca] section: the time-domain "
                       "model needs at least the coil diameter (dynamics.thermal.coil_diameter_mm)");
    return p;
  }
  TomlReader r(file, *dt, "dynamics");

  if (r.has("tables_csv")) p.tables_csv = resolve(case_file, r.get_string("tables_csv"));
  const std::string lk = r.get_choice("inductance", {"auto", "incremental", "apparent"}, "auto");
  p.L_kind = lk == "incremental" ? InductanceKind::Incremental
                                 : (lk == "apparent" ? InductanceKind::Apparent : InductanceKind::Auto);
  p.emf = r.get_choice("emf_model", {"paper", "energy_consistent"}, "paper") == "paper"
              ? EmfModel::Paper
              : EmfModel::EnergyConsistent;
  parse_mechanical(r, p.mech);
  p.x0 = r.get_double("x0_mm", p.mech.x_min / common::units::mm) * common::units::mm;
  if (p.x0 < p.mech.x_min || p.x0 > p.mech.x_max)
    r.fail("x0_mm", fmt::format("{} mm is outside the stops [{}, {}] mm", p.x0 / common::units::mm,
                                p.mech.x_min / common::units::mm, p.mech.x_max / common::units::mm));
  p.sim.duration = r.get_positive("duration_s", p.sim.duration);
  p.sim.rtol = r.get_positive("rtol", p.sim.rtol);
  if (p.sim.rtol < 1e-12 || p.sim.rtol > 1e-2)
    r.fail("rtol", fmt::format("{} is outside [1e-12, 1e-2]", p.sim.rtol));
  const long long every = r.get_int("output_every", 1);
  if (every < 1) r.fail("output_every", "must be at least 1");
  p.sim.output_every = static_cast<int>(every);

  {
    auto sub = r.sub_opt("thermal");
    if (sub) {
      parse_thermal(*sub, p.thermal, p.T0, cvca);
      sub->finish();
    } else if (cvca == nullptr) {
      r.fail("thermal", "missing [dynamics.thermal] with coil_diameter_mm (the case has no [cvca])");
    } else {
      p.T0 = p.thermal.T_inf = p.thermal.T_ref = celsius_to_K(25.0);
    }
  }
  if (auto sub = r.sub_opt("amplifier")) {
    parse_amplifier(*sub, p.amp);
    sub->finish();
  }
  if (auto sub = r.sub_opt("controller")) {
    parse_controller(*sub, p.ctrl);
    sub->finish();
  }
  if (p.sim.duration < p.ctrl.Ts) r.fail("duration_s", "must be at least one sample time");
  // Bounded cost: at most 1e6 controller samples (100 s at the paper's 0.1 ms; each sample is a
  // few RODAS steps and, with output_every = 1, a row of sim.csv of about 200 bytes).
  if (const double samples = p.sim.duration / p.ctrl.Ts; !(samples <= max_samples))
    r.fail("duration_s", fmt::format("duration {:.4g} s / sample time {:.4g} ms = {:.3g} samples, more than {:g}",
                                     p.sim.duration, p.ctrl.Ts * 1e3, samples, max_samples));
  if (auto sub = r.sub_opt("input")) {
    parse_input(*sub, p.input, p.ctrl.closed_loop, case_file);
    sub->finish();
  } else if (!p.ctrl.closed_loop) {
    r.fail("input", "open loop needs an [dynamics.input] command signal (in volts)");
  }
  if (auto sub = r.sub_opt("load")) {
    p.load.constant = sub->get_double("F_N", 0.0);
    if (sub->has("csv")) read_series(resolve(case_file, sub->get_string("csv")), "F_N", 1.0, p.load.t, p.load.F);
    sub->finish();
  }
  r.finish();
  return p;
}

}  // namespace vca::casefile
