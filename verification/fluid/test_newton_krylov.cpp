// Matrix-free GMRES and the Newton-Krylov helpers (newton_krylov.hpp) against answers
// they did not produce: a nonsymmetric convection-diffusion matrix solved by a sparse
// LU (Eigen's SparseLU), GMRES's exact termination in n steps without preconditioning,
// a one-step solve with the exact inverse as preconditioner, the forward-difference
// Jacobian's first-order error, pack/unpack round trips, and the uniform-mode coarse
// correction on an operator with a weak mean mode built in closed form.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SparseLU>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/newton_krylov.hpp"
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

}  // namespace

// Both sides, from x₀ = 0 and from x₀ ≠ 0 (right: A P⁻¹ z = b − A x₀, x = x₀ + P⁻¹ z).
TEST(NewtonKrylov, GmresMatchesSparseLuOnANonsymmetricSystem) {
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

TEST(NewtonKrylov, ExactPreconditionerSolvesInOneProduct) {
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
TEST(NewtonKrylov, RightPreconditioningBoundsTheSystemResidualWhereLeftDoesNot) {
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

TEST(NewtonKrylov, UnpreconditionedGmresTerminatesInAtMostNSteps) {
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

TEST(NewtonKrylov, ForwardDifferenceJacobianIsFirstOrderAccurate) {
  // F(x) = (x0² x1, sin x1 + x2³, exp(x0) x2); J v by forward differences with the
  // step of difference_step: error O(ε ‖v‖² |F''|) + O(ε_mach |F| / ε) ≈ 1e-7 relative.
  auto f = [](const KrylovVector& x) {
    KrylovVector y(3);
    y << x[0] * x[0] * x[1], std::sin(x[1]) + x[2] * x[2] * x[2], std::exp(x[0]) * x[2];
    return y;
  };
  KrylovVector x(3), v(3);
  x << 0.7, -1.3, 0.4;
  v << 0.2, 0.5, -0.9;
  Eigen::Matrix3d j;
  j << 2 * x[0] * x[1], x[0] * x[0], 0, 0, std::cos(x[1]), 3 * x[2] * x[2], std::exp(x[0]) * x[2], 0,
      std::exp(x[0]);
  const double eps = difference_step(x, v);
  EXPECT_GT(eps, 0.0);
  const KrylovVector fd = (f(x + eps * v) - f(x)) / eps;
  EXPECT_TRUE(fsi::testing::report_at_most("forward-difference J v", "relative error",
                                           (fd - j * v).norm() / (j * v).norm(), 1e-6));
  EXPECT_EQ(difference_step(x, KrylovVector::Zero(3)), 0.0);
}

TEST(NewtonKrylov, PackUnpackRoundTripsRealCellsAndLeavesGhosts) {
  BoxSpec s;
  s.ni = 3;
  s.nj = 4;
  s.nk = 2;
  const MultiblockGrid grid = cartesian_box(s);
  FlowField f(grid, Vec5(1, 2, 3, 4, 5)), g(grid, Vec5::Constant(-7.0));
  f.set_from_function(grid, [](const fsi::Vec3& x) { return Vec5(x[0], x[1], x[2], 1.0, 2.0); });
  KrylovVector v;
  pack_real_cells(grid, f, v);
  EXPECT_EQ(v.size(), 5 * 3 * 4 * 2);
  EXPECT_EQ(real_cell_unknowns(grid), v.size());
  unpack_real_cells(grid, v, g);
  const auto& blk = grid.block(0);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 3; ++i) {
        const auto c = blk.layout().index(i, j, k);
        EXPECT_EQ(cell_q(g.block(0), c), cell_q(f.block(0), c));  // copies: bit for bit
      }
  // a ghost slot keeps its value
  EXPECT_EQ(cell_q(g.block(0), blk.layout().index(-1, 0, 0))[0], -7.0);
  EXPECT_THROW(unpack_real_cells(grid, KrylovVector::Zero(3), g), fsi::InputError);
}

TEST(NewtonKrylov, BadOptionsAreInputErrors) {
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

// An operator with a weak uniform mode: J = S on the complement of Z (S symmetric with
// eigenvalues in [1, 2]) and δ on span Z (the five uniform modes), as the mean pressure
// of a closed low-Mach box. Built in closed form: J = (I − Π) S (I − Π) + δ Π, Π = Z (ZᵀZ)⁻¹ Zᵀ.
struct WeakMeanModeOperator {
  Eigen::MatrixXd j;
  Eigen::MatrixXd z;
  WeakMeanModeOperator(int cells, double delta) {
    const int n = 5 * cells;
    z = Eigen::MatrixXd::Zero(n, 5);
    for (int c = 0; c < cells; ++c) z.block(5 * c, 0, 5, 5).setIdentity();
    const Eigen::MatrixXd pi = z * z.transpose() / cells;  // ZᵀZ = N I
    std::srand(7);
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
    const Eigen::MatrixXd q = a.householderQr().householderQ();
    const Eigen::VectorXd lam = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    const Eigen::MatrixXd s = q * lam.asDiagonal() * q.transpose();
    const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
    j = (id - pi) * s * (id - pi) + delta * pi;
  }
};

// The correction solves the Galerkin problem on span Z: Zᵀ J (Z E⁺ Zᵀ r) = Zᵀ r for any
// r (here E regular), to rounding (E's condition ~ 1/δ times ε).
TEST(NewtonKrylov, UniformModeCorrectionSolvesTheCoarseProblem) {
  const WeakMeanModeOperator op(12, 1e-3);
  const Eigen::Index n = op.j.rows();
  UniformModeCorrection corr;
  KrylovVector y = KrylovVector::Zero(n);
  corr.add_to(KrylovVector::Ones(n), y);  // before build: no-op
  EXPECT_EQ(y.norm(), 0.0);
  corr.build(n, [&](const KrylovVector& v, KrylovVector& out) { out = op.j * v; });
  ASSERT_TRUE(corr.built());
  // E = Zᵀ J Z = δ N I for this operator
  EXPECT_NEAR((corr.coarse_operator() - 1e-3 * 12 * Mat5::Identity()).norm(), 0.0, 1e-12);
  std::srand(3);
  const KrylovVector r = KrylovVector::Random(n);
  corr.add_to(r, y);
  const Vec5 lhs = op.z.transpose() * (op.j * y), rhs = op.z.transpose() * r;
  EXPECT_TRUE(fsi::testing::report_at_most("uniform-mode correction", "|Z^T J y - Z^T r| / |Z^T r|",
                                           (lhs - rhs).norm() / rhs.norm(), 1e-10));
  EXPECT_THROW(corr.build(7, [](const KrylovVector&, KrylovVector&) {}), fsi::InputError);
}

// GMRES(10) with an identity preconditioner cannot resolve an eigenvalue δ = 1e-8 next
// to a spectrum in [1, 2] (a degree-10 residual polynomial with p(0) = 1, p(δ) ≈ 0 is
// ~1/δ on [1, 2]), with the coarse correction it converges: the additive two-level
// preconditioner lifts that eigenvalue to 1 + δ.
TEST(NewtonKrylov, UniformModeCorrectionRescuesGmresFromAWeakMeanMode) {
  const WeakMeanModeOperator op(12, 1e-8);
  const Eigen::Index n = op.j.rows();
  const LinearAction apply = [&](const KrylovVector& v, KrylovVector& out) { out = op.j * v; };
  std::srand(5);
  const KrylovVector b = KrylovVector::Random(n);
  KrylovOptions o;
  o.restart = o.max_iterations = 10;
  o.tolerance = 1e-8;
  KrylovVector x = KrylovVector::Zero(n);
  const KrylovReport plain = solve_gmres(
      n, apply, [](const KrylovVector& v, KrylovVector& out) { out = v; }, b, x, o);
  UniformModeCorrection corr;
  corr.build(n, apply);
  KrylovVector xc = KrylovVector::Zero(n);
  const KrylovReport coarse = solve_gmres(
      n, apply,
      [&](const KrylovVector& v, KrylovVector& out) {
        out = v;
        corr.add_to(v, out);
      },
      b, xc, o);
  fsi::testing::report("GMRES(10), weak mean mode", "relative error without the correction",
                       plain.relative_error, 0.0, true);
  EXPECT_FALSE(plain.converged);
  EXPECT_TRUE(coarse.converged);
  // GMRES's estimate is ‖M⁻¹(b − Jx)‖ ≤ 1e-8 ‖M⁻¹b‖ with M⁻¹J = J + Π symmetric with
  // eigenvalues in [1, 2] ∪ {1 + δ}: the error against a dense LU solve is then within
  // 1e-8 × cond(M⁻¹J) ≤ 2e-8 of the solution (bound 1e-7 for rounding in the 1/δ parts).
  const KrylovVector exact = op.j.partialPivLu().solve(b);
  EXPECT_TRUE(fsi::testing::report_at_most("GMRES(10) + coarse correction", "|x - x_LU| / |x_LU|",
                                           (xc - exact).norm() / exact.norm(), 1e-7));
}
