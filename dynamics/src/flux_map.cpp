#include <vca/dynamics/flux_map.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/common/units.hpp>

namespace vca::dynamics {

namespace {

// Quintic Hermite basis functions on u in [0, 1] as polynomial coefficients (c[0] + c[1] u +
// ...): value, slope (times h), curvature (times h^2) at 0; the same at 1. Used in x and in i.
constexpr double kQuintic[6][6] = {{1, 0, 0, -10, 15, -6},     {0, 1, 0, -6, 8, -3},
                                   {0, 0, 0.5, -1.5, 1.5, -0.5}, {0, 0, 0, 10, -15, 6},
                                   {0, 0, 0, -4, 7, -3},         {0, 0, 0, 0.5, -1, 0.5}};
constexpr int kQuinticPower[6] = {0, 1, 2, 0, 1, 2};  // slope h, curvature h^2

// P[q][m] = d^q/du^q u^m at u (m <= 5, q <= 3), divided by h^q: the physical derivatives of the
// monomials of a cell-local coordinate u = (z - z0)/h.
void monomial_derivatives(double u, double h, int mmax, int qmax, double (*P)[6]) {
  double pw[6] = {1, u, u * u, u * u * u, u * u * u * u, u * u * u * u * u};
  double ih = 1;
  for (int q = 0; q <= qmax; ++q) {
    for (int m = 0; m <= mmax; ++m) {
      double f = 1;  // m (m-1) ... (m-q+1)
      for (int r = 0; r < q; ++r) f *= static_cast<double>(m - r);
      P[q][m] = m >= q ? f * pw[m - q] * ih : 0.0;
    }
    ih /= h;
  }
}

std::size_t find_cell(const std::vector<double>& nodes, double z) {
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), z);
  const std::size_t i = static_cast<std::size_t>(it - nodes.begin());
  return i == 0 ? 0 : std::min(i - 1, nodes.size() - 2);
}

}  // namespace

FluxMap::FluxMap(std::string source, std::vector<double> x, std::vector<double> I, const Nodes& n)
    : source_(std::move(source)), x_(std::move(x)), I_(std::move(I)) {
  const std::size_t nx = x_.size(), ni = I_.size();
  if (nx < 2 || ni < 2)
    throw common::InputError(source_, "x_mm", 0,
                             fmt::format("a map needs at least 2 positions and 2 currents (got {} x {})", nx, ni));
  for (const auto* v : {&n.W, &n.psi, &n.L_inc, &n.F, &n.F_i, &n.F_ii, &n.F_x, &n.F_xi, &n.F_xii})
    if (v->size() != nx * ni) throw common::InputError(source_, "", 0, "map data of the wrong size");
  cells_.resize((nx - 1) * (ni - 1));
  for (std::size_t j = 0; j + 1 < nx; ++j)
    for (std::size_t k = 0; k + 1 < ni; ++k) {
      // Corner data D[a][b]: x functions a (value, slope, curvature at x_j; the same at x_j+1)
      // by i functions b (value, slope, curvature at I_k; the same at I_k+1):
      // d^a/dx^a d^b/di^b W = {W, psi, L_inc | F, F_i, F_ii | F_x, F_xi, F_xii}.
      double D[6][6];
      for (int ea = 0; ea < 2; ++ea)
        for (int eb = 0; eb < 2; ++eb) {
          const std::size_t node = (j + static_cast<std::size_t>(ea)) * ni + k + static_cast<std::size_t>(eb);
          const int a = 3 * ea, b = 3 * eb;
          D[a][b] = n.W[node], D[a][b + 1] = n.psi[node], D[a][b + 2] = n.L_inc[node];
          D[a + 1][b] = n.F[node], D[a + 1][b + 1] = n.F_i[node], D[a + 1][b + 2] = n.F_ii[node];
          D[a + 2][b] = n.F_x[node], D[a + 2][b + 1] = n.F_xi[node], D[a + 2][b + 2] = n.F_xii[node];
        }
      const double hx = x_[j + 1] - x_[j], hi = I_[k + 1] - I_[k];
      Cell& C = cells_[j * (ni - 1) + k];
      C.fill(0.0);
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
          const double d = D[a][b] * std::pow(hx, kQuinticPower[a]) * std::pow(hi, kQuinticPower[b]);
          for (int m = 0; m < 6; ++m)
            for (int q = 0; q < 6; ++q) C[static_cast<std::size_t>(m * 6 + q)] += d * kQuintic[a][m] * kQuintic[b][q];
        }
    }
  check_monotone();
}

