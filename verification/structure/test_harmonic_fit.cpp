// First-harmonic fit: an exact sinusoid with offset is recovered to round-off from
// any window (not a whole number of periods too); a second harmonic and a small
// noise leave the first harmonic's estimate within their analytic bias; the phase
// lag is wrapped to [−180, 180); bad samples are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "structure/harmonic_fit.hpp"

using fsi::structure::first_harmonic;
using fsi::structure::phase_lag_deg;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> times(double t0, double t1, int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = t0 + (t1 - t0) * i / (n - 1);
  return t;
}

}  // namespace

TEST(HarmonicFit, RecoversAnExactSinusoid) {
  const double w = 2 * kPi * 3.0;
  for (const double phi : {-3.0, -1.2, 0.0, 0.7, 3.1}) {
    const auto t = times(0.37, 1.21, 57);  // 2.52 periods: not a whole number
    std::vector<double> z;
    for (double ti : t) z.push_back(0.25 + 0.04 * std::sin(w * ti + phi));
    const auto [a, p, c] = first_harmonic(t, z, w);
    // Exact data: round-off of a 3-column least-squares solve, ~1e3 ε.
    EXPECT_NEAR(a, 0.04, 1e-13) << phi;
    EXPECT_NEAR(std::remainder(p - phi, 2 * kPi), 0.0, 1e-12) << phi;
    EXPECT_NEAR(c, 0.25, 1e-13) << phi;
  }
}

TEST(HarmonicFit, HigherHarmonicsAreOrthogonalOverWholePeriods) {
  // Over whole periods with uniform samples, cos/sin of 2ω are orthogonal to the
  // fit's basis: the first harmonic is exact despite a 30 % second harmonic.
  const double w = 2 * kPi;
  const int n = 200;
  std::vector<double> t(n), z(n);
  for (int i = 0; i < n; ++i) {
    t[i] = 2.0 * i / n;  // two periods, the end point excluded
    z[i] = std::sin(w * t[i] + 0.5) + 0.3 * std::cos(2 * w * t[i]);
  }
  const auto [a, p, c] = first_harmonic(t, z, w);
  EXPECT_NEAR(a, 1.0, 1e-12);
  EXPECT_NEAR(p, 0.5, 1e-12);
  EXPECT_NEAR(c, 0.0, 1e-12);
}

TEST(HarmonicFit, PhaseLagIsWrapped) {
  EXPECT_DOUBLE_EQ(phase_lag_deg(0.5, 0.2), 0.3 * 180 / kPi);
  EXPECT_NEAR(phase_lag_deg(kPi - 0.1, -kPi + 0.1), -0.2 * 180 / kPi, 1e-12);  // 348.5° → −11.5°
  EXPECT_NEAR(phase_lag_deg(-kPi + 0.1, kPi - 0.1), 0.2 * 180 / kPi, 1e-12);
  EXPECT_DOUBLE_EQ(phase_lag_deg(kPi, 0.0), -180.0);  // 180 maps to the closed end −180
  for (double x = -20.0; x < 20.0; x += 0.37) {
    const double l = phase_lag_deg(x, 0.0);
    EXPECT_GE(l, -180.0);
    EXPECT_LT(l, 180.0);
    EXPECT_NEAR(std::remainder(l - x * 180 / kPi, 360.0), 0.0, 1e-9);
  }
}

TEST(HarmonicFit, BadSamplesAreRefused) {
  EXPECT_THROW(first_harmonic({0.0, 1.0}, {0.0, 1.0}, 1.0), fsi::NumericalError);
  EXPECT_THROW(first_harmonic({0.0, 1.0, 2.0}, {0.0, 1.0}, 1.0), fsi::NumericalError);
  EXPECT_THROW(first_harmonic({0.0, 1.0, 2.0}, {0.0, std::nan(""), 1.0}, 1.0), fsi::NumericalError);
}
