#pragma once
// Field probes (docs/theory.md (T3.18)): B, H and A at chosen points and along line segments, as
// a FEMM user reads them off the solution, from the element's own field (not a cell average):
//   B_h(x) = (-dA_h/dz, dA_h/dr + A_h / r) in the element containing x (T2.2),
//   H = dw/dB of the element's material law at B_h (T2.3) (magnets: nu_m (B - Br d)),
// and, for a point beyond the open boundary's inner radius (rho' > R_in), the physical field
// mapped back from the shell (T2.29): A = u / r' with u = r A invariant, B from the Jacobian of
// the inverse map, H = nu0 B. A point on an element edge takes the element the locator finds
// first: across a material interface the tangential B (normal H) jumps, so a line crossing one
// shows the jump at the interface to within one element.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/common/output_dir.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/material_law.hpp>

namespace vca::postproc {

/// A named point [m].
struct ProbePoint {
  std::string name;
  mesh::Point x{0, 0};
};

/// A named segment from a to b sampled at `points` equally spaced points (ends included).
struct ProbeLine {
  std::string name;
  mesh::Point a{0, 0}, b{0, 0};
  std::size_t points = 101;
};

/// The probes of a case ([[probe]], [[line]]) or of the command line.
struct ProbeSet {
  std::vector<ProbePoint> points;
  std::vector<ProbeLine> lines;
  bool empty() const { return points.empty() && lines.empty(); }
};

/// Largest number of points on one line (a bounded cost: about 1 us each).
inline constexpr std::size_t kMaxLinePoints = 1'000'000;

/// The field at one probe point. Values are NaN when status != "ok".
struct ProbeSample {
  mesh::Point x{0, 0};
  std::string status;  ///< "ok", "outside" (not in the mesh nor beyond the shell: r < 0, ...)
  std::string region;  ///< mesh region name ("exterior" beyond the shell's inner radius)
  double A = 0;        ///< A_phi [Wb/m]
  Eigen::Vector2d B{0, 0};  ///< (B_r, B_z) [T]
  Eigen::Vector2d H{0, 0};  ///< (H_r, H_z) [A/m]
};

/// The points of a line (T3.18): a + (b - a) k / (n - 1), k = 0..n-1 (n = 1: a).
std::vector<mesh::Point> line_points(const ProbeLine& line);

/// Evaluates probes on one mesh for any number of solutions.
class Prober {
 public:
  /// @param laws the solver's material law per mesh region (MagnetostaticSolver::laws()); both
  ///             arguments must outlive the Prober
  Prober(const mesh::TriMesh& mesh, const std::vector<solver::MaterialLaw>& laws);

  /// The field of the nodal potential @p A at @p x.
  ProbeSample sample(const Eigen::VectorXd& A, const mesh::Point& x) const;
  std::vector<ProbeSample> sample(const Eigen::VectorXd& A, const std::vector<mesh::Point>& xs) const;

 private:
  const mesh::TriMesh& mesh_;
  const std::vector<solver::MaterialLaw>& laws_;
  solver::PointLocator locator_;
  int shell_region_ = -1;
};

/// The probes of a set evaluated on one solution.
struct ProbeResults {
  std::vector<ProbeSample> points;             ///< one per ProbeSet::points
  std::vector<std::vector<ProbeSample>> lines;  ///< one list per ProbeSet::lines
};
ProbeResults evaluate_probes(const Prober& prober, const Eigen::VectorXd& A, const ProbeSet& set);

/// The field columns of the probe tables: B_r_T, B_z_T, B_T, H_r_A_per_m, H_z_A_per_m, H_A_per_m,
/// A_phi_Wb_per_m.
const std::vector<std::string>& probe_field_columns();

/// Write `<prefix>probes.csv` (name, r_mm, z_mm, region, status, the field columns; when the set
/// has points) and per line `<prefix>line_<name>.csv` (s_mm = distance from the start, r_mm, z_mm,
/// region, status, the field columns) and `<prefix>line_<name>.png` (B_r, B_z, |B| against s).
/// Returns the file names written. @p title names the case in the charts.
std::vector<std::string> write_probe_outputs(common::OutputDir& out, const std::string& prefix, const ProbeSet& set,
                                             const ProbeResults& results, const std::string& title);

/// A probe or line name usable in a file name: 1-64 characters of letters, digits, '_', '-', '.'
/// (not starting with '.').
bool valid_probe_name(const std::string& name);

}  // namespace vca::postproc
