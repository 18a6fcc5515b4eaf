// Verification of fluid/roe (Roe 1981; Weiss & Smith 1995 eq. 24).
// The U_r = c limit is compared with Roe's conservative flux built here from
// scratch: Roe average in conservative variables, the textbook conservative
// Jacobian, and |Â_W| from Eigen's eigen-decomposition.
#include "fluid/roe.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/preconditioner.hpp"
#include "physics_test_support.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kMachs[] = {0.001, 0.01, 0.1, 0.3, 0.8};

FreeStream stream(double mach) {
  FlowConditions c;
  c.mach = mach;
  return make_free_stream(c);
}

// A right state: the left one with O(10%) jumps in every variable.
Vec5 perturbed(std::mt19937& g, const Vec5& q, double size) {
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  Vec5 d;
  const double v = velocity(q).norm();
  d << size * q[kP] * r(g), size * v * r(g), size * v * r(g), size * v * r(g), size * q[kT] * r(g);
  return q + d;
}

// Flux scale for relative errors: |S| (ρ|u|, p + ρ|u|², …, (ρE + p)|u|).
Vec5 flux_scale(const Vec5& q, const Vec3& s, const IdealGas& gas) {
  const Vec5 w = conservative_from_primitive(q, gas);
  const double v = std::max(velocity(q).norm(), 1e-3 * sound_speed(q, gas));
  const double a = s.norm();
  Vec5 f;
  f << w[0] * v * a, (q[kP] + w[0] * v * v) * a, (q[kP] + w[0] * v * v) * a, (q[kP] + w[0] * v * v) * a,
      (w[4] + q[kP]) * v * a;
  return f;
}

// ---- independent conservative Roe flux ----
// Jacobian ∂(F·n)/∂W of the Euler flux, unit n, in terms of (u, H) (e.g.
// Toro, Riemann Solvers, §3.2, rotated to an arbitrary normal).
Mat5 conservative_flux_jacobian(const Vec3& u, double h, const Vec3& n, double gamma) {
  const double g1 = gamma - 1.0;
  const double un = u.dot(n);
  const double k = 0.5 * u.squaredNorm();
  Mat5 a = Mat5::Zero();
  a(0, 1) = n[0];
  a(0, 2) = n[1];
  a(0, 3) = n[2];
  for (int i = 0; i < 3; ++i) {
    a(1 + i, 0) = g1 * k * n[i] - u[i] * un;
    for (int j = 0; j < 3; ++j) a(1 + i, 1 + j) = u[i] * n[j] - g1 * n[i] * u[j] + (i == j ? un : 0.0);
    a(1 + i, 4) = g1 * n[i];
  }
  a(4, 0) = un * (g1 * k - h);
  for (int j = 0; j < 3; ++j) a(4, 1 + j) = h * n[j] - g1 * u[j] * un;
  a(4, 4) = gamma * un;
  return a;
}

Vec5 euler_flux(const Vec5& w, const Vec3& s, double gamma) {
  const Vec3 u = w.segment<3>(1) / w[0];
  const double p = (gamma - 1.0) * (w[4] - 0.5 * w[0] * u.squaredNorm());
  Vec5 f;
  f[0] = w[0] * u.dot(s);
  f.segment<3>(1) = w.segment<3>(1) * u.dot(s) + p * s;
  f[4] = (w[4] + p) * u.dot(s);
  return f;
}

