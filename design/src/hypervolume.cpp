#include <vca/design/hypervolume.hpp>

#include <algorithm>
#include <array>
#include <iterator>
#include <map>
#include <numeric>
#include <stdexcept>

namespace vca::design {

namespace {

// (T5.23) HV_2 = sum_i (r_1 - a_i)(h_{i-1} - b_i) over the points sorted by a = f_1, where
// h_{i-1} is the lowest f_2 seen so far (r_2 at the start) and only points with b_i < h_{i-1}
// count.
double hv2(std::vector<std::pair<double, double>> p, double r1, double r2) {
  std::sort(p.begin(), p.end());
  double area = 0, h = r2;
  for (const auto& [a, b] : p) {
    if (b < h) {
      area += (r1 - a) * (h - b);
      h = b;
    }
  }
  return area;
}

// The dominated area of a 2-D staircase (keys f_1 increasing, values f_2 strictly decreasing)
// within [.., r1] x [.., r2], kept up to date as points are inserted.
class Staircase2 {
 public:
  Staircase2(double r1, double r2) : r1_(r1), r2_(r2) {}
  double area() const { return area_; }

  // Insert (a, b). The area gained is the integral over x in [a, x_end) of (h_old(x) - b), with
  // h_old the old staircase height and x_end the key of the first entry lower than b (or r1);
  // the entries in between are the ones (a, b) dominates, and they are removed.
  void insert(double a, double b) {
    auto it = s_.upper_bound(a);
    double h = r2_;  // height just left of a
    if (it != s_.begin()) {
      h = std::prev(it)->second;
      if (h <= b) return;  // dominated: nothing changes
    }
    auto cur = s_.lower_bound(a);
    double x = a;
    while (cur != s_.end() && cur->second >= b) {
      area_ += (cur->first - x) * (h - b);
      x = cur->first;
      h = cur->second;
      cur = s_.erase(cur);
    }
    const double x_end = cur == s_.end() ? r1_ : cur->first;
    area_ += (x_end - x) * (h - b);
    s_.emplace(a, b);
  }

 private:
  double r1_, r2_;
  double area_ = 0;
  std::map<double, double> s_;
};

// (T5.24) HV_3 = sum_i A_i (c_{i+1} - c_i): points sorted by c = f_3, A_i the 2-D HV of the
// (f_1, f_2) projections of points 1..i, c_{n+1} = r_3.
double hv3(std::vector<std::array<double, 3>> p, const std::vector<double>& ref) {
  std::sort(p.begin(), p.end(), [](const auto& x, const auto& y) { return x[2] < y[2]; });
  Staircase2 st(ref[0], ref[1]);
  double vol = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    st.insert(p[i][0], p[i][1]);
    const double next = i + 1 < p.size() ? p[i + 1][2] : ref[2];
    vol += st.area() * (next - p[i][2]);
  }
  return vol;
}

}  // namespace

double hypervolume(const std::vector<double>& f, const std::vector<double>& ref) {
  const std::size_t m = ref.size();
  if (m != 2 && m != 3) throw std::invalid_argument("hypervolume: only 2 or 3 objectives");
  const std::size_t n = f.size() / m;
  auto inside = [&](std::size_t i) {
    for (std::size_t k = 0; k < m; ++k)
      if (!(f[i * m + k] < ref[k])) return false;
    return true;
  };
  if (m == 2) {
    std::vector<std::pair<double, double>> p;
    for (std::size_t i = 0; i < n; ++i)
      if (inside(i)) p.emplace_back(f[i * 2], f[i * 2 + 1]);
    return hv2(std::move(p), ref[0], ref[1]);
  }
  std::vector<std::array<double, 3>> p;
  for (std::size_t i = 0; i < n; ++i)
    if (inside(i)) p.push_back({f[i * 3], f[i * 3 + 1], f[i * 3 + 2]});
  return hv3(std::move(p), ref);
}

}  // namespace vca::design
