// A sweep row as bytes (common/bytes.hpp), for common::item_runner(): every field of SweepRow
// and its SaturationReport, doubles bit for bit, in declaration order.
#include <vca/postproc/sweep.hpp>

#include <array>
#include <stdexcept>

#include <vca/common/bytes.hpp>

namespace vca::postproc {

namespace {

template <class R>
auto row_doubles(R& r) {
  return std::array{&r.x,   &r.I,        &r.F_lorentz, &r.F_stress, &r.F_stress_raw, &r.F_virtual, &r.K,
                    &r.psi, &r.psi_magnet, &r.L_inc,   &r.L_app,    &r.kB,           &r.kB_exact,  &r.coenergy,
                    &r.energy, &r.F_body, &r.F_body_virtual, &r.F_detent};
}
template <class S>
auto sat_doubles(S& s) {
  return std::array{&s.B_max_iron_T, &s.B_avg_max_iron_T, &s.sat_fraction, &s.sat_region_fraction,
                    &s.sat_threshold, &s.Bm_min_T,        &s.Hm_min_A_per_m};
}
template <class I>
auto iron_doubles(I& e) {
  return std::array{&e.B_knee_T,      &e.volume_m3,       &e.fraction_above_knee, &e.B_max_T,  &e.B_max_at[0],
                    &e.B_max_at[1],    &e.B_avg_max_T,     &e.B_avg_max_at[0],      &e.B_avg_max_at[1],
                    &e.B_mean_T,      &e.fraction_avg_above_knee};
}
template <class M>
auto magnet_doubles(M& m) {
  return std::array{&m.direction[0],   &m.direction[1], &m.Bd_min_T,          &m.Bd_min_at[0],
                    &m.Bd_min_at[1],    &m.Bd_avg_min_T, &m.Bd_avg_min_at[0],   &m.Bd_avg_min_at[1],
                    &m.Bd_mean_T,      &m.Hd_at_min_A_per_m, &m.H_knee_A_per_m, &m.Hd_limit_A_per_m};
}

}  // namespace

void write_row_bytes(common::ByteWriter& w, const SweepRow& r) {
  for (const double* d : row_doubles(r)) w.f64(*d);
  w.i64(r.newton_iterations).i64(r.status).str(r.reason);
  const SaturationReport& s = r.sat;
  for (const double* d : sat_doubles(s)) w.f64(*d);
  w.str(s.B_avg_max_region).str(s.sat_region).u64(s.saturated).u64(s.demag_ok);
  w.u64(s.iron.size());
  for (const auto& e : s.iron) {
    w.str(e.region).str(e.material).u64(e.saturated);
    for (const double* d : iron_doubles(e)) w.f64(*d);
  }
  w.u64(s.magnets.size());
  for (const auto& m : s.magnets) {
    w.str(m.region).str(m.material).u64(m.has_knee).u64(m.demag_ok);
    for (const double* d : magnet_doubles(m)) w.f64(*d);
  }
}

SweepRow read_row_bytes(common::ByteReader& rd) {
  SweepRow r;
  for (double* d : row_doubles(r)) *d = rd.f64();
  r.newton_iterations = static_cast<int>(rd.i64());
  r.status = static_cast<int>(rd.i64());
  r.reason = rd.str();
  SaturationReport& s = r.sat;
  for (double* d : sat_doubles(s)) *d = rd.f64();
  s.B_avg_max_region = rd.str();
  s.sat_region = rd.str();
  s.saturated = rd.u64() != 0;
  s.demag_ok = rd.u64() != 0;
  s.iron.resize(rd.u64());
  for (auto& e : s.iron) {
    e.region = rd.str();
    e.material = rd.str();
    e.saturated = rd.u64() != 0;
    for (double* d : iron_doubles(e)) *d = rd.f64();
  }
  s.magnets.resize(rd.u64());
  for (auto& m : s.magnets) {
    m.region = rd.str();
    m.material = rd.str();
    m.has_knee = rd.u64() != 0;
    m.demag_ok = rd.u64() != 0;
    for (double* d : magnet_doubles(m)) *d = rd.f64();
  }
  return r;
}

}  // namespace vca::postproc
