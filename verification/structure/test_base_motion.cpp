// Prescribed support motion (seed eqs. 24-26): derivatives of the laws against
// finite differences of the displacement laws, exact rigid-point kinematics against
// finite differences of the rigid position, and the seed's linear a_m against the
// exact rigid acceleration.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "structure/base_motion.hpp"
#include "support/report.hpp"

namespace fsi::structure {
namespace {

// 4th-order central differences of a vector function of time.
template <typename F>
Vec3 fd1(F f, double t, double h) {
  return (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h);
}
template <typename F>
Vec3 fd2(F f, double t, double h) {
  return (-f(t + 2 * h) + 16 * f(t + h) - 30 * f(t) + 16 * f(t - h) - f(t - 2 * h)) / (12 * h * h);
}

const double kOmega = 2 * std::numbers::pi * 1.738;  // Heathcote kG = 1.82 at U = 0.3 m/s

TEST(BaseMotion, PlungeDerivativesMatchFiniteDifferences) {
  const PlungeMotion m(0.0175, kOmega, 0.3, Vec3(0, 0.2, 1.0));
  double worst = 0.0;
  for (double t : {0.0, 0.1, 0.37, 1.2}) {
    auto u = [&](double s) { return m.displacement(s); };
    auto v = [&](double s) { return m.velocity(s); };
    const double h = 1e-3;  // 4th order: error ~ h⁴ ω⁵ z0 ≈ 1e-12·1.6e5·0.0175
    worst = std::max(worst, (fd1(u, t, h) - m.velocity(t)).norm() / (kOmega * 0.0175));
    worst = std::max(worst, (fd1(v, t, h) - m.acceleration(t)).norm() / (kOmega * kOmega * 0.0175));
    worst = std::max(worst, (fd2(u, t, h) - m.acceleration(t)).norm() / (kOmega * kOmega * 0.0175));
  }
  EXPECT_NEAR(m.displacement(0.0).norm(), 0.0175 * std::sin(0.3), 1e-15);
  // Truncation (ωh)⁴/30 ≈ 5e-12 plus round-off 1e-16/(ωh)² ≈ 1e-9 for the second derivative.
  EXPECT_TRUE(fsi::testing::report_at_most("base motion: plunge derivatives vs FD", "max relative error",
                                           worst, 1e-8));
}

// The start ramp: u = r(t) s(t) with the quintic smoothstep r over T_r. Inside the ramp
// the analytic velocity and acceleration against 4th-order differences, with the order
// shown (halving h divides the error by ~16); at t = 0 and T_r, where only r, r', r''
// are continuous, the velocity and the acceleration are continuous (their one-sided
// values at ±1e-9 s agree to O(1e-9 ω) relative); before 0 the support rests, after T_r
// the law is the unramped one exactly.
TEST(BaseMotion, RampedPlungeIsSmoothAndBecomesThePlainLaw) {
  const double tr = 0.5;
  const PlungeMotion m(0.0175, kOmega, 0.3, Vec3(0, 0.2, 1.0), tr),
      plain(0.0175, kOmega, 0.3, Vec3(0, 0.2, 1.0));
  auto u = [&](double s) { return m.displacement(s); };
  auto v = [&](double s) { return m.velocity(s); };
  const double sv = kOmega * 0.0175, sa = kOmega * kOmega * 0.0175;
  auto fd_error = [&](double h) {
    double worst = 0.0;
    for (double t : {0.06, 0.17, 0.25, 0.33, 0.44}) {  // stencils inside (0, T_r)
      worst = std::max(worst, (fd1(u, t, h) - m.velocity(t)).norm() / sv);
      worst = std::max(worst, (fd1(v, t, h) - m.acceleration(t)).norm() / sa);
    }
    return worst;
  };
  const double e1 = fd_error(8e-3), e2 = fd_error(4e-3);
  // Truncation h⁴ u⁽⁵⁾/30 relative to ω z0, u⁽⁵⁾ = Σ C(5,k) r⁽ᵏ⁾ s⁽⁵⁻ᵏ⁾ ≈ 8 ω⁵ z0 here
  // (r‴ ≈ 60/T_r³ against ω = 10.9/s): ≈ 1e-6 at h = 4 ms (measured 8e-7).
  EXPECT_TRUE(fsi::testing::report_at_most("ramped plunge: derivatives vs FD (h = 4 ms)",
                                           "max relative error", e2, 3e-6));
  EXPECT_TRUE(
      fsi::testing::report_at_least("ramped plunge: FD error ratio h/2", "order", std::log2(e1 / e2), 3.7));
  for (double t0 : {0.0, tr}) {
    const double eps = 1e-9;
    EXPECT_LT((m.velocity(t0 + eps) - m.velocity(t0 - eps)).norm() / sv, 1e-7) << "t = " << t0;
    EXPECT_LT((m.acceleration(t0 + eps) - m.acceleration(t0 - eps)).norm() / sa, 1e-7) << "t = " << t0;
  }
  EXPECT_EQ(m.displacement(-0.1).norm(), 0.0);
  EXPECT_EQ(m.velocity(0.0).norm(), 0.0);
  EXPECT_EQ(m.acceleration(0.0).norm(), 0.0);
  for (double t : {tr, 0.61, 1.3}) {
    EXPECT_EQ(m.displacement(t), plain.displacement(t)) << t;
    EXPECT_EQ(m.velocity(t), plain.velocity(t)) << t;
    EXPECT_EQ(m.acceleration(t), plain.acceleration(t)) << t;
  }
  EXPECT_THROW(PlungeMotion(0.0175, kOmega, 0.3, Vec3::UnitZ(), -1.0), InputError);
  EXPECT_THROW(PlungeMotion(0.0175, kOmega, 0.3, Vec3::UnitZ(), std::nan("")), InputError);
}

TEST(BaseMotion, FlapDerivativesAndRigidPointKinematics) {
  const Vec3 pivot(0.0, 0.05, 0.0);
  const FlapMotion m(0.4, kOmega, -0.7, Vec3(1.0, 0.0, 0.1), pivot);
  const Vec3 x(0.02, 0.3, 0.01);  // a tip point
  double worst = 0.0;
  for (double t : {0.0, 0.13, 0.5}) {
    const double h = 1e-3;
    auto th = [&](double s) { return m.rotation(s); };
    auto w = [&](double s) { return m.angular_velocity(s); };
    auto pos = [&](double s) { return m.point_position(x, s); };
    auto vel = [&](double s) { return m.point_velocity(x, s); };
    const double sv = kOmega * 0.4, sa = kOmega * kOmega * 0.4;
    worst = std::max(worst, (fd1(th, t, h) - m.angular_velocity(t)).norm() / sv);
    worst = std::max(worst, (fd1(w, t, h) - m.angular_acceleration(t)).norm() / sa);
    worst = std::max(worst, (fd1(pos, t, h) - m.point_velocity(x, t)).norm() / (sv * 0.3));
    worst = std::max(worst, (fd1(vel, t, h) - m.point_acceleration(x, t)).norm() / (sa * 0.3));
    worst = std::max(worst, (fd2(pos, t, h) - m.point_acceleration(x, t)).norm() / (sa * 0.3));
    // The pivot does not move; distances to the pivot are preserved (rigid).
    EXPECT_NEAR((m.point_position(pivot, t) - pivot).norm(), 0.0, 1e-15);
    EXPECT_NEAR((m.point_position(x, t) - pivot).norm(), (x - pivot).norm(), 1e-15);
  }
  // Same bound reasoning as for the plunge (4th-order FD, h = 1e-3).
  EXPECT_TRUE(
      fsi::testing::report_at_most("base motion: flap derivatives vs FD", "max relative error", worst, 1e-8));
}

TEST(BaseMotion, SeedFrameAccelerationIsExactForPlungeAndFirstOrderForFlap) {
  const PlungeMotion pl(0.0175, kOmega, 0.0, Vec3::UnitZ());
  const Vec3 x(0.05, 0.25, 0.0);
  for (double t : {0.0, 0.2, 0.41}) {
    const Vec6 am = pl.frame_acceleration(x, t);
    EXPECT_LT((am.head<3>() - pl.point_acceleration(x, t)).norm(), 1e-14);  // identical formulas
    EXPECT_EQ(am.tail<3>().norm(), 0.0);
  }
  // Flap: a_m,u = θ̈ × X_p (seed eq. 26a) versus the exact θ̈ × R X_p + θ̇ × (θ̇ × R X_p).
  // The difference is O(θ0²) while both are O(θ0): the relative gap halves with θ0.
  std::vector<double> gap;
  for (double th0 : {0.2, 0.1, 0.05, 0.025}) {
    const FlapMotion fl(th0, kOmega, 0.4, Vec3::UnitX(), Vec3::Zero());
    double g = 0.0;
    for (double t : {0.0, 0.1, 0.2, 0.3}) {
      const Vec6 am = fl.frame_acceleration(x, t);
      g = std::max(g,
                   (am.head<3>() - fl.point_acceleration(x, t)).norm() / (th0 * kOmega * kOmega * x.norm()));
      EXPECT_LT((am.tail<3>() - fl.angular_acceleration(t)).norm(), 1e-15);
    }
    gap.push_back(g);
  }
  for (std::size_t i = 1; i < gap.size(); ++i) {
    const double rate = std::log2(gap[i - 1] / gap[i]);
    EXPECT_GT(rate, 0.9);  // first order in θ0 (margin 0.1)
  }
  EXPECT_LT(gap.back(), 0.03);  // ≈ θ0 = 0.025 (centripetal/rotated-arm terms)
}

TEST(BaseMotion, FactoryBuildsLawsAndRejectsUnknownTypes) {
  BaseMotionParameters p;
  p.type = "plunge";
  p.amplitude = 0.0175;
  p.omega = kOmega;
  auto m = make_base_motion(p);
  EXPECT_EQ(m->type(), "plunge");
  EXPECT_NEAR(m->displacement(0.25 * 2 * std::numbers::pi / kOmega).z(), 0.0175, 1e-15);
  p.type = "flap";
  EXPECT_EQ(make_base_motion(p)->type(), "flap");
  p.type = "none";
  auto none = make_base_motion(p);
  EXPECT_EQ(none->frame_acceleration(Vec3(1, 2, 3), 0.3).norm(), 0.0);
  p.type = "heave";
  try {
    make_base_motion(p, "case.toml [structure.base_motion]");
    FAIL() << "unknown type accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const char* s : {"case.toml", "heave", "plunge", "flap", "none"})
      EXPECT_NE(msg.find(s), std::string::npos) << msg;
  }
  p.type = "plunge";
  p.omega = -1.0;
  EXPECT_THROW(make_base_motion(p), InputError);
  p.omega = 1.0;
  p.direction = Vec3::Zero();
  EXPECT_THROW(make_base_motion(p), InputError);
  p.amplitude = std::nan("");
  p.direction = Vec3::UnitZ();
  EXPECT_THROW(make_base_motion(p), InputError);
}

}  // namespace
}  // namespace fsi::structure