// Roe (1981) flux; Harten's fix on the two acoustic eigenvalues (those
// farther than c/2 from u_n) when fraction > 0.
Vec5 reference_roe_flux(const Vec5& wl, const Vec5& wr, const Vec3& s, double gamma, double fraction) {
  auto enthalpy = [&](const Vec5& w) {
    const double p = (gamma - 1.0) * (w[4] - 0.5 * w.segment<3>(1).squaredNorm() / w[0]);
    return (w[4] + p) / w[0];
  };
  const double sl = std::sqrt(wl[0]), sr = std::sqrt(wr[0]);
  const Vec3 u = (wl.segment<3>(1) / sl + wr.segment<3>(1) / sr) / (sl + sr);
  const double h = (sl * enthalpy(wl) + sr * enthalpy(wr)) / (sl + sr);
  const double c = std::sqrt((gamma - 1.0) * (h - 0.5 * u.squaredNorm()));
  const Vec3 n = s.normalized();
  const double un = u.dot(n);
  Eigen::EigenSolver<Mat5> es(conservative_flux_jacobian(u, h, n, gamma));
  const Eigen::Matrix<std::complex<double>, 5, 5> v = es.eigenvectors();
  Eigen::Matrix<std::complex<double>, 5, 1> lam = es.eigenvalues();
  const double delta = fraction * (std::abs(un) + c);
  for (int k = 0; k < 5; ++k) {
    const double l = lam[k].real();
    double a = std::abs(l);
    if (std::abs(l - un) > 0.5 * c && a < delta) a = 0.5 * (l * l + delta * delta) / delta;
    lam[k] = a;
  }
  const Mat5 abs_a = (v * lam.asDiagonal() * v.inverse()).real();
  return 0.5 * (euler_flux(wl, s, gamma) + euler_flux(wr, s, gamma)) - 0.5 * s.norm() * abs_a * (wr - wl);
}

TEST(Roe, ConsistencyOnUniformStates) {
  std::mt19937 g(31);
  double worst = 0.0;
  for (double m : kMachs) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 20; ++t) {
      const Vec5 q = test::random_state(g, fs);
      const Vec3 s = 0.5 * test::random_unit(g);
      const double wf = (t % 2) ? 0.0 : 0.6;
      RoeOptions o;
      o.average = (t % 4 < 2) ? FaceAverage::roe : FaceAverage::arithmetic;
      o.precondition = t % 3 != 0;
      o.entropy_fraction = 0.2;
      const Vec5 f = roe_flux(q, q, s, velocity(q).norm(), fs.gas, o, wf);
      const Vec5 ref = inviscid_flux(q, s, fs.gas, wf);
      worst = std::max(worst, (f - ref).cwiseQuotient(flux_scale(q, s, fs.gas)).cwiseAbs().maxCoeff());
    }
  }
  // ΔW = 0 exactly, so the only difference is ½(F + F) vs F: ≤ 1 ulp; the
  // Roe average of equal states reproduces them to a few ulps.
  EXPECT_TRUE(fsi::testing::report_at_most("roe: F(q, q) = F(q).S", "max rel. error", worst, 10 * kEps));
}

TEST(Roe, FusedFluxEqualsTheCompositionOfItsParts) {
  // roe_flux computes everything in one pass; here the same flux is composed from the
  // public helpers in their matrix forms: q̂ by face_average, U_r by
  // face_reference_velocity, ΔQ̃ = (∂W/∂Q)⁻¹ΔW by an LU solve of conservative_jacobian,
  // Γ|Γ⁻¹A| by preconditioned_dissipation_matrix, F_L, F_R by inviscid_flux. Both
  // averages, with and without preconditioning and the entropy fix, moving faces, Mach
  // 0.001 to 0.8, O(10 %) jumps.
  std::mt19937 g(77);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  double worst = 0.0;
  for (const double m : kMachs)
    for (const FaceAverage avg : {FaceAverage::roe, FaceAverage::arithmetic})
      for (const bool pre : {true, false})
        for (int trial = 0; trial < 20; ++trial) {
          const FreeStream fs = stream(m);
          const Vec5 ql = perturbed(g, fs.primitive, 0.1), qr = perturbed(g, ql, 0.1);
          const Vec3 s(0.3 + 0.1 * r(g), -0.2 + 0.1 * r(g), 0.4 + 0.1 * r(g));
          const double ur = (0.5 + 0.5 * std::abs(r(g))) * std::max(velocity(ql).norm(), 1e-5);
          const double wf = 0.3 * r(g) * velocity(ql).norm();
          RoeOptions o;
          o.average = avg;
          o.precondition = pre;
          o.entropy_fraction = trial % 2 == 0 ? 0.0 : 0.2;
          const Vec5 qf = face_average(ql, qr, fs.gas, avg);
          const double urf = face_reference_velocity(qf, ur, fs.gas, o);
          const Vec5 dw = conservative_from_primitive(qr, fs.gas) - conservative_from_primitive(ql, fs.gas);
          const Vec5 jump = conservative_jacobian(qf, fs.gas).fullPivLu().solve(dw);
          const Mat5 d =
              preconditioned_dissipation_matrix(qf, s.normalized(), urf, fs.gas, o.entropy_fraction, wf);
          const Vec5 ref = 0.5 * (inviscid_flux(ql, s, fs.gas, wf) + inviscid_flux(qr, s, fs.gas, wf)) -
                           0.5 * s.norm() * d * jump;
          const Vec5 f = roe_flux(ql, qr, s, ur, fs.gas, o, wf);
          // relative to the flux scale and to the conditioning 1 + p/(ρ|u|²) = 1 + 1/(γM²)
          // of the low-Mach algebra (∂W/∂Q mixes p ~ 1/(γM²) with ρ|u|² ~ 1)
          const double cond = 1.0 + 1.0 / (fs.gas.gamma * m * m);
          worst = std::max(worst,
                           ((f - ref).array() / flux_scale(ql, s, fs.gas).array()).abs().maxCoeff() / cond);
        }
  // Same algebra in another order of operations, and an LU solve for ΔQ̃ whose rounding
  // grows with the condition number (measured: 1.5e-11 of the flux scale at M 0.001,
  // 2.8e-13 at M 0.01, i.e. 1/M²): rounding, 0.44 ε times the conditioning at most here;
  // 4 ε leaves a factor 20 — an error in a term would be of the size of that term.
  EXPECT_TRUE(fsi::testing::report_at_most("roe: fused flux = composition of its parts",
                                           "max rel. error / (1 + 1/(gamma M^2))", worst, 4 * kEps));
}

