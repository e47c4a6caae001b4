// The toleranced parameters (docs/theory.md T7.1, T7.2).
#include <vca/uncertainty/tolerance_spec.hpp>

#include <stdexcept>

#include <fmt/format.h>

#include <vca/common/units.hpp>
#include <vca/uncertainty/latin_hypercube.hpp>

namespace vca::uncertainty {

const std::vector<ParameterInfo>& parameter_table() {
  static const std::vector<ParameterInfo> t = {
      {Parameter::Br, "Br", true, "magnet remanence"},
      {Parameter::BHScale, "bh_scale", true, "core B-H curve (B scaled at every H, knee too)"},
      {Parameter::Gap, "g", false, "radial air gap (shell bore moves, coil stays)"},
      {Parameter::CoilPosition, "coil_position", false, "radial coil position in the gap"},
      {Parameter::CoreRadius, "r", false, "core radius"},
      {Parameter::MagnetRadius, "r_m", false, "magnet radius"},
      {Parameter::MagnetLength, "l_m", false, "magnet length"},
      {Parameter::PoleThickness, "l", false, "pole-piece thickness"},
      {Parameter::PlateThickness, "x1", false, "bottom plate thickness"},
      {Parameter::ShellThickness, "x2", false, "outer shell thickness"},
      {Parameter::YokeHeight, "x3", false, "lower yoke height"},
  };
  return t;
}

const ParameterInfo& info(Parameter p) {
  for (const auto& i : parameter_table())
    if (i.parameter == p) return i;
  throw std::logic_error("uncertainty::info: unknown parameter");
}

// (T7.1) The inverse CDF of the parameter's distribution at u.
double Tolerance::deviation(double u) const {
  if (distribution == Distribution::Uniform) return plus_minus * (2 * u - 1);
  return plus_minus / sigmas * normal_quantile(u);
}

std::string Tolerance::column() const {
  const ParameterInfo& i = info(parameter);
  return fmt::format("d_{}_{}", i.name, i.relative ? "pct" : "mm");
}

double Tolerance::to_case_units(double d) const { return info(parameter).relative ? 100 * d : d / common::units::mm; }

}  // namespace vca::uncertainty
