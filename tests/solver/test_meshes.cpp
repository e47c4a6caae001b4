#include "test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vca::test {

mesh::TriMesh tensor_mesh(const std::vector<double>& rl, const std::vector<double>& zl, int order) {
  mesh::TriMesh m = mesh::tensor_product_mesh(rl, zl);
  if (order == 2) mesh::make_order2(m);
  return m;
}

std::vector<double> graded_lines(double a, double b, const std::vector<std::pair<double, double>>& fine, double h,
                                 double growth, double hmax) {
  // Required lines: the ends of every fine interval; size field: h inside, growing outside.
  std::vector<double> keys{a, b};
  for (const auto& f : fine) {
    keys.push_back(std::clamp(f.first, a, b));
    keys.push_back(std::clamp(f.second, a, b));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end(), [](double x, double y) { return std::abs(x - y) < 1e-15; }),
             keys.end());
  auto size_at = [&](double x) {
    double d = 1e300;
    for (const auto& f : fine) {
      if (x >= f.first && x <= f.second) return h;
      d = std::min(d, std::min(std::abs(x - f.first), std::abs(x - f.second)));
    }
    // Geometric growth: h_k = h g^k over distance sum ~ h (g^k - 1)/(g - 1).
    const double hs = h + (growth - 1) * d;
    return std::min(hs, hmax);
  };
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const double x0 = keys[k], x1 = keys[k + 1];
    // Integrate 1/size to get the number of cells, then place lines by the same measure.
    const int ns = 2000;
    std::vector<double> cum(ns + 1, 0.0);
    for (int s = 0; s < ns; ++s) {
      const double xm = x0 + (x1 - x0) * (s + 0.5) / ns;
      cum[static_cast<std::size_t>(s) + 1] = cum[static_cast<std::size_t>(s)] + (x1 - x0) / ns / size_at(xm);
    }
    const int n = std::max(1, static_cast<int>(std::ceil(cum[ns] - 1e-9)));
    out.push_back(x0);
    for (int c = 1; c < n; ++c) {
      const double target = cum[ns] * c / n;
      const auto it = std::lower_bound(cum.begin(), cum.end(), target);
      const auto s = static_cast<std::size_t>(it - cum.begin());
      const double f = (target - cum[s - 1]) / (cum[s] - cum[s - 1]);
      out.push_back(x0 + (x1 - x0) * (static_cast<double>(s) - 1 + f) / ns);
    }
  }
  out.push_back(b);
  return out;
}

void assign_regions(mesh::TriMesh& m, const mesh::Problem& pb) {
  m.regions.clear();
  for (const auto& r : pb.regions) m.regions.push_back({r.name, r.material, mesh::RegionKind::Normal});
  m.regions.push_back({"air", pb.background_material, mesh::RegionKind::Background});
  for (std::size_t t = 0; t < m.tri.size(); ++t) {
    const mesh::Point c = m.centroid(t);
    int reg = static_cast<int>(pb.regions.size());
    for (std::size_t i = 0; i < pb.regions.size(); ++i)
      if (pb.regions[i].boundary.contains(c)) {
        reg = static_cast<int>(i);
        break;
      }
    m.tri_region[t] = reg;
  }
}

mesh::MaterialSpec linear_material(const std::string& name, double mu_r) {
  mesh::MaterialSpec s;
  s.name = name;
  s.kind = mesh::MaterialKind::Linear;
  s.mu_r = mu_r;
  return s;
}

mesh::MaterialSpec magnet_material(const std::string& name, double Br, double mu_r) {
  mesh::MaterialSpec s;
  s.name = name;
  s.kind = mesh::MaterialKind::PermanentMagnet;
  s.Br = Br;
  s.mu_r = mu_r;
  return s;
}

mesh::MaterialSpec steel_1010() {
  mesh::MaterialSpec s;
  s.name = "steel_1010";
  s.kind = mesh::MaterialKind::Nonlinear;
  std::ifstream in(std::string(VCA_SOURCE_DIR) + "/cases/materials/steel_1010_bh.csv");
  if (!in) throw std::runtime_error("cannot open steel_1010_bh.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'H') continue;
    std::istringstream ss(line);
    double H = 0, B = 0;
    char comma = 0;
    ss >> H >> comma >> B;
    s.bh_H.push_back(H);
    s.bh_B.push_back(B);
  }
  return s;
}

mesh::Problem make_problem(const std::vector<BoxRegion>& regions, const std::vector<mesh::MaterialSpec>& extra) {
  mesh::Problem pb;
  pb.name = "test";
  pb.materials["air"] = linear_material("air", 1.0);
  for (const auto& m : extra) pb.materials[m.name] = m;
  for (const auto& r : regions) {
    mesh::Region reg;
    reg.name = r.name;
    reg.material = r.material;
    reg.boundary = mesh::Polygon::rectangle(r.box);
    pb.regions.push_back(reg);
  }
  return pb;
}

}  // namespace vca::test
