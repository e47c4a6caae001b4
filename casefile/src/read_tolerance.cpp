// [tolerance] -> uncertainty::ToleranceSpec (docs/case-format.md, "[tolerance]").
#include "readers.hpp"

#include <vca/common/units.hpp>

#include <fmt/format.h>

namespace vca::casefile {

// [tolerance]: samples, seed, positions, sampling, and one sub-table per toleranced parameter
// ([tolerance.Br] plus_minus_pct = 3, [tolerance.g] plus_minus_mm = 0.05, distribution =
// "uniform" | "normal", sigmas). Per cent and mm are converted here, once.
std::optional<uncertainty::ToleranceSpec> detail::read_tolerance(const toml::table& root, const std::string& file) {
  const toml::table* table = section(root, file, "tolerance");
  if (table == nullptr) return std::nullopt;
  TomlReader r(file, *table, "tolerance");
  uncertainty::ToleranceSpec spec;
  const long long n = r.get_int("samples", static_cast<long long>(spec.samples));
  if (n < 1 || n > static_cast<long long>(uncertainty::max_samples))
    r.fail("samples", fmt::format("must be in 1..{}", uncertainty::max_samples));
  spec.samples = static_cast<std::size_t>(n);
  const long long seed = r.get_int("seed", 1);
  if (seed < 0) r.fail("seed", "must not be negative");
  spec.seed = static_cast<std::uint64_t>(seed);
  const long long pos = r.get_int("positions", static_cast<long long>(spec.positions));
  if (pos < 2 || pos > 2000) r.fail("positions", "must be in 2..2000 (screening positions over the stroke)");
  spec.positions = static_cast<std::size_t>(pos);
  r.get_choice("sampling", {"latin_hypercube"}, "latin_hypercube");
  for (const uncertainty::ParameterInfo& info : uncertainty::parameter_table()) {
    std::optional<TomlReader> t = r.sub_opt(info.name);
    if (!t) continue;
    uncertainty::Tolerance tol;
    tol.parameter = info.parameter;
    const std::string unit_key = info.relative ? "plus_minus_pct" : "plus_minus_mm";
    const std::string wrong_key = info.relative ? "plus_minus_mm" : "plus_minus_pct";
    if (t->has(wrong_key))
      t->fail(wrong_key, fmt::format("{} is {}: give {}", info.name, info.relative ? "relative" : "a length", unit_key));
    const double pm = t->get_positive(unit_key);
    tol.plus_minus = info.relative ? pm / 100 : pm * common::units::mm;
    tol.distribution = t->get_choice("distribution", {"uniform", "normal"}, "uniform") == "uniform"
                           ? uncertainty::Distribution::Uniform
                           : uncertainty::Distribution::Normal;
    if (tol.distribution == uncertainty::Distribution::Normal) {
      tol.sigmas = t->get_positive("sigmas", 3);
      if (tol.sigmas > 10) t->fail("sigmas", "must be at most 10 (plus_minus is the +-sigmas band)");
    }
    t->finish();
    spec.tolerances.push_back(tol);
  }
  r.finish();
  if (spec.tolerances.empty())
    r.fail("", "names no toleranced parameter (e.g. [tolerance.Br] plus_minus_pct = 3; docs/case-format.md)");
  return spec;
}

}  // namespace vca::casefile