std::size_t FluxMap::cell_x(double x) const { return find_cell(x_, x); }
std::size_t FluxMap::cell_i(double i) const { return find_cell(I_, i); }

// T[p][q] = sum_m sum_n (d^p/dx^p s^m) C[m][n] (d^q/di^q t^n).
void FluxMap::table(std::size_t jx, std::size_t ki, double x, double i, double T[3][4]) const {
  const double hx = x_[jx + 1] - x_[jx], hi = I_[ki + 1] - I_[ki];
  double S[4][6], P[4][6];
  monomial_derivatives((x - x_[jx]) / hx, hx, 5, 2, S);
  monomial_derivatives((i - I_[ki]) / hi, hi, 5, 3, P);
  const Cell& C = cells_[jx * (I_.size() - 1) + ki];
  double R[6][4];  // R[m][q] = sum_n C[m][n] P[q][n]
  for (int m = 0; m < 6; ++m)
    for (int q = 0; q < 4; ++q) {
      double s = 0;
      for (int n = q; n < 6; ++n) s += C[static_cast<std::size_t>(m * 6 + n)] * P[q][n];
      R[m][q] = s;
    }
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 4; ++q) {
      double s = 0;
      for (int m = p; m < 6; ++m) s += S[p][m] * R[m][q];
      T[p][q] = s;
    }
}

// Outside the grid: W(x, i) = W(x, i_e) + d W_i + d^2/2 W_ii (d = i - i_e, i_e the nearest end
// current), then W(x, i) = W(x_e, i) + d W_x (d = x - x_e): polynomial continuations, C^1 (C^2
// in i) across the grid's edge, so psi, F and L_inc stay continuous and psi linear in i.
MapPoint FluxMap::at(double x, double i) const {
  const double xc = std::clamp(x, x_.front(), x_.back()), ic = std::clamp(i, I_.front(), I_.back());
  double T[3][4];
  table(cell_x(xc), cell_i(ic), xc, ic, T);
  if (i != ic) {
    const double d = i - ic;
    for (auto& row : T) {
      row[0] += d * row[1] + 0.5 * d * d * row[2];
      row[1] += d * row[2];
      row[3] = 0;
    }
  }
  if (x != xc) {
    const double d = x - xc;
    for (int q = 0; q < 4; ++q) T[0][q] += d * T[1][q], T[2][q] = 0;
  }
  MapPoint m;
  m.W = T[0][0], m.Wx = T[1][0], m.Wi = T[0][1], m.Wxx = T[2][0], m.Wxi = T[1][1], m.Wii = T[0][2];
  m.Wxxi = T[2][1], m.Wxii = T[1][2];
  m.outside = x != xc || i != ic;
  return m;
}

// The slice's polynomial of interval k: sum_m (s^m + d m s^(m-1)) C[m][n] with d = (x - x_c)/hx
// the x-continuation outside the grid (W(x) = W(x_c) + (x - x_c) W_x(x_c)).
FluxMap::Slice FluxMap::slice(double x) const {
  Slice s;
  slice(x, s);
  return s;
}

