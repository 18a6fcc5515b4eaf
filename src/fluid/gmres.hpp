#pragma once
// Restarted GMRES (Saad & Schultz 1986, SIAM J. Sci. Stat. Comput. 7:856-869) for the
// matrix-free Newton update of a dual-time step (fluid/newton_krylov.hpp), with the
// Arnoldi basis orthogonalised by classical Gram-Schmidt with one selective second pass
// (Daniel, Gragg, Kaufman & Stewart 1976, Math. Comp. 30:772-795: repeat the projection
// when ‖w‖ fell below ‖w₀‖/√2; "twice is enough", Giraud, Langou & Rozložník 2005,
// Comput. Math. Appl. 50:1069-1075), and the Hessenberg least-squares problem reduced by
// Givens rotations (Saad 2003, Iterative Methods for Sparse Linear Systems, Alg. 6.9).
//
// Why not Eigen's unsupported GMRES (Householder Arnoldi, Walker 1988) that this replaced:
// on the coupled wing its orthogonalisation, serial and about twice the flops of
// Gram-Schmidt, was 15-25 % of a fluid step beside the parallel residual evaluations
// (validation/heathcote/fsi_plunge.md, "Cost"). Classical Gram-Schmidt projects onto all
// previous vectors in one pass over the basis (h = Vᵀw, then w −= V h), which the row
// ranges of the threads share without any ordering between vectors; the second pass
// restores the orthogonality modified Gram-Schmidt would give.
//
// Determinism: the passes work on fixed chunks of rows and every reduction adds the chunks'
// partial sums in chunk order, so the iterates are the same bit for bit at any thread
// count (the fluid's residual is per cell, so a run on 1 or 2 threads stays identical).

#include <Eigen/Core>

#include <functional>
#include <optional>

namespace fsi::fluid {

using KrylovVector = Eigen::VectorXd;
/// y = A x (the operator) or y = P⁻¹ x (the preconditioner).
using LinearAction = std::function<void(const KrylovVector& x, KrylovVector& y)>;

struct KrylovOptions {
  int restart = 30;         ///< Krylov vectors per GMRES cycle (≥ 1)
  int max_iterations = 30;  ///< Arnoldi products in all (≥ 1)
  /// Stop when the solve's measure (see solve_gmres) ≤ tolerance (in (0, 1)).
  double tolerance = 1e-2;
  /// Add the uniform-mode coarse correction (UniformModeCorrection) to the
  /// preconditioner: 5 more residual evaluations per Newton step.
  bool coarse_correction = false;
  /// Right preconditioning: GMRES solves A P⁻¹ z = b − A x₀, x = x₀ + P⁻¹ z, and so
  /// minimises (and the tolerance measures) the residual ‖b − A x‖ of the system itself;
  /// left (false) minimises the preconditioned ‖P⁻¹(b − A x)‖, which can be small while
  /// b − A x is not where P⁻¹ is far from A⁻¹ (Saad 2003, §9.3.4). One more P⁻¹ action
  /// per cycle.
  bool right_preconditioned = false;
  /// newton_krylov only (read by the dual-time solver, not by solve_gmres): store the
  /// ADI preconditioner's line factors in single precision (AdiSolver::FactorPrecision):
  /// ≈ 0.9 kB per cell less, the same Newton iteration up to a different preconditioner
  /// rounding (the Krylov iterates change, not what Newton converges to). The default
  /// since 2026-12-25 (seed wing: 48 → 38 s per step on 2 threads, README); false keeps
  /// them in double.
  bool single_precision_factors = true;
};

/// Throws InputError naming the field and the allowed range.
void validate(const KrylovOptions& options);

struct KrylovReport {
  /// Arnoldi steps (products with A inside the Krylov space); the residual of a non-zero
  /// start and of every restart is one product more each, not counted here.
  int iterations = 0;
  double relative_error = 0;  ///< reached measure, relative (see solve_gmres)
  bool converged = false;     ///< measure ≤ tolerance with a finite x
  int second_passes = 0;      ///< Arnoldi steps that needed the second Gram-Schmidt pass
};

/// x ← approximate solution of A x = b from the initial x, preconditioner P⁻¹ on the side
/// options.right_preconditioned chooses. A and P⁻¹ only through their actions; both must
/// not throw (report failure by filling y with non-finite values, which ends the solve as
/// not converged and leaves x at its last finite update). KrylovReport::relative_error is
/// ‖P⁻¹(b − Ax)‖/‖P⁻¹b‖ (left) or ‖b − Ax‖/‖b − Ax₀‖ (right), from the least-squares
/// recurrence (equal to the directly computed residual up to rounding). `workspace` (may
/// be null: local storage) keeps the basis and work vectors between calls.
struct GmresWorkspace;
KrylovReport solve_gmres(Eigen::Index n, const LinearAction& apply, const LinearAction& precondition,
                         const KrylovVector& b, KrylovVector& x, const KrylovOptions& options,
                         GmresWorkspace* workspace = nullptr);

/// An orthonormal basis v₀ … v_{capacity−1} of vectors of n entries, with the passes over
/// it in fixed row chunks shared out over the OpenMP threads (one thread below ~32k rows).
class KrylovBasis {
 public:
  KrylovBasis(Eigen::Index n, int capacity);
  Eigen::Index size() const { return v_.rows(); }
  int capacity() const { return static_cast<int>(v_.cols()); }
  auto vector(int j) const { return v_.col(j); }
  /// v_j ← w / norm.
  void set(int j, const KrylovVector& w, double norm);
  /// Orthogonalises w against v₀ … v_{k−1}: w ← w − V_k h with h = V_kᵀ w by classical
  /// Gram-Schmidt, a second pass (added into h) where ‖w‖ fell below ‖w₀‖/√2. h gets the
  /// k projections; returns ‖w‖ after; `passes` 1 or 2.
  double orthogonalize(int k, KrylovVector& w, Eigen::VectorXd& h, int& passes) const;
  /// out = V_k y (the first k vectors).
  void combine(int k, const Eigen::VectorXd& y, KrylovVector& out) const;

 private:
  void project(int k, const KrylovVector& w, Eigen::VectorXd& h) const;
  void subtract(int k, const Eigen::VectorXd& h, KrylovVector& w) const;
  Eigen::MatrixXd v_;
};

/// solve_gmres's storage for a caller that solves again and again (a Newton loop): the
/// basis of m + 1 vectors and three work vectors, resized only when n or m change. A
/// fresh basis per call is (m + 1) n doubles — above glibc's mmap threshold on the wing
/// grids (41 MB coarse, 327 MB seed), so it was mapped and faulted in anew at every
/// Newton step (2.3 million page faults in 4 seed steps). Contents are not kept.
struct GmresWorkspace {
  std::optional<KrylovBasis> basis;
  KrylovVector r, t, w;
};

/// ‖w‖₂ with the same chunks and chunk-order reduction as KrylovBasis.
double parallel_norm(const KrylovVector& w);

}  // namespace fsi::fluid
