#include <vca/postproc/postproc_options.hpp>

#include <vca/common/toml_reader.hpp>
#include <vca/common/units.hpp>

#include <fmt/format.h>

namespace vca::postproc {

PostprocOptions parse_postproc_options(const mesh::Case& c) {
  PostprocOptions o;
  if (!c.root) return o;
  const toml::node* node = c.root->get("postproc");
  if (node == nullptr) return o;
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    TomlReader top(c.file.string(), *c.root);
    top.fail("postproc", "must be a table ([postproc])");
  }
  TomlReader r(c.file.string(), *table, "postproc");
  if (r.has("B_knee_T")) o.B_knee = r.get_positive("B_knee_T");
  else r.accept("B_knee_T");
  o.disc_diameter = r.get_positive("disc_diameter_mm", o.disc_diameter / units::mm) * units::mm;
  o.sample_spacing = r.get_positive("sample_spacing_mm", o.sample_spacing / units::mm) * units::mm;
  if (o.sample_spacing > o.disc_diameter / 2)
    r.fail("sample_spacing_mm", fmt::format("must not exceed half the disc diameter ({} mm): a disc would hold "
                                            "too few samples", o.disc_diameter / 2 / units::mm));
  o.stress_band = r.get_nonnegative("stress_band_mm", o.stress_band / units::mm) * units::mm;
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

}  // namespace vca::postproc
