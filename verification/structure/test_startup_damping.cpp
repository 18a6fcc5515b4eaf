// Verification of the start-up damping schedule (structure/startup_damping.hpp) and of
// HHT-α with a Rayleigh coefficient that changes from step to step
// (HhtIntegrator::set_rayleigh_damping), on a single-degree-of-freedom oscillator whose
// answers the integrator did not produce: the exact damped free vibration, an RK4
// reference of the scheduled equation, and the analytic periodic forced response.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "structure/hht.hpp"
#include "structure/startup_damping.hpp"
#include "support/report.hpp"

namespace fsi::structure {
namespace {

constexpr double kPi = std::numbers::pi;

// m ẍ + C_R ẋ + k x = f(t) with m = 1 (C_R from the integrator's Rayleigh coefficients).
class Oscillator : public DynamicProblem {
 public:
  double k = 1.0;
  std::function<double(double)> force = [](double) { return 0.0; };
  int num_unknowns() const override { return 1; }
  void evaluate(const VecX& q, const VecX&, const VecX& a, double t, bool tangents,
                DynamicEvaluation& out) override {
    out.static_residual = VecX::Constant(1, k * q[0] - force(t));
    out.inertia_force = a;
    if (tangents) {
      out.stiffness = SparseMatrix(1, 1);
      out.stiffness.insert(0, 0) = k;
      out.mass = SparseMatrix(1, 1);
      out.mass.insert(0, 0) = 1.0;
      out.gyroscopic = SparseMatrix();
    }
  }
};

// (x, v) at t1 by classical RK4 for ẍ = f(t) − c(t) ẋ − k x.
std::pair<double, double> rk4(const std::function<double(double)>& c, const std::function<double(double)>& f,
                              double k, double t1, int steps) {
  const double h = t1 / steps;
  double x = 0.0, v = 0.0, t = 0.0;
  const auto acc = [&](double tt, double xx, double vv) { return f(tt) - c(tt) * vv - k * xx; };
  for (int i = 0; i < steps; ++i) {
    const double k1x = v, k1v = acc(t, x, v);
    const double k2x = v + h / 2 * k1v, k2v = acc(t + h / 2, x + h / 2 * k1x, v + h / 2 * k1v);
    const double k3x = v + h / 2 * k2v, k3v = acc(t + h / 2, x + h / 2 * k2x, v + h / 2 * k2v);
    const double k4x = v + h * k3v, k4v = acc(t + h, x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
  }
  return {x, v};
}

// HHT from x = x0, v = 0 to t1 in `steps` steps, C_R = c(t_{n+1}) set before each step
// (the protocol of the coupled driver).
std::pair<double, double> hht_run(Oscillator& p, const std::function<double(double)>& c, double alpha,
                                  double x0, double t1, int steps) {
  HhtOptions o;
  o.alpha = alpha;
  o.rayleigh_mass = c(0.0);
  HhtIntegrator hht(p, o);
  hht.initialize(0.0, VecX::Constant(1, x0), VecX::Zero(1));
  const double h = t1 / steps;
  for (int i = 1; i <= steps; ++i) {
    hht.set_rayleigh_damping(c(i * h), 0.0);
    hht.solve_step(h);
    hht.commit();
  }
  return {hht.committed().q[0], hht.committed().v[0]};
}

}  // namespace

TEST(StartupDamping, FactorIsHeldThenRemovedWithZeroSlopeAtBothEnds) {
  StartupDamping d;
  d.ratio = 0.3;
  d.frequency_hz = 2.0;
  d.hold = 1.0;
  d.ramp = 4.0;
  EXPECT_EQ(d.factor(-1.0), 1.0);
  EXPECT_EQ(d.factor(1.0), 1.0);
  EXPECT_NEAR(d.factor(3.0), 0.5, 1e-15);  // cos(π/2) = 0 to round-off
  EXPECT_EQ(d.factor(5.0), 0.0);
  EXPECT_EQ(d.factor(50.0), 0.0);
  EXPECT_DOUBLE_EQ(d.end_time(), 5.0);
  EXPECT_NEAR(d.mass_coefficient(0.5), 4.0 * kPi * 0.3 * 2.0, 1e-14);
  double last = 1.0;
  for (int i = 0; i <= 1000; ++i) {
    const double s = d.factor(1.0 + 4.0 * i / 1000.0);
    EXPECT_LE(s, last);  // non-increasing
    last = s;
  }
  // Zero slope at both ends: the departure from 1 (and from 0) is quadratic in the
  // distance δ, so halving δ divides it by 4 (by 4 − O(δ²): 0.1 % at δ = 0.01 t_r).
  for (double end : {1.0, 5.0}) {
    const double sign = end == 1.0 ? 1.0 : -1.0, target = end == 1.0 ? 1.0 : 0.0;
    const double e1 = std::abs(d.factor(end + sign * 0.04) - target),
                 e2 = std::abs(d.factor(end + sign * 0.02) - target);
    EXPECT_NEAR(e1 / e2, 4.0, 0.01);
  }
  StartupDamping none;
  EXPECT_FALSE(none.active());
  EXPECT_EQ(none.mass_coefficient(0.0), 0.0);
  none.validate();  // the default (no damping) is valid
}

TEST(StartupDamping, BadInputIsNamed) {
  const auto throws = [](StartupDamping d, const char* what) {
    try {
      d.validate();
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  StartupDamping d;
  d.ratio = -0.1;
  d.frequency_hz = 1.0;
  throws(d, "ratio");
  d.ratio = 0.2;
  d.hold = std::nan("");
  throws(d, "hold and ramp");
  d.hold = 1.0;
  d.ramp = -1.0;
  throws(d, "hold and ramp");
  d.ramp = 1.0;
  d.frequency_hz = 0.0;
  throws(d, "reference frequency");
  HhtOptions o;
  Oscillator p;
  HhtIntegrator hht(p, o);
  EXPECT_THROW(hht.set_rayleigh_damping(-1.0, 0.0), InputError);
  EXPECT_THROW(hht.set_rayleigh_damping(0.0, std::numeric_limits<double>::infinity()), InputError);
}

// Held damping gives the mode at f_ref the ratio ζ_a: the exact damped free vibration
// x = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t).
TEST(StartupDamping, ModeAtTheReferenceFrequencyGetsTheRatio) {
  StartupDamping d;
  d.ratio = 0.2;
  d.frequency_hz = 1.5;
  d.hold = 1e9;
  const double w = 2.0 * kPi * d.frequency_hz, z = d.ratio, wd = w * std::sqrt(1.0 - z * z), t1 = 2.0;
  Oscillator p;
  p.k = w * w;
  const auto [x, v] = hht_run(
      p, [&](double t) { return d.mass_coefficient(t); }, 0.0, 1.0, t1, 4000);
  const double exact = std::exp(-z * w * t1) * (std::cos(wd * t1) + z * w / wd * std::sin(wd * t1));
  // Trapezoidal rule, h = 5e-4 s: phase error ~ (ωh)²/12 ω t ≈ 1e-5 of the amplitude,
  // well below the 1e-3 that a wrong ratio (e.g. ζ_a/2: e^{ζωt/2} ≈ 3x off) would miss by.
  EXPECT_NEAR(x, exact, 1e-4);
}

// A coefficient set before each step keeps HHT second order (the damping force of
// every time level is C_R(t) v(t)); the RK4 reference uses the same c(t).
TEST(StartupDamping, TimeVaryingRayleighCoefficientKeepsSecondOrder) {
  StartupDamping d;
  d.ratio = 0.3;
  d.frequency_hz = 1.0;
  d.hold = 0.5;
  d.ramp = 1.5;
  const double w = 2.0 * kPi, T = 3.0;
  const auto c = [&](double t) { return d.mass_coefficient(t) + 0.05; };
  const auto f = [](double t) { return std::cos(1.7 * t); };
  Oscillator p;
  p.k = w * w;
  p.force = f;
  // RK4 with h = 1e-4 s: error ~ (ωh)⁴ ~ 1e-13 (the schedule's second derivative jumps
  // at its ends: one step's O(h³) local error there, 1e-12), far below the HHT errors.
  const auto ref = rk4(c, f, p.k, T, 30000);
  for (double alpha : {0.0, -0.1}) {
    std::vector<double> err;
    for (int steps : {150, 300, 600, 1200, 2400}) {
      Oscillator q = p;
      const auto [x, v] = hht_run(q, c, alpha, 0.0, T, steps);
      err.push_back(std::hypot(x - ref.first, (v - ref.second) / w));
    }
    double worst = 1e300;
    for (std::size_t i = 1; i < err.size(); ++i) worst = std::min(worst, std::log2(err[i - 1] / err[i]));
    // Design order 2; margin 0.1 as in MFEM's convergence tests.
    EXPECT_TRUE(
        fsi::testing::report_at_least(fmt::format("startup damping: time-varying a0, alpha = {:.2f}", alpha),
                                      "min observed order", worst, 1.9));
  }
}

// The point of the schedule: a lightly damped oscillator forced above its resonance
// (r = Ω/ω₁ = 1.8, ζ = 0.04: the single-mode picture of the highly flexible wing at
// kG 4.8, validation/heathcote/fsi_plunge.md) started from rest. Its free response,
// measured against the analytic periodic solution x_p = Re(X e^{iΩt}), still has
// e^{−ζω₁t} = 38 % of its initial size after 7 forcing periods; with ζ_a = 0.3 at ω₁
// held for one period and removed over six it is far smaller, as the RK4 reference of
// the same equation says.
TEST(StartupDamping, ShortensTheStartUpTransientOfALightlyDampedForcedOscillator) {
  const double W = 2.0 * kPi, r = 1.8, w1 = W / r, zeta = 0.04, periods = 7.0;
  StartupDamping d;
  d.ratio = 0.3;
  d.frequency_hz = w1 / (2.0 * kPi);
  d.hold = 1.0;
  d.ramp = 6.0;
  const auto f = [&](double t) { return W * W * std::cos(W * t); };  // base excitation −z̈_r
  const std::complex<double> X = W * W / std::complex<double>(w1 * w1 - W * W, 2.0 * zeta * w1 * W);
  const auto free_part = [&](double x, double v, double t) {
    const std::complex<double> e = X * std::exp(std::complex<double>(0.0, W * t));
    const double xp = e.real(), vp = (std::complex<double>(0.0, W) * e).real();
    return std::hypot(x - xp, (v - vp) / w1) / std::abs(X);
  };
  Oscillator p;
  p.k = w1 * w1;
  p.force = f;
  const auto c_rest = [&](double) { return 2.0 * zeta * w1; };
  const auto c_damped = [&](double t) { return 2.0 * zeta * w1 + d.mass_coefficient(t); };
  const int steps = 7 * 200;  // 200 steps per forcing period: the HHT error well below the free part measured
  const auto rest = hht_run(p, c_rest, -0.05, 0.0, periods, steps);
  const auto damped = hht_run(p, c_damped, -0.05, 0.0, periods, steps);
  const auto ref = rk4(c_damped, f, p.k, periods, 70000);
  const double e_rest = free_part(rest.first, rest.second, periods),
               e_damped = free_part(damped.first, damped.second, periods),
               e_ref = free_part(ref.first, ref.second, periods);
  // From rest the free part is e^{−ζω₁t} of the forced amplitude exactly (the start
  // x = v = 0 makes it −x_p(0), −v_p(0)); HHT-α's own damping at ω₁h = 0.017 and
  // α = −0.05 is ~1e-6 per step: 0.2 % over the run.
  EXPECT_NEAR(e_rest, std::exp(-zeta * w1 * periods), 0.01);
  // HHT against RK4 on the scheduled equation: second-order phase error at 200 steps
  // per period, ~(Ωh)²/12 Ωt ≈ 3e-3 of the forced amplitude over 7 periods.
  EXPECT_NEAR(e_damped, e_ref, 5e-3);
  EXPECT_TRUE(fsi::testing::report_at_most("startup damping: free response left after 7 periods (RK4)",
                                           "fraction of the forced amplitude", e_ref, 0.1 * e_rest));
}

}  // namespace fsi::structure
