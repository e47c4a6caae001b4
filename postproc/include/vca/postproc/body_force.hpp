#pragma once
// Axial force on any rigid body: a named group of regions and coils (docs/theory.md (T3.19)).
//   weighted stress tensor  F_z = -int_air T(B) . grad g dV                            (T3.2)
//     g = 1 on the body, 0 on every other body, harmonic in the free air between (T3.4);
//   virtual work            F_z = dW'/d delta at constant currents, by moving the mesh nodes
//     by delta g(x) e_z (the body rigidly, the air band around it deformed, the topology kept)
//     and differencing the coenergy of two solves at +-delta                         (T3.19)
// Newton's third law: the force on a body plus the force on everything else is zero.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/postproc/force.hpp>
#include <vca/solver/magnetostatic_solver.hpp>
#include <vca/solver/solution.hpp>

namespace vca::postproc {

/// A rigid body: the regions and coils (by name) it is made of.
struct BodySpec {
  std::string name;
  std::vector<std::string> parts;  ///< mesh region names or coil names (a coil: its cross-section)
};

struct BodyForceOptions {
  /// Thickness of the air band around the body where g falls from 1 to 0 [m]; 0 = all connected
  /// free air (T3.4). The band is measured from the body's bounding box.
  double band = 3e-3;
  /// Also compute the virtual-work force (two extra nonlinear solves on deformed meshes).
  bool virtual_work = true;
  /// delta = delta_rel x the smallest edge of the band elements (the deformation stays far from
  /// inverting an element); the central difference has an O(delta^2) truncation error.
  double delta_rel = 1e-3;
  solver::SolverOptions solver;  ///< for the virtual-work solves (tolerances tightened to 1e-12)
};

/// The field with one coil's current off (the zero-current field of a sweep or solve_at), for the
/// subtraction of T3.19.
struct ZeroCurrentReference {
  const solver::Solution* solution = nullptr;
  std::size_t coil = 0;  ///< the coil whose current is off in `solution`
};

struct BodyForce {
  std::string name;
  double F_stress = 0;      ///< (T3.2), minus F_stress(B_0) when `subtracted` [N]; NaN when not valid
  double F_stress_raw = 0;  ///< (T3.2) of the field as it is [N]
  double F_zero_raw = 0;    ///< (T3.2) of the zero-current field (the detent force) [N]; NaN without one
  double F_virtual = 0;     ///< (T3.19), minus the same of B_0 when `subtracted` [N]; NaN when not computed
  bool subtracted = false;  ///< the zero-current force (exactly 0 for exact fields) was subtracted
  double delta = 0;      ///< the virtual displacement [m]
  std::size_t elements = 0, band_elements = 0;
  bool valid = true;
  std::string reason;  ///< why not valid
};

/// Elements of @p body in the mesh of @p sv (1 = in the body): the elements of its regions and
/// the elements its coils' cross-sections cover. Throws InputError (key @p key) for a name that
/// is neither a region nor a coil.
std::vector<char> body_elements(const solver::MagnetostaticSolver& sv, const BodySpec& body,
                                const std::string& source = "", const std::string& key = "body");

/// Free air around a body (T3.3): mu_r = 1 linear law, no current from a coil outside the body,
/// not the shell, not in the body.
std::vector<char> free_air_around(const solver::MagnetostaticSolver& sv, const std::vector<char>& body);

/// The force on @p body of the field @p sol of @p sv (its last solve: the currents of
/// sv.problem()). With @p zero (the field with coil zero.coil off) and when that field exerts no
/// force on the body for exact fields, its discrete force is subtracted (T3.19): when zero.coil is
/// in the body and the body is otherwise passive (mu_r = 1, no other current), or when zero.coil is
/// outside and everything outside the body is passive. Does not throw on solver trouble in the
/// virtual-work solves: F_virtual is then NaN and reason says why.
BodyForce body_force(const solver::MagnetostaticSolver& sv, const solver::Solution& sol, const BodySpec& body,
                     const BodyForceOptions& options = {}, const ZeroCurrentReference& zero = {});

}  // namespace vca::postproc
