// Verification of coupling/acceleration: the convergence measures, constant
// relaxation, and Aitken's factors on the scripted residual sequence whose
// factors follow by hand from Küttler & Wall (2008)'s update formula.
#include "coupling/acceleration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::coupling;
constexpr double kEps = std::numeric_limits<double>::epsilon();

VecX scalar(double v) {
  return VecX::Constant(1, v);
}

TEST(ConvergenceMeasure, AbsoluteOrRelative) {
  const ConvergenceMeasure both{1e-6, 1e-3};
  EXPECT_TRUE(both.satisfied(1e-6, 0.0));    // absolute met
  EXPECT_TRUE(both.satisfied(0.5, 1000.0));  // relative met: 0.5 <= 1e-3 * 1000
  EXPECT_FALSE(both.satisfied(0.5, 100.0));  // neither
  const ConvergenceMeasure rel{0.0, 1e-3};
  EXPECT_FALSE(rel.satisfied(1e-300, 0.0));  // relative alone never holds at a zero output with r > 0
  EXPECT_TRUE(rel.satisfied(0.0, 0.0));
  EXPECT_THROW((ConvergenceMeasure{0.0, 0.0}.validate()), InputError);
  EXPECT_THROW((ConvergenceMeasure{-1.0, 1e-3}.validate()), InputError);
  EXPECT_THROW((ConvergenceMeasure{1e-3, std::nan("")}.validate()), InputError);
}

TEST(ConstantRelaxation, StepIsOmegaTimesResidualAndFlagsConvergence) {
  ConstantRelaxation c(0.25, {1e-8, 0.0});
  c.begin_step();
  const VecX x = (VecX(2) << 1.0, 2.0).finished(), xt = (VecX(2) << 3.0, 0.0).finished();
  const VecX next = c.accelerate(x, xt);
  EXPECT_EQ(next, x + 0.25 * (xt - x));  // exact: one multiply-add per entry on representable values
  EXPECT_FALSE(c.converged());
  EXPECT_DOUBLE_EQ(c.residual_norm(), std::sqrt(8.0));
  c.accelerate(xt, xt);
  EXPECT_TRUE(c.converged());
  EXPECT_EQ(c.iterations(), 2);
  c.end_step();
  EXPECT_THROW(c.accelerate(x, xt), std::logic_error);  // outside a step
  c.begin_step();
  VecX bad = xt;
  bad(1) = std::nan("");
  EXPECT_THROW(c.accelerate(x, bad), NumericalError);
  EXPECT_THROW(ConstantRelaxation(0.0, {1e-8, 0.0}), InputError);
}

TEST(AitkenRelaxation, FactorsOnTheScriptedSequence) {
  // x held at 10 while the solver returns 10.5, 10.2, 10.1: residuals
  // r0 = 0.5, r1 = 0.2, r2 = 0.1. The update in one dimension,
  // ω_k = −ω_{k−1} r_{k−1}(r_k − r_{k−1})/(r_k − r_{k−1})², gives
  //   ω0 = ω_max,  ω1 = −ω0·0.5·(−0.3)/0.09 = (5/3) ω_max,
  //   ω2 = −ω1·0.2·(−0.1)/0.01 = 2 ω1 = (10/3) ω_max,
  // and the next step starts from sign(ω2)·min(ω_max, |ω2|) = ω_max.
  const double omega_max = 0.4;
  AitkenRelaxation a(omega_max, {1e-12, 0.0});
  a.begin_step();
  const double outputs[] = {10.5, 10.2, 10.1};
  const double expected[] = {omega_max, 5.0 / 3.0 * omega_max, 10.0 / 3.0 * omega_max};
  double worst = 0.0;
  for (int k = 0; k < 3; ++k) {
    const VecX next = a.accelerate(scalar(10.0), scalar(outputs[k]));
    worst = std::max(worst, std::abs(a.omega() - expected[k]) / expected[k]);
    // x + ω r with |x| = 10: a few ulps of 10.
    EXPECT_NEAR(next(0), 10.0 + expected[k] * (outputs[k] - 10.0), 1e-14);
  }
  a.end_step();
  // A handful of roundings on O(1) numbers (0.3/0.09 is not exact in binary).
  EXPECT_TRUE(fsi::testing::report_at_most("aitken: factors on the scripted sequence 0.5, 0.2, 0.1",
                                           "max rel. error", worst, 16 * kEps));
  a.begin_step();
  a.accelerate(scalar(10.0), scalar(10.5));
  EXPECT_DOUBLE_EQ(a.omega(), omega_max);  // reset: min(ω_max, 10/3 ω_max)
  a.end_step();
}

TEST(AitkenRelaxation, ResetKeepsTheSignAndBoundsTheMagnitude) {
  // r0 = 1, r1 = 3: ω1 = −ω0·1·2/4 = −ω0/2 (negative); the next step starts at −ω0/2.
  AitkenRelaxation a(0.5, {1e-12, 0.0});
  a.begin_step();
  a.accelerate(scalar(0.0), scalar(1.0));
  a.accelerate(scalar(0.0), scalar(3.0));
  EXPECT_DOUBLE_EQ(a.omega(), -0.25);
  a.end_step();
  a.begin_step();
  a.accelerate(scalar(0.0), scalar(1.0));
  EXPECT_DOUBLE_EQ(a.omega(), -0.25);
  a.end_step();
}

TEST(AitkenRelaxation, SolvesALinearScalarFixedPointInTwoUpdates) {
  // x̃ = 3 − 2x (root 1; plain iteration diverges, |slope| = 2). Aitken's
  // secant step is exact for a linear map: the second update lands on the root.
  AitkenRelaxation a(0.3, {1e-13, 0.0});
  a.begin_step();
  VecX x = scalar(0.0);
  int k = 0;
  for (; k < 10; ++k) {
    const VecX next = a.accelerate(x, scalar(3.0 - 2.0 * x(0)));
    if (a.converged()) break;
    x = next;
  }
  a.end_step();
  EXPECT_EQ(k, 2);  // evaluations at x0, x1 and the converged x2
  EXPECT_NEAR(x(0), 1.0, 4 * kEps);
}

TEST(Accelerators, FactoryNamesTheAllowedValues) {
  EXPECT_NE(make_accelerator("aitken", 0.5, {1e-6, 0.0}), nullptr);
  EXPECT_NE(make_accelerator("iqn_ils", 0.1, {1e-6, 0.0}), nullptr);
  try {
    make_accelerator("broyden", 0.5, {1e-6, 0.0});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: constant, aitken, iqn_ils"), std::string::npos);
  }
}

}  // namespace
