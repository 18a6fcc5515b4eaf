// Verification of fluid/preconditioner (seed eq. 1; Weiss & Smith 1995).
// The eigenvalues are checked against the generalised eigenproblem
// det(A_n − λΓ) = 0 with A_n from finite differences of the flux (not from
// inviscid_flux_jacobian); the eigenvectors against Γ⁻¹A R = R Λ and L R = I;
// the dissipation matrix against an Eigen eigen-decomposition of Γ⁻¹A.
#include "fluid/preconditioner.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "fluid/flow_conditions.hpp"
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
  c.reynolds = 1.0e3;
  return make_free_stream(c);
}

TEST(Preconditioner, EigenvaluesSolveTheGeneralisedProblemWithFiniteDifferenceJacobian) {
  std::mt19937 g(21);
  double worst = 0.0, worst_det = 0.0;
  for (double m : kMachs) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 10; ++t) {
      const Vec5 q = test::random_state(g, fs);
      const Vec3 n = test::random_unit(g);
      const double wf = (t % 2) ? 0.0 : 0.4;
      // U_r between |u| (the usual low-Mach choice) and c.
      const double ur = (t % 3 == 0) ? sound_speed(q, fs.gas) : velocity(q).norm() * (1.0 + 0.5 * (t % 2));
      const Mat5 a = test::fd_jacobian([&](const Vec5& x) { return inviscid_flux(x, n, fs.gas, wf); }, q);
      const Mat5 gam = preconditioning_matrix(q, ur, fs.gas);
      const PreconditionedEigensystem e = preconditioned_eigensystem(q, n, ur, fs.gas, wf);
      // The independent generalised eigenvalues μ_j of (A, Γ).
      Eigen::GeneralizedEigenSolver<Mat5> ges(a, gam, false);
      const Eigen::Matrix<std::complex<double>, 5, 1> mu = ges.eigenvalues();
      const double rho = spectral_radius(q, n, ur, fs.gas, wf);
      const double det_gamma = std::abs(gam.determinant());
      for (int k = 0; k < 5; ++k) {
        double best = std::numeric_limits<double>::infinity();
        for (int j = 0; j < 5; ++j) best = std::min(best, std::abs(mu[j] - e.eigenvalues[k]));
        worst = std::max(worst, best / rho);
        // det(A − λΓ)/det Γ = Π_j(μ_j − λ): normalised by ρ⁵ it is scale free.
        worst_det = std::max(
            worst_det, std::abs((a - e.eigenvalues[k] * gam).determinant()) / det_gamma / std::pow(rho, 5));
      }
    }
  }
  // The FD Jacobian is accurate to ~1e-11 of each row (test_gas); the
  // triple eigenvalue V is semisimple, so it moves linearly with that error,
  // amplified by the condition of the eigenvectors at M = 0.001 (~1/M).
  EXPECT_TRUE(
      fsi::testing::report_at_most("preconditioner: eigenvalues vs generalised eigenproblem (A_FD, Gamma)",
                                   "max |mu - lambda| / rho", worst, 1e-6));
  // A product of five factors, one at O(1e-7) and the others O(1): same bound
  // times the largest other factor (≤ 2ρ).
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: det(A_FD - lambda Gamma)/(det Gamma rho^5)",
                                           "max", worst_det, 1e-5));
}

