// maps.csv and maps.json of a sweep over several currents (issue 15): the flux-linkage and force
// maps psi(x, i), F(x, i) in long format for the time-domain model (`vca simulate --tables
// maps.csv`, docs/theory.md (T6.25)). Column and key names are a contract.
#include <vca/postproc/sweep.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <nlohmann/json.hpp>

#include <vca/common/units.hpp>

namespace vca::postproc {

namespace {

using common::units::mm;

// Row order of maps.csv: position ascending, then current ascending.
std::vector<std::size_t> map_order(const SweepResult& r) {
  std::vector<std::size_t> k_sorted(r.currents.size());
  std::iota(k_sorted.begin(), k_sorted.end(), std::size_t{0});
  std::stable_sort(k_sorted.begin(), k_sorted.end(),
                   [&](std::size_t a, std::size_t b) { return r.currents[a] < r.currents[b]; });
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    for (std::size_t k : k_sorted) rows.push_back(k * r.x.size() + i);
  return rows;
}

const std::vector<std::pair<std::string, std::string>> kColumns = {
    {"x_mm", "coil position [mm]"},
    {"I_A", "current per turn in the coil's reference direction [A]"},
    {"psi_Wb", "flux linkage in the reference direction (T2.21, T3.7) [Wb]"},
    {"F_N", "axial force on the coil, Lorentz (T3.1) [N]: dW'/dx at constant current"},
    {"L_inc_mH", "incremental inductance dpsi/di from the Newton Jacobian (T2.27, T3.9) [mH]"},
    {"coenergy_J", "co-energy W' of the whole field (T2.26) [J]: dW'/di = psi, dW'/dx = F"},
    {"K_N_per_A", "F / I at this current [N/A]; at I = 0 its limit k_B (T3.8)"},
    {"L_app_mH", "apparent inductance, frozen permeability (T2.28) [mH]"},
    {"psi_magnet_Wb", "flux linkage with the coil's current zero (T3.7) [Wb]"},
    {"kB_exact_Vs_per_m", "dpsi_magnet/dx, exact (T3.8) [V s/m]: dF/di at i = 0"},
    {"F_stress_N", "axial force, weighted stress tensor (T3.2) [N]: an independent check of F_N"},
    {"sat_region_fraction", "largest iron-region fraction above the knee (T3.16) [-]"},
    {"saturated", "saturation verdict (T3.16): 1 saturated, 0 not"},
    {"status", "0 solved; 1 Newton did not converge; 2 solver breakdown (values NaN)"}};

// L_app_mH only when the sweep computed it ([postproc] apparent_inductance): a map is a model
// input, and the CSV reader takes finite numbers only.
bool has_column(const SweepResult& r, const std::string& c) { return c != "L_app_mH" || r.post.apparent_inductance; }

}  // namespace

common::CsvTable map_table(const SweepResult& r) {
  common::CsvTable t;
  for (const auto& c : kColumns)
    if (has_column(r, c.first)) t.columns.push_back(c.first);
  for (std::size_t q : map_order(r)) {
    const SweepRow& w = r.rows[q];
    std::vector<double> row = {w.x / mm, w.I, w.psi, w.F_lorentz, w.L_inc / common::units::mH, w.coenergy, w.K,
                               w.L_app / common::units::mH, w.psi_magnet, w.kB_exact, w.F_stress,
                               w.sat.sat_region_fraction, w.ok() ? (w.sat.saturated ? 1.0 : 0.0) : std::nan(""),
                               static_cast<double>(w.status)};
    if (!r.post.apparent_inductance) row.erase(row.begin() + 7);
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string map_report(const SweepResult& r) {
  using J = nlohmann::ordered_json;
  std::vector<double> I(r.currents);
  std::sort(I.begin(), I.end());
  bool symmetric = true;
  for (std::size_t k = 0; k < I.size(); ++k) symmetric = symmetric && I[k] == -I[I.size() - 1 - k];
  const bool has_zero = std::find(I.begin(), I.end(), 0.0) != I.end();
  J xs = J::array();
  for (double x : r.x) xs.push_back(x / mm);
  J units = J::object(), columns = J::object();
  for (const auto& c : kColumns)
    if (has_column(r, c.first)) columns[c.first] = c.second;
  units = {{"x_mm", "mm"},        {"I_A", "A"},         {"psi_Wb", "Wb"},           {"F_N", "N"},
           {"L_inc_mH", "mH"},    {"coenergy_J", "J"},  {"K_N_per_A", "N/A"},       {"L_app_mH", "mH"},
           {"psi_magnet_Wb", "Wb"}, {"kB_exact_Vs_per_m", "V s/m"}, {"F_stress_N", "N"},
           {"sat_region_fraction", "1"}, {"saturated", "1"}, {"status", "1"}};
  if (!r.post.apparent_inductance) units.erase("L_app_mH");
  J failed = J::array();
  for (const auto& w : r.rows)
    if (!w.ok()) failed.push_back({{"x_mm", w.x / mm}, {"I_A", w.I}, {"status", w.status}, {"reason", w.reason}});
  J j;
  j["file"] = "maps.csv";
  j["format"] = "long: one row per (position, current), sorted by x_mm, then I_A; every position at every current";
  j["grid"] = {{"positions", r.x.size()}, {"currents", I.size()}, {"x_mm", xs}, {"I_A", I}};
  j["currents_symmetric_about_0"] = symmetric;
  j["includes_0_A"] = has_zero;
  j["complete"] = failed.empty();
  j["failed"] = failed;
  j["units"] = units;
  j["columns"] = columns;
  j["how_made"] = {
      {"command", "vca sweep over positions x currents (the same solves as table.csv's rows)"},
      {"case", r.case_name},
      {"case_file", r.case_file},
      {"coil", {{"name", r.coil_name}, {"reference_direction", r.coil_sign > 0 ? "+phi" : "-phi"}, {"model", r.coil_model}}},
      {"mesh", {{"dofs", r.dofs}, {"element_order", r.mesh->order}, {"meshed_once", true}}},
      {"solver", {{"residual_tol", r.solver_options.newton.rtol_residual}, {"update_tol", r.solver_options.newton.rtol_update}}},
      {"consistency", "on the fixed band mesh W' is the discrete co-energy: dW'/di = psi and dW'/dx = F hold to the "
                      "Newton tolerance, so psi, F and W' are one potential's data (docs/theory.md T6.25)"},
      {"digits", 17}};
  j["use"] = "vca simulate CASE --tables maps.csv (psi(x, i), F(x, i) model; needs 0 A among the currents)";
  return j.dump(2) + "\n";
}

}  // namespace vca::postproc
