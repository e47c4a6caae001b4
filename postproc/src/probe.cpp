// Field probes (probe.hpp, docs/theory.md (T3.18)).
#include <vca/postproc/probe.hpp>

#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include <vca/common/constants.hpp>
#include <vca/common/units.hpp>
#include <vca/plot/chart.hpp>
#include <vca/raster/png.hpp>

namespace vca::postproc {

namespace {
using common::units::mm;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

ProbeSample invalid(const mesh::Point& x, std::string status) {
  ProbeSample s;
  s.x = x;
  s.status = std::move(status);
  s.A = nan;
  s.B = {nan, nan};
  s.H = {nan, nan};
  return s;
}

/// A number for a CSV cell; NaN when not finite (MATLAB's readtable reads it as NaN).
std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v == 0 ? 0.0 : v) : std::string("NaN"); }

void field_cells(std::ostream& os, const ProbeSample& s) {
  os << cell(s.B[0]) << ',' << cell(s.B[1]) << ',' << cell(s.B.norm()) << ',' << cell(s.H[0]) << ','
     << cell(s.H[1]) << ',' << cell(s.H.norm()) << ',' << cell(s.A);
}

std::string header(const std::vector<std::string>& lead) {
  std::string h;
  for (const auto& c : lead) h += c + ",";
  const auto& f = probe_field_columns();
  for (std::size_t k = 0; k < f.size(); ++k) h += f[k] + (k + 1 < f.size() ? "," : "\n");
  return h;
}
}  // namespace

std::vector<mesh::Point> line_points(const ProbeLine& line) {
  std::vector<mesh::Point> xs;
  xs.reserve(line.points);
  for (std::size_t k = 0; k < line.points; ++k) {
    const double t = line.points > 1 ? static_cast<double>(k) / static_cast<double>(line.points - 1) : 0.0;
    xs.push_back(line.a + t * (line.b - line.a));
  }
  return xs;
}

Prober::Prober(const mesh::TriMesh& mesh, const std::vector<solver::MaterialLaw>& laws)
    : mesh_(mesh), laws_(laws), locator_(mesh) {
  for (std::size_t k = 0; k < mesh.regions.size(); ++k)
    if (mesh.regions[k].kind == mesh::RegionKind::Shell) shell_region_ = static_cast<int>(k);
}

// (T3.18): B_h and the law's H in the element containing x; beyond the shell's inner radius the
// physical field at x from the computational one at the inverse image (T2.29).
ProbeSample Prober::sample(const Eigen::VectorXd& A, const mesh::Point& x) const {
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || x[0] < 0) return invalid(x, "outside");
  const mesh::ShellGeometry& sh = mesh_.shell;
  const bool exterior = sh.present && shell_region_ >= 0 && std::hypot(x[0], x[1] - sh.z_c) >= sh.r_in;
  if (exterior) {
    if (!(x[0] > 0)) {
      // On the axis u = r A vanishes and B_z' = lim (du/dr') / r': evaluate just off the axis.
      ProbeSample s = sample(A, {1e-9 * sh.r_in, x[1]});
      s.x = x;
      s.A = 0;
      return s;
    }
    const solver::ShellMap map{sh.z_c, sh.r_in, sh.r_out};
    const Eigen::Vector2d xc = map.inverse(x[0], x[1]);
    const auto p = locator_.locate(xc);
    if (!p) return invalid(x, "outside");
    ProbeSample s;
    s.x = x;
    s.status = "ok";
    s.region = "exterior";
    s.B = map.physical_B(xc[0], xc[1], solver::flux_density_at(mesh_, A, *p));
    s.A = xc[0] * solver::potential_at(mesh_, A, *p) / x[0];  // u = r A is invariant
    s.H = common::constants::nu0 * s.B;
    return s;
  }
  const auto p = locator_.locate(x);
  if (!p) return invalid(x, "outside");
  const int region = mesh_.tri_region[p->element];
  ProbeSample s;
  s.x = x;
  s.status = "ok";
  s.region = mesh_.regions[static_cast<std::size_t>(region)].name;
  s.A = solver::potential_at(mesh_, A, *p);
  s.B = solver::flux_density_at(mesh_, A, *p);
  const solver::MaterialLaw& law = laws_[static_cast<std::size_t>(region)];
  s.H = solver::evaluate(law, s.B, x[0], x[1]).H;
  return s;
}

