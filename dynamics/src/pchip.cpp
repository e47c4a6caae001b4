#include <vca/dynamics/pchip.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace vca::dynamics {

namespace {
// One-sided three-point end slope, limited so that the end interval stays shape preserving
// (Moler, NCM section 3.4, pchipend).
double end_slope(double h0, double h1, double del0, double del1) {
  double d = ((2 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (std::copysign(1.0, d) != std::copysign(1.0, del0) || del0 == 0.0)
    d = 0;
  else if (std::copysign(1.0, del0) != std::copysign(1.0, del1) && std::abs(d) > std::abs(3 * del0))
    d = 3 * del0;
  return d;
}
}  // namespace

// Interior slopes: weighted harmonic mean of the neighbouring secants when they have the same
// sign, 0 otherwise (Fritsch-Carlson with the Brodlie weights w1 = 2h_k + h_{k-1},
// w2 = h_k + 2h_{k-1}). This guarantees monotonicity on monotone data.
Pchip::Pchip(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("Pchip: need >= 2 points of x and y");
  for (std::size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("Pchip: x must be strictly increasing");
  d_.assign(n, 0.0);
  const double dx = (x_.back() - x_.front()) / static_cast<double>(n - 1);
  bool uniform = true;
  for (std::size_t i = 0; i < n && uniform; ++i)
    uniform = std::abs(x_[i] - (x_.front() + static_cast<double>(i) * dx)) <= 1e-9 * dx;
  uniform_dx_ = uniform ? dx : 0.0;
  std::vector<double> h(n - 1), del(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    del[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  if (n == 2) {
    d_[0] = d_[1] = del[0];
    return;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (del[k - 1] * del[k] > 0) {
      const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
      d_[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
    }
  }
  d_[0] = end_slope(h[0], h[1], del[0], del[1]);
  d_[n - 1] = end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
}

std::size_t Pchip::interval(double x) const {
  if (uniform_dx_ > 0) {
    // Guess from the spacing, then correct by one for rounding at the nodes.
    const double g = std::floor((x - x_.front()) / uniform_dx_);
    std::size_t i = g <= 0 ? 0 : std::min(static_cast<std::size_t>(g), x_.size() - 2);
    if (i > 0 && x < x_[i]) --i;
    if (i + 2 < x_.size() && x >= x_[i + 1]) ++i;
    return i;
  }
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - x_.begin());
  if (i == 0) return 0;
  return std::min(i - 1, x_.size() - 2);
}

// Cubic Hermite form on [x_k, x_{k+1}], t = (x - x_k)/h:
//   p = h00 y_k + h10 h d_k + h01 y_{k+1} + h11 h d_{k+1}.
// At the end nodes themselves the end interval's formula is used (value and one-sided slope),
// so a mover resting on a stop at the table's end sees the same L'(x) and force as just inside;
// only strictly outside the table are the values held with zero slope.
void Pchip::eval(double x, double& y, double& dydx) const {
  if (x < x_.front()) {
    y = y_.front();
    dydx = 0;
    return;
  }
  if (x > x_.back()) {
    y = y_.back();
    dydx = 0;
    return;
  }
  const std::size_t k = interval(x);
  const double h = x_[k + 1] - x_[k];
  const double t = (x - x_[k]) / h;
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
  const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  y = h00 * y_[k] + h10 * h * d_[k] + h01 * y_[k + 1] + h11 * h * d_[k + 1];
  const double dh00 = (6 * t2 - 6 * t) / h, dh10 = 3 * t2 - 4 * t + 1;
  const double dh01 = (-6 * t2 + 6 * t) / h, dh11 = 3 * t2 - 2 * t;
  dydx = dh00 * y_[k] + dh10 * d_[k] + dh01 * y_[k + 1] + dh11 * d_[k + 1];
}

void Pchip::eval_pair(const Pchip& a, const Pchip& b, double x, double& ya, double& da, double& yb,
                      double& db, std::size_t& hint) {
  if (x < a.x_.front() || x > a.x_.back()) {
    a.eval(x, ya, da);
    b.eval(x, yb, db);
    return;
  }
  // interval() returns the k with x_k <= x < x_{k+1} (x <= x_n in the last interval).
  const std::size_t last = a.x_.size() - 2;
  const bool hit = hint <= last && x >= a.x_[hint] && (x < a.x_[hint + 1] || hint == last);
  const std::size_t k = hit ? hint : a.interval(x);
  hint = k;
  const double h = a.x_[k + 1] - a.x_[k];
  const double t = (x - a.x_[k]) / h;
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
  const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  const double dh00 = (6 * t2 - 6 * t) / h, dh10 = 3 * t2 - 4 * t + 1;
  const double dh01 = (-6 * t2 + 6 * t) / h, dh11 = 3 * t2 - 2 * t;
  for (const auto& [p, y, d] : {std::tie(a, ya, da), std::tie(b, yb, db)}) {
    y = h00 * p.y_[k] + h10 * h * p.d_[k] + h01 * p.y_[k + 1] + h11 * h * p.d_[k + 1];
    d = dh00 * p.y_[k] + dh10 * p.d_[k] + dh01 * p.y_[k + 1] + dh11 * p.d_[k + 1];
  }
}

void Pchip::eval2(double x, double& y, double& dydx, double& d2ydx2) const {
  eval(x, y, dydx);
  d2ydx2 = 0;
  if (x < x_.front() || x > x_.back()) return;
  const std::size_t k = interval(x);
  const double h = x_[k + 1] - x_[k];
  const double t = (x - x_[k]) / h;
  const double a00 = (12 * t - 6) / (h * h), a10 = (6 * t - 4) / h;
  const double a01 = (-12 * t + 6) / (h * h), a11 = (6 * t - 2) / h;
  d2ydx2 = a00 * y_[k] + a10 * d_[k] + a01 * y_[k + 1] + a11 * d_[k + 1];
}

double Pchip::operator()(double x) const {
  double y = 0, d = 0;
  eval(x, y, d);
  return y;
}

double Pchip::derivative(double x) const {
  double y = 0, d = 0;
  eval(x, y, d);
  return d;
}

double Pchip::min_value() const { return *std::min_element(y_.begin(), y_.end()); }
double Pchip::max_value() const { return *std::max_element(y_.begin(), y_.end()); }

}  // namespace vca::dynamics
