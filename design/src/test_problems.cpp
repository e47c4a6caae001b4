#include <vca/design/test_problems.hpp>

#include <cmath>
#include <numeric>
#include <stdexcept>

#include <vca/common/constants.hpp>
#include <vca/design/nondominated.hpp>

namespace vca::design {

Zdt::Zdt(int which, std::size_t n) : which_(which), n_(n) {
  if (which < 1 || which > 3) throw std::invalid_argument("Zdt: which must be 1, 2 or 3");
  if (n < 2) throw std::invalid_argument("Zdt: n must be >= 2");
}

double Zdt::front_f2(double f1) const {
  switch (which_) {
    case 1: return 1.0 - std::sqrt(f1);
    case 2: return 1.0 - f1 * f1;
    default: return 1.0 - std::sqrt(f1) - f1 * std::sin(10.0 * common::constants::pi * f1);
  }
}

// f1 = x1, g = 1 + 9/(n-1) sum_{i>=2} x_i, f2 = g h(f1, g) with h = 1 - sqrt(f1/g) (ZDT1),
// 1 - (f1/g)^2 (ZDT2), 1 - sqrt(f1/g) - (f1/g) sin(10 pi f1) (ZDT3). Optimum: g = 1.
double Zdt::evaluate(const double* x, double* f) const {
  double sum = 0;
  for (std::size_t i = 1; i < n_; ++i) sum += x[i];
  const double g = 1.0 + 9.0 * sum / static_cast<double>(n_ - 1);
  const double q = x[0] / g;
  f[0] = x[0];
  switch (which_) {
    case 1: f[1] = g * (1.0 - std::sqrt(q)); break;
    case 2: f[1] = g * (1.0 - q * q); break;
    default: f[1] = g * (1.0 - std::sqrt(q) - q * std::sin(10.0 * common::constants::pi * x[0])); break;
  }
  return 0.0;
}

double Bnh::evaluate(const double* x, double* f) const {
  f[0] = 4.0 * x[0] * x[0] + 4.0 * x[1] * x[1];
  f[1] = (x[0] - 5.0) * (x[0] - 5.0) + (x[1] - 5.0) * (x[1] - 5.0);
  // Normalised: c1 = ((x1-5)^2 + x2^2)/25 - 1 <= 0, c2 = 1 - ((x1-8)^2 + (x2+3)^2)/7.7 <= 0.
  const double c1 = ((x[0] - 5.0) * (x[0] - 5.0) + x[1] * x[1]) / 25.0 - 1.0;
  const double c2 = 1.0 - ((x[0] - 8.0) * (x[0] - 8.0) + (x[1] + 3.0) * (x[1] + 3.0)) / 7.7;
  return std::max(0.0, c1) + std::max(0.0, c2);
}

double Srn::evaluate(const double* x, double* f) const {
  f[0] = 2.0 + (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
  f[1] = 9.0 * x[0] - (x[1] - 1.0) * (x[1] - 1.0);
  const double c1 = (x[0] * x[0] + x[1] * x[1]) / 225.0 - 1.0;
  const double c2 = (x[0] - 3.0 * x[1] + 10.0) / 10.0;
  return std::max(0.0, c1) + std::max(0.0, c2);
}

namespace {
std::vector<double> filter(const std::vector<double>& f) {
  std::vector<std::size_t> idx(f.size() / 2);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::vector<double> out;
  for (std::size_t i : nondominated_subset(f, 2, idx)) {
    out.push_back(f[2 * i]);
    out.push_back(f[2 * i + 1]);
  }
  return out;
}
double lin(double a, double b, std::size_t i, std::size_t n) {
  return a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
}
}  // namespace

std::vector<double> zdt_reference_front(int which, std::size_t samples) {
  const Zdt z(which, 2);
  std::vector<double> f;
  for (std::size_t i = 0; i < samples; ++i) {
    const double f1 = lin(0.0, 1.0, i, samples);
    f.push_back(f1);
    f.push_back(z.front_f2(f1));
  }
  return filter(f);
}

// BNH Pareto set: x1 = x2 = t in [0, 3] (the unconstrained optimum line between the two minima,
// cut by x2 <= 3), then x2 = 3, x1 in [3, 5]. Neither constraint is active on it.
std::vector<double> bnh_reference_front(std::size_t samples) {
  std::vector<double> f;
  const Bnh p;
  double x[2], y[2];
  for (std::size_t i = 0; i < samples; ++i) {
    x[0] = x[1] = lin(0.0, 3.0, i, samples);
    p.evaluate(x, y);
    f.insert(f.end(), y, y + 2);
    x[0] = lin(3.0, 5.0, i, samples);
    x[1] = 3.0;
    p.evaluate(x, y);
    f.insert(f.end(), y, y + 2);
  }
  return filter(f);
}

// SRN candidates (KKT): the interior stationary set grad f1 = -lambda grad f2 gives x1 = -2.5
// (for x2 != 1), limited by c2 (x2 >= 2.5) and c1 (x2 <= sqrt(225 - 6.25)); the boundary pieces
// are the circle x1^2 + x2^2 = 225 and the line x1 = 3 x2 - 10. The non-dominated filter keeps the
// line x1 = -2.5 and a short arc of the circle beyond it (x1 from -2.5 to about -4.8), which the
// often-quoted Pareto set "x1 = -2.5, 2.5 <= x2 <= 14.79" leaves out.
std::vector<double> srn_reference_front(std::size_t samples) {
  const Srn p;
  std::vector<double> f;
  double x[2], y[2];
  auto add = [&](double a, double b) {
    x[0] = a;
    x[1] = b;
    if (p.evaluate(x, y) <= 1e-12) f.insert(f.end(), y, y + 2);
  };
  for (std::size_t i = 0; i < samples; ++i) {
    add(-2.5, lin(2.5, std::sqrt(225.0 - 6.25), i, samples));
    const double t = lin(0.0, 2.0 * common::constants::pi, i, samples);
    add(15.0 * std::cos(t), 15.0 * std::sin(t));
    const double x2 = lin(-20.0, 20.0, i, samples);
    add(3.0 * x2 - 10.0, x2);
  }
  return filter(f);
}

}  // namespace vca::design