void FluxMap::slice(double x, Slice& s) const {
  s.x = x;
  const double xc = std::clamp(x, x_.front(), x_.back());
  const std::size_t jx = cell_x(xc);
  const double hx = x_[jx + 1] - x_[jx];
  double S[4][6];
  monomial_derivatives((xc - x_[jx]) / hx, hx, 5, 1, S);
  const double d = x - xc;
  s.poly.resize(I_.size() - 1);
  for (std::size_t k = 0; k + 1 < I_.size(); ++k) {
    const Cell& C = cells_[jx * (I_.size() - 1) + k];
    for (int n = 0; n < 6; ++n) {
      double v = 0;
      for (int m = 0; m < 6; ++m) v += (S[0][m] + d * S[1][m]) * C[static_cast<std::size_t>(m * 6 + n)];
      s.poly[k][static_cast<std::size_t>(n)] = v;
    }
  }
}

// psi at the node I_k of a slice: the t-slope of interval k at t = 0 (of the last at t = 1) / hi.
double FluxMap::psi_node(const Slice& s, std::size_t k) const {
  if (k + 1 < I_.size()) return s.poly[k][1] / (I_[k + 1] - I_[k]);
  const auto& c = s.poly[k - 1];
  return (c[1] + 2 * c[2] + 3 * c[3] + 4 * c[4] + 5 * c[5]) / (I_[k] - I_[k - 1]);
}

double FluxMap::current(const Slice& s, double psi) const {
  const std::size_t ni = I_.size();
  auto slope = [&](std::size_t k, double t, double& g1, double& g2) {  // psi and L_inc at t
    const auto& c = s.poly[k];
    const double hi = I_[k + 1] - I_[k];
    g1 = (c[1] + t * (2 * c[2] + t * (3 * c[3] + t * (4 * c[4] + t * 5 * c[5])))) / hi;
    g2 = (2 * c[2] + t * (6 * c[3] + t * (12 * c[4] + t * 20 * c[5]))) / (hi * hi);
  };
  double g1 = 0, g2 = 0;
  const double p_lo = psi_node(s, 0), p_hi = psi_node(s, ni - 1);
  if (psi <= p_lo) {
    slope(0, 0.0, g1, g2);
    return I_.front() + (psi - p_lo) / g2;
  }
  if (psi >= p_hi) {
    slope(ni - 2, 1.0, g1, g2);
    return I_.back() + (psi - p_hi) / g2;
  }
  std::size_t lo = 0, up = ni - 1;  // psi_node(lo) < psi < psi_node(up)
  while (up - lo > 1) {
    const std::size_t mid = (lo + up) / 2;
    (psi_node(s, mid) <= psi ? lo : up) = mid;
  }
  const std::size_t k = lo;
  const double hi = I_[k + 1] - I_[k];
  double a = 0, b = 1;  // bracket in t
  const double pa = psi_node(s, k), pb = psi_node(s, k + 1);
  double t = (psi - pa) / (pb - pa);
  for (int it = 0; it < 60; ++it) {
    slope(k, t, g1, g2);
    const double g = g1 - psi;
    if (g == 0) break;
    (g < 0 ? a : b) = t;
    double next = t - g / (g2 * hi);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    const bool done = std::abs(next - t) <= 1e-12 || b - a <= 1e-15;  // quadratic: the next error is at round-off
    t = next;
    if (done) break;
  }
  return I_[k] + t * hi;
}

double FluxMap::current(double x, double psi) const {
  return current(slice(x), psi);
}

// d2W/di2 = L_inc > 0 on a 9 x 9 lattice of every cell (corners included).
void FluxMap::check_monotone() const {
  for (std::size_t j = 0; j + 1 < x_.size(); ++j)
    for (std::size_t k = 0; k + 1 < I_.size(); ++k)
      for (int a = 0; a <= 8; ++a)
        for (int b = 0; b <= 8; ++b) {
          const double x = x_[j] + (x_[j + 1] - x_[j]) * a / 8.0, i = I_[k] + (I_[k + 1] - I_[k]) * b / 8.0;
          double T[3][4];
          table(j, k, x, i, T);
          if (!(T[0][2] > 0))
            throw common::InputError(
                source_, "psi_Wb", 0,
                fmt::format("psi(x, i) does not increase with i at x = {:.6g} mm, I = {:.6g} A (dpsi/di = {:.6g} mH "
                            "between the map's currents {:.6g} and {:.6g} A): the inverse i(x, psi) needs "
                            "L_inc > 0; add currents between them",
                            x / common::units::mm, i, T[0][2] / common::units::mH, I_[k], I_[k + 1]));
        }
}

