#include <vca/solver/sparse_cholesky.hpp>

#include <vca/common/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <cholmod.h>
#include <fmt/format.h>

namespace vca::solver {

struct SparseCholesky::Impl {
  cholmod_common c{};
  cholmod_sparse* A = nullptr;
  cholmod_factor* L = nullptr;
  cholmod_dense* B = nullptr;
  cholmod_dense* X = nullptr;
  cholmod_dense* Y = nullptr;  // cholmod_solve2 workspaces, reused
  cholmod_dense* E = nullptr;
  FactorMethod method;
  bool factored = false;
  long n_factor = 0;
  int n = 0;

  explicit Impl(FactorMethod m) : method(m) {
    cholmod_start(&c);
    c.error_handler = nullptr;  // errors are read from c.status and reported by us
    c.print = 0;
    c.supernodal = m == FactorMethod::Simplicial ? CHOLMOD_SIMPLICIAL
                   : m == FactorMethod::Supernodal ? CHOLMOD_SUPERNODAL
                                                   : CHOLMOD_AUTO;
    // Simplicial: keep LDL^T (no square roots); positive definiteness is checked on D below.
    c.final_ll = 0;
    c.quick_return_if_not_posdef = 1;
    // Auto: CHOLMOD goes supernodal when flops / nnz(L) >= supernodal_switch (default 40). On the
    // 2-D P2 Jacobians of this solver (flops / nnz(L) = 58 at 6k unknowns, 130 at 44k) the simplicial
    // LDL^T was as fast or faster at every size measured on the 2-core machine
    // (docs/performance.md), so Auto stays simplicial up to flops / nnz(L) = 200 (~10^5 unknowns).
    c.supernodal_switch = 200;
  }
  ~Impl() {
    if (E) cholmod_free_dense(&E, &c);
    if (Y) cholmod_free_dense(&Y, &c);
    if (X) cholmod_free_dense(&X, &c);
    if (B) cholmod_free_dense(&B, &c);
    if (L) cholmod_free_factor(&L, &c);
    if (A) cholmod_free_sparse(&A, &c);
    cholmod_finish(&c);
  }
  std::string status_text() const {
    switch (c.status) {
      case CHOLMOD_OK: return "ok";
      case CHOLMOD_NOT_POSDEF: return "matrix not positive definite";
      case CHOLMOD_OUT_OF_MEMORY: return "out of memory";
      case CHOLMOD_TOO_LARGE: return "problem too large";
      case CHOLMOD_INVALID: return "invalid input";
      case CHOLMOD_DSMALL: return "diagonal entry tiny (warning)";
      default: return fmt::format("CHOLMOD status {}", c.status);
    }
  }
};

SparseCholesky::SparseCholesky(FactorMethod method) : impl_(std::make_unique<Impl>(method)) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::analyze(int n, const std::vector<int>& colptr, const std::vector<int>& rowind) {
  Impl& m = *impl_;
  if (m.L) cholmod_free_factor(&m.L, &m.c);
  if (m.A) cholmod_free_sparse(&m.A, &m.c);
  m.factored = false;
  m.n = n;
  const std::size_t nnz = rowind.size();
  m.A = cholmod_allocate_sparse(static_cast<std::size_t>(n), static_cast<std::size_t>(n), nnz, 1, 1, 1,
                                CHOLMOD_REAL, &m.c);
  if (!m.A) throw common::SolverError(fmt::format("CHOLMOD: cannot allocate a {} x {} matrix: {}", n, n, m.status_text()));
  std::memcpy(m.A->p, colptr.data(), sizeof(int) * colptr.size());
  std::memcpy(m.A->i, rowind.data(), sizeof(int) * nnz);
  std::fill_n(static_cast<double*>(m.A->x), nnz, 0.0);
  for (int j = 0; j < n; ++j) static_cast<double*>(m.A->x)[colptr[static_cast<std::size_t>(j) + 1] - 1] = 1.0;
  m.L = cholmod_analyze(m.A, &m.c);
  if (!m.L || m.c.status < CHOLMOD_OK)
    throw common::SolverError(fmt::format("CHOLMOD symbolic analysis failed ({} unknowns, {} nonzeros): {}", n, nnz,
                                  m.status_text()));
}

FactorStatus SparseCholesky::factorize(const double* values) {
  Impl& m = *impl_;
  FactorStatus st;
  if (!m.L) throw common::SolverError("SparseCholesky::factorize called before analyze");
  std::memcpy(m.A->x, values, sizeof(double) * m.A->nzmax);
  m.factored = false;
  const int ok = cholmod_factorize(m.A, m.L, &m.c);
  ++m.n_factor;
  if (!ok || m.c.status == CHOLMOD_NOT_POSDEF || m.c.status < CHOLMOD_OK) {
    st.ok = false;
    st.not_positive_definite = m.c.status == CHOLMOD_NOT_POSDEF;
    st.column = static_cast<int>(m.L->minor);
    st.message = m.status_text();
    return st;
  }
  if (!m.L->is_super && !m.L->is_ll) {
    // Simplicial LDL^T: CHOLMOD accepts negative pivots; require D > 0 here.
    const int* Lp = static_cast<const int*>(m.L->p);
    const double* Lx = static_cast<const double*>(m.L->x);
    for (int j = 0; j < m.n; ++j) {
      const double d = Lx[Lp[j]];
      if (!(d > 0) || !std::isfinite(d)) {
        st.ok = false;
        st.not_positive_definite = true;
        st.column = j;
        st.message = fmt::format("matrix not positive definite (LDL^T pivot D = {:.3g} at column {})", d, j);
        return st;
      }
    }
  }
  m.factored = true;
  return st;
}

void SparseCholesky::solve(const double* b, double* x) {
  Impl& m = *impl_;
  if (!m.factored) throw common::SolverError("SparseCholesky::solve called without a valid factorisation");
  if (!m.B) m.B = cholmod_allocate_dense(static_cast<std::size_t>(m.n), 1, static_cast<std::size_t>(m.n), CHOLMOD_REAL, &m.c);
  std::memcpy(m.B->x, b, sizeof(double) * static_cast<std::size_t>(m.n));
  const int ok = cholmod_solve2(CHOLMOD_A, m.L, m.B, nullptr, &m.X, nullptr, &m.Y, &m.E, &m.c);
  if (!ok || !m.X) throw common::SolverError(fmt::format("CHOLMOD solve failed: {}", m.status_text()));
  std::memcpy(x, m.X->x, sizeof(double) * static_cast<std::size_t>(m.n));
}

bool SparseCholesky::analyzed() const { return impl_->L != nullptr; }
bool SparseCholesky::factorized() const { return impl_->factored; }
int SparseCholesky::size() const { return impl_->n; }
long SparseCholesky::factorizations() const { return impl_->n_factor; }

std::string SparseCholesky::describe() const {
  const Impl& m = *impl_;
  if (!m.L) return "not analysed";
  static constexpr const char* ordering[] = {"natural", "given", "AMD", "METIS", "NESDIS", "COLAMD", "postordered"};
  const int o = m.L->ordering;
  return fmt::format("{} {}, nnz(L) = {:.0f}, {:.3g} flops, ordering {}",
                     m.L->is_super ? "supernodal" : "simplicial", m.L->is_super || m.L->is_ll ? "LL^T" : "LDL^T",
                     m.c.lnz, m.c.fl, o >= 0 && o <= 6 ? ordering[o] : "?");
}

}  // namespace vca::solver
