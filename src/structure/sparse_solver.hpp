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

/// Reuse of an LU factorisation for a sequence of matrices of one pattern whose values
/// change little (the Newton iterations of one time step): A x = b is solved by GMRES
/// preconditioned with the kept factors of an earlier matrix A₀, and A is factorised
/// only when GMRES does not converge quickly (see SparseSolver::solve_reusing).
struct FactorReuse {
  /// GMRES products allowed before A is factorised instead (≥ 1). Each costs one product
  /// with A and one substitution with the kept factors, ~1/14 of a factorisation of the
  /// Heathcote plate's tangent (0.5 against 7.3 ms): 12 stays below the break-even, and
  /// lets the 5-iteration steps of 20 steps per period keep one factorisation
  /// (bench_shell_dynamics BM_HhtStep; 8 needed 3 there).
  int max_iterations = 12;
  /// GMRES stops at ‖A₀⁻¹(b − A x)‖ ≤ tolerance ‖A₀⁻¹ b‖ (left-preconditioned residual).
  /// 1e-12: ~10⁴ ε, so a Newton correction is the direct one to well below the Newton
  /// tolerance (relative 1e-10 of the forces): the iteration counts stay those of exact
  /// solves (test_shell_dynamics FactorReuseKeepsTheNewtonIterations).
  double tolerance = 1e-12;
};
/// Throws InputError naming the field (`where`) and the allowed range.
void validate(const FactorReuse& reuse, const std::string& where);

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

  /// x = A⁻¹ b (Kind::lu only) reusing the kept factorisation: if one exists, of a
  /// matrix of A's pattern, GMRES (Eigen's, restart = reuse.max_iterations) on A x = b
  /// with those factors as left preconditioner; if there is none, the pattern changed,
  /// or GMRES does not reach reuse.tolerance within reuse.max_iterations products, A is
  /// factorised (it becomes the kept one) and x = A⁻¹ b directly. The first call on a
  /// solver turns UMFPACK's iterative refinement off for it, so the kept factors never
  /// read a matrix again: A may be refilled in place between calls. Throws like
  /// factorize() and solve().
  Eigen::VectorXd solve_reusing(const Matrix& a, const Eigen::VectorXd& b, const FactorReuse& reuse);
  /// Forget the kept factorisation: the next solve_reusing() factorises (e.g. at the
  /// start of each time step, so that a step depends only on its own inputs).
  void drop_factorization() { factorized_ = false; }
  /// Numerical factorisations done so far (factorize() and solve_reusing()).
  long num_factorizations() const { return factorizations_; }
  /// GMRES products of all solve_reusing() calls so far (those that ended in a
  /// factorisation included).
  long num_krylov_iterations() const { return krylov_iterations_; }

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
  long factorizations_ = 0;
  long krylov_iterations_ = 0;
  bool factorized_ = false;
};

}  // namespace fsi::structure