TEST(Preconditioner, EigenvectorsDiagonaliseTheSystem) {
  std::mt19937 g(22);
  double worst = 0.0, worst_inv = 0.0;
  for (double m : kMachs) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 10; ++t) {
      const Vec5 q = test::random_state(g, fs);
      const Vec3 n = test::random_unit(g);
      const double wf = (t % 2) ? 0.0 : -0.3;
      const double ur = (t % 3 == 0) ? sound_speed(q, fs.gas) : velocity(q).norm();
      const Mat5 a = inviscid_flux_jacobian(q, n, fs.gas, wf);  // verified against FD in test_gas
      const Mat5 gam = preconditioning_matrix(q, ur, fs.gas);
      const PreconditionedEigensystem e = preconditioned_eigensystem(q, n, ur, fs.gas, wf);
      // A R = Γ R Λ, componentwise backward error: |A r − λ Γ r|_i over
      // (|A| |r| + |λ| |Γ| |r|)_i (the rows span scales from 1 to 1/M²).
      for (int k = 0; k < 5; ++k) {
        const Vec5 res = a * e.right.col(k) - gam * e.right.col(k) * e.eigenvalues[k];
        const Vec5 mag = a.cwiseAbs() * e.right.col(k).cwiseAbs() +
                         std::abs(e.eigenvalues[k]) * (gam.cwiseAbs() * e.right.col(k).cwiseAbs());
        for (int i = 0; i < 5; ++i)
          if (mag[i] > 0.0) worst = std::max(worst, std::abs(res[i]) / mag[i]);
      }
      worst_inv = std::max(worst_inv, (e.left * e.right - Mat5::Identity()).cwiseAbs().maxCoeff());
    }
  }
  // A componentwise backward error of products of 5×5 matrices: a few ulps
  // per term, five terms per entry, plus the rounding of λ and r.
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: A R = Gamma R Lambda",
                                           "max componentwise backward error", worst, 100 * kEps));
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: L R = I", "max |L R - I|", worst_inv, 1e-12));
}

TEST(Preconditioner, DissipationMatrixMatchesEigenDecomposition) {
  std::mt19937 g(23);
  double worst = 0.0;
  for (double m : kMachs) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 10; ++t) {
      const Vec5 q = test::random_state(g, fs);
      const Vec3 n = test::random_unit(g);
      const double ur = (t % 3 == 0) ? sound_speed(q, fs.gas) : velocity(q).norm();
      const Mat5 a = inviscid_flux_jacobian(q, n, fs.gas);
      const Mat5 gam = preconditioning_matrix(q, ur, fs.gas);
      // Independent |Γ⁻¹A| from Eigen's general eigen-solver.
      Eigen::EigenSolver<Mat5> es(gam.lu().solve(a));
      const Eigen::Matrix<std::complex<double>, 5, 5> v = es.eigenvectors();
      Eigen::Matrix<std::complex<double>, 5, 1> lam = es.eigenvalues();
      for (int k = 0; k < 5; ++k) lam[k] = std::abs(lam[k].real());
      const Mat5 abs_ref = (v * lam.asDiagonal() * v.inverse()).real();
      const Mat5 ref = gam * abs_ref;
      const Mat5 d = preconditioned_dissipation_matrix(q, n, ur, fs.gas);
      worst = std::max(worst, test::scaled_difference(d, ref, test::primitive_scale(q)));
    }
  }
  // The eigenvectors of the reference include a nearly defective pair at
  // M = 0.001 (u' ± c' with u' ≈ 0.5|u|); Eigen's decomposition loses a few
  // digits there.
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: Gamma|Gamma^-1 A| vs Eigen decomposition",
                                           "max scaled error", worst, 1e-8));
}

// The rank-reduced forms the Roe flux uses against the matrices they replace (the
// matrix itself is verified above against an independent eigen-decomposition): Γv and
// Γ|Γ⁻¹A|δQ for random states, normals, jumps, U_r (= c: no preconditioning; and
// reduced), Harten's fix on and off, and moving faces.
TEST(Preconditioner, RankReducedDissipationEqualsTheMatrixProduct) {
  std::mt19937 g(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_g = 0.0, worst_d = 0.0;
  for (double m : kMachs) {
    const FreeStream fs = stream(m);
    for (int t = 0; t < 12; ++t) {
      const Vec5 q = test::random_state(g, fs);
      const Vec3 n = test::random_unit(g);
      const double c = sound_speed(q, fs.gas);
      const double ur = (t % 3 == 0) ? c : std::max(velocity(q).norm(), 1e-3 * c);
      const double fix = (t % 2 == 0) ? 0.0 : 0.1, speed = (t % 4 < 2) ? 0.0 : 0.3 * velocity(q).norm();
      Vec5 jump;
      for (int k = 0; k < 5; ++k) jump[k] = u(g) * test::primitive_scale(q)[k];
      // Componentwise against Σ_j |M_ij| |v_j|: the rounding of a 5-term dot product.
      const auto error = [](const Mat5& mat, const Vec5& v, const Vec5& got) {
        const Vec5 ref = mat * v, size = mat.cwiseAbs() * v.cwiseAbs();
        return ((got - ref).cwiseAbs().array() / size.array()).maxCoeff();
      };
      worst_g = std::max(worst_g, error(preconditioning_matrix(q, ur, fs.gas), jump,
                                        apply_preconditioning_matrix(q, ur, fs.gas, jump)));
      worst_d = std::max(worst_d, error(preconditioned_dissipation_matrix(q, n, ur, fs.gas, fix, speed), jump,
                                        preconditioned_dissipation(q, n, ur, fs.gas, fix, speed, jump)));
    }
  }
  // Both sides sum the same terms in another order (the matrix form forms Γ|Γ⁻¹A| first):
  // a few ulps per term, relative to the sum of absolute terms; the dissipation's two
  // acoustic projectors nearly cancel at M 0.001 (|V| ≪ c'), so allow 1e3 ε there.
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: Gamma v without the matrix",
                                           "max componentwise error", worst_g, 100 * kEps));
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: rank-reduced Gamma|Gamma^-1 A| dQ",
                                           "max componentwise error", worst_d, 1000 * kEps));
}

