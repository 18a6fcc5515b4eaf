#pragma once
// Sparse direct solvers for the structural systems, through Eigen's SuiteSparse
// wrappers: UMFPACK for the general (nonsymmetric) co-rotational tangent and
// CHOLMOD for symmetric positive definite matrices (linear statics, mass).
//
// Usage in a Newton loop with a fixed pattern (see SparseAssembler):
//   SparseSolver s(SparseSolver::Kind::lu);
//   s.factorize(K);            // first call also does the symbolic analysis
//   x = s.solve(b);            // ... then refill K, factorize(K), solve ...
// The symbolic analysis (ordering) is redone only when the pattern (size or
// number of non-zeros or index arrays) changes.
//
// Failures: a structurally or numerically singular matrix (UMFPACK's status,
// or the reciprocal condition estimate rcond below `min_rcond`, for both; CHOLMOD's
// "not positive definite") and any non-finite entry throw fsi::NumericalError
// with a message that says the model is probably not constrained enough.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>

namespace fsi::structure {

class SparseSolver {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  enum class Kind {
    lu,       // UMFPACK, any square matrix
    cholesky  // CHOLMOD (supernodal LLᵀ), symmetric positive definite; reads the lower triangle
  };

  explicit SparseSolver(Kind kind = Kind::lu, std::string context = "structural tangent");
  ~SparseSolver();
  SparseSolver(SparseSolver&&) noexcept;
  SparseSolver& operator=(SparseSolver&&) noexcept;

  /// Numerical factorisation (symbolic analysis on the first call or when the
  /// pattern changed). The matrix must stay alive and unchanged until the
  /// last solve() of this factorisation (UMFPACK keeps a view on it).
  void factorize(const Matrix& a);
  /// x = A⁻¹ b with the last factorisation. Throws NumericalError if the
  /// result is not finite.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  /// Reciprocal condition estimate of the last factorisation: UMFPACK's
  /// min |u_ii| / max |u_ii|, CHOLMOD's (min L_ii / max L_ii)² (the same measure).
  double rcond() const { return rcond_; }
  /// Factorisations with rcond below this are rejected as numerically singular
  /// (default 1e-14: ~50 ε, below any meaningful shell stiffness ratio).
  void set_min_rcond(double r) { min_rcond_ = r; }
  /// Number of symbolic analyses done so far (tests check the reuse).
  int num_analyses() const { return analyses_; }
  Kind kind() const { return kind_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Kind kind_;
  std::string context_;
  double rcond_ = 0.0;
  double min_rcond_ = 1e-14;
  int analyses_ = 0;
  bool factorized_ = false;
};

}  // namespace fsi::structure
