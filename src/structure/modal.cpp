#include "structure/modal.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"

namespace fsi::structure {
namespace {

// Relative asymmetry |A − Aᵀ|_F / |A|_F.
double asymmetry(const SparseMatrix& a) {
  const SparseMatrix at = a.transpose();
  const double na = a.norm();
  return na > 0.0 ? (a - at).norm() / na : 0.0;
}

}  // namespace

ShiftInvertOperator::ShiftInvertOperator(const SparseMatrix& stiffness, const SparseMatrix& mass)
    : stiffness_(stiffness), mass_(mass), solver_(SparseSolver::Kind::lu, "modal: K - sigma M") {
  if (stiffness.rows() != stiffness.cols() || mass.rows() != stiffness.rows() ||
      mass.cols() != stiffness.cols())
    throw InputError(fmt::format("modal: K is {}x{} and M is {}x{}; both must be square and of equal size",
                                 stiffness.rows(), stiffness.cols(), mass.rows(), mass.cols()));
}

void ShiftInvertOperator::set_shift(double sigma) {
  if (!std::isfinite(sigma)) throw InputError(fmt::format("modal: shift sigma = {} must be finite", sigma));
  sigma_ = sigma;
  shifted_ = stiffness_ - sigma * mass_;
  shifted_.makeCompressed();
  ++factorizations_;
  try {
    solver_.factorize(shifted_);
  } catch (const NumericalError& e) {
    throw NumericalError(fmt::format(
        "modal: K - sigma M is singular for the shift sigma = {:.6g} rad^2/s^2 (UMFPACK rcond = {:.3g}): "
        "sigma lies on an eigenvalue, or the model has a free rigid-body motion and sigma = 0. Choose "
        "another shift (e.g. slightly below zero, the default) or check the supports ([[bc]]). ({})",
        sigma, solver_.rcond(), e.what()));
  }
}

void ShiftInvertOperator::perform_op(const double* x_in, double* y_out) const {
  const Eigen::Index n = rows();
  Eigen::Map<VecX>(y_out, n) = solver_.solve(Eigen::Map<const VecX>(x_in, n));
}

ModalResult solve_modes(const SparseMatrix& stiffness, const SparseMatrix& mass,
                        const ModalOptions& options) {
  const int n = static_cast<int>(stiffness.rows());
  if (stiffness.cols() != n || mass.rows() != n || mass.cols() != n)
    throw InputError(fmt::format("modal: K is {}x{} and M is {}x{}; both must be square and of equal size",
                                 stiffness.rows(), stiffness.cols(), mass.rows(), mass.cols()));
  const int nev = options.num_modes;
  if (nev < 1 || nev >= n)
    throw InputError(
        fmt::format("modal: num_modes = {} is not allowed; it must lie in [1, {}] (below the {} free DOFs)",
                    nev, n - 1, n));
  if (options.max_iterations < 1 || !(options.tolerance > 0.0))
    throw InputError("modal: max_iterations must be >= 1 and tolerance > 0");
  // Symmetry to 1e-10 relative: assembled symmetric matrices agree to round-off
  // (~1e-16 per entry); a tangent away from equilibrium is not symmetric at all.
  if (asymmetry(stiffness) > 1e-10 || asymmetry(mass) > 1e-10)
    throw InputError(fmt::format("modal: K and M must be symmetric (relative asymmetry K {:.2e}, M {:.2e})",
                                 asymmetry(stiffness), asymmetry(mass)));
  if (!Eigen::VectorXd(Eigen::Map<const VecX>(stiffness.valuePtr(), stiffness.nonZeros())).allFinite() ||
      !Eigen::VectorXd(Eigen::Map<const VecX>(mass.valuePtr(), mass.nonZeros())).allFinite())
    throw NumericalError("modal: K or M contains NaN or Inf");
  {
    Eigen::SimplicialLLT<SparseMatrix> llt(mass);
    if (llt.info() != Eigen::Success)
      throw NumericalError(
          "modal: the mass matrix is not symmetric positive definite (a free DOF without mass or rotary "
          "inertia, or a negative density?)");
  }
  double sigma = options.shift;
  if (std::isnan(sigma)) {
    const double trm = mass.diagonal().sum();
    sigma = -1e-6 * std::abs(stiffness.diagonal().sum()) / trm;
  }

  using BOpType = Spectra::SparseSymMatProd<double>;
  ShiftInvertOperator op(stiffness, mass);
  BOpType bop(mass);
  const int ncv = std::min(n, std::max(2 * nev + 1, 20));
  // The constructor calls op.set_shift(σ): the one factorisation of K − σM (a
  // singular one throws NumericalError from there).
  Spectra::SymGEigsShiftSolver<ShiftInvertOperator, BOpType, Spectra::GEigsMode::ShiftInvert> eigs(
      op, bop, nev, ncv, sigma);
  eigs.init();
  const int converged = static_cast<int>(eigs.compute(Spectra::SortRule::LargestMagn, options.max_iterations,
                                                      options.tolerance, Spectra::SortRule::SmallestAlge));
  if (eigs.info() != Spectra::CompInfo::Successful || converged < nev)
    throw NumericalError(
        fmt::format("modal: Lanczos converged {} of {} modes in {} iterations (tolerance {})", converged, nev,
                    options.max_iterations, options.tolerance));
  const VecX lambda_raw = eigs.eigenvalues();
  const MatX vectors_raw = eigs.eigenvectors();
  std::vector<int> order(nev);
  for (int j = 0; j < nev; ++j) order[j] = j;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda_raw[a] < lambda_raw[b]; });
  VecX lambda(nev);
  MatX vectors(n, nev);
  for (int j = 0; j < nev; ++j) {
    lambda[j] = lambda_raw[order[j]];
    vectors.col(j) = vectors_raw.col(order[j]);
  }
  if (!lambda.allFinite() || !vectors.allFinite()) throw NumericalError("modal: non-finite eigenpairs");

  ModalResult r;
  r.omega_squared.resize(nev);
  r.frequency_hz.resize(nev);
  r.shapes.resize(n, nev);
  // Round-off level of ω² for a rigid mode: ~1e-12 of the spectrum's scale |σ| / 1e-6.
  const double zero_level = 1e-8 * std::max(std::abs(sigma) * 1e6, lambda.cwiseAbs().maxCoeff());
  for (int j = 0; j < nev; ++j) {
    double w2 = lambda[j];
    if (w2 < -zero_level)
      throw NumericalError(fmt::format("modal: omega^2 = {:.6e} < 0: K is not positive semidefinite", w2));
    w2 = std::max(w2, 0.0);
    r.omega_squared[j] = w2;
    r.frequency_hz[j] = std::sqrt(w2) / (2.0 * std::numbers::pi);
    // Spectra returns B-normalised vectors; make the sign deterministic (largest entry positive).
    VecX phi = vectors.col(j);
    Eigen::Index imax;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi[imax] < 0) phi = -phi;
    r.shapes.col(j) = phi / std::sqrt(phi.dot(mass * phi));
  }
  log::debug("modal: {} modes, f1 = {:.6g} Hz, f{} = {:.6g} Hz (sigma = {:.3e})", nev, r.frequency_hz[0], nev,
             r.frequency_hz[nev - 1], sigma);
  return r;
}

}  // namespace fsi::structure
