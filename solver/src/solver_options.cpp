#include <vca/solver/solver_options.hpp>

#include <vca/common/toml_reader.hpp>

namespace vca::solver {

void apply_order(const SolverOptions& options, mesh::Problem& problem) {
  if (options.order != 0) problem.mesh.order = options.order;
}

int effective_quadrature_degree(const SolverOptions& options, int order) {
  if (options.quadrature_degree > 0) return options.quadrature_degree;
  return order == 1 ? 2 : 4;
}

SolverOptions parse_solver_options(const mesh::Case& c) {
  SolverOptions o;
  if (!c.root) return o;
  const toml::node* node = c.root->get("solver");
  if (node == nullptr) return o;
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    TomlReader top(c.file.string(), *c.root);
    top.fail("solver", "must be a table ([solver])");
  }
  TomlReader r(c.file.string(), *table, "solver");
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

}  // namespace vca::solver