// The header only (the first line that is not a comment): a map with an unsolved point (NaN
// values) is still recognised, and read_flux_map says what is wrong with it.
bool is_flux_map_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string header;
  while (std::getline(in, header))
    if (!header.empty() && header[0] != '#') break;
  if (!header.empty() && header.back() == '\r') header.pop_back();
  std::vector<std::string> cols;
  std::stringstream ss(header);
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  for (const char* c : {"x_mm", "I_A", "psi_Wb", "F_N", "coenergy_J"})
    if (std::find(cols.begin(), cols.end(), c) == cols.end()) return false;
  return true;
}

namespace {
// Three-point first and second derivatives (T3.6) of y over the nodes z at node k (one-sided at
// the ends; the second derivative is that of the parabola through the three nodes); two nodes:
// the secant and 0.
std::pair<double, double> three_point(const std::vector<double>& z, const std::vector<double>& y, std::size_t k) {
  const std::size_t n = z.size();
  if (n == 2) return {(y[1] - y[0]) / (z[1] - z[0]), 0.0};
  const std::size_t c = std::clamp<std::size_t>(k, 1, n - 2);  // centre of the stencil
  const double h1 = z[c] - z[c - 1], h2 = z[c + 1] - z[c];
  const double y0 = y[c - 1], y1 = y[c], y2 = y[c + 1];
  const double d2 = 2 * (y0 / (h1 * (h1 + h2)) - y1 / (h1 * h2) + y2 / (h2 * (h1 + h2)));
  const double d_mid = -h2 / (h1 * (h1 + h2)) * y0 + (h2 - h1) / (h1 * h2) * y1 + h1 / (h2 * (h1 + h2)) * y2;
  // The parabola's slope at z[k]: at the centre d_mid, at an end d_mid -+ h d2.
  const double d1 = d_mid + d2 * (z[k] - z[c]);
  return {d1, d2};
}
}  // namespace