TEST(Roe, UnpreconditionedLimitIsRoesConservativeFlux) {
  std::mt19937 g(32);
  double worst = 0.0, worst_fix = 0.0;
  for (double m : {0.05, 0.3, 0.8, 1.5}) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 20; ++t) {
      const Vec5 ql = test::random_state(g, fs);
      const Vec5 qr = perturbed(g, ql, 0.3);
      const Vec3 s = 0.7 * test::random_unit(g);
      const Vec5 wl = conservative_from_primitive(ql, fs.gas), wr = conservative_from_primitive(qr, fs.gas);
      const Vec5 scale = flux_scale(ql, s, fs.gas);
      RoeOptions o;
      o.precondition = false;
      // Via U_r = c by switching preconditioning off …
      const Vec5 ref = reference_roe_flux(wl, wr, s, fs.gas.gamma, 0.0);
      worst = std::max(
          worst, (roe_flux(ql, qr, s, 1.0, fs.gas, o) - ref).cwiseQuotient(scale).cwiseAbs().maxCoeff());
      // … and by passing U_r ≥ ĉ with preconditioning on (capped at ĉ).
      o.precondition = true;
      worst = std::max(
          worst, (roe_flux(ql, qr, s, 1e6, fs.gas, o) - ref).cwiseQuotient(scale).cwiseAbs().maxCoeff());
      // With Harten's fix on u ± c.
      o.precondition = false;
      o.entropy_fraction = 0.3;
      const Vec5 ref_fix = reference_roe_flux(wl, wr, s, fs.gas.gamma, 0.3);
      worst_fix = std::max(
          worst_fix,
          (roe_flux(ql, qr, s, 1.0, fs.gas, o) - ref_fix).cwiseQuotient(scale).cwiseAbs().maxCoeff());
    }
  }
  // Both sides are exact in exact arithmetic (ΔQ̃ = (∂W/∂Q)⁻¹ΔW keeps Roe's
  // property). Rounding: the temperature jump is extracted from
  // Δ(ρE) − ĤΔρ − …, whose terms are ~1/M² times the result (ε/M² ≈ 1e-13 at
  // M = 0.05), and the reference's eigen-decomposition of a non-normal 5×5
  // with a triple eigenvalue costs about a digit more.
  const double tol = 20 * kEps / (0.05 * 0.05);
  EXPECT_TRUE(
      fsi::testing::report_at_most("roe: U_r = c vs conservative Roe flux", "max rel. error", worst, tol));
  EXPECT_TRUE(fsi::testing::report_at_most("roe: U_r = c with Harten fix vs conservative Roe flux",
                                           "max rel. error", worst_fix, tol));
}

