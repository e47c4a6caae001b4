// [postproc] -> postproc::PostprocOptions (docs/case-format.md, "## [postproc]").
#include "readers.hpp"

#include <vca/common/units.hpp>

#include <fmt/format.h>

namespace vca::casefile {

// [postproc]: B_knee_T, disc_diameter_mm, sample_spacing_mm, stress_band_mm, sat_threshold, demag_margin, coil,
// block_positions, extrapolate, threads.
postproc::PostprocOptions detail::read_postproc(const toml::table& root, const std::string& file) {
  postproc::PostprocOptions o;
  const toml::table* table = section(root, file, "postproc");
  if (table == nullptr) return o;
  TomlReader r(file, *table, "postproc");
  if (r.has("B_knee_T")) o.B_knee = r.get_positive("B_knee_T");
  else r.accept("B_knee_T");
  o.disc_diameter = r.get_positive("disc_diameter_mm", o.disc_diameter / common::units::mm) * common::units::mm;
  o.sample_spacing = r.get_positive("sample_spacing_mm", o.sample_spacing / common::units::mm) * common::units::mm;
  if (o.sample_spacing > o.disc_diameter / 2)
    r.fail("sample_spacing_mm", fmt::format("must not exceed half the disc diameter ({} mm): a disc would hold "
                                            "too few samples", o.disc_diameter / 2 / common::units::mm));
  o.stress_band = r.get_nonnegative("stress_band_mm", o.stress_band / common::units::mm) * common::units::mm;
  o.sat_threshold = r.get_double("sat_threshold", o.sat_threshold);
  if (!(o.sat_threshold > 0 && o.sat_threshold < 1))
    r.fail("sat_threshold", "must lie strictly between 0 and 1 (a volume fraction of an iron region; T3.16)");
  o.demag_margin = r.get_nonnegative("demag_margin", o.demag_margin);
  if (o.demag_margin >= 1) r.fail("demag_margin", "must be below 1 (a fraction of |H_knee|)");
  o.coil = r.get_string("coil", o.coil);
  const long long bp = r.get_int("block_positions", static_cast<long long>(o.block_positions));
  if (bp < 1 || bp > 100000) r.fail("block_positions", "must be in 1..100000");
  o.block_positions = static_cast<std::size_t>(bp);
  o.extrapolate = r.get_bool("extrapolate", o.extrapolate);
  const long long th = r.get_int("threads", 0);
  if (th < 0 || th > 256) r.fail("threads", "must be 0 (automatic) or 1..256");
  o.threads = static_cast<unsigned>(th);
  r.finish();
  return o;
}

}  // namespace vca::casefile
