// Restarted GMRES with the Gram-Schmidt Arnoldi basis (fluid/gmres.hpp) against answers it
// did not produce: a nonsymmetric convection-diffusion system solved by a sparse LU
// (Eigen's SparseLU) and by Eigen's Householder GMRES (Walker 1988, an independent
// implementation), exact termination in n steps without preconditioning, a one-step solve
// with the exact inverse as preconditioner, the reported measure against the directly
// computed residual on both sides, the second Gram-Schmidt pass on a nearly dependent
// vector, one against two threads, and failures of the operator.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <omp.h>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <unsupported/Eigen/IterativeSolvers>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "fluid/gmres.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;

namespace {

// 1D upwind convection + central diffusion on n nodes: nonsymmetric, diagonally dominant.
Eigen::SparseMatrix<double> convection_diffusion(int n, double peclet) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + peclet);
    if (i > 0) t.emplace_back(i, i - 1, -1.0 - peclet);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// Restores the OpenMP thread count a test changed.
struct ThreadCount {
  int saved = omp_get_max_threads();
  explicit ThreadCount(int n) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(saved); }
};

}  // namespace

// Both sides, from x₀ = 0 and from x₀ ≠ 0 (right: A P⁻¹ z = b − A x₀, x = x₀ + P⁻¹ z).
TEST(Gmres, GmresMatchesSparseLuOnANonsymmetricSystem) {
  const int n = 200;
  const auto a = convection_diffusion(n, 3.0);
  KrylovVector b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(0.1 * i) + 1.0;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
  const KrylovVector exact = lu.solve(b);
  // Jacobi preconditioner: diag(A)⁻¹.
  const KrylovVector inv_diag = a.diagonal().cwiseInverse();
  for (const bool right : {false, true})
    for (const double start : {0.0, 0.5}) {
      const std::string name =
          fmt::format("gmres vs SparseLU (n = 200, Pe = 3, {}, x0 = {})", right ? "right" : "left", start);
      KrylovVector x = KrylovVector::Constant(n, start);
      const KrylovVector r_start = b - a * x;
      KrylovOptions o;
      o.restart = 200;  // full GMRES: terminates in at most n = 200 steps
      o.max_iterations = 200;
      o.tolerance = 1e-12;
      o.right_preconditioned = right;
      const KrylovReport rep = solve_gmres(
          n, [&](const KrylovVector& v, KrylovVector& y) { y = a * v; },
          [&](const KrylovVector& v, KrylovVector& y) { y = inv_diag.cwiseProduct(v); }, b, x, o);
      EXPECT_TRUE(rep.converged) << name << ": " << rep.iterations << " products, error "
                                 << rep.relative_error;
      // ‖x − x*‖/‖x*‖ ≤ κ(P⁻¹A) · tolerance; κ of this matrix is O(10²) (Péclet 3, n = 200).
      EXPECT_TRUE(
          fsi::testing::report_at_most(name, "relative error", (x - exact).norm() / exact.norm(), 1e-9));
      fsi::testing::report(name, "matrix-vector products", rep.iterations, 0.0, true);
      if (right) {
        // The reported error is the system's own residual, measured here independently:
        // GMRES's recurrence for it differs from the true residual by the rounding of the
        // final x = x₀ + P⁻¹z and of A x, ~κ(A) ε √n ≈ 3e-13 (at n products the recurrence
        // reports exactly 0 while the true residual is ~1e-13).
        const double true_error = (b - a * x).norm() / r_start.norm();
        EXPECT_LE(true_error, 2e-12) << name;
        EXPECT_NEAR(rep.relative_error, true_error, 5e-13) << name;
      }
    }
}