TEST(Preconditioner, NoPreconditioningWhenUrEqualsC) {
  std::mt19937 g(24);
  double worst_g = 0.0, worst_l = 0.0;
  for (double m : kMachs) {
    const FreeStream fs = stream(m);
    const Vec5 q = test::random_state(g, fs);
    const Vec3 n = test::random_unit(g);
    const double c = sound_speed(q, fs.gas);
    worst_g = std::max(worst_g,
                       test::scaled_difference(preconditioning_matrix(q, c, fs.gas),
                                               conservative_jacobian(q, fs.gas), test::primitive_scale(q)));
    const PreconditionedEigensystem e = preconditioned_eigensystem(q, n, c, fs.gas);
    const double vn = velocity(q).dot(n);
    worst_l = std::max(
        {worst_l, std::abs(e.eigenvalues[3] - (vn + c)) / c, std::abs(e.eigenvalues[4] - (vn - c)) / c});
    // Always true: the CFL3D form of the acoustic eigenvalues.
    const double ur = 0.7 * velocity(q).norm();
    const double mr2 = ur * ur / (c * c);
    const AcousticSpeeds s = acoustic_speeds(q, n, ur, fs.gas);
    const double root = std::sqrt((1 - mr2) * (1 - mr2) * vn * vn + 4 * mr2 * c * c);
    worst_l =
        std::max(worst_l, std::abs(s.u_prime + s.c_prime - 0.5 * ((1 + mr2) * vn + root)) / (s.c_prime));
    worst_l =
        std::max(worst_l, std::abs(s.u_prime - s.c_prime - 0.5 * ((1 + mr2) * vn - root)) / (s.c_prime));
  }
  // Θ = 1/c² − ρ_T/(ρc_p) equals ρ_p = 1/(RT) up to the rounding of two
  // divisions: relative 1e-15 of the entries (Θ is the small ρ_p ~ M²).
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: Gamma(U_r = c) = dW/dQ", "max scaled error",
                                           worst_g, 1e-13));
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: U_r = c eigenvalues u_n +- c; CFL3D form",
                                           "max rel. error", worst_l, 1e-13));
}

