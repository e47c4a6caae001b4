// [design] -> design::DesignSettings (docs/case-format.md, "[design]").
#include "readers.hpp"

#include <cmath>

#include <fmt/format.h>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

#include <vca/mesh/problem.hpp>

namespace vca::casefile {

using namespace vca::design;

namespace {

/// [base_min, base_max] in the file's unit (x scale -> SI); base_max at most @p limit (file unit):
/// the optimiser samples the interval, so it must be finite after scaling (issue 13:
/// J_A_per_mm2_max = 1e308 overflowed to inf and was an internal error).
Interval read_interval(TomlReader& t, const std::string& base, double lo, double hi, double scale, double limit) {
  Interval iv;
  iv.lo = t.get_nonnegative(base + "_min", lo) * scale;
  const double hi_given = t.get_positive(base + "_max", hi);
  if (!(hi_given <= limit)) t.fail(base + "_max", fmt::format("{:g} is above the largest accepted, {:g}", hi_given, limit));
  iv.hi = hi_given * scale;
  if (!(iv.hi > iv.lo))
    t.fail(base + "_max", fmt::format("must exceed {}_min ({} <= {})", base, iv.hi / scale, iv.lo / scale));
  return iv;
}

std::array<double, 3> read_triple_mm(TomlReader& t, const std::string& key, std::array<double, 3> fallback_m) {
  if (!t.has(key)) {
    t.accept(key);
    return fallback_m;
  }
  const auto v = t.get_double_array(key);
  if (v.size() != 3) t.fail(key, fmt::format("expected 3 values [r, g, r_m] in mm, got {}", v.size()));
  for (double x : v)
    if (!(x > 0)) t.fail(key, "values must be positive");
  return {v[0] * common::units::mm, v[1] * common::units::mm, v[2] * common::units::mm};
}

std::size_t read_count(TomlReader& t, const std::string& key, long long fallback, long long min) {
  const long long v = t.get_int(key, fallback);
  if (v < min) t.fail(key, fmt::format("must be >= {} (got {})", min, v));
  return static_cast<std::size_t>(v);
}

}  // namespace

design::DesignSettings detail::read_design(const toml::table& root, const std::string& file,
                                           const std::map<std::string, mesh::MaterialSpec>& materials,
                                           const mesh::CvcaParams* cvca) {
  static const toml::table empty;
  const toml::table* sec = section(root, file, "design");
  TomlReader t(file, sec ? *sec : empty, "design");
  DesignSettings s;
  s.file = file;
  if (cvca) {
    s.case_cvca = *cvca;
    s.spec.N = cvca->N;
    s.magnet_material = cvca->magnet_material;
    s.core_material = cvca->core_material;
    s.coil_material = cvca->coil_material;
  }

  // Table 1.
  // Limits: 10 T (no iron circuit carries more), the coil's 1e5 A/mm^2 (mesh::max_current_density)
  // and 10 m (the [cvca] length range).
  s.bounds.B_g = read_interval(t, "B_g_T", 0.0, 2.0, 1.0, 10.0);
  s.bounds.J = read_interval(t, "J_A_per_mm2", 0.0, 6.5, common::units::A_per_mm2,
                             mesh::max_current_density / common::units::A_per_mm2);
  s.bounds.l_m = read_interval(t, "l_m_mm", 0.0, 900.0, common::units::mm, 1e4);
  s.bounds.l = read_interval(t, "l_mm", 0.0, 90.0, common::units::mm, 1e4);

  // Constraints g3-g6 and the coil data of section 2.1.
  s.spec.F = t.get_positive("F_N", 15.0);
  s.spec.s = t.get_positive("s_mm", 65.0) * common::units::mm;
  s.spec.c = t.get_nonnegative("c_mm", 2.0) * common::units::mm;
  s.spec.P_max = t.get_positive("P_max_W", 40.0);
  s.spec.N = t.get_positive("N", s.spec.N);
  s.spec.rho = t.get_positive("rho_ohm_m", 1.68e-8);

  // g1, g2: the magnet's working point, from its demagnetisation line unless given.
  s.magnet_material = t.get_string("magnet_material", s.magnet_material);
  const auto H = t.get_double_opt("H_m_kA_per_m");
  const auto B = t.get_double_opt("B_m_T");
  if (H.has_value() != B.has_value())
    t.fail(H ? "H_m_kA_per_m" : "B_m_T", "give both H_m_kA_per_m and B_m_T, or neither (then the "
                                         "maximum-energy point of the magnet's line is used)");
  auto mat = materials.find(s.magnet_material);
  const bool have_line = mat != materials.end() && mat->second.kind == mesh::MaterialKind::PermanentMagnet;
  if (have_line) {
    s.line.Br = mat->second.Br;
    s.line.mu_r = mat->second.mu_r;
  }
  if (H) {
    if (!(*H < 0)) t.fail("H_m_kA_per_m", fmt::format("must be negative (second quadrant), got {}", *H));
    if (!(*B > 0)) t.fail("B_m_T", fmt::format("must be positive, got {}", *B));
    s.spec.H_m = *H * common::units::kA_per_m;
    s.spec.B_m = *B;
    s.working_point_from_line = false;
  } else {
    if (!have_line)
      t.fail("magnet_material",
             mat == materials.end()
                 ? fmt::format("material '{}' is not defined in the case; define it or give "
                               "H_m_kA_per_m and B_m_T", s.magnet_material)
                 : fmt::format("material '{}' is not a permanent magnet", s.magnet_material));
    if (!(s.line.Br > 0 && s.line.mu_r > 0))
      t.fail("magnet_material", fmt::format("material '{}' has no usable line (Br = {} T, mu_r = {})",
                                            s.magnet_material, s.line.Br, s.line.mu_r));
    const WorkingPoint wp = max_energy_point(s.line);
    if (mat->second.H_knee < 0 && wp.H_m < mat->second.H_knee)
      t.fail("magnet_material", fmt::format("the maximum-energy point H = {:.1f} kA/m lies beyond the "
                                            "knee H_knee = {:.1f} kA/m of '{}'", wp.H_m / common::units::kA_per_m,
                                            mat->second.H_knee / common::units::kA_per_m, s.magnet_material));
    s.spec.H_m = wp.H_m;
    s.spec.B_m = wp.B_m;
  }

  // Table 2 and the convergence rule.
  s.nsga.population = read_count(t, "population", 1000, 4);
  s.nsga.crossover_fraction = t.get_nonnegative("crossover_fraction", 0.75);
  if (s.nsga.crossover_fraction > 1) t.fail("crossover_fraction", "must lie in [0, 1]");
  s.nsga.function_tolerance = t.get_nonnegative("function_tolerance", 1e-5);
  s.nsga.constraint_tolerance = t.get_nonnegative("constraint_tolerance", 1e-6);
  s.nsga.max_generations = read_count(t, "max_generations", 5000, 1);
  // Bounded cost: the paper's 1000 x 5000 = 5e6 evaluations of the analytic model take about a
  // minute; 1e5 individuals (memory) and 1e8 evaluations (about 20 minutes) are the limits.
  if (s.nsga.population > 100000)
    t.fail("population", fmt::format("{} individuals: give at most 100000", s.nsga.population));
  if (static_cast<double>(s.nsga.population) * static_cast<double>(s.nsga.max_generations) > 1e8)
    t.fail("max_generations", fmt::format("population {} x max_generations {} = {:.3g} evaluations, more than 1e8",
                                          s.nsga.population, s.nsga.max_generations,
                                          static_cast<double>(s.nsga.population) * static_cast<double>(s.nsga.max_generations)));
  s.nsga.stall_generations = read_count(t, "stall_generations", 100, 1);
  const long long seed = t.get_int("seed", 1);
  if (seed < 0) t.fail("seed", "must be >= 0");
  s.nsga.seed = static_cast<std::uint64_t>(seed);
  s.nsga.eta_c = t.get_nonnegative("eta_c", 20.0);
  s.nsga.eta_m = t.get_nonnegative("eta_m", 20.0);
  s.nsga.mutation_probability = t.get_nonnegative("mutation_probability", 0.25);
  if (s.nsga.mutation_probability > 1) t.fail("mutation_probability", "must lie in [0, 1]");
  s.nsga.threads = 1;  // the model costs ~50 ns per design: threads would only add overhead
  // Front polishing (T5.39): a solve costs ~0.5 ms, so its solves run on all cores.
  s.polish = t.get_bool("polish", false);
  s.polish_options.evaluations_per_solve = read_count(t, "polish_evaluations", 400, 10);
  s.polish_options.constraint_tolerance = s.nsga.constraint_tolerance;
  s.polish_options.threads = 0;

  // Region of interest and hypervolume reference.
  const auto lim = read_triple_mm(t, "objective_max_mm", {50e-3, 50e-3, 50e-3});
  s.limits = {lim[0], lim[1], lim[2]};
  if (!(s.limits.g > s.spec.c)) t.fail("objective_max_mm", "the gap limit must exceed c_mm");
  const auto ref = read_triple_mm(t, "hv_reference_mm", lim);
  s.nsga.hv_reference.assign(ref.begin(), ref.end());

  // Stator sizing.
  s.core_material = t.get_string("core_material", s.core_material);
  double B_lim_default = 1.5;
  if (auto core = materials.find(s.core_material); core != materials.end() && core->second.is_iron())
    B_lim_default = core->second.B_knee;
  s.B_limit = t.get_positive("B_limit_T", B_lim_default);
  s.stator_safety_factor = t.get_positive("stator_safety_factor", s.stator_safety_factor);
  if (s.stator_safety_factor < 1) t.fail("stator_safety_factor", "must be >= 1 (the stator is sized for this multiple of the flux)");
  s.stator_flux = t.get_choice("stator_flux", {"remanence", "working_point"}, "remanence") == "remanence"
                      ? StatorFlux::Remanence
                      : StatorFlux::WorkingPoint;
  s.coil_material = t.get_string("coil_material", s.coil_material);

  // Selection.
  const std::string sel = t.get_choice("selection", {"knee", "compromise", "nearest"}, "knee");
  s.selection = sel == "knee" ? SelectionRule::Knee : sel == "compromise" ? SelectionRule::Compromise : SelectionRule::Nearest;
  s.select_near = read_triple_mm(t, "select_near_mm", s.select_near);
  s.round_to_mm = t.get_bool("round_to_mm", true);
  const std::string fam = t.get_choice("family_rule", {"min_power", "min_magnet", "none"}, "min_power");
  s.family = fam == "min_power" ? FamilyRule::MinPower : fam == "min_magnet" ? FamilyRule::MinMagnet : FamilyRule::None;

  t.finish();
  return s;
}

}  // namespace vca::casefile