TEST(Gmres, ExactPreconditionerSolvesInOneProduct) {
  const int n = 50;
  const auto a = convection_diffusion(n, 1.0);
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
  KrylovVector b = KrylovVector::LinSpaced(n, 1.0, 2.0), x = KrylovVector::Zero(n);
  KrylovOptions o;
  o.tolerance = 1e-10;
  const KrylovReport rep = solve_gmres(
      n, [&](const KrylovVector& v, KrylovVector& y) { y = a * v; },
      [&](const KrylovVector& v, KrylovVector& y) { y = lu.solve(v); }, b, x, o);
  // P⁻¹A = I: the first Krylov vector spans the solution.
  EXPECT_EQ(rep.iterations, 1);
  EXPECT_LT((a * x - b).norm() / b.norm(), 1e-12);  // LU rounding, κ ~ 10
}

// Left preconditioning measures ‖P⁻¹(b − Ax)‖: with a P⁻¹ that shrinks half of the rows
// by 1e-6, the solve stops while those rows' residual is still large. Right
// preconditioning measures b − Ax itself and meets the tolerance in the system's norm.
TEST(Gmres, RightPreconditioningBoundsTheSystemResidualWhereLeftDoesNot) {
  const int n = 100;
  const auto a = convection_diffusion(n, 1.0);
  const KrylovVector b = KrylovVector::Ones(n);
  KrylovVector d = a.diagonal().cwiseInverse();
  for (int i = n / 2; i < n; ++i) d[i] *= 1e-6;
  const auto apply = [&](const KrylovVector& v, KrylovVector& y) { y = a * v; };
  const auto precondition = [&](const KrylovVector& v, KrylovVector& y) { y = d.cwiseProduct(v); };
  KrylovOptions o;
  o.restart = o.max_iterations = 100;
  o.tolerance = 1e-3;
  KrylovVector x_left = KrylovVector::Zero(n), x_right = KrylovVector::Zero(n);
  const KrylovReport left = solve_gmres(n, apply, precondition, b, x_left, o);
  o.right_preconditioned = true;
  const KrylovReport right = solve_gmres(n, apply, precondition, b, x_right, o);
  ASSERT_TRUE(left.converged && right.converged);
  const double left_residual = (b - a * x_left).norm() / b.norm();
  const double right_residual = (b - a * x_right).norm() / b.norm();
  fsi::testing::report("badly scaled Jacobi, left", "system residual at tolerance 1e-3", left_residual, 0.0,
                       true);
  EXPECT_TRUE(fsi::testing::report_at_most("badly scaled Jacobi, right", "system residual (tolerance 1e-3)",
                                           right_residual, 1e-3 * (1.0 + 1e-9)));
  // The left solve stopped with its half-shrunk rows unresolved (measured 5.0: the
  // scaled rows' residual hardly enters ‖P⁻¹ r‖).
  EXPECT_GT(left_residual, 0.1);
}

TEST(Gmres, UnpreconditionedGmresTerminatesInAtMostNSteps) {
  // Dense random 8×8 (shifted to be nonsingular): GMRES's residual is zero after at
  // most n = 8 steps in exact arithmetic; in floating point ≤ 1e-10 (κ ~ 10).
  const int n = 8;
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n) + 4.0 * Eigen::MatrixXd::Identity(n, n);
  const KrylovVector b = KrylovVector::Random(n);
  KrylovVector x = KrylovVector::Zero(n);
  KrylovOptions o;
  o.restart = n;
  o.max_iterations = n;
  o.tolerance = 1e-14;
  solve_gmres(
      n, [&](const KrylovVector& v, KrylovVector& y) { y = a * v; },
      [](const KrylovVector& v, KrylovVector& y) { y = v; }, b, x, o);
  EXPECT_LT((a * x - b).norm() / b.norm(), 1e-10);
}

TEST(Gmres, BadOptionsAreInputErrors) {
  KrylovOptions o;
  o.restart = 0;
  EXPECT_THROW(validate(o), fsi::InputError);
  o = {};
  o.max_iterations = 0;
  EXPECT_THROW(validate(o), fsi::InputError);
  o = {};
  o.tolerance = 1.0;
  EXPECT_THROW(validate(o), fsi::InputError);
}

