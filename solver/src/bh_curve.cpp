#include <vca/solver/bh_curve.hpp>

#include <vca/common/constants.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vca::solver {

namespace {
// Cubic on [B_k, B_k + h] in t = B - B_k: H = a + b t + c t^2 + d t^3 (Hermite form of the
// endpoint values H0, H1 and slopes m0, m1).
using Cubic = BHCurve::Cubic;
Cubic hermite(double h, double H0, double H1, double m0, double m1) {
  const double delta = (H1 - H0) / h;
  return {H0, m0, (3 * delta - 2 * m0 - m1) / h, (m0 + m1 - 2 * delta) / (h * h)};
}
}  // namespace

// Knot slopes (T2.5): interior knots use Brodlie's weighted harmonic mean of the neighbouring
// secants, which is <= 3 min(secants), so every interval lies in the Fritsch-Carlson monotone
// region (alpha, beta <= 3). First knot: m0 = (3 delta_0 - m1) / 2 makes H''(0) = 0 (H odd and
// C2 through 0, nu linear in b2 near 0); m1 is capped at 2.9 delta_0 so that m0 >= 0.05 delta_0.
// Last knot: the extrapolation slope 1/mu0, capped at 3 delta_last to stay monotone (a table whose
// last secant has dB/dH < mu0/3 is unphysical; then H' jumps to 1/mu0 past the end).
BHCurve::BHCurve(std::vector<double> H, std::vector<double> B) : H_(std::move(H)), B_(std::move(B)) {
  const std::size_t n = H_.size();
  if (n < 2 || B_.size() != n || H_[0] != 0 || B_[0] != 0)
    throw std::invalid_argument("BHCurve: table must have >= 2 points starting at (0, 0)");
  for (std::size_t i = 1; i < n; ++i)
    if (!(H_[i] > H_[i - 1]) || !(B_[i] > B_[i - 1]))
      throw std::invalid_argument("BHCurve: H and B must be strictly increasing");
  std::vector<double> h(n - 1), delta(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = B_[k + 1] - B_[k];
    delta[k] = (H_[k + 1] - H_[k]) / h[k];
  }
  m_.assign(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = h[k - 1], h1 = h[k], d0 = delta[k - 1], d1 = delta[k];
    m_[k] = 3 * (h0 + h1) / ((2 * h1 + h0) / d0 + (h1 + 2 * h0) / d1);
  }
  m_[n - 1] = std::min(common::constants::nu0, 3 * delta[n - 2]);
  m_[1] = std::min(m_[1], 2.9 * delta[0]);
  m_[0] = 0.5 * (3 * delta[0] - m_[1]);
  W_.assign(n, 0.0);
  coef_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Cubic c = hermite(h[k], H_[k], H_[k + 1], m_[k], m_[k + 1]);
    coef_[k] = {c.a, c.b, c.c, c.d};
    const double t = h[k];
    W_[k + 1] = W_[k] + t * (c.a + t * (c.b / 2 + t * (c.c / 3 + t * c.d / 4)));
  }
}

int BHCurve::interval(double B) const {
  const auto it = std::upper_bound(B_.begin(), B_.end(), B);
  const int k = static_cast<int>(it - B_.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(B_.size()) - 1);
}

double BHCurve::H(double B) const {
  const int k = interval(B);
  const auto ku = static_cast<std::size_t>(k);
  if (ku + 1 == B_.size()) return H_[ku] + (B - B_[ku]) * common::constants::nu0;
  const auto& c = coef_[ku];
  const double t = B - B_[ku];
  return c.a + t * (c.b + t * (c.c + t * c.d));
}

double BHCurve::dH_dB(double B) const {
  const int k = interval(B);
  const auto ku = static_cast<std::size_t>(k);
  if (ku + 1 == B_.size()) return common::constants::nu0;
  const auto& c = coef_[ku];
  const double t = B - B_[ku];
  return c.b + t * (2 * c.c + t * 3 * c.d);
}

double BHCurve::energy(double B) const {
  const int k = interval(B);
  const auto ku = static_cast<std::size_t>(k);
  const double t = B - B_[ku];
  if (ku + 1 == B_.size()) return W_[ku] + t * (H_[ku] + t * common::constants::nu0 / 2);
  const auto& c = coef_[ku];
  return W_[ku] + t * (c.a + t * (c.b / 2 + t * (c.c / 3 + t * c.d / 4)));
}

ReluctivityEval BHCurve::eval(double b2) const {
  ReluctivityEval e;
  if (b2 < B_[1] * B_[1]) {
    // First interval: H = m0 B + c3 B^3 (c2 = 0 by the choice of m0).
    const auto& c = coef_[0];
    e.nu = c.b + c.d * b2;
    e.dnu_db2 = c.d;
    e.w = b2 * (c.b / 2 + c.d * b2 / 4);
    return e;
  }
  const double B = std::sqrt(b2);
  const int k = interval(B);
  const auto ku = static_cast<std::size_t>(k);
  const double t = B - B_[ku];
  double H = 0, dH = 0;
  if (ku + 1 == B_.size()) {
    H = H_[ku] + t * common::constants::nu0;
    dH = common::constants::nu0;
    e.w = W_[ku] + t * (H_[ku] + t * common::constants::nu0 / 2);
  } else {
    const auto& c = coef_[ku];
    H = c.a + t * (c.b + t * (c.c + t * c.d));
    dH = c.b + t * (2 * c.c + t * 3 * c.d);
    e.w = W_[ku] + t * (c.a + t * (c.b / 2 + t * (c.c / 3 + t * c.d / 4)));
  }
  e.nu = H / B;
  e.dnu_db2 = (dH - e.nu) / (2 * b2);
  return e;
}

}  // namespace vca::solver
