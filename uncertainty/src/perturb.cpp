// The built actuator of one tolerance sample (docs/theory.md T7.2).
#include <vca/uncertainty/perturb.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

namespace vca::uncertainty {

namespace {

mesh::MaterialSpec& material(std::map<std::string, mesh::MaterialSpec>& m, const std::string& name, const char* role) {
  auto it = m.find(name);
  if (it == m.end())
    throw common::InputError("", "tolerance", 0, fmt::format("the {} material '{}' is not defined", role, name));
  return it->second;
}

}  // namespace

// (T7.2) The stator parts take their deviations; the coil (radii r0 = r + c_in, r1 = r + g - c_out)
// is rigid and only moves by d_coil; the clearances follow: c_in' = r0 + d_coil - r',
// c_out' = r' + g' - (r1 + d_coil). The current per turn is the nominal one.
PerturbedDesign perturb(const mesh::CvcaParams& nominal, const std::map<std::string, mesh::MaterialSpec>& materials,
                        const std::vector<Tolerance>& tolerances, const std::vector<double>& d) {
  PerturbedDesign out{nominal, materials};
  mesh::CvcaParams& p = out.cvca;
  p.I = nominal.current();
  p.current_given = true;
  const bool flush = nominal.r_m >= nominal.r * (1 - 1e-12);
  double d_r = 0, d_g = 0, d_coil = 0, d_rm = 0;
  for (std::size_t k = 0; k < tolerances.size(); ++k) {
    const double dk = d.at(k);
    switch (tolerances[k].parameter) {
      case Parameter::Br: material(out.materials, p.magnet_material, "magnet").Br *= 1 + dk; break;
      case Parameter::BHScale: {
        mesh::MaterialSpec& m = material(out.materials, p.core_material, "core");
        for (double& B : m.bh_B) B *= 1 + dk;
        m.B_knee *= 1 + dk;
        if (m.kind == mesh::MaterialKind::Linear) m.mu_r *= 1 + dk;
        break;
      }
      case Parameter::Gap: d_g = dk; break;
      case Parameter::CoilPosition: d_coil = dk; break;
      case Parameter::CoreRadius: d_r = dk; break;
      case Parameter::MagnetRadius: d_rm = dk; break;
      case Parameter::MagnetLength: p.l_m += dk; break;
      case Parameter::PoleThickness: p.l += dk; break;
      case Parameter::PlateThickness: p.x1 += dk; break;
      case Parameter::ShellThickness: p.x2 += dk; break;
      case Parameter::YokeHeight: p.x3 += dk; break;
    }
  }
  const double r0 = nominal.coil_r0() + d_coil, r1 = nominal.coil_r1() + d_coil;
  const double bore = nominal.r + nominal.g + d_g;
  p.r = nominal.r + d_r;
  p.g = bore - p.r;
  p.r_m = flush ? p.r : std::min(nominal.r_m + d_rm, p.r);
  p.c_in = r0 - p.r;
  p.c = p.c_in + (bore - r1);
  return out;
}

void check_tolerances(const ToleranceSpec& spec, const mesh::CvcaParams& nominal,
                      const std::map<std::string, mesh::MaterialSpec>& materials, const std::string& file) {
  using common::units::mm;
  if (spec.samples < 1 || spec.samples > max_samples)
    throw common::InputError(file, "tolerance.samples", 0,
                             fmt::format("{} samples: give 1..{}", spec.samples, max_samples));
  if (spec.positions < 2 || spec.positions > 2000)
    throw common::InputError(file, "tolerance.positions", 0, fmt::format("{} positions: give 2..2000", spec.positions));
  if (spec.tolerances.empty())
    throw common::InputError(file, "tolerance", 0, "no toleranced parameter (add e.g. [tolerance.Br] plus_minus_pct = 3)");
  std::set<Parameter> seen;
  for (const Tolerance& t : spec.tolerances) {
    const ParameterInfo& i = info(t.parameter);
    const std::string key = fmt::format("tolerance.{}", i.name);
    if (!seen.insert(t.parameter).second) throw common::InputError(file, key, 0, "given twice");
    if (!(t.plus_minus > 0) || !std::isfinite(t.plus_minus))
      throw common::InputError(file, key, 0, "the tolerance must be a positive number");
    if (t.distribution == Distribution::Normal && !(t.sigmas > 0 && t.sigmas <= 10))
      throw common::InputError(file, key + ".sigmas", 0, "must lie in (0, 10]");
    // The length a deviation of -t (or +t) would use up, and its name.
    double base = 1;
    const char* limit = "";
    switch (t.parameter) {
      case Parameter::Br: case Parameter::BHScale: break;
      case Parameter::Gap: base = nominal.c_out(), limit = "the coil's outer clearance c_out"; break;
      case Parameter::CoilPosition:
        base = std::min(nominal.c_in, nominal.c_out()), limit = "the coil's smaller clearance (c_in, c_out)";
        break;
      case Parameter::CoreRadius: base = std::min(nominal.r, nominal.c_in), limit = "the coil's inner clearance c_in"; break;
      case Parameter::MagnetRadius: base = nominal.r_m, limit = "the magnet radius"; break;
      case Parameter::MagnetLength: base = nominal.l_m, limit = "the magnet length"; break;
      case Parameter::PoleThickness: base = nominal.l, limit = "the pole thickness"; break;
      case Parameter::PlateThickness: base = nominal.x1, limit = "the plate thickness"; break;
      case Parameter::ShellThickness: base = nominal.x2, limit = "the shell thickness"; break;
      case Parameter::YokeHeight: base = nominal.x3, limit = "the yoke height"; break;
    }
    if (!(t.plus_minus < base))
      throw common::InputError(file, key, 0,
                               i.relative ? fmt::format("+-{} % leaves nothing at the lower end", 100 * t.plus_minus)
                                          : fmt::format("+-{} mm is not smaller than {} ({} mm)", t.plus_minus / mm,
                                                        limit, base / mm));
    if (t.parameter == Parameter::MagnetRadius && nominal.r_m >= nominal.r * (1 - 1e-12))
      throw common::InputError(file, key, 0,
                               "the magnet is flush with the core (r_m = r): it follows the core radius; "
                               "tolerance r instead");
  }
  std::map<std::string, mesh::MaterialSpec> m = materials;
  material(m, nominal.magnet_material, "magnet");
  material(m, nominal.core_material, "core");
}

}  // namespace vca::uncertainty