// The reported measure of the left solve is ‖P⁻¹(b − Ax)‖/‖P⁻¹b‖, here computed directly after
// restarted solves (restart 7 of 60 products): the Givens recurrence and the direct residual
// differ by rounding only, ~κ ε √n (κ ~ 1e2 here) ≈ 1e-13 of the initial measure.
TEST(Gmres, LeftMeasureEqualsTheDirectPreconditionedResidualAcrossRestarts) {
  const int n = 300;
  const auto a = convection_diffusion(n, 2.0);
  const KrylovVector inv_diag = a.diagonal().cwiseInverse();
  KrylovVector b(n);
  for (int i = 0; i < n; ++i) b[i] = std::cos(0.05 * i);
  for (const int cap : {7, 21, 60}) {
    KrylovVector x = KrylovVector::Zero(n);
    KrylovOptions o;
    o.restart = 7;
    o.max_iterations = cap;
    o.tolerance = 1e-14;  // not reached: the solve runs to the cap
    const KrylovReport rep = solve_gmres(
        n, [&](const KrylovVector& v, KrylovVector& y) { y = a * v; },
        [&](const KrylovVector& v, KrylovVector& y) { y = inv_diag.cwiseProduct(v); }, b, x, o);
    EXPECT_EQ(rep.iterations, cap);
    const double direct = inv_diag.cwiseProduct(b - a * x).norm() / inv_diag.cwiseProduct(b).norm();
    EXPECT_NEAR(rep.relative_error, direct, 1e-13 + 1e-9 * direct) << cap << " products";
    fsi::testing::report(fmt::format("GMRES(7), {} products", cap), "left measure", rep.relative_error, 0.0,
                         true);
  }
}

// Eigen's Householder-Arnoldi GMRES (unsupported/Eigen/IterativeSolvers) on the same left-
// preconditioned system with the same restart: in exact arithmetic both produce the same
// iterates (GMRES's iterate is unique: the minimiser over the same Krylov space), so after the
// same number of products the two x agree to rounding, amplified by the least-squares
// problems' conditioning (κ(H) ≲ 1e3 here): 1e-10 relative.
TEST(Gmres, EqualsEigensHouseholderGmresAfterTheSameProducts) {
  const int n = 400;
  const auto a = convection_diffusion(n, 4.0);
  Eigen::DiagonalPreconditioner<double> jacobi(a);
  const KrylovVector inv_diag = a.diagonal().cwiseInverse();
  const KrylovVector b = KrylovVector::LinSpaced(n, -1.0, 2.0);
  for (const int restart : {10, 30}) {
    KrylovVector ours = KrylovVector::Zero(n), theirs = KrylovVector::Zero(n);
    KrylovOptions o;
    o.restart = restart;
    o.max_iterations = 3 * restart;
    o.tolerance = 1e-15;  // both run to 3 cycles
    solve_gmres(
        n, [&](const KrylovVector& v, KrylovVector& y) { y = a * v; },
        [&](const KrylovVector& v, KrylovVector& y) { y = inv_diag.cwiseProduct(v); }, b, ours, o);
    Eigen::Index iters = o.max_iterations;
    double err = o.tolerance;
    Eigen::internal::gmres(a, b, theirs, jacobi, iters, static_cast<Eigen::Index>(restart), err);
    ASSERT_EQ(iters, o.max_iterations);
    EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("GMRES({}) x 3 cycles vs Eigen's", restart),
                                             "|x - x_Eigen| / |x_Eigen|",
                                             (ours - theirs).norm() / theirs.norm(), 1e-10));
  }
}