std::vector<ProbeSample> Prober::sample(const Eigen::VectorXd& A, const std::vector<mesh::Point>& xs) const {
  std::vector<ProbeSample> out;
  out.reserve(xs.size());
  for (const auto& x : xs) out.push_back(sample(A, x));
  return out;
}

ProbeResults evaluate_probes(const Prober& prober, const Eigen::VectorXd& A, const ProbeSet& set) {
  ProbeResults r;
  for (const auto& p : set.points) r.points.push_back(prober.sample(A, p.x));
  for (const auto& l : set.lines) r.lines.push_back(prober.sample(A, line_points(l)));
  return r;
}

const std::vector<std::string>& probe_field_columns() {
  static const std::vector<std::string> cols{"B_r_T",       "B_z_T", "B_T", "H_r_A_per_m", "H_z_A_per_m",
                                             "H_A_per_m", "A_phi_Wb_per_m"};
  return cols;
}

bool valid_probe_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] == '.') return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

namespace {
std::string probes_csv(const std::vector<ProbePoint>& points, const std::vector<ProbeSample>& samples) {
  std::ostringstream os;
  os << header({"name", "r_mm", "z_mm", "region", "status"});
  for (std::size_t k = 0; k < points.size(); ++k) {
    const ProbeSample& s = samples[k];
    os << points[k].name << ',' << cell(s.x[0] / mm) << ',' << cell(s.x[1] / mm) << ',' << s.region << ',' << s.status
       << ',';
    field_cells(os, s);
    os << '\n';
  }
  return os.str();
}

std::string line_csv(const ProbeLine& line, const std::vector<ProbeSample>& samples) {
  std::ostringstream os;
  os << header({"s_mm", "r_mm", "z_mm", "region", "status"});
  for (const ProbeSample& s : samples) {
    os << cell((s.x - line.a).norm() / mm) << ',' << cell(s.x[0] / mm) << ',' << cell(s.x[1] / mm) << ',' << s.region
       << ',' << s.status << ',';
    field_cells(os, s);
    os << '\n';
  }
  return os.str();
}

raster::Image line_chart(const ProbeLine& line, const std::vector<ProbeSample>& samples, const std::string& title) {
  plot::Panel p{fmt::format("{}: B along line {} from ({:g}, {:g}) to ({:g}, {:g}) mm", title, line.name,
                            line.a[0] / mm, line.a[1] / mm, line.b[0] / mm, line.b[1] / mm),
                "distance along the line s [mm]", "B [T]", {}};
  plot::Series br{"B_r", {}, {}, {31, 119, 180}, 2.0, plot::Style::Line};
  plot::Series bz{"B_z", {}, {}, {255, 127, 14}, 2.0, plot::Style::Line};
  plot::Series bn{"|B|", {}, {}, {60, 60, 60}, 1.5, plot::Style::Dashed};
  for (const ProbeSample& s : samples) {
    const double d = (s.x - line.a).norm() / mm;
    for (plot::Series* ser : {&br, &bz, &bn}) ser->x.push_back(d);
    br.y.push_back(s.B[0]);
    bz.y.push_back(s.B[1]);
    bn.y.push_back(s.B.norm());
  }
  p.series = {bn, br, bz};
  plot::Figure f{{p}};
  return plot::render(f).image;
}
}  // namespace

std::vector<std::string> write_probe_outputs(common::OutputDir& out, const std::string& prefix, const ProbeSet& set,
                                             const ProbeResults& results, const std::string& title) {
  std::vector<std::string> names;
  if (!set.points.empty()) {
    names.push_back(prefix + "probes.csv");
    out.write_text(names.back(), probes_csv(set.points, results.points));
  }
  for (std::size_t k = 0; k < set.lines.size(); ++k) {
    const ProbeLine& l = set.lines[k];
    names.push_back(prefix + "line_" + l.name + ".csv");
    out.write_text(names.back(), line_csv(l, results.lines[k]));
    const raster::Image img = line_chart(l, results.lines[k], title);
    names.push_back(prefix + "line_" + l.name + ".png");
    out.write(names.back(), [&](std::ostream& os) { raster::write_png(img, os); });
  }
  return names;
}

}  // namespace vca::postproc
