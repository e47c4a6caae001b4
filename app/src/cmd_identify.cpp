// vca identify DATA.csv [-o DIR] [--mass-g M] [--gain-A-per-V G]: fit the open-loop G(s) of the
// paper's (17) to command/position data (t_s, V_cmd_V, x_mm), paper section 4.2.
// Writes identify.json, fit.csv and fit.png.
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/dynamics/identify.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

#include "commands.hpp"

#include "parse_options.hpp"

namespace vca::app {

namespace {
struct IdentifyOptions {
  std::string data;
  std::string out = "out/identify";
  double mass_g = 0;      // > 0: also report c and k_s (17)
  double gain_A_per_V = 1.7;  // amplifier transconductance: K_f = K m / gain
};

int run_identify(const IdentifyOptions& o) {
  namespace dyn = vca::dynamics;
  if (!std::filesystem::exists(o.data)) throw common::InputError(o.data, "", 0, "data file not found");
  // --mass-g 0 (the default) means "not given"; anything else must be a real mass.
  if (o.mass_g != 0) check_positive_option(o.mass_g, "--mass-g", "grams");
  check_positive_option(o.gain_A_per_V, "--gain-A-per-V", "A/V");
  const dyn::IdentData d = dyn::read_ident_data(o.data);
  common::OutputDir out(o.out);
  const dyn::IdentResult r = dyn::identify_second_order(d);
  nlohmann::json j;
  j["model"] = "G(s) = K / (s^2 + a1 s + a0), x in mm, V in volts (paper eq. 17)";
  j["K_mm_per_V_s2"] = r.K;
  j["a1_per_s"] = r.a1;
  j["a0_per_s2"] = r.a0;
  j["se_K_mm_per_V_s2"] = r.se_K;
  j["se_a1_per_s"] = r.se_a1;
  j["se_a0_per_s2"] = r.se_a0;
  j["omega_n_rad_per_s"] = r.omega_n();
  j["zeta"] = r.zeta();
  j["dc_gain_mm_per_V"] = r.K / r.a0;
  j["x0_mm"] = r.x0;
  j["rms_residual_mm"] = r.rms_residual;
  j["fit_percent"] = r.fit_percent;
  j["evaluations"] = r.evaluations;
  j["samples"] = d.t.size();
  if (o.mass_g > 0) {
    const double m = o.mass_g * 1e-3;
    j["mass_kg"] = m;
    j["c_N_s_per_m"] = r.a1 * m;
    j["k_s_N_per_m"] = r.a0 * m;
    j["K_f_N_per_A"] = r.K * 1e-3 * m / o.gain_A_per_V;  // K [mm/(V s^2)] = 1e3 gain K_f / m
  }
  out.write_text("identify.json", j.dump(2) + "\n");
  common::CsvTable csv;
  csv.columns = {"t_s", "V_cmd_V", "x_mm", "x_fit_mm"};
  for (std::size_t k = 0; k < d.t.size(); ++k) csv.rows.push_back({d.t[k], d.V[k], d.x[k], r.x_fit[k]});
  out.write("fit.csv", [&](std::ostream& s) { common::write_csv(s, csv); });
  plot::Panel fit{fmt::format("Identified G(s) = {:.1f} / (s^2 + {:.3f} s + {:.3f})", r.K, r.a1, r.a0),
                  "time [s]", "position x [mm]", {}};
  fit.x_margin = 0;
  fit.series.push_back({"measured", d.t, d.x, {31, 119, 180}, 1.5, plot::Style::Line});
  fit.series.push_back({"fitted G(s)", d.t, r.x_fit, {214, 39, 40}, 1.5, plot::Style::Dashed});
  const raster::Image img = plot::render(plot::Figure{{std::move(fit)}}).image;
  out.write("fit.png", [&](std::ostream& s) { raster::write_png(img, s); });
  out.commit();
  common::log::info("identify: K = {:.2f} mm/(V s^2), a1 = {:.4f} 1/s, a0 = {:.4f} 1/s^2 (fit {:.2f} %) -> {}",
            r.K, r.a1, r.a0, r.fit_percent, o.out);
  return common::exit_ok;
}
}  // namespace

void register_identify(CLI::App& app, Action& action) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "identify", "Fit the second-order open-loop G(s) (paper eq. 17) to command/position data");
  sub->add_option("DATA", o->data, "CSV with t_s, V_cmd_V, x_mm (uniform sampling)")->required();
  sub->add_option("-o,--out,--output", o->out, "Output directory")->capture_default_str();
  sub->add_option("--mass-g", o->mass_g, "Moving mass [g]: also report c, k_s and K_f");
  sub->add_option("--gain-A-per-V", o->gain_A_per_V, "Amplifier gain [A/V] for K_f")->capture_default_str();
  sub->callback([o, &action] { action = [o] { return run_identify(*o); }; });
}

}  // namespace vca::app