// A vector that lies in span V up to 1e-10 of its size: one classical Gram-Schmidt pass leaves
// a remainder carrying V's rounding (projections ~1 against a remainder ~1e-10, so ~1e-6 of it
// is not orthogonal to V); the second pass (Daniel et al. 1976) brings |Vᵀw|/‖w‖ to ~√k ε. A
// vector far from the span needs one pass.
TEST(Gmres, SecondGramSchmidtPassRestoresOrthogonalityOfANearlyDependentVector) {
  const Eigen::Index n = 5000;
  const int k = 12;
  std::srand(3);
  const Eigen::MatrixXd q =
      Eigen::MatrixXd::Random(n, k).householderQr().householderQ() * Eigen::MatrixXd::Identity(n, k);
  KrylovBasis basis(n, k + 1);
  for (int j = 0; j < k; ++j) basis.set(j, q.col(j), 1.0);
  const KrylovVector u = KrylovVector::Random(n).normalized();
  const KrylovVector c = KrylovVector::Random(k);
  for (const double eps : {1e-10, 1.0}) {
    const double in_span = eps < 1.0 ? 1.0 : 0.1;  // the far vector: ‖w‖ falls by only ~2 %
    KrylovVector w = in_span * (q * c) + eps * u;
    Eigen::VectorXd h;
    int passes = 0;
    const double norm = basis.orthogonalize(k, w, h, passes);
    EXPECT_EQ(passes, eps < 1.0 ? 2 : 1) << eps;
    const double leak = (q.transpose() * w).norm() / norm;
    EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("Gram-Schmidt, remainder {:g}", eps),
                                             "|V^T w| / |w|", leak,
                                             1e-14));  // the last pass's rounding, ~√k ε ‖w_in‖/‖w‖ ≲ 1e-15
    // ‖w‖ and h against the exact split of w; absolute rounding ~√k ε ‖c‖ ≈ 1e-15
    const KrylovVector exact_rest = eps * u - q * (q.transpose() * (eps * u));
    EXPECT_NEAR(norm, exact_rest.norm(), 1e-14 * c.norm()) << eps;
    EXPECT_LT((h - (in_span * c + eps * q.transpose() * u)).norm(), 1e-14 * c.norm()) << eps;
  }
}

// Two threads share out the chunks of the passes over the basis; the reductions add the
// chunks in chunk order whatever the thread count, so the solution equals the one-thread
// solve bit for bit (n = 100,000 is above the parallel threshold: 13 chunks).
TEST(Gmres, TwoThreadsGiveTheOneThreadSolutionBitForBit) {
  const int n = 100000;
  const auto a = convection_diffusion(n, 1.5);
  const KrylovVector inv_diag = a.diagonal().cwiseInverse();
  KrylovVector b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(1e-3 * i);
  const auto solve = [&](int threads) {
    ThreadCount tc(threads);
    KrylovVector x = KrylovVector::Zero(n);
    KrylovOptions o;
    o.restart = 20;
    o.max_iterations = 40;
    o.tolerance = 1e-14;
    o.right_preconditioned = true;
    solve_gmres(
        n, [&](const KrylovVector& v, KrylovVector& y) { y = a * v; },
        [&](const KrylovVector& v, KrylovVector& y) { y = inv_diag.cwiseProduct(v); }, b, x, o);
    return x;
  };
  const KrylovVector one = solve(1), two = solve(2), again = solve(2);
  EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((two - again).cwiseAbs().maxCoeff(), 0.0);
}

// The identity with the identity preconditioner: the Krylov space is invariant after one step
// (happy breakdown, ‖w‖ = 0 after the projection); the solve stops there with x = b exactly.
TEST(Gmres, HappyBreakdownStopsAtTheExactSolution) {
  const int n = 64;
  const KrylovVector b = KrylovVector::LinSpaced(n, 1.0, 3.0);
  KrylovVector x = KrylovVector::Zero(n);
  KrylovOptions o;
  o.tolerance = 1e-15;
  const auto copy = [](const KrylovVector& v, KrylovVector& y) { y = v; };
  const KrylovReport rep = solve_gmres(n, copy, copy, b, x, o);
  EXPECT_EQ(rep.iterations, 1);
  EXPECT_TRUE(rep.converged);
  EXPECT_LE((x - b).norm(), 4.0 * std::numeric_limits<double>::epsilon() * b.norm());
}

