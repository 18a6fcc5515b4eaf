// UMFPACK and CHOLMOD through SparseSolver against a dense LU; singular
// matrices give NumericalError; the symbolic analysis is reused; solve_reusing
// (GMRES with the kept factors of an earlier matrix) solves the matrix it is given.
#include "structure/sparse_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdlib>

#include "core/error.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::structure;
using Sp = SparseSolver::Matrix;

// 1D Laplacian-like banded matrix with a nonsymmetric perturbation.
Sp banded(int n, double skew) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 4.0);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0 + skew);
      t.emplace_back(i + 1, i, -1.0 - skew);
    }
    if (i + 5 < n) {
      t.emplace_back(i, i + 5, -0.5);
      t.emplace_back(i + 5, i, -0.5);
    }
  }
  Sp a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

TEST(SparseSolver, LuAndCholeskyMatchDenseLu) {
  const int n = 300;
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  for (auto [kind, skew] :
       {std::pair{SparseSolver::Kind::lu, 0.3}, std::pair{SparseSolver::Kind::cholesky, 0.0}}) {
    Sp a = banded(n, skew);
    SparseSolver s(kind);
    s.factorize(a);
    const Eigen::VectorXd x = s.solve(b);
    const Eigen::VectorXd xd = Eigen::MatrixXd(a).partialPivLu().solve(b);
    const double err = (x - xd).norm() / xd.norm();
    // well-conditioned (κ ≈ 10): both solutions agree to a few ε·κ
    EXPECT_TRUE(fsi::testing::report_at_most(kind == SparseSolver::Kind::lu
                                                 ? "sparse solver: UMFPACK vs dense LU"
                                                 : "sparse solver: CHOLMOD vs dense LU",
                                             "rel. difference", err, 1e-13));
  }
}

TEST(SparseSolver, SymbolicAnalysisReusedAcrossRefills) {
  Sp a = banded(100, 0.2);
  SparseSolver s;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < a.nonZeros(); ++i) a.valuePtr()[i] *= 1.1;  // new values, same pattern
    s.factorize(a);
  }
  EXPECT_EQ(s.num_analyses(), 1);
  Sp b = banded(120, 0.2);
  s.factorize(b);
  EXPECT_EQ(s.num_analyses(), 2);
}

TEST(SparseSolver, SingularMatrixThrowsWithConstraintHint) {
  for (auto kind : {SparseSolver::Kind::lu, SparseSolver::Kind::cholesky}) {
    // Free-free 1D spring chain: K has the rigid translation as null space.
    const int n = 20;
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i + 1 < n; ++i) {
      t.emplace_back(i, i, 1.0);
      t.emplace_back(i + 1, i + 1, 1.0);
      t.emplace_back(i, i + 1, -1.0);
      t.emplace_back(i + 1, i, -1.0);
    }
    Sp a(n, n);
    a.setFromTriplets(t.begin(), t.end());
    a.makeCompressed();
    SparseSolver s(kind);
    try {
      s.factorize(a);
      const Eigen::VectorXd x = s.solve(Eigen::VectorXd::Ones(n));
      FAIL() << "singular matrix accepted, |x| = " << x.norm();
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("not constrained enough"), std::string::npos) << e.what();
    }
  }
}

TEST(SparseSolver, NanEntryRejected) {
  Sp a = banded(10, 0.0);
  a.valuePtr()[3] = NAN;
  SparseSolver s;
  EXPECT_THROW(s.factorize(a), NumericalError);
}

// Same pattern, every value scaled by 1 + 1 % noise (a Newton iteration's next tangent).
void perturb(Sp& a, double size, unsigned seed) {
  std::srand(seed);
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k)
    a.valuePtr()[k] *= 1.0 + size * (2.0 * std::rand() / RAND_MAX - 1.0);
}

TEST(SparseSolver, SolveReusingSolvesTheRefilledMatrix) {
  const int n = 300;
  Sp a = banded(n, 0.3);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  SparseSolver s;
  const FactorReuse reuse;
  s.solve_reusing(a, b, reuse);  // no kept factors yet: factorises a
  EXPECT_EQ(s.num_factorizations(), 1);
  EXPECT_EQ(s.num_krylov_iterations(), 0);
  perturb(a, 0.01, 7);  // refilled in place: the kept factors are of the old values
  const Eigen::VectorXd x = s.solve_reusing(a, b, reuse);
  const Eigen::VectorXd xd = Eigen::MatrixXd(a).partialPivLu().solve(b);
  EXPECT_EQ(s.num_factorizations(), 1);
  EXPECT_GT(s.num_krylov_iterations(), 0);
  // GMRES tolerance 1e-12 on the left-preconditioned residual, κ(A₀⁻¹A) ≈ 1 and
  // κ(A) ≈ 10: the error is ≲ 1e-11 relative; the old matrix's solution is 1e-2 away.
  EXPECT_TRUE(fsi::testing::report_at_most("solve_reusing: refilled matrix vs dense LU", "rel. difference",
                                           (x - xd).norm() / xd.norm(), 1e-10));
}

TEST(SparseSolver, SolveReusingFactorisesWhenGmresIsNotEnough) {
  const int n = 300;
  Sp a = banded(n, 0.3);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  SparseSolver s;
  FactorReuse reuse;
  reuse.max_iterations = 1;  // one product cannot take a 1 % perturbation down to 1e-12
  s.solve_reusing(a, b, reuse);
  perturb(a, 0.01, 11);
  const Eigen::VectorXd x = s.solve_reusing(a, b, reuse);
  EXPECT_EQ(s.num_factorizations(), 2);
  EXPECT_EQ(s.num_krylov_iterations(), 1);
  const Eigen::VectorXd xd = Eigen::MatrixXd(a).partialPivLu().solve(b);
  // A direct solve now: a few ε κ, as LuAndCholeskyMatchDenseLu.
  EXPECT_TRUE(fsi::testing::report_at_most("solve_reusing after refactorising vs dense LU", "rel. difference",
                                           (x - xd).norm() / xd.norm(), 1e-13));
  // A new pattern and a dropped factorisation each factorise again, without GMRES.
  const Sp c = banded(n + 10, 0.3);
  s.solve_reusing(c, Eigen::VectorXd::Ones(n + 10), reuse);
  EXPECT_EQ(s.num_factorizations(), 3);
  s.drop_factorization();
  s.solve_reusing(c, Eigen::VectorXd::Ones(n + 10), reuse);
  EXPECT_EQ(s.num_factorizations(), 4);
  EXPECT_EQ(s.num_krylov_iterations(), 1);
}

TEST(SparseSolver, SolveReusingRejectsBadOptionsAndCholesky) {
  const Sp a = banded(20, 0.0);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(20);
  SparseSolver lu;
  FactorReuse bad;
  bad.max_iterations = 0;
  try {
    lu.solve_reusing(a, b, bad);
    FAIL() << "max_iterations = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_iterations = 0"), std::string::npos) << e.what();
  }
  bad = FactorReuse{};
  bad.tolerance = 1.0;
  EXPECT_THROW(lu.solve_reusing(a, b, bad), InputError);
  SparseSolver chol(SparseSolver::Kind::cholesky);
  EXPECT_THROW(chol.solve_reusing(a, b, FactorReuse{}), NumericalError);
}

}  // namespace
