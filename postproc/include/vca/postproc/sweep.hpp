#pragma once
// K(x)/L(x) sweep of a case over coil positions and currents (issue 4; docs/theory.md (T3.15)).
//
//   SweepResult r = vca::postproc::run_sweep(model, options);  // casefile::sweep_options(case)
//   vca::OutputDir out(dir);
//   vca::postproc::write_sweep_outputs(out, "", r);           // table.csv, sweep.json
//   out.commit();
//
// One fixed mesh for every position: a [cvca] case is meshed once with the coil's travel band as
// one region (CoilModel::Band) and the coil a window in it; a generic case must move its driven
// coil as a window (`moves = true` with `window_mm`), regions may not move. The coil is
// non-magnetic, so a position changes only the source: the solver keeps its geometry, pattern
// and symbolic factorisation, and warm starts chain within fixed blocks of positions.
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/common/bytes.hpp>
#include <vca/common/csv.hpp>
#include <vca/common/output_dir.hpp>
#include <vca/mesh/model.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/postproc/postproc_options.hpp>
#include <vca/postproc/saturation.hpp>
#include <vca/solver/solver_options.hpp>

namespace vca::postproc {

/// Smallest spacing of sweep positions relative to the model's height (1e-4: 7 um on the paper's
/// actuator, 1/70 of its 0.5 mm step): closer positions make F_virtual a quotient of noise.
inline constexpr double min_relative_spacing = 1e-4;

struct SweepOptions {
  std::vector<double> x;         ///< positions [m] (strictly increasing; at least one)
  /// Currents per turn [A] in the coil's reference direction (cvca: current_direction; generic:
  /// +phi); empty = the model's own current.
  std::vector<double> currents;
  /// Override of post.threads (0 = keep); results do not depend on it.
  unsigned threads = 0;
  bool progress = true;          ///< progress bar on a terminal
  bool keep_solutions = false;   ///< keep A of every row (renderer, tests)
  solver::SolverOptions solver;  ///< the case's [solver]
  PostprocOptions post;          ///< the case's [postproc]
  /// Test hook: rows (current-major index) whose solve is reported failed (status 1) without
  /// solving, to prove that a sweep survives a failed position.
  std::vector<std::size_t> fail_rows_for_testing;
  /// Estimate the discretisation error of F, psi, L_inc, L_app, K (SweepResult::error_estimate,
  /// T3.17): the sweep again at error_positions positions on the same geometry with every mesh
  /// size x error_mesh_scale. Off by default in the library (verification screening does not
  /// need it); `vca sweep` and `vca run` take it from [sweep] error_estimate (default true).
  bool error_estimate = false;
  std::size_t error_positions = 3;
  double error_mesh_scale = 0.5;
  /// Spread the blocks of positions over common::item_runner() (the ranks of an MPI job; issue
  /// 18). `vca sweep` only: a sweep that is itself one item (a verification candidate) runs on
  /// its own rank. Under MPI every rank meshes and solves the zero-current field, the blocks are
  /// handed out, rank 0 gathers the rows (bit for bit: the result is the one-process result) and
  /// computes the rest (derivatives, the error estimate); the other ranks get a result without
  /// rows (SweepResult::rows empty) and must not write. keep_solutions is refused with several ranks.
  bool distribute = false;
};

/// One row of table.csv: one position at one current. SI (the CSV converts).
struct SweepRow {
  double x = 0;                  ///< coil position [m]
  double I = 0;                  ///< current per turn, reference direction [A]
  double F_lorentz = 0;          ///< (T3.1) [N], along +z (the direction of increasing x)
  double F_stress = 0;           ///< (T3.2) weighted stress tensor, zero-current field subtracted [N]
  double F_stress_raw = 0;       ///< (T3.2) without the subtraction [N]
  double F_virtual = 0;          ///< (T3.5) dW'/dx at constant current [N]
  double K = 0;                  ///< F_lorentz / I [N/A]; at I = 0 its limit (T3.8)
  double psi = 0;                ///< flux linkage, reference direction [Wb] (T2.21)
  double psi_magnet = 0;         ///< flux linkage with the coil's own current zero [Wb] (T3.7)
  double L_inc = 0;              ///< d psi / d I, Newton Jacobian (T2.27) [H]
  double L_app = 0;              ///< frozen permeability, magnets off (T2.28) [H]
  double kB = 0;                 ///< d psi_magnet / dx, central differences over the sweep [V s/m] (T3.8)
  double kB_exact = 0;           ///< d psi_magnet / dx exactly (Leibniz, T3.8) [V s/m]
  double coenergy = 0;           ///< W' [J] (T2.26)
  double energy = 0;             ///< W [J]
  /// A sweep that moves regions (SweepResult::moving, T3.20): the force on the moving body by the
  /// weighted stress tensor and by virtual work (T3.19), and its detent force (coil current zero)
  /// [N]. NaN in a moving-coil sweep.
  double F_body = std::numeric_limits<double>::quiet_NaN();
  double F_body_virtual = std::numeric_limits<double>::quiet_NaN();
  double F_detent = std::numeric_limits<double>::quiet_NaN();
  int newton_iterations = 0;
  /// 0 = solved; 1 = Newton did not converge; 2 = the solver failed otherwise (a Jacobian that is
  /// not positive definite, a non-finite load). A failed row keeps x and I, every value is NaN,
  /// and `reason` says why (sweep.json "failed").
  int status = 0;
  std::string reason;
  SaturationReport sat;
  bool ok() const { return status == 0; }
};

/// Wall-clock split summed over all positions and threads [s] (thread-seconds).
struct SweepTimings {
  double mesh = 0, setup = 0, magnet_solve = 0;  ///< once
  double solve = 0, assembly = 0, factorization = 0, triangular = 0;
  double stress = 0, inductance = 0, saturation = 0, other = 0;
  double wall = 0;  ///< whole run_sweep
};

/// The estimated relative discretisation error of one quantity over a sweep (T3.17).
struct QuantityErrorEstimate {
  std::string name;       ///< F_lorentz, psi, L_inc, L_app, K, psi_magnet
  double max_rel = 0;     ///< max over the sampled positions of |Q_h - Q_fine| / |Q_fine|
  double x = 0, I = 0;    ///< where the maximum is [m], [A]
  std::size_t samples = 0;  ///< positions x currents that entered (both solves succeeded, Q_fine != 0)
};

/// The sweep's error estimate by a mesh pair (T3.17).
struct SweepErrorEstimate {
  std::string method;
  double mesh_scale = 0.5;        ///< every mesh size of the fine mesh, relative to the sweep's
  std::vector<double> x;          ///< the sampled positions [m]
  std::size_t dofs = 0, dofs_fine = 0;
  std::vector<QuantityErrorEstimate> quantities;
  std::vector<SweepRow> fine_rows;  ///< the fine mesh's rows (current-major over x)
  double wall = 0;                ///< [s]
};

struct SweepResult {
  std::string case_name, case_file;
  std::string coil_name;
  double coil_sign = 1;             ///< reference direction: +1 = +phi
  std::string coil_model = "band";  ///< "band" (cvca) or "window" (generic)
  std::vector<double> x, currents;  ///< [m], [A]
  std::vector<SweepRow> rows;       ///< current-major, then x ascending
  std::shared_ptr<const mesh::TriMesh> mesh;
  std::size_t dofs = 0;
  std::string linear_solver;
  solver::SolverOptions solver_options;
  PostprocOptions post;
  unsigned threads = 1;
  std::size_t blocks = 0;
  SweepTimings timings;
  std::vector<Eigen::VectorXd> A;  ///< per row if keep_solutions
  std::vector<std::vector<double>> iron_element_B;  ///< per row if keep_solutions (saturation map)
  Eigen::VectorXd A_magnet;        ///< the solution with the coil's current zero
  std::optional<SweepErrorEstimate> error_estimate;  ///< if SweepOptions::error_estimate
  /// A sweep that moves regions (T3.20): their names (and moving coils'); empty = the moving-coil
  /// sweep on one mesh. Then every position has its own mesh (`mesh` is the first one's).
  std::vector<std::string> moving;