// A zero right-hand side: x = 0 on the left (P⁻¹b = 0), x₀ kept on the right when it solves
// the system already; no products either way.
TEST(Gmres, ZeroResidualNeedsNoProducts) {
  const int n = 10;
  int products = 0;
  const auto apply = [&](const KrylovVector& v, KrylovVector& y) {
    ++products;
    y = 2.0 * v;
  };
  const auto copy = [](const KrylovVector& v, KrylovVector& y) { y = v; };
  KrylovVector x = KrylovVector::Zero(n);
  KrylovOptions o;
  KrylovReport rep = solve_gmres(n, apply, copy, KrylovVector::Zero(n), x, o);
  EXPECT_TRUE(rep.converged);
  EXPECT_EQ(rep.iterations, 0);
  EXPECT_EQ(products, 0);
  EXPECT_EQ(x.norm(), 0.0);
}

// An operator that returns non-finite values (a residual evaluation that failed): the solve
// ends, not converged, with a NaN measure and x left at its start (no throw, no NaN in x).
TEST(Gmres, NonFiniteOperatorEndsTheSolveUnconvergedAndLeavesX) {
  const int n = 20;
  int calls = 0;
  const KrylovVector d = KrylovVector::LinSpaced(n, 1.0, 3.0);  // distinct eigenvalues: n Arnoldi steps
  const auto apply = [&](const KrylovVector& v, KrylovVector& y) {
    y = d.cwiseProduct(v);
    if (++calls == 3) y[5] = std::numeric_limits<double>::quiet_NaN();
  };
  const auto copy = [](const KrylovVector& v, KrylovVector& y) { y = 1.0 * v; };
  for (const bool right : {false, true}) {
    calls = 0;
    const KrylovVector start = KrylovVector::Constant(n, 0.25);
    KrylovVector x = start;
    KrylovOptions o;
    o.right_preconditioned = right;
    o.tolerance = 1e-12;
    const KrylovReport rep = solve_gmres(n, apply, copy, KrylovVector::Ones(n), x, o);
    EXPECT_FALSE(rep.converged) << right;
    EXPECT_TRUE(std::isnan(rep.relative_error)) << right;
    EXPECT_EQ((x - start).norm(), 0.0) << right;
  }
}

// A kept GmresWorkspace changes nothing but the allocations: solves through one workspace
// (restarted, of two sizes in turn) equal the solves with local storage bit for bit, and
// the basis is reallocated only when n or the restart length change.
TEST(Gmres, KeptWorkspaceGivesTheLocalStorageSolutionsBitForBit) {
  GmresWorkspace ws;
  for (const int n : {150, 150, 90, 150}) {
    const auto a = convection_diffusion(n, 2.0);
    const KrylovVector b = KrylovVector::LinSpaced(n, 1.0, 2.0);
    const KrylovVector inv_diag = a.diagonal().cwiseInverse();
    const auto apply = [&](const KrylovVector& v, KrylovVector& y) { y = a * v; };
    const auto precondition = [&](const KrylovVector& v, KrylovVector& y) { y = inv_diag.cwiseProduct(v); };
    KrylovOptions o;
    o.restart = 10;  // restarted: the kept r, t, w carry over between cycles
    o.max_iterations = 60;
    o.tolerance = 1e-10;
    KrylovVector x_local = KrylovVector::Zero(n), x_kept = KrylovVector::Zero(n);
    const KrylovReport local = solve_gmres(n, apply, precondition, b, x_local, o);
    const KrylovReport kept = solve_gmres(n, apply, precondition, b, x_kept, o, &ws);
    EXPECT_EQ(local.iterations, kept.iterations) << n;
    EXPECT_EQ((x_local - x_kept).lpNorm<Eigen::Infinity>(), 0.0) << n;
    ASSERT_TRUE(ws.basis.has_value());
    EXPECT_EQ(ws.basis->size(), n);
    EXPECT_EQ(ws.basis->capacity(), o.restart + 1);
  }
}
