// A verification verdict as bytes (common/bytes.hpp), for common::item_runner(): every field,
// doubles bit for bit, in declaration order; the kept sweep stays where it was computed.
#include <vca/design/verify.hpp>

#include <array>

#include <vca/common/bytes.hpp>

namespace vca::design {

namespace {

/// The doubles of a verdict, in one list so that writing and reading cannot disagree.
template <class V>
auto doubles(V& v) {
  return std::array{&v.I,         &v.F_min,          &v.F_max,           &v.x_F_min,     &v.F_below_from,
                    &v.F_below_to, &v.K_min,          &v.K_max,           &v.K_ripple_pct, &v.F_reluctance_max,
                    &v.sat_fraction_max, &v.sat_x,    &v.B_avg_max_iron,  &v.B_magnet_min, &v.demag_margin,
                    &v.P_fea,     &v.F_analytic,     &v.F_fea_over_analytic, &v.B_g_analytic, &v.B_g_fea,
                    &v.L_min,     &v.L_max,          &v.wall_s};
}

}  // namespace

std::string verdict_bytes(const CandidateVerdict& v) {
  common::ByteWriter w;
  w.u64(v.pass ? 1 : 0).strings(v.reasons).strings(v.details).str(v.status).str(v.failure).str(v.sat_region);
  w.i64(v.newton_iterations);
  for (const double* d : doubles(v)) w.f64(*d);
  return w.take();
}

CandidateVerdict verdict_from_bytes(const std::string& bytes) {
  common::ByteReader r(bytes);
  CandidateVerdict v;
  v.pass = r.u64() != 0;
  v.reasons = r.strings();
  v.details = r.strings();
  v.status = r.str();
  v.failure = r.str();
  v.sat_region = r.str();
  v.newton_iterations = static_cast<int>(r.i64());
  for (double* d : doubles(v)) *d = r.f64();
  if (!r.at_end()) throw std::runtime_error("verdict_from_bytes: trailing bytes");
  return v;
}

}  // namespace vca::design
