// Block Thomas solver against a dense LU solve of the same assembled system.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <random>
#include <vector>

#include "core/error.hpp"
#include "fluid/block_tridiagonal.hpp"
#include "support/report.hpp"

using fsi::fluid::Block5;
using fsi::fluid::Vec5;

namespace {

struct System {
  std::vector<Block5> a, b, c;
  std::vector<Vec5> r;
};

System random_system(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rnd = [&] {
    Block5 m;
    for (int i = 0; i < 25; ++i) m.data()[i] = u(gen);
    return m;
  };
  System s;
  for (std::size_t i = 0; i < n; ++i) {
    s.a.push_back(rnd());
    s.c.push_back(rnd());
    // Non-symmetric diagonal blocks, dominant enough that the system is well conditioned
    // (as the ADI factors I + dtau/V (A+ - A-) are), but not so that pivoting is idle.
    s.b.push_back(rnd() + 6.0 * Block5::Identity());
    Vec5 r;
    for (int k = 0; k < 5; ++k) r[k] = u(gen);
    s.r.push_back(r);
  }
  return s;
}

double relative_error_vs_dense(std::size_t n, unsigned seed) {
  System s = random_system(n, seed);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(5 * n, 5 * n);
  Eigen::VectorXd rhs(5 * n);
  for (std::size_t i = 0; i < n; ++i) {
    dense.block<5, 5>(5 * i, 5 * i) = s.b[i];
    if (i > 0) dense.block<5, 5>(5 * i, 5 * (i - 1)) = s.a[i];
    if (i + 1 < n) dense.block<5, 5>(5 * i, 5 * (i + 1)) = s.c[i];
    rhs.segment<5>(5 * i) = s.r[i];
  }
  const Eigen::VectorXd xd = dense.partialPivLu().solve(rhs);
  fsi::fluid::solve_block_tridiagonal(s.a, s.b, s.c, s.r);
  double err = 0;
  for (std::size_t i = 0; i < n; ++i)
    err = std::max(err, (s.r[i] - xd.segment<5>(5 * i)).cwiseAbs().maxCoeff());
  return err / xd.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(BlockTridiagonal, MatchesDenseSolve) {
  double worst = 0;
  for (std::size_t n : {1u, 2u, 3u, 17u, 64u}) worst = std::max(worst, relative_error_vs_dense(n, 11 + n));
  // Both solves are backward stable on a system with condition number O(10): agreement
  // to 1e-13 (about 500 ulp, growth over 64 elimination steps) is what round-off allows.
  EXPECT_TRUE(
      fsi::testing::report_at_most("block tridiagonal vs dense LU", "max rel. difference", worst, 1e-13));
}

// Factor once, solve many: each right-hand side against the dense LU solve of the same
// system, and the factors unchanged by a solve (the second solve of the first
// right-hand side repeats the first bit for bit).
TEST(BlockTridiagonal, FactoredSolveMatchesDenseSolveForManyRightHandSides) {
  double worst = 0;
  for (std::size_t n : {1u, 2u, 3u, 17u, 64u}) {
    const System s = random_system(n, 29 + n);
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(5 * n, 5 * n);
    for (std::size_t i = 0; i < n; ++i) {
      dense.block<5, 5>(5 * i, 5 * i) = s.b[i];
      if (i > 0) dense.block<5, 5>(5 * i, 5 * (i - 1)) = s.a[i];
      if (i + 1 < n) dense.block<5, 5>(5 * i, 5 * (i + 1)) = s.c[i];
    }
    const auto lu = dense.partialPivLu();
    std::vector<fsi::fluid::FactoredRow> rows(n);
    fsi::fluid::factor_block_tridiagonal(s.a, s.b, s.c, rows);
    std::vector<Vec5> first;
    for (unsigned k = 0; k < 4; ++k) {
      const System other = random_system(n, 100 * k + n);  // its r: another right-hand side
      std::vector<Vec5> x = other.r;
      fsi::fluid::solve_factored_block_tridiagonal(rows, x);
      Eigen::VectorXd rhs(5 * n);
      for (std::size_t i = 0; i < n; ++i) rhs.segment<5>(5 * i) = other.r[i];
      const Eigen::VectorXd xd = lu.solve(rhs);
      for (std::size_t i = 0; i < n; ++i)
        worst =
            std::max(worst, (x[i] - xd.segment<5>(5 * i)).cwiseAbs().maxCoeff() / xd.cwiseAbs().maxCoeff());
      if (k == 0) first = x;
    }
    std::vector<Vec5> again = random_system(n, n).r;
    fsi::fluid::solve_factored_block_tridiagonal(rows, again);
    for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(again[i] == first[i]) << "row " << i;
  }
  // As for the one-shot solve (backward stable, condition number O(10)); the explicit
  // pivot inverse adds one more rounding per row: 1e-13.
  EXPECT_TRUE(fsi::testing::report_at_most("factored block tridiagonal vs dense LU", "max rel. difference",
                                           worst, 1e-13));
}

// Single-precision storage: every stored block is exactly the double factorisation's
// block rounded to float (the recurrences run in double), and the solve with them is a
// fixed linear map within the rounding of the factors of the double one.
TEST(BlockTridiagonal, SinglePrecisionRowsAreTheDoubleRowsRounded) {
  double worst = 0, worst_repeat = 0;
  for (std::size_t n : {1u, 2u, 17u, 64u}) {
    const System s = random_system(n, 71 + n);
    std::vector<fsi::fluid::FactoredRow> rows(n);
    std::vector<fsi::fluid::FactoredRowSingle> rows_f(n);
    fsi::fluid::factor_block_tridiagonal(s.a, s.b, s.c, rows);
    fsi::fluid::factor_block_tridiagonal(s.a, s.b, s.c, rows_f);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_TRUE(rows_f[i].lower == rows[i].lower.cast<float>()) << "row " << i;
      EXPECT_TRUE(rows_f[i].inverse_pivot == rows[i].inverse_pivot.cast<float>()) << "row " << i;
      EXPECT_TRUE(rows_f[i].reduced_upper == rows[i].reduced_upper.cast<float>()) << "row " << i;
    }
    std::vector<Vec5> x = s.r, xf = s.r;
    fsi::fluid::solve_factored_block_tridiagonal(rows, x);
    fsi::fluid::solve_factored_block_tridiagonal(rows_f, xf);
    double scale = 0;
    for (const Vec5& v : x) scale = std::max(scale, v.cwiseAbs().maxCoeff());
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, (xf[i] - x[i]).cwiseAbs().maxCoeff() / scale);
    std::vector<Vec5> again = s.r;  // the same map every time (a fixed preconditioner)
    fsi::fluid::solve_factored_block_tridiagonal(rows_f, again);
    for (std::size_t i = 0; i < n; ++i) worst_repeat = std::max(worst_repeat, (again[i] - xf[i]).norm());
  }
  // Each stored entry carries a relative rounding of at most 2^-24 ≈ 6e-8; a solve through
  // 3 products per row of a system with condition number O(10) amplifies that by O(10-100):
  // 1e-5. It must also be clearly above double rounding (1e-12), or the rows were not
  // rounded at all.
  EXPECT_TRUE(
      fsi::testing::report_at_most("float-stored factors vs double", "max rel. difference", worst, 1e-5));
  EXPECT_GT(worst, 1e-12);
  EXPECT_EQ(worst_repeat, 0.0);
}

TEST(BlockTridiagonal, SingularPivotNamesPosition) {
  System s = random_system(5, 3);
  s.b[0] = Block5::Identity();
  s.c[0] = Block5::Zero();
  s.a[1] = Block5::Zero();
  s.b[1] = Block5::Zero();  // second pivot exactly zero
  try {
    fsi::fluid::solve_block_tridiagonal(s.a, s.b, s.c, s.r);
    FAIL() << "singular pivot not detected";
  } catch (const fsi::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("pivot block 1"), std::string::npos) << e.what();
  }
  std::vector<fsi::fluid::FactoredRow> rows(5);
  try {
    fsi::fluid::factor_block_tridiagonal(s.a, s.b, s.c, rows);
    FAIL() << "singular pivot not detected by the factorisation";
  } catch (const fsi::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("pivot block 1"), std::string::npos) << e.what();
  }
}
