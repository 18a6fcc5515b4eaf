// Verification of fluid/reconstruction (van Leer 1979 κ-scheme; van Albada
// et al. 1982 limiter in the Anderson-Thomas-van Leer form): exact on linear
// data, measured second order on smooth data, no new extrema at steps or on
// random data.
#include "fluid/reconstruction.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kKappas[] = {-1.0, 0.0, 1.0 / 3.0, 0.5};

Vec5 values(double x) {
  // Five different smooth periodic profiles, one per primitive variable.
  const double t = 2.0 * std::numbers::pi * x;
  Vec5 v;
  v << 1.0 + 0.5 * std::sin(t), std::cos(t), 0.3 * std::sin(2 * t + 1.0), std::sin(t) * std::cos(t),
      2.0 + std::cos(3 * t);
  return v;
}

// Max error of q_L and q_R at every face of a periodic grid of n points
// x_j = (j + ½)/n against the exact point values at the faces.
double face_error(int n, const MusclOptions& o) {
  auto q = [&](int j) { return values((((j % n) + n) % n + 0.5) / n); };
  double e = 0.0;
  for (int i = 0; i < n; ++i) {
    const FaceStates f = muscl_face_states(q(i - 1), q(i), q(i + 1), q(i + 2), o);
    const Vec5 exact = values(static_cast<double>(i + 1) / n);
    e = std::max({e, (f.left - exact).cwiseAbs().maxCoeff(), (f.right - exact).cwiseAbs().maxCoeff()});
  }
  return e;
}

TEST(Reconstruction, ExactOnLinearData) {
  double worst = 0.0;
  Vec5 a, b;
  a << 7.1e5, 1.0, -0.3, 0.2, 1.0;
  b << -3.0e2, 0.05, 0.01, -0.02, 1e-3;
  for (double kappa : kKappas) {
    for (Limiter lim : {Limiter::van_albada, Limiter::none}) {
      MusclOptions o;
      o.kappa = kappa;
      o.limiter = lim;
      for (int i = -3; i < 4; ++i) {
        auto q = [&](int j) { return Vec5(a + j * b); };
        const FaceStates f = muscl_face_states(q(i - 1), q(i), q(i + 1), q(i + 2), o);
        const Vec5 exact = a + (i + 0.5) * b;
        const Vec5 scale = a.cwiseAbs() + 4 * b.cwiseAbs();
        worst = std::max(worst, (f.left - exact).cwiseQuotient(scale).cwiseAbs().maxCoeff());
        worst = std::max(worst, (f.right - exact).cwiseQuotient(scale).cwiseAbs().maxCoeff());
      }
    }
  }
  // s = (2Δ² + ε)/(2Δ² + ε) = 1 up to one rounding; the rest is a few ulps of
  // the largest value involved.
  EXPECT_TRUE(fsi::testing::report_at_most("reconstruction: linear data reproduced", "max rel. error", worst,
                                           10 * kEps));
}

TEST(Reconstruction, SecondOrderOnSmoothData) {
  for (double kappa : kKappas) {
    for (Limiter lim : {Limiter::van_albada, Limiter::none}) {
      MusclOptions o;
      o.kappa = kappa;
      o.limiter = lim;
      const double e1 = face_error(128, o), e2 = face_error(256, o);
      const double rate = std::log2(e1 / e2);
      const std::string name = fmt::format("reconstruction: order on smooth data, kappa = {:.3g}, {}", kappa,
                                           lim == Limiter::none ? "unlimited" : "van Albada");
      // Design order 2 (3 for κ = ½ on point values when unlimited); the
      // limiter degrades it only near extrema, where the slopes are O(h) and
      // the error stays O(h²). Margin 0.1 as in MFEM's rate checks.
      EXPECT_TRUE(fsi::testing::report_at_least(name, "observed order (L_inf, N = 128 -> 256)", rate, 1.9));
    }
  }
  MusclOptions o;
  o.limiter = Limiter::first_order;
  const double rate = std::log2(face_error(128, o) / face_error(256, o));
  // First order must really be first order: 1 ± 0.1.
  EXPECT_NEAR(rate, 1.0, 0.1);
}

