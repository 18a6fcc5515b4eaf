// Modal analysis K φ = ω² M φ against closed-form spectra: a fixed-free spring-mass
// chain (exact discrete eigenvalues) and an Euler-Bernoulli cantilever with Hermite
// elements (convergence to the continuum value (1.8751/L)² √(EI/ρA) at rate h⁴);
// the SuiteSparse shift-invert operator against a dense generalised eigensolve.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "structure/modal.hpp"
#include "support/report.hpp"

namespace fsi::structure {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

SparseMatrix from(const Triplets& t, int n) {
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

// n equal masses m, n equal springs k, the first spring to the ground.
void chain(int n, double k, double m, SparseMatrix& kk, SparseMatrix& mm) {
  Triplets tk, tm;
  for (int i = 0; i < n; ++i) {
    tm.emplace_back(i, i, m);
    tk.emplace_back(i, i, (i + 1 < n) ? 2 * k : k);
    if (i + 1 < n) {
      tk.emplace_back(i, i + 1, -k);
      tk.emplace_back(i + 1, i, -k);
    }
  }
  kk = from(tk, n);
  mm = from(tm, n);
}

TEST(Modal, SpringMassChainMatchesClosedForm) {
  const int n = 40, nev = 8;
  const double k = 250.0, m = 0.3;
  SparseMatrix kk, mm;
  chain(n, k, m, kk, mm);
  ModalOptions o;
  o.num_modes = nev;
  const ModalResult r = solve_modes(kk, mm, o);
  double worst = 0.0;
  for (int j = 1; j <= nev; ++j) {
    // Fixed-free chain: ω_j² = (4k/m) sin²((2j − 1)π / (2(2n + 1))).
    const double s = std::sin((2 * j - 1) * std::numbers::pi / (2.0 * (2 * n + 1)));
    const double w2 = 4 * k / m * s * s;
    worst = std::max(worst, std::abs(r.omega_squared[j - 1] / w2 - 1.0));
    EXPECT_NEAR(r.frequency_hz[j - 1], std::sqrt(w2) / (2 * std::numbers::pi), 1e-9 * std::sqrt(w2));
  }
  // Lanczos tolerance 1e-12 on Ritz values; conditioning of the chain ~(n)² → 1e-9.
  EXPECT_TRUE(fsi::testing::report_at_most("modal: spring-mass chain (n = 40), 8 modes",
                                           "max relative error in omega^2", worst, 1e-9));
  const MatX ortho = r.shapes.transpose() * (mm * r.shapes) - MatX::Identity(nev, nev);
  const MatX kdiag = r.shapes.transpose() * (kk * r.shapes);
  const MatX kerr = kdiag - MatX(r.omega_squared.asDiagonal());
  // Round-off of n-term dot products (~n·1e-16) and the eigenvector accuracy
  // (~sqrt(tolerance) relative to the gap) → 1e-8.
  EXPECT_TRUE(fsi::testing::report_at_most("modal: M-orthonormality of chain modes", "max |Phi^T M Phi - I|",
                                           ortho.cwiseAbs().maxCoeff(), 1e-8));
  EXPECT_LT(kerr.cwiseAbs().maxCoeff(), 1e-8 * r.omega_squared.maxCoeff());
}

// Cantilever Euler-Bernoulli beam, Hermite cubic elements, consistent mass.
void cantilever(int ne, double L, double EI, double rhoA, SparseMatrix& kk, SparseMatrix& mm) {
  const double h = L / ne;
  Eigen::Matrix4d ke, me;
  ke << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h * h, -6 * h, 2 * h * h, -12, -6 * h, 12, -6 * h, 6 * h, 2 * h * h,
      -6 * h, 4 * h * h;
  ke *= EI / (h * h * h);
  me << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h * h, 13 * h, -3 * h * h, 54, 13 * h, 156, -22 * h, -13 * h,
      -3 * h * h, -22 * h, 4 * h * h;
  me *= rhoA * h / 420;
  const int n = 2 * ne;  // node 0 (w, w') clamped
  Triplets tk, tm;
  for (int e = 0; e < ne; ++e)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const int i = 2 * e + a - 2, j = 2 * e + b - 2;
        if (i < 0 || j < 0) continue;
        tk.emplace_back(i, j, ke(a, b));
        tm.emplace_back(i, j, me(a, b));
      }
  kk = from(tk, n);
  mm = from(tm, n);
}

TEST(Modal, CantileverBeamConvergesToTenHertzAtFourthOrder) {
  // shell.md §6: the end-shear strip, E = 1.2e6, b = 1, h = 0.1, L = 10, ρ = 3.1314e-4.
  const double E = 1.2e6, b = 1.0, t = 0.1, L = 10.0, rho = 3.1314e-4;
  const double EI = E * b * t * t * t / 12, rhoA = rho * b * t;
  const double exact = std::pow(1.87510407 / L, 2) * std::sqrt(EI / rhoA) / (2 * std::numbers::pi);
  EXPECT_NEAR(exact, 10.0, 0.01);  // the published 10.0 Hz
  std::vector<double> err;
  for (int ne : {2, 4, 8, 16}) {
    SparseMatrix kk, mm;
    cantilever(ne, L, EI, rhoA, kk, mm);
    ModalOptions o;
    o.num_modes = 2;
    err.push_back(std::abs(solve_modes(kk, mm, o).frequency_hz[0] / exact - 1.0));
  }
  double rate = 1e300;
  for (std::size_t i = 1; i < err.size(); ++i) rate = std::min(rate, std::log2(err[i - 1] / err[i]));
  // Hermite cubics: eigenvalue error O(h^{2(p+1-m)}) = O(h⁴); margin 0.2 for the
  // pre-asymptotic 2-element mesh.
  EXPECT_TRUE(fsi::testing::report_at_least("modal: cantilever first bending frequency", "min observed order",
                                            rate, 3.8));
  EXPECT_TRUE(fsi::testing::report_at_most("modal: cantilever f1, 16 elements",
                                           "relative error vs beam theory", err.back(), 1e-5));
}

TEST(Modal, FreeFreeChainHasARigidModeAtZero) {
  // No ground spring: one rigid mode (ω = 0); the default negative shift handles it.
  const int n = 10;
  Triplets tk, tm;
  for (int i = 0; i < n; ++i) tm.emplace_back(i, i, 1.0);
  for (int i = 0; i + 1 < n; ++i) {
    tk.emplace_back(i, i, 1.0);
    tk.emplace_back(i + 1, i + 1, 1.0);
    tk.emplace_back(i, i + 1, -1.0);
    tk.emplace_back(i + 1, i, -1.0);
  }
  ModalOptions o;
  o.num_modes = 3;
  const ModalResult r = solve_modes(from(tk, n), from(tm, n), o);
  EXPECT_LT(r.frequency_hz[0], 1e-6);  // sqrt of a round-off-level ω² (~1e-14)
  // Free-free chain: ω_j² = 4 sin²(jπ/(2n)).
  EXPECT_NEAR(r.omega_squared[1], 4 * std::pow(std::sin(std::numbers::pi / (2 * n)), 2), 1e-10);
}

TEST(Modal, RejectsBadRequestsAndMatrices) {
  SparseMatrix kk, mm;
  chain(5, 1.0, 1.0, kk, mm);
  ModalOptions o;
  o.num_modes = 5;  // = n
  EXPECT_THROW(solve_modes(kk, mm, o), InputError);
  o.num_modes = 0;
  EXPECT_THROW(solve_modes(kk, mm, o), InputError);
  o.num_modes = 2;
  SparseMatrix bad = mm;
  bad.coeffRef(2, 2) = -1.0;  // indefinite mass
  EXPECT_THROW(solve_modes(kk, bad, o), NumericalError);
  bad.coeffRef(2, 2) = 0.0;  // massless DOF
  EXPECT_THROW(solve_modes(kk, bad, o), NumericalError);
  SparseMatrix unsym = kk;
  unsym.coeffRef(0, 1) = 5.0;
  EXPECT_THROW(solve_modes(unsym, mm, o), InputError);
  SparseMatrix small(3, 3);
  EXPECT_THROW(solve_modes(kk, small, o), InputError);
}

// A chain of n springs k_i (the first to the ground) with consistent (tridiagonal)
// mass m_i/6 [2 1; 1 2] per spring element: a generalised pencil with a non-diagonal
// M and a small condition number (λ_max/λ_min ~ 4n²/π²).
void consistent_chain(int n, SparseMatrix& kk, SparseMatrix& mm) {
  Triplets tk, tm;
  for (int e = 0; e < n; ++e) {
    const double k = 100.0 * (1.0 + 0.3 * std::sin(e)), m = 0.2 * (1.0 + 0.2 * std::cos(1.7 * e));
    const int a = e - 1, b = e;  // DOF −1 is the ground
    tk.emplace_back(b, b, k);
    tm.emplace_back(b, b, m / 3.0);
    if (a >= 0) {
      tk.emplace_back(a, a, k);
      tk.emplace_back(a, b, -k);
      tk.emplace_back(b, a, -k);
      tm.emplace_back(a, a, m / 3.0);
      tm.emplace_back(a, b, m / 6.0);
      tm.emplace_back(b, a, m / 6.0);
    }
  }
  kk = from(tk, n);
  mm = from(tm, n);
}

TEST(Modal, SuiteSparseShiftInvertMatchesDenseGeneralisedEigensolve) {
  const int n = 30, nev = 6;
  SparseMatrix kk, mm;
  consistent_chain(n, kk, mm);
  const MatX kd = MatX(kk), md = MatX(mm);
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> dense(kd, md);
  const VecX ref = dense.eigenvalues();  // ascending
  // The operator alone: y = (K − σM)⁻¹ x against a dense LU solve, σ inside the
  // spectrum (K − σM indefinite), one factorisation reused for several products.
  const double sigma_mid = 0.5 * (ref[9] + ref[10]);
  ShiftInvertOperator op(kk, mm);
  op.set_shift(sigma_mid);
  const MatX shifted = kd - sigma_mid * md;
  double op_err = 0.0;
  for (int j = 0; j < 4; ++j) {
    const VecX x = VecX::LinSpaced(n, 1.0, 2.0 + j).array().sin();
    VecX y(n);
    op.perform_op(x.data(), y.data());
    const VecX yd = shifted.partialPivLu().solve(x);
    op_err = std::max(op_err, (y - yd).norm() / yd.norm());
  }
  EXPECT_EQ(op.factorizations(), 1);
  // Both are backward-stable LU solves of a matrix with condition ~|K|/gap ~ 1e3:
  // agreement to ~1e3 ε; 1e-11 leaves a margin of 50.
  EXPECT_TRUE(fsi::testing::report_at_most("modal: SuiteSparse shift-invert operator",
                                           "rel. diff of (K - sigma M)^-1 x vs dense LU", op_err, 1e-11));

  // Whole solve_modes (Lanczos on that operator) against the dense generalised
  // eigenvalues: the default shift (lowest modes) and an interior shift (the modes
  // nearest σ). The pencil is well conditioned (λ_max/λ_1 ~ 400, cond(M) ~ 10), so
  // the dense eigenvalues are exact to ~1e-13 relative; Lanczos converges the Ritz
  // values to ModalOptions::tolerance = 1e-12 (relative residual; for this well-separated
  // spectrum the eigenvalue error is of that order). Hence 1e-10: 100x the solver tolerance.
  double worst = 0.0;
  ModalOptions o;
  o.num_modes = nev;
  const ModalResult low = solve_modes(kk, mm, o);
  for (int j = 0; j < nev; ++j) worst = std::max(worst, std::abs(low.omega_squared[j] / ref[j] - 1.0));
  o.shift = sigma_mid;
  const ModalResult mid = solve_modes(kk, mm, o);
  // The nev eigenvalues nearest σ_mid: indices 7..12 (σ between 9 and 10, ascending).
  std::vector<double> dist;
  for (int j = 0; j < n; ++j) dist.push_back(std::abs(ref[j] - sigma_mid));
  std::vector<int> idx(n);
  for (int j = 0; j < n; ++j) idx[j] = j;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return dist[a] < dist[b]; });
  std::sort(idx.begin(), idx.begin() + nev);
  for (int j = 0; j < nev; ++j) worst = std::max(worst, std::abs(mid.omega_squared[j] / ref[idx[j]] - 1.0));
  EXPECT_TRUE(fsi::testing::report_at_most("modal: SuiteSparse shift-invert vs dense generalised eigensolve",
                                           "max rel. error in omega^2 (low and interior shift)", worst,
                                           1e-10));
  // Mode shapes: M-orthonormal and K φ = ω² M φ to the same accuracy.
  for (int j = 0; j < nev; ++j) {
    const VecX phi = mid.shapes.col(j);
    const double res = (kk * phi - mid.omega_squared[j] * (mm * phi)).norm() / (kk * phi).norm();
    EXPECT_LT(res, 1e-8) << "mode " << j;  // eigenvector error ~ sqrt(tolerance)/gap
  }
}