TEST(Roe, GalileanInvarianceOnMovingFaces) {
  // A face moving with normal speed w sees the flow as a face at rest sees the
  // flow shifted by −w n̂: mass flux equal, momentum + w n̂ × mass,
  // energy + w n̂·momentum + ½w² mass.
  std::mt19937 g(33);
  double worst = 0.0;
  for (double m : {0.01, 0.2, 0.7}) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 20; ++t) {
      const Vec5 ql = test::random_state(g, fs);
      const Vec5 qr = perturbed(g, ql, 0.2);
      const Vec3 s = 1.3 * test::random_unit(g);
      const Vec3 n = s.normalized();
      const double w = 0.8;
      RoeOptions o;
      o.average = t % 2 ? FaceAverage::roe : FaceAverage::arithmetic;
      o.entropy_fraction = 0.1;
      const double ur = 0.9 * velocity(ql).norm();
      const Vec5 f = roe_flux(ql, qr, s, ur, fs.gas, o, w);
      Vec5 sl = ql, sr = qr;
      sl.segment<3>(kU) -= w * n;
      sr.segment<3>(kU) -= w * n;
      const Vec5 fr = roe_flux(sl, sr, s, ur, fs.gas, o, 0.0);
      Vec5 back;
      back[0] = fr[0];
      back.segment<3>(1) = fr.segment<3>(1) + w * n * fr[0];
      back[4] = fr[4] + w * n.dot(fr.segment<3>(1)) + 0.5 * w * w * fr[0];
      worst = std::max(worst, (f - back).cwiseQuotient(flux_scale(ql, s, fs.gas)).cwiseAbs().maxCoeff());
    }
  }
  // Exact in exact arithmetic. The energy flux carries internal energy
  // ~ 1/((γ − 1)M²) while the temperature jump ΔQ̃_T is extracted from
  // Δ(ρE) − ĤΔρ − …: rounding grows like ε/M², 2e-12 at M = 0.01.
  EXPECT_TRUE(fsi::testing::report_at_most("roe: moving face = shifted frame", "max rel. error", worst,
                                           20 * kEps / (0.01 * 0.01)));
}

TEST(Roe, FirstOrderJacobiansMatchFiniteDifferences) {
  std::mt19937 g(34);
  double worst = 0.0;
  std::vector<double> dev_ratio;
  for (double m : kMachs) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 6; ++t) {
      const Vec5 q = test::random_state(g, fs);
      const Vec3 s = 0.4 * test::random_unit(g);
      const double wf = (t % 2) ? 0.0 : 0.3;
      RoeOptions o;
      o.precondition = t % 3 != 0;
      const double ur = velocity(q).norm();
      // At Q_L = Q_R the frozen dissipation is the exact derivative.
      const RoeJacobians j = roe_flux_jacobians(q, q, s, ur, fs.gas, o, wf);
      const Mat5 fl =
          test::fd_jacobian([&](const Vec5& x) { return roe_flux(x, q, s, ur, fs.gas, o, wf); }, q);
      const Mat5 fr =
          test::fd_jacobian([&](const Vec5& x) { return roe_flux(q, x, s, ur, fs.gas, o, wf); }, q);
      worst = std::max(worst, test::scaled_difference(j.left, fl, test::primitive_scale(q)));
      worst = std::max(worst, test::scaled_difference(j.right, fr, test::primitive_scale(q)));
      // Away from equal states the error of freezing is O(|ΔQ|): halve the jump.
      double e[2];
      for (int h = 0; h < 2; ++h) {
        std::mt19937 gg(100 + t);
        const Vec5 qr = perturbed(gg, q, 0.005 / (1 << h));
        const RoeJacobians jj = roe_flux_jacobians(q, qr, s, ur, fs.gas, o, wf);
        const Mat5 fdl =
            test::fd_jacobian([&](const Vec5& x) { return roe_flux(x, qr, s, ur, fs.gas, o, wf); }, q, 1e-5);
        e[h] = test::scaled_difference(jj.left, fdl, test::primitive_scale(q));
      }
      dev_ratio.push_back(std::log2(e[0] / e[1]));
    }
  }
  // The Roe flux is smooth here (no eigenvalue crosses zero at these states):
  // the fourth-order FD error is ~1e-11 of each row.
  EXPECT_TRUE(fsi::testing::report_at_most("roe: first-order Jacobians at Q_L = Q_R vs FD",
                                           "max scaled error", worst, 1e-8));
  double min_rate = 1e9;
  for (double r : dev_ratio) min_rate = std::min(min_rate, r);
  // First order in the jump: rate ≈ 1; 0.8 allows for the O(|ΔQ|²) term at
  // a 0.5% jump with coefficients up to ~30 times the linear one.
  EXPECT_TRUE(fsi::testing::report_at_least("roe: frozen-dissipation Jacobian error vs jump size",
                                            "min order", min_rate, 0.8));
}