TEST(Preconditioner, ReferenceVelocityLimits) {
  const FreeStream fs = stream(0.01);
  Vec5 q = fs.primitive;  // ρ = 1, |u| = 1, c = 100
  PreconditionerOptions o;
  const double c = 100.0;
  // Only |u|: tolerances are ulps of the formula's few operations.
  EXPECT_NEAR(reference_velocity(q, fs.gas, o), 1.0, 1e-12);
  // Viscous limit ν/Δx = 1e-3/1e-4 = 10.
  EXPECT_NEAR(reference_velocity(q, fs.gas, o, 1e-4), 10.0, 1e-12);
  o.viscous_limit = false;
  EXPECT_NEAR(reference_velocity(q, fs.gas, o, 1e-4), 1.0, 1e-12);
  // Pressure limit ε_p √(Δp/ρ) = 2·√9 = 6.
  o.pressure_coefficient = 2.0;
  EXPECT_NEAR(reference_velocity(q, fs.gas, o, 0.0, 9.0), 6.0, 1e-12);
  o.pressure_limit = false;
  EXPECT_NEAR(reference_velocity(q, fs.gas, o, 0.0, 9.0), 1.0, 1e-12);
  // Free-stream floor K∞|u∞| = 0.5 (default) at a stagnation point, then K∞ = 0.7, |u∞| = 2.
  Vec5 q0 = q;
  q0.segment<3>(kU).setZero();
  EXPECT_NEAR(reference_velocity(q0, fs.gas, o), 0.5, 1e-12);
  o.free_stream_fraction = 0.7;
  o.free_stream_speed = 2.0;
  EXPECT_NEAR(reference_velocity(q0, fs.gas, o), 1.4, 1e-12);
  // Cutoff ε c at a stagnation point (floor off).
  o.free_stream_fraction = 0.0;
  o.cutoff = 1e-3;
  EXPECT_NEAR(reference_velocity(q0, fs.gas, o), 1e-3 * c, 1e-12);
  // Pseudo-time U_r,τ = min(c, max(U_r, floor)): the floor raises U_r, is capped at c,
  // and ≤ 0 leaves U_r (exact arithmetic: min/max of the inputs).
  EXPECT_EQ(pseudo_time_reference_velocity(1.0, 1.0 / (std::numbers::pi * 0.01), q, fs.gas),
            1.0 / (std::numbers::pi * 0.01));
  EXPECT_EQ(pseudo_time_reference_velocity(1.0, 0.5, q, fs.gas), 1.0);
  EXPECT_EQ(pseudo_time_reference_velocity(1.0, 1e6, q, fs.gas), sound_speed(q, fs.gas));
  EXPECT_EQ(pseudo_time_reference_velocity(1.0, 0.0, q, fs.gas), 1.0);
  o.enabled = false;
  EXPECT_NEAR(reference_velocity(q, fs.gas, PreconditionerOptions{.enabled = false}), c, 1e-10);
  PreconditionerOptions bad;
  bad.cutoff = 0.0;
  EXPECT_THROW(validate(bad), InputError);
  bad = {};
  bad.pressure_coefficient = -1.0;
  EXPECT_THROW(validate(bad), InputError);
  bad = {};
  bad.free_stream_fraction = -0.1;
  EXPECT_THROW(validate(bad), InputError);
  EXPECT_THROW(preconditioning_matrix(q, 0.0, fs.gas), NumericalError);
  EXPECT_THROW(preconditioning_matrix(q, std::nan(""), fs.gas), NumericalError);
}

TEST(Preconditioner, ConditionNumberIsMachIndependent) {
  // The point of preconditioning (seed §2.1): the ratio of the fastest to the
  // slowest wave speed stays O(1) as M → 0 with U_r = |u|, instead of 1/M.
  double worst = 0.0, unprec_low = 0.0;
  for (double m : {0.001, 0.01, 0.1}) {
    const FreeStream fs = stream(m);
    const Vec5 q = fs.primitive;
    const Vec3 n(1, 0, 0);
    const PreconditionedEigensystem e = preconditioned_eigensystem(q, n, 1.0, fs.gas);
    worst = std::max(worst, e.eigenvalues.cwiseAbs().maxCoeff() / e.eigenvalues.cwiseAbs().minCoeff());
    if (m == 0.001) {
      const PreconditionedEigensystem u = preconditioned_eigensystem(q, n, sound_speed(q, fs.gas), fs.gas);
      unprec_low = u.eigenvalues.cwiseAbs().maxCoeff() / u.eigenvalues.cwiseAbs().minCoeff();
    }
  }
  // With U_r = u_n = |u| the ratio tends to (1 + √5)/(√5 − 1) ≈ 2.618 as
  // M → 0 (u' → u/2, c' → √5 u/2); at M = 0.1 it is 2.655. (Towards M = 1 it
  // returns to the unpreconditioned (1 + M)/(1 − M): the method targets low
  // Mach.)
  EXPECT_TRUE(fsi::testing::report_at_most("preconditioner: condition number max|lambda|/min|lambda|", "max",
                                           worst, 2.7));
  EXPECT_GT(unprec_low, 900.0);  // (1 + M)/M = 1001 without preconditioning
}

}  // namespace
