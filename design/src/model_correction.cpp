// Space-mapping correction of the analytic circuit (docs/theory.md 5.9, T5.41-T5.43).
#include <vca/design/model_correction.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vca::design {

namespace {

// (T5.42) y = c0 + c1 ln q: c1 = sum (t - t_mean)(y - y_mean) / sum (t - t_mean)^2 with t = ln q
// (0 for a spread of t below 0.05), c0 = y_last - c1 t_last.
void fit_line(const std::vector<double>& t, const std::vector<double>& y, double& c0, double& c1) {
  const double n = static_cast<double>(t.size());
  double tm = 0, ym = 0;
  for (std::size_t i = 0; i < t.size(); ++i) tm += t[i] / n, ym += y[i] / n;
  double stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) stt += (t[i] - tm) * (t[i] - tm), sty += (t[i] - tm) * (y[i] - ym);
  const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  c1 = (*hi - *lo) >= 0.05 && stt > 0 ? sty / stt : 0.0;
  c0 = y.back() - c1 * t.back();
}

}  // namespace

double ModelCorrection::force_factor(double l, double g) const {
  return std::clamp(a1 == 0 ? a0 : a0 + a1 * std::log(l / g), k_floor, k_ceiling);
}

double ModelCorrection::gap_factor(double l, double g) const {
  return b1 == 0 ? b0 : b0 + b1 * std::log(l / g);
}

ModelCorrection fit_correction(const std::vector<CorrectionSample>& samples, double q_min, double m_min) {
  if (samples.empty()) throw std::invalid_argument("fit_correction: no samples");
  ModelCorrection c;
  c.q_min = q_min;
  c.m_min = m_min;
  std::vector<double> t, y, tb, yb;
  for (const auto& s : samples) {
    if (!(s.l > 0 && s.g > 0) || !(std::isfinite(s.k_F) && s.k_F > 0)) continue;
    t.push_back(std::log(s.l / s.g));
    y.push_back(s.k_F);
    if (std::isfinite(s.k_B)) tb.push_back(t.back()), yb.push_back(s.k_B);
  }
  if (t.empty()) throw std::invalid_argument("fit_correction: no sample with k_F > 0 and l, g > 0");
  fit_line(t, y, c.a0, c.a1);
  if (!tb.empty()) fit_line(tb, yb, c.b0, c.b1);
  return c;
}

}  // namespace vca::design
