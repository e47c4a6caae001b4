// [refine] -> design::RefineOptions (docs/case-format.md, "## [refine]").
#include "readers.hpp"

#include <cmath>

#include <fmt/format.h>

#include <vca/common/units.hpp>

namespace vca::casefile {

namespace {

// An integer key in lo..hi (the cost bound of the loop).
std::size_t count(TomlReader& r, const std::string& key, std::size_t fallback, long long lo, long long hi) {
  const long long v = r.get_int(key, static_cast<long long>(fallback));
  if (v < lo || v > hi) r.fail(key, fmt::format("must be an integer in {}..{} (got {})", lo, hi, v));
  return static_cast<std::size_t>(v);
}

// A number in [lo, hi) (open at hi unless closed).
double in_range(TomlReader& r, const std::string& key, double fallback, double lo, double hi, bool closed = false) {
  const double v = r.get_double(key, fallback);
  if (!(v >= lo && (closed ? v <= hi : v < hi)))
    r.fail(key, fmt::format("must lie in [{}, {}{} (got {})", lo, hi, closed ? "]" : ")", v));
  return v;
}

}  // namespace

// [refine]: space_mapping, stator_sizing, screening_positions, mapping_iterations, force_margin,
// force_tolerance, l_over_g_min, l_m_over_s_min, reversal_raise, stator_evaluations, saturation_margin, min_thickness_mm,
// max_thickness_mm, R_A_max_mm, stage_in_run.
design::RefineOptions detail::read_refine(const toml::table& root, const std::string& file) {
  design::RefineOptions o;
  const toml::table* table = section(root, file, "refine");
  if (table == nullptr) return o;
  TomlReader r(file, *table, "refine");
  constexpr double mm = common::units::mm;
  o.space_mapping = r.get_bool("space_mapping", o.space_mapping);
  o.stator_sizing = r.get_bool("stator_sizing", o.stator_sizing);
  o.stage_in_run = r.get_bool("stage_in_run", o.stage_in_run);
  o.screening_positions = count(r, "screening_positions", o.screening_positions, 2, 200);
  o.mapping.max_iterations = count(r, "mapping_iterations", o.mapping.max_iterations, 1, 50);
  o.stator.max_evaluations = count(r, "stator_evaluations", o.stator.max_evaluations, 1, 500);
  o.mapping.force_margin = in_range(r, "force_margin", o.mapping.force_margin, 0, 1);
  o.mapping.force_tolerance = in_range(r, "force_tolerance", o.mapping.force_tolerance, 0, 1);
  o.mapping.q_min = in_range(r, "l_over_g_min", o.mapping.q_min, 0, 10, true);
  o.mapping.m_min = in_range(r, "l_m_over_s_min", o.mapping.m_min, 0, 1, true);
  o.mapping.reversal_raise = in_range(r, "reversal_raise", o.mapping.reversal_raise, 1, 10, true);
  o.stator.saturation_margin = in_range(r, "saturation_margin", o.stator.saturation_margin, 0, 1);
  o.stator.min_thickness = in_range(r, "min_thickness_mm", o.stator.min_thickness / mm, 0.1, 1000) * mm;
  o.stator.max_thickness = in_range(r, "max_thickness_mm", o.stator.max_thickness / mm, 0.1, 1000, true) * mm;
  if (!(o.stator.max_thickness > o.stator.min_thickness))
    r.fail("max_thickness_mm", "must be larger than min_thickness_mm");
  o.stator.R_A_max = in_range(r, "R_A_max_mm", 0.0, 0, 10000, true) * mm;
  r.finish();
  return o;
}

design::RefineOptions refine_options(const Case& c) { return c.refine ? *c.refine : design::RefineOptions{}; }

}  // namespace vca::casefile
