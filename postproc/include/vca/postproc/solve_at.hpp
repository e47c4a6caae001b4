#pragma once
// One solve at coil position x, posed, meshed and solved exactly as run_sweep() poses, meshes and
// solves each of its positions (issue 11.3), then evaluated with evaluate_row():
//
//   SolveAtOptions o;
//   o.solver = c.solver;  o.post = c.post;  o.mesh_x = c.sweep.x.front();  // the sweep's mesh
//   const SolveAt r = solve_at(c.model, x, o);
//   r.row.F_lorentz, r.row.F_stress, r.row.psi, r.row.L_inc, r.row.L_app, r.row.sat.saturated ...
//
// A [cvca] model: the coil's travel band is one region (CoilModel::Band) and the coil a window in
// it at x; the mesh is generated once from the problem at mesh_x (the sweep's first position) and
// does not depend on where the window sits unless [mesh] region_size_mm names the coil. A generic
// model: its own problem at x (moving regions and coil windows shifted, CoilModel::Conforming),
// meshed at mesh_x when no region moves (the sweep's case), else at x.
//
// Sequence (the sweep's, for the first position of a block): the field with the driven coil's
// current zero (magnets and other coils on) is solved first; then the coil's current is set on a
// solver built from the same problem and solved from that field. So the row of `vca solve` at x is
// the row of the sweep at x bit for bit when x is the first position of a sweep block (x = 0 in a
// sweep starting there), and within the Newton tolerance otherwise (docs/validation.md).
//
// The virtual-work force F_virtual (T3.5) and k_B (T3.8) need neighbouring positions: a single
// solve leaves them NaN (row.kB_exact, the exact d psi_magnet / dx, is set).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/mesher.hpp>
#include <vca/mesh/model.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/postproc/postproc_options.hpp>
#include <vca/postproc/saturation.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/magnetostatic_solver.hpp>
#include <vca/solver/solver_options.hpp>

namespace vca::postproc {

/// The driven coil: [postproc] coil by name, else (cvca) coil 0, else the first coil whose window
/// moves, else coil 0. InputError for an unknown name or a model without coils.
std::size_t driven_coil(const mesh::Model& model, const PostprocOptions& po);

/// How a position is posed: the coil model, the driven coil and its reference direction.
struct PositionSetup {
  const mesh::Model* model = nullptr;
  bool has_coil = false;       ///< false: the model has no coil (nothing is driven)
  std::size_t coil = 0;        ///< the driven coil (driven_coil())
  double sign = 1;             ///< its reference direction: +1 = +phi (cvca: current_direction)
  mesh::CoilModel coil_model = mesh::CoilModel::Band;  ///< Band for [cvca], Conforming otherwise
  /// The problem at @p x [m], the driven coil carrying @p I [A] per turn in its reference direction.
  mesh::Problem problem(double x, double I) const;
  /// The problem at @p x with every current as the model gives it.
  mesh::Problem problem(double x) const;
  /// The model's own current of the driven coil, reference direction [A] (0 without a coil).
  double own_current() const;
};
/// @p conforming: studies only (bench/solve_study, sweep_study) -- a [cvca] coil as a region of
/// its own (CoilModel::Conforming), i.e. a mesh per position, not the sweep's mesh.
PositionSetup position_setup(const mesh::Model& model, const PostprocOptions& po, bool conforming = false);

/// The fixed mesh and the field with the driven coil's current zero: the first stage of run_sweep()
/// and of solve_at(). The analyzer and free_air depend on the mesh only.
struct ZeroCurrentField {
  mesh::Problem problem;                       ///< at the mesh position, driven coil at 0 A, order applied
  std::shared_ptr<const mesh::TriMesh> mesh;
  mesh::MeshStats mesh_stats;
  std::unique_ptr<solver::MagnetostaticSolver> solver;  ///< on `problem`; its last solve is `solution`
  solver::Solution solution;                   ///< A_zero
  /// 0 solved; in status mode (so.newton.error_on_nonconvergence = false) 1 = Newton did not
  /// converge, 2 = the solver failed otherwise (solution.reason says why).
  int status = 0;
  std::unique_ptr<SaturationAnalyzer> analyzer;  ///< on *solver (mesh-only data)
  std::vector<char> free_air;                  ///< free_air_elements(*solver, coil) (empty without a coil)
  double t_mesh = 0, t_setup = 0, t_solve = 0, t_saturation = 0;  ///< [s]
};
/// Mesh the problem of @p s at @p x_mesh with the driven coil's current zero and solve it with
/// @p so. Throws InputError; SolverError/ConvergenceError when so.newton.error_on_nonconvergence,
/// else a failed solve is reported in `status`.
ZeroCurrentField zero_current_field(const PositionSetup& s, double x_mesh, const solver::SolverOptions& so,
                                    const PostprocOptions& po);

/// psi_magnet(x) (T3.7) and its exact derivative k_B (T3.8) of the driven coil at @p x on mesh
/// @p m from the zero-current field @p A_zero, reference direction. {psi [Wb], k_B [V s/m]}.
std::pair<double, double> magnet_linkage(const mesh::TriMesh& m, const PositionSetup& s, double x,
                                         const Eigen::VectorXd& A_zero);

struct SolveAtOptions {
  solver::SolverOptions solver;     ///< the case's [solver]
  PostprocOptions post;             ///< the case's [postproc] (knee, sat_threshold, stress band, coil)
  /// Current per turn of the driven coil in its reference direction [A]; unset = the model's own.
  std::optional<double> current;
  /// Mesh the problem at this position [m] (the sweep's first position: the sweep's mesh) when no
  /// region moves; unset = at x.
  std::optional<double> mesh_x;
  /// Studies only: a [cvca] coil as a region of its own, meshed at x (not the sweep's mesh).
  bool conforming = false;
  /// false: a solve that fails (Newton not converged, non-finite load, a Jacobian that is not
  /// positive definite) returns row.status != 0 and row.reason instead of throwing.
  bool throw_on_failure = true;
};

struct SolveAt {
  double x = 0;       ///< [m]
  double mesh_x = 0;  ///< where the mesh was generated [m]
  PositionSetup setup;
  ZeroCurrentField zero;      ///< mesh, the zero-current field, the saturation analyzer
  mesh::Problem problem;      ///< at x with the current
  /// The solver of the solve at x; its last solve is `solution` (factor in hand). Null when the
  /// model has no coil: then `zero.solver` solved the problem as given.
  std::unique_ptr<solver::MagnetostaticSolver> solver_at;
  solver::Solution solution;  ///< the field at x
  /// evaluate_row() of the solution: I, F_lorentz, F_stress(_raw), K, psi, psi_magnet, kB_exact,
  /// L_inc, L_app, energies, saturation (the verdict T3.16), status. F_virtual and kB NaN (they
  /// need neighbouring positions). Without a coil only energies and saturation are set.
  SweepRow row;
  double solve_seconds = 0;   ///< both solves and the evaluation [s]

  const mesh::TriMesh& mesh() const { return *zero.mesh; }
  /// The solver that produced `solution`.
  const solver::MagnetostaticSolver& solver() const { return solver_at ? *solver_at : *zero.solver; }
  bool ok() const { return row.ok(); }
};

/// Solve @p model at coil position @p x [m] (see the top of this file). x is checked with
/// Model::check_position (key "x"). Throws InputError; SolverError/ConvergenceError on a failed
/// solve unless !options.throw_on_failure.
SolveAt solve_at(const mesh::Model& model, double x, const SolveAtOptions& options);

}  // namespace vca::postproc
