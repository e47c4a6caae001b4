// vca simulate CASE [--tables table.csv] [-o DIR]: the time-domain actuator model (paper section 5)
// in closed (or open) loop, driven by the K(x)/L(x) table of `vca sweep`.
// Writes sim.csv, sim.json, position.png, control_effort.png, current.png, temperature.png.
#include <cmath>
#include <cstdio>
#include <memory>

#include <vca/common/error.hpp>
#include <vca/common/log.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/common/progress.hpp>
#include <vca/common/units.hpp>
#include <vca/dynamics/params.hpp>
#include <vca/casefile/case.hpp>
#include <vca/dynamics/report.hpp>
#include <vca/dynamics/simulate.hpp>
#include <vca/dynamics/tables.hpp>

#include "commands.hpp"

namespace vca::app {

namespace {
struct SimulateOptions {
  std::string case_file;
  std::string tables;
  std::string out = "out/simulate";
};

int run_simulate(const SimulateOptions& o) {
  namespace dyn = vca::dynamics;
  // A case with geometry is loaded (and validated) by load_case(); its [cvca] gives the coil
  // diameter. A case that holds only [dynamics] (the tables come from elsewhere) is read as is.
  const dyn::DynamicsParams p = casefile::read_dynamics_file(o.case_file);
  std::filesystem::path table_file = o.tables.empty() ? p.tables_csv : std::filesystem::path(o.tables);
  if (table_file.empty())
    throw common::InputError(o.case_file, "dynamics.tables_csv", 0,
                     "no K(x)/L(x) table: pass --tables FILE (the table.csv that `vca sweep` "
                     "writes) or set tables_csv in [dynamics]");
  if (!std::filesystem::exists(table_file))
    throw common::InputError(table_file.string(), "", 0, "table file not found");
  const dyn::ActuatorTables tables = dyn::read_actuator_tables(table_file, p.L_kind);
  if (tables.map)
    common::log::info("simulate: {} s, {} loop, psi(x, i)/F(x, i) map {} ({} positions x {} currents)",
                      p.sim.duration, p.ctrl.closed_loop ? "closed" : "open", table_file.string(),
                      tables.map->x().size(), tables.map->currents().size());
  else
    common::log::info("simulate: {} s, {} loop, table {} ({} rows, {})", p.sim.duration,
                      p.ctrl.closed_loop ? "closed" : "open", table_file.string(), tables.x.size(),
                      tables.L_column);
  if (tables.map && (p.mech.k_B || p.emf == dyn::EmfModel::Paper))
    common::log::info("simulate: the map model is energy-consistent by construction (T6.27): emf_model{} "
                      "not used (back-EMF dpsi/dx v and force dW/dx from the map)",
                      p.mech.k_B ? " and k_B_V_s_per_m are" : " is");
  common::OutputDir out(o.out);  // created before the run: a bad -o fails fast
  dyn::SimHooks hooks;
  std::unique_ptr<common::Progress> bar;
  const long n = static_cast<long>(std::floor(p.sim.duration / p.ctrl.Ts + 1e-9));
  if (p.sim.duration >= 20.0) bar = std::make_unique<common::Progress>("simulate", static_cast<std::size_t>(n / 1000 + 1));
  if (bar) hooks.on_sample = [&](long k, long) { if (k % 1000 == 0) bar->tick(); };
  const dyn::SimResult r = dyn::simulate(p, tables, hooks);
  if (bar) bar->done();
  if (tables.map && r.steps_outside_map > 0)
    common::log::warn("simulate: the current left the map's range [{}, {}] A on {} steps (reached {:.3f} ... {:.3f} A): "
                      "the map was continued beyond its end currents (sim.json table_model.outside_map); sweep "
                      "wider currents for an exact model there",
                      tables.map->i_lo(), tables.map->i_hi(), r.steps_outside_map, r.current_min, r.current_max);
  dyn::write_simulation(out, p, tables, r);
  out.commit();
  const dyn::StepMetrics m = dyn::position_metrics(p, r);
  common::log::info("simulate: final x = {:.3f} mm, peak I = {:.3f} A, T = {:.2f} C, {} steps ({} rejected), "
            "{} stop events -> {}",
            m.final_value / common::units::mm, r.peak_current, r.final_state[dyn::idx::T] - common::units::celsius_offset,
            r.stats.steps, r.stats.rejected, r.stats.events, o.out);
  return common::exit_ok;
}
}  // namespace

void register_simulate(CLI::App& app, Action& action) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Time-domain actuator model (servo amplifier, coil, mover with end stops, coil "
                  "temperature, digital lead controller) driven by a K(x)/L(x) table");
  sub->add_option("CASE", o->case_file, "Case file (TOML) with a [dynamics] section")->required();
  sub->add_option("--tables", o->tables,
                  "K(x)/L(x) table CSV (x_mm, K_N_per_A, L_inc_mH or L_app_mH), e.g. the sweep's "
                  "table.csv, or the psi(x, i)/F(x, i) map maps.csv of a sweep over currents "
                  "(recognised by its columns); default: the case's dynamics.tables_csv");
  sub->add_option("-o,--out,--output", o->out, "Output directory")->capture_default_str();
  sub->callback([o, &action] { action = [o] { return run_simulate(*o); }; });
}

}  // namespace vca::app