  std::size_t failed() const {
    std::size_t n = 0;
    for (const auto& r : rows) n += r.ok() ? 0 : 1;
    return n;
  }
  const SweepRow& row(std::size_t current_index, std::size_t x_index) const {
    return rows[current_index * x.size() + x_index];
  }
};

/// A row as bytes and back, bit for bit (common/bytes.hpp): how rows travel between ranks.
void write_row_bytes(common::ByteWriter& w, const SweepRow& row);
SweepRow read_row_bytes(common::ByteReader& r);

/// Run the sweep of @p model (regions that move: run_moving_sweep). Throws InputError (no coil, positions outside the
/// stroke, bad options) and SolverError/ConvergenceError when the field with the coil's current
/// zero cannot be solved (nothing usable then). A position that fails is marked in its row
/// (SweepRow::status, reason) and the sweep goes on; SweepResult::failed() counts them.
SweepResult run_sweep(const mesh::Model& model, const SweepOptions& options);

/// (T3.20) The sweep of a model whose regions move (`moves`, [sweep] moving), as run_sweep() calls
/// it after checking the positions: each position (and current) posed and meshed at x by
/// solve_at() and solved from its own zero-current field; the force on the moving body (F_body, F_body_virtual: T3.19) and its detent force F_detent per
/// row; F_virtual = F_body_virtual, K = (F_body - F_detent) / I. Positions are independent (no warm
/// start across meshes): the result does not depend on the thread count. No error estimate and no
/// kept solutions (each row has its own mesh: InputError for keep_solutions).
SweepResult run_moving_sweep(const mesh::Model& model, const SweepOptions& options);

/// (T3.17) The discretisation error of @p sweep (run_sweep of @p model with @p options) from a
/// second sweep at options.error_positions of its positions (first, last and evenly between) on
/// the same geometry with every mesh size x options.error_mesh_scale. run_sweep calls it when
/// options.error_estimate is set.
SweepErrorEstimate estimate_sweep_error(const mesh::Model& model, const SweepOptions& options, const SweepResult& sweep);

/// table.csv of every row (columns with units: x_mm, I_A, F_lorentz_N, ...; docs/case-format.md).
common::CsvTable sweep_table(const SweepResult& r);
/// The rows of one current only (x strictly increasing, as `vca simulate --tables` reads it).
common::CsvTable sweep_table(const SweepResult& r, std::size_t current_index);
/// sweep.json: case, mesh and solver settings, wall time, per-position Newton iterations, summary.
std::string sweep_report(const SweepResult& r);  ///< JSON text
/// maps.csv: the flux-linkage and force maps psi(x, i), F(x, i) in long format (x_mm, I_A,
/// psi_Wb, F_N, L_inc_mH, coenergy_J, ...; sorted by x, then I; 17 digits: it is a model input).
common::CsvTable map_table(const SweepResult& r);
/// maps.json: the grid, units, column meanings and how the map was made.
std::string map_report(const SweepResult& r);  ///< JSON text
/// `<prefix>table.csv`, `<prefix>sweep.json`, and with several currents also
/// `<prefix>table_I<k>.csv` (k = 1, 2, ...: one current each, for `vca simulate --tables`) and
/// `<prefix>maps.csv`, `<prefix>maps.json` (the psi(x, i), F(x, i) maps, docs/theory.md (T6.25)).
void write_sweep_outputs(common::OutputDir& out, const std::string& prefix, const SweepResult& r);

/// Fields of one row for the renderer (needs keep_solutions): recovered nodal |B| (T3.14) and the
/// flux function r A at every node, and the saturation map (per-element mean |B| in iron).
struct SweepFrame {
  double x = 0, I = 0;
  std::vector<double> B_abs_T;         ///< per node [T]
  std::vector<double> rA_Wb;           ///< per node [Wb/rad]
  std::vector<double> iron_element_B_T;  ///< per element, NaN outside iron [T]
};
SweepFrame sweep_frame(const SweepResult& r, std::size_t row);

}  // namespace vca::postproc