// Largest excursion of the face values beyond [q_i, q_i+1], per variable and
// absolute, over steps and random data, for the limiter's ε of a face of width h.
Vec5 overshoot(double kappa, double h) {
  Vec5 worst = Vec5::Zero();
  std::mt19937 g(41);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  MusclOptions o;
  o.kappa = kappa;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Vec5> q(8);
    for (int j = 0; j < 8; ++j) {
      if (trial < 100) {  // steps of several heights at several positions
        const double hs = std::pow(10.0, trial % 7 - 3) * (trial % 2 ? 1 : -1);
        q[j] = Vec5::Constant(j < 2 + trial % 5 ? 0.0 : hs);
      } else {  // random data, including extrema with |Δ₋| ≪ |Δ₊|
        for (int k = 0; k < 5; ++k) q[j][k] = r(g) * std::pow(10.0, k - 2);
      }
    }
    for (int i = 1; i + 2 < 8; ++i) {
      const FaceStates f = muscl_face_states(q[i - 1], q[i], q[i + 1], q[i + 2], o, h);
      const Vec5 lo = q[i].cwiseMin(q[i + 1]), hi = q[i].cwiseMax(q[i + 1]);
      const Vec5 span = (hi - lo).cwiseMax(Vec5::Constant(1e-300));
      for (const Vec5& v : {f.left, f.right}) {
        const Vec5 over = (v - hi).cwiseMax(lo - v).cwiseMax(Vec5::Zero());
        // ε = 0: relative to the jump (exactly bounded); ε > 0: absolute
        worst = worst.cwiseMax(h > 0.0 ? over : over.cwiseQuotient(span));
      }
    }
  }
  return worst;
}

TEST(Reconstruction, NoNewExtremaAtStepsAndOnRandomData) {
  double worst = 0.0;
  for (double kappa : kKappas) worst = std::max(worst, overshoot(kappa, 0.0).maxCoeff());
  // ε = 0: exactly bounded in exact arithmetic; rounding of q_i + δ may overshoot
  // by an ulp of |q_i|, which for the random data is ≤ 1e4 ε of the span.
  EXPECT_TRUE(fsi::testing::report_at_most("reconstruction: face values within [q_i, q_i+1] (eps = 0)",
                                           "max overshoot / jump", worst, 1e-12));
  // ε = (K h)³σ² > 0: where s > 0 against a slope Δ of the other sign, s|Δ| ≤
  // ε|Δ|/(Δ² + ε) ≤ √ε/2, so the face value leaves the interval by at most
  // (1 + |κ|)/4 · √ε/2 (reconstruction.hpp: no new extrema beyond O(√ε)).
  const double h = 0.05;
  MusclOptions o;
  double ratio = 0.0;
  for (double kappa : kKappas) {
    const Vec5 bound = (1.0 + std::abs(kappa)) / 8.0 * limiter_epsilon(o, h).cwiseSqrt();
    ratio = std::max(ratio, overshoot(kappa, h).cwiseQuotient(bound).maxCoeff());
  }
  EXPECT_TRUE(fsi::testing::report_at_most("reconstruction: overshoot with eps = (K h)^3",
                                           "max overshoot / ((1+|kappa|) sqrt(eps)/8)", ratio, 1.0));
}

TEST(Reconstruction, OptionsAndFactor) {
  MusclOptions o;
  o.kappa = 1.5;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.limiter_scale[2] = -1.0;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.limiter_k = -1.0;
  EXPECT_THROW(validate(o), InputError);
  // ε = 0: s is 1 for equal slopes, 0 for opposite or zero slopes, symmetric.
  EXPECT_EQ(van_albada_factor(2.0, 2.0, 0.0), 1.0);
  EXPECT_EQ(van_albada_factor(2.0, -1.0, 0.0), 0.0);
  EXPECT_EQ(van_albada_factor(0.0, 1.0, 0.0), 0.0);
  EXPECT_EQ(van_albada_factor(0.0, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(van_albada_factor(1.0, 3.0, 0.0), 0.6);  // 2·3/(1 + 9)
  EXPECT_DOUBLE_EQ(van_albada_factor(3.0, 1.0, 0.0), 0.6);
  // ε > 0: slopes far below √ε are left alone whatever their signs (s ≈ 1), so s
  // does not flip between 0 and 1 on noise in flat regions; the flat side of a
  // step gets s = ε/(Δ² + ε).
  EXPECT_NEAR(van_albada_factor(1e-9, -1e-9, 1e-12), 1.0, 1e-5);
  EXPECT_NEAR(van_albada_factor(1e-9, 1e-9, 1e-12), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(van_albada_factor(0.0, 1e-3, 1e-12), 1e-12 / (1e-6 + 1e-12));
  EXPECT_EQ(van_albada_factor(1.0, -1.0, 1e-12), 0.0);  // an extremum far above √ε: first order
  // ε = (K h)³ σ²
  o = {};
  o.limiter_k = 2.0;
  o.limiter_scale << 3.0, 1.0, 1.0, 1.0, 0.5;
  const Vec5 eps = limiter_epsilon(o, 0.1);
  EXPECT_DOUBLE_EQ(eps[0], 0.008 * 9.0);
  EXPECT_DOUBLE_EQ(eps[4], 0.008 * 0.25);
  o = {};
  o.limiter = Limiter::first_order;
  const FaceStates f =
      muscl_face_states(Vec5::Constant(0), Vec5::Constant(1), Vec5::Constant(3), Vec5::Constant(4), o);
  EXPECT_EQ(f.left, Vec5::Constant(1));
  EXPECT_EQ(f.right, Vec5::Constant(3));
}

}  // namespace