TEST(Roe, LowMachScalingOfTheArtificialPressure) {
  // A small jump δu in the normal velocity at Mach M. The dissipation in the
  // normal momentum equation acts like an added pressure; relative to p∞ it
  // is ~ρcδu/p∞ ~ M without preconditioning and ~ρ|u|δu/p∞ ~ M² with
  // preconditioning (U_r = |u|) — the accuracy signature of the method
  // (Guillard & Viozat 1999; Weiss & Smith 1995).
  const double machs[] = {1e-1, 1e-2, 1e-3, 1e-4};
  double dprec[4], dplain[4];
  for (int k = 0; k < 4; ++k) {
    const FreeStream fs = stream(machs[k]);
    const Vec5 ql = fs.primitive;
    Vec5 qr = ql;
    qr[kU] += 1e-3;
    const Vec3 s(1.0, 0.0, 0.0);
    RoeOptions o;
    const Vec5 central = 0.5 * (inviscid_flux(ql, s, fs.gas) + inviscid_flux(qr, s, fs.gas));
    dprec[k] = std::abs((roe_flux(ql, qr, s, 1.0, fs.gas, o) - central)[1]) / fs.pressure;
    o.precondition = false;
    dplain[k] = std::abs((roe_flux(ql, qr, s, 1.0, fs.gas, o) - central)[1]) / fs.pressure;
  }
  const double rate_prec = std::log10(dprec[2] / dprec[3]);
  const double rate_plain = std::log10(dplain[2] / dplain[3]);
  // Asymptotic exponents 2 and 1; at M = 1e-3..1e-4 the O(M) corrections are
  // below 1e-3.
  EXPECT_TRUE(fsi::testing::report_at_least("roe: artificial pressure/p_inf ~ M^a, preconditioned", "a",
                                            rate_prec, 1.95));
  EXPECT_TRUE(fsi::testing::report_at_most("roe: artificial pressure/p_inf ~ M^a, preconditioned",
                                           "a (upper)", rate_prec, 2.05));
  EXPECT_TRUE(fsi::testing::report_at_least("roe: artificial pressure/p_inf ~ M^a, not preconditioned", "a",
                                            rate_plain, 0.95));
  EXPECT_TRUE(fsi::testing::report_at_most("roe: artificial pressure/p_inf ~ M^a, not preconditioned",
                                           "a (upper)", rate_plain, 1.05));
}

TEST(Roe, RejectsBadInput) {
  const FreeStream fs = stream(0.1);
  const Vec5 q = fs.primitive;
  EXPECT_THROW(roe_flux(q, q, Vec3::Zero(), 1.0, fs.gas), NumericalError);
  EXPECT_THROW(roe_flux(q, q, Vec3(1, 0, 0), -1.0, fs.gas), NumericalError);
  Vec5 bad = q;
  bad[kT] = std::nan("");
  EXPECT_THROW(roe_flux(q, bad, Vec3(1, 0, 0), 1.0, fs.gas), NumericalError);
  RoeOptions o;
  o.entropy_fraction = -0.1;
  EXPECT_THROW(validate(o), InputError);
}

}  // namespace
