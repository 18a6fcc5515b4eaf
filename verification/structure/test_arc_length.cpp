// solve_arc_length (Crisfield's cylindrical arc length) on the snap-through of a
// shallow two-bar truss (von Mises truss), whose equilibrium path is known in
// closed form. Two bars of axial stiffness EA from the supports (±a, 0) to the
// apex (0, h); the apex moves down by w under a downward load P. With y = h − w,
// bar length L(y) = √(a² + y²), L0 = L(h), and the engineering strain
// (L − L0)/L0, vertical equilibrium reads
//   P(y) = 2 EA y (1/L(y) − 1/L0)
// (odd in y). It rises to the limit load at (a² + y*²)^{3/2} = a² L0,
//   P_lim = 2 EA y* ((a² L0)^{-1/3} − 1/L0),
// falls through zero at y = 0 (the bars horizontal) to −P_lim at y = −y*, and
// rises again after the inversion (y < −h). Load control cannot pass the limit
// point; the arc length must follow the whole curve: every converged step on the
// analytic curve, a maximum of λ at P_lim and a minimum at −P_lim, λ = target
// reached on the inverted branch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "structure/arc_length.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::structure;

constexpr double kEA = 1.0e4, kA = 10.0, kH = 0.5;  // shallow: h/a = 0.05
const double kL0 = std::hypot(kA, kH);

double force(double y) {
  return 2 * kEA * y * (1 / std::hypot(kA, y) - 1 / kL0);
}  // P(y)
double force_dy(double y) {
  return 2 * kEA * (kA * kA / std::pow(kA * kA + y * y, 1.5) - 1 / kL0);
}
double force_dyy(double y) {
  return -6 * kEA * kA * kA * y / std::pow(kA * kA + y * y, 2.5);
}
const double kYStar = std::sqrt(std::pow(kA * kA * kL0, 2.0 / 3.0) - kA * kA);
const double kPLim = force(kYStar);

/// One unknown, the apex deflection w; load q = P_ref downward.
class VonMisesTruss final : public StaticSystem {
 public:
  explicit VonMisesTruss(double p_ref) : p_ref_(p_ref) {
    k_.resize(1, 1);
    k_.insert(0, 0) = 1.0;
    k_.makeCompressed();
  }
  int num_equations() const override { return 1; }
  void set_load_factor(double) override {}
  void evaluate(double lambda, VecX& r, VecX& q, bool tangent) override {
    r.resize(1);
    q.resize(1);
    q[0] = p_ref_;
    r[0] = force(kH - w_) - lambda * p_ref_;
    if (tangent) k_.coeffRef(0, 0) = -force_dy(kH - w_);  // ∂r/∂w = −dP/dy
  }
  const SparseMatrix& tangent() const override { return k_; }
  void apply_increment(const VecX& du) override { w_ += du[0]; }
  void commit() override { committed_ = w_; }
  void revert() override { w_ = committed_; }
  double w() const { return w_; }

 private:
  double p_ref_;
  double w_ = 0, committed_ = 0;
  SparseMatrix k_;
};

}  // namespace

TEST(ArcLength, FollowsTheSnapThroughOfAShallowTwoBarTruss) {
  VonMisesTruss truss(kPLim);  // λ = 1 at the limit load
  ArcLengthOptions o;
  o.final_load_factor = 1.5;  // above the limit load: reached only on the inverted branch (w > 2h)
  o.initial_increment = 0.05;
  o.max_steps = 400;
  o.max_growth = 1.0;  // constant Δl: the extremes are sampled at a known spacing
  o.tol_residual = 1e-10;
  o.tol_energy = 1e-20;
  std::vector<double> lambda, w;
  const StaticResult res = solve_arc_length(truss, o, [&](const StepRecord& s) {
    lambda.push_back(s.load_factor);
    w.push_back(truss.w());
  });
  ASSERT_GE(lambda.size(), 5u);
  EXPECT_GE(res.load_factor, o.final_load_factor);

  // Every converged point lies on the analytic curve: |P(y_k)/P_lim − λ_k| at most the
  // Newton tolerance (relative residual 1e-10 of max(|λ q|, |q|) = P_lim) times a few.
  double off = 0;
  for (std::size_t k = 0; k < lambda.size(); ++k)
    off = std::max(off, std::abs(force(kH - w[k]) / kPLim - lambda[k]));
  EXPECT_TRUE(
      fsi::testing::report_at_most("arc length: von Mises truss", "max |P(w_k)/P_lim − λ_k|", off, 1e-9));

  // The path passes the limit point, the zero-force state and the lower limit point, and ends
  // inverted: w beyond 2h.
  EXPECT_GT(w.back(), 2 * kH);
  // Extremes of λ on the primary branch (y > 0) and on the way down (0 > y > −h).
  std::size_t kmax = 0, kmin = 0;
  for (std::size_t k = 0; k < lambda.size(); ++k) {
    if (w[k] < kH && lambda[k] > lambda[kmax]) kmax = k;
    if (w[k] > kH && w[k] < 2 * kH && lambda[k] < lambda[kmin]) kmin = k;
  }
  ASSERT_LT(kmax, kmin);
  ASSERT_GT(kmax, 0u);
  ASSERT_LT(kmin + 1, lambda.size());
  // The sampled extremes fall short of ±1 by at most the curvature term of the nearest sample:
  // λ(y) = ±(1 − c (y ∓ y*)²/2 + O(Δy³)), c = |P''(y*)|/P_lim, and the extremum lies between the
  // neighbours of the best sample, so its distance is at most half the larger spacing Δy.
  // 1.5: the cubic remainder over a step of Δy/2 ≤ 0.1 y* (checked below).
  const double c = std::abs(force_dyy(kYStar)) / kPLim;
  const auto gap = [&](std::size_t k) {
    return std::max(std::abs(w[k + 1] - w[k]), std::abs(w[k] - w[k - 1]));
  };
  const double dy_max = gap(kmax), dy_min = gap(kmin);
  // The quadratic model above needs steps small against y* (relative cubic term ≤ 0.1 · 1/3).
  EXPECT_LE(dy_max, 0.2 * kYStar);
  EXPECT_LE(dy_min, 0.2 * kYStar);
  // No sample beyond the exact extremes, up to the equilibrium tolerance of the points (1e-9 above).
  EXPECT_LE(lambda[kmax], 1.0 + 1e-9);
  EXPECT_GE(lambda[kmin], -1.0 - 1e-9);
  EXPECT_TRUE(fsi::testing::report_at_most("arc length: von Mises truss", "1 − max λ (limit load P_lim)",
                                           1.0 - lambda[kmax], 1.5 * 0.5 * c * std::pow(dy_max / 2, 2)));
  EXPECT_TRUE(fsi::testing::report_at_most("arc length: von Mises truss", "1 + min λ (lower limit −P_lim)",
                                           1.0 + lambda[kmin], 1.5 * 0.5 * c * std::pow(dy_min / 2, 2)));
  // Where: the upper limit at w = h − y*, the lower at h + y*.
  EXPECT_LE(std::abs(w[kmax] - (kH - kYStar)), dy_max);
  EXPECT_LE(std::abs(w[kmin] - (kH + kYStar)), dy_min);
}
