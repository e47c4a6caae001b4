#pragma once
// Sparse symmetric positive definite solver: CHOLMOD (SuiteSparse) behind a small interface, so
// that cholmod.h stays inside src/sparse_cholesky.cpp (STYLE.md 2.1). The split follows Eigen:
// analyze() once per sparsity pattern (fill-reducing ordering + symbolic factorisation), then
// factorize() for every new set of values (each Newton step, each sweep position), solve() any
// number of times with the factor in hand. Each object owns its cholmod_common: two objects may
// be used on two threads at once.
#include <memory>
#include <string>
#include <vector>

namespace vca::solver {

enum class FactorMethod {
  Auto,        ///< CHOLMOD chooses (supernodal when the factor is dense enough)
  Simplicial,  ///< simplicial LDL^T
  Supernodal,  ///< supernodal LL^T (BLAS-3, OpenBLAS)
};

/// Outcome of a numeric factorisation (a status, not an exception: the caller words the error).
struct FactorStatus {
  bool ok = true;
  bool not_positive_definite = false;
  int column = -1;          ///< first column where positive definiteness failed
  std::string message;      ///< CHOLMOD's status text when !ok
};

class SparseCholesky {
 public:
  explicit SparseCholesky(FactorMethod method = FactorMethod::Auto);
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Symbolic analysis of an n x n symmetric matrix given by its UPPER triangle in compressed
  /// columns (colptr size n+1, rows sorted within each column, diagonal present).
  /// Throws vca::SolverError if CHOLMOD fails (out of memory, invalid pattern).
  void analyze(int n, const std::vector<int>& colptr, const std::vector<int>& rowind);
  /// Numeric factorisation for @p values (nnz entries in the pattern's order).
  FactorStatus factorize(const double* values);
  /// x = K^{-1} b with the current factor (b, x: n entries; may alias).
  void solve(const double* b, double* x);

  bool analyzed() const;
  bool factorized() const;
  int size() const;
  /// "supernodal LL^T, nnz(L) = ..., ordering ..." for reports.
  std::string describe() const;
  /// Number of numeric factorisations done by this object.
  long factorizations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vca::solver