TEST(Modal, SingularShiftIsAClearNumericalError) {
  // Free-free chain of 3 unit masses and unit springs: ω² = 4 sin²(jπ/6) = 0, 1, 3
  // exactly, so K − σM is exactly singular for σ = 0 (rigid mode) and σ = 1.
  Triplets tk, tm;
  for (int i = 0; i < 3; ++i) tm.emplace_back(i, i, 1.0);
  for (int i = 0; i + 1 < 3; ++i) {
    tk.emplace_back(i, i, 1.0);
    tk.emplace_back(i + 1, i + 1, 1.0);
    tk.emplace_back(i, i + 1, -1.0);
    tk.emplace_back(i + 1, i, -1.0);
  }
  const SparseMatrix kk = from(tk, 3), mm = from(tm, 3);
  for (double sigma : {0.0, 1.0}) {
    ModalOptions o;
    o.num_modes = 1;
    o.shift = sigma;
    try {
      solve_modes(kk, mm, o);
      ADD_FAILURE() << "no error for sigma = " << sigma;
    } catch (const NumericalError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("singular"), std::string::npos) << m;
      EXPECT_NE(m.find("another shift"), std::string::npos) << m;
      EXPECT_NE(m.find("supports"), std::string::npos) << m;
    }
  }
  // A shift off the spectrum works on the same matrices.
  ModalOptions o;
  o.num_modes = 2;
  o.shift = 0.5;
  const ModalResult r = solve_modes(kk, mm, o);
  EXPECT_NEAR(r.omega_squared[0], 0.0, 1e-12);  // round-off of an exact zero eigenvalue
  EXPECT_NEAR(r.omega_squared[1], 1.0, 1e-12);
}

}  // namespace
}  // namespace fsi::structure