FluxMap read_flux_map(const std::filesystem::path& file) {
  const std::string src = file.string();
  common::CsvTable csv;
  try {
    csv = common::read_csv(file);
  } catch (const common::InputError& e) {
    throw common::InputError(e.file(), e.key(), e.line(),
                             fmt::format("{} (a map must be complete: every point solved and finite; see the "
                                         "sweep's maps.json 'failed')",
                                         e.reason()));
  }
  const auto x_mm = csv.values("x_mm", src), I = csv.values("I_A", src), psi = csv.values("psi_Wb", src);
  const auto F = csv.values("F_N", src), Wc = csv.values("coenergy_J", src), L_mH = csv.values("L_inc_mH", src);
  const bool has_kB = csv.column("kB_exact_Vs_per_m") >= 0, has_status = csv.column("status") >= 0;
  const auto kB = has_kB ? csv.values("kB_exact_Vs_per_m", src) : std::vector<double>{};
  const auto status = has_status ? csv.values("status", src) : std::vector<double>{};
  const std::size_t n = x_mm.size();
  auto line = [](std::size_t r) { return static_cast<int>(r) + 2; };  // header on line 1 (no comments)
  std::vector<double> xs(x_mm), is(I);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::sort(is.begin(), is.end());
  is.erase(std::unique(is.begin(), is.end()), is.end());
  const std::size_t nx = xs.size(), ni = is.size();
  if (nx < 2 || ni < 2)
    throw common::InputError(src, nx < 2 ? "x_mm" : "I_A", 0,
                             fmt::format("a map needs at least 2 positions and 2 currents (got {} x {})", nx, ni));
  if (!std::binary_search(is.begin(), is.end(), 0.0))
    throw common::InputError(src, "I_A", 0,
                             "the map's currents must include 0 A (the co-energy is taken relative to it; "
                             "sweep e.g. --currents -3.6,-1.8,0,1.8,3.6)");
  std::vector<std::size_t> row_of(nx * ni, n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t j = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), x_mm[r]) - xs.begin());
    const std::size_t k = static_cast<std::size_t>(std::lower_bound(is.begin(), is.end(), I[r]) - is.begin());
    if (row_of[j * ni + k] != n)
      throw common::InputError(src, "x_mm", line(r),
                               fmt::format("x = {} mm, I = {} A appears twice (also on line {})", x_mm[r], I[r],
                                           line(row_of[j * ni + k])));
    if (has_status && status[r] != 0)
      throw common::InputError(src, "status", line(r),
                               fmt::format("the map point x = {} mm, I = {} A was not solved (status {}): the "
                                           "map must be complete",
                                           x_mm[r], I[r], status[r]));
    if (!(L_mH[r] > 0))
      throw common::InputError(src, "L_inc_mH", line(r), fmt::format("inductance must be positive (got {} mH)", L_mH[r]));
    row_of[j * ni + k] = r;
  }
  for (std::size_t j = 0; j < nx; ++j)
    for (std::size_t k = 0; k < ni; ++k)
      if (row_of[j * ni + k] == n)
        throw common::InputError(src, "x_mm", 0,
                                 fmt::format("no row for x = {} mm, I = {} A: a map holds every position at every "
                                             "current ({} x {} rows, got {})",
                                             xs[j], is[k], nx, ni, n));
  const std::size_t k0 = static_cast<std::size_t>(std::lower_bound(is.begin(), is.end(), 0.0) - is.begin());
  FluxMap::Nodes nd;
  for (auto* v : {&nd.W, &nd.psi, &nd.L_inc, &nd.F, &nd.F_i, &nd.F_ii, &nd.F_x, &nd.F_xi, &nd.F_xii})
    v->resize(nx * ni);
  for (std::size_t j = 0; j < nx; ++j) {
    std::vector<double> Fj(ni);
    for (std::size_t k = 0; k < ni; ++k) Fj[k] = F[row_of[j * ni + k]];
    const double W0 = Wc[row_of[j * ni + k0]];
    for (std::size_t k = 0; k < ni; ++k) {
      const std::size_t r = row_of[j * ni + k], node = j * ni + k;
      nd.W[node] = Wc[r] - W0;
      nd.psi[node] = psi[r];
      nd.L_inc[node] = L_mH[r] * common::units::mH;
      nd.F[node] = F[r];
      const auto [d1, d2] = three_point(is, Fj, k);
      nd.F_i[node] = (k == k0 && has_kB) ? kB[r] : d1;
      nd.F_ii[node] = d2;
    }
  }
  for (double& x : xs) x *= common::units::mm;
  // The x-curvatures of W: three-point differences along x of F, F_i and F_ii (T3.6).
  for (std::size_t k = 0; k < ni; ++k) {
    std::vector<double> F_k(nx), Fi_k(nx), Fii_k(nx);
    for (std::size_t j = 0; j < nx; ++j)
      F_k[j] = nd.F[j * ni + k], Fi_k[j] = nd.F_i[j * ni + k], Fii_k[j] = nd.F_ii[j * ni + k];
    for (std::size_t j = 0; j < nx; ++j) {
      nd.F_x[j * ni + k] = three_point(xs, F_k, j).first;
      nd.F_xi[j * ni + k] = three_point(xs, Fi_k, j).first;
      nd.F_xii[j * ni + k] = three_point(xs, Fii_k, j).first;
    }
  }
  return FluxMap(src, std::move(xs), std::move(is), nd);
}

}  // namespace vca::dynamics
