// [solver] -> solver::SolverOptions (docs/case-format.md, "## [solver]").
#include "readers.hpp"

namespace vca::casefile {

// [solver]: order, quadrature_degree, max_newton_iterations, residual_tol, update_tol, line_search,
// factorization ("auto" | "simplicial" | "supernodal").
solver::SolverOptions detail::read_solver(const toml::table& root, const std::string& file) {
  using namespace vca::solver;
  SolverOptions o;
  const toml::table* table = section(root, file, "solver");
  if (table == nullptr) return o;
  TomlReader r(file, *table, "solver");
  o.order = static_cast<int>(r.get_int("order", o.order));
  if (r.has("order") && o.order != 1 && o.order != 2) r.fail("order", "must be 1 or 2");
  o.quadrature_degree = static_cast<int>(r.get_int("quadrature_degree", o.quadrature_degree));
  if (o.quadrature_degree < 0 || o.quadrature_degree > 20)
    r.fail("quadrature_degree", "must be 0 (automatic) or 1..20");
  o.newton.max_iterations = static_cast<int>(r.get_int("max_newton_iterations", o.newton.max_iterations));
  if (o.newton.max_iterations < 1 || o.newton.max_iterations > 1000)
    r.fail("max_newton_iterations", "must be in 1..1000");
  o.newton.rtol_residual = r.get_positive("residual_tol", o.newton.rtol_residual);
  o.newton.rtol_update = r.get_positive("update_tol", o.newton.rtol_update);
  if (o.newton.rtol_residual >= 1) r.fail("residual_tol", "must be < 1");
  if (o.newton.rtol_update >= 1) r.fail("update_tol", "must be < 1");
  o.newton.line_search = r.get_bool("line_search", o.newton.line_search);
  const std::string f = r.get_choice("factorization", {"auto", "simplicial", "supernodal"}, "auto");
  o.factorization = f == "simplicial" ? FactorMethod::Simplicial
                    : f == "supernodal" ? FactorMethod::Supernodal
                                        : FactorMethod::Auto;
  r.finish();
  return o;
}

}  // namespace vca::casefile
