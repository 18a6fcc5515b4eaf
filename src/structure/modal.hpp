#pragma once
// Natural vibration modes: the generalised symmetric eigenproblem
//   K φ = ω² M φ
// for the N lowest modes, by Lanczos (Spectra) in shift-invert mode about σ:
// the operator (K − σM)⁻¹ M has eigenvalues 1/(ω² − σ), so the modes nearest σ
// converge first. K and M are the matrices of the FREE DOFs (constraints removed).
// K − σM is factorised once per shift by UMFPACK (SparseSolver; K − σM is
// symmetric but indefinite for σ inside the spectrum, so not CHOLMOD's LLᵀ).

#include <Eigen/SparseCore>
#include <limits>

#include "core/types.hpp"
#include "structure/sparse_solver.hpp"

namespace fsi::structure {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct ModalOptions {
  int num_modes = 6;  ///< N, 1 ≤ N < number of free DOFs
  /// Shift σ [rad²/s²]. NaN (default): σ = −10⁻⁶·tr(K)/tr(M), slightly below zero so
  /// that K − σM is positive definite even with rigid-body (zero-frequency) modes.
  double shift = std::numeric_limits<double>::quiet_NaN();
  double tolerance = 1e-12;  ///< Spectra's relative convergence tolerance of the Ritz values
  int max_iterations = 1000;
};

struct ModalResult {
  VecX omega_squared;  ///< ω² [rad²/s²], ascending
  VecX frequency_hz;   ///< f = ω/2π [Hz]
  MatX shapes;         ///< n × N, columns mass-normalised: Φᵀ M Φ = I, Φᵀ K Φ = diag(ω²)
};

/// Spectra's shift-invert operator (the OpType of SymGEigsShiftSolver in
/// GEigsMode::ShiftInvert): y = (K − σM)⁻¹ x through the SuiteSparse wrapper.
/// set_shift(σ) forms K − σM and factorises it once (UMFPACK LU); perform_op
/// reuses that factorisation for every Lanczos iteration. K and M must outlive it.
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const SparseMatrix& stiffness, const SparseMatrix& mass);
  Eigen::Index rows() const { return stiffness_.rows(); }
  Eigen::Index cols() const { return stiffness_.cols(); }
  /// Forms and factorises K − σM. Throws NumericalError when it is singular (σ on
  /// an eigenvalue, or σ = 0 with a rigid-body mode free), naming σ and what to try.
  void set_shift(double sigma);
  /// y = (K − σM)⁻¹ x with the factorisation of the last set_shift().
  void perform_op(const double* x_in, double* y_out) const;
  double shift() const { return sigma_; }
  /// Numerical factorisations done so far (one per set_shift()).
  int factorizations() const { return factorizations_; }
  /// UMFPACK's reciprocal pivot ratio of the last factorisation.
  double rcond() const { return solver_.rcond(); }

 private:
  const SparseMatrix& stiffness_;
  const SparseMatrix& mass_;
  SparseMatrix shifted_;  // K − σM: UMFPACK keeps a view on it until the next factorisation
  SparseSolver solver_;
  double sigma_ = std::numeric_limits<double>::quiet_NaN();
  int factorizations_ = 0;
};

/// Throws InputError for N < 1 or N ≥ n (number of free DOFs), mismatched or
/// non-symmetric K, M; NumericalError when M is not symmetric positive definite,
/// K − σM is singular, Lanczos does not converge, or an ω² is clearly negative
/// (K not positive semidefinite, e.g. a buckled prestressed state).
ModalResult solve_modes(const SparseMatrix& stiffness, const SparseMatrix& mass,
                        const ModalOptions& options = {});

}  // namespace fsi::structure
