// Verification of structure/cr_shell (seed eqs. 10-13; Battini 2007; Battini &
// Pacoste 2002). The co-rotational wrapper is checked against answers it does not
// produce: rigid-body kinematics (zero force), central finite differences of its
// own energy (force) and of its own force (tangent), the rotated state
// (objectivity), the renumbered element, and the linear element it wraps.
#include "structure/cr_shell.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "structure/opt_dkt.hpp"
#include "structure/shell_section.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::structure;
using Tri = std::array<Vec3, 3>;
using Rots = std::array<Mat3, 3>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

Vec3 normal3(std::mt19937& g, double s = 1.0) {
  std::normal_distribution<double> n(0.0, s);
  return Vec3(n(g), n(g), n(g));
}

// Linear test element with a random symmetric positive semi-definite stiffness:
// no rigid-body null space and no equilibrium of its forces, so every term of
// the CR tangent is exercised (a real element would hide terms that vanish at
// local equilibrium, e.g. the projector's own variation).
class RandomLinearElement final : public LocalElement {
 public:
  RandomLinearElement(double area, std::mt19937& g) : area_(area) {
    std::normal_distribution<double> n(0.0, 1.0);
    Mat18 m;
    for (int i = 0; i < 18; ++i)
      for (int j = 0; j < 18; ++j) m(i, j) = n(g);
    k_ = m.transpose() * m / 18.0;
  }
  void force_and_tangent(const Vec18& p, Vec18& f, Mat18& k) const override {
    f = k_ * p;
    k = k_;
  }
  StressResultants resultants(const Vec18&) const override { return {}; }
  double area() const override { return area_; }
  double energy(const Vec18& p) const { return 0.5 * p.dot(k_ * p); }

 private:
  double area_;
  Mat18 k_;
};

// A steel-like plate section scaled to O(1) numbers: E = 1e3, ν = 0.3, t = 0.05.
const IsotropicSection& section() {
  static const IsotropicSection s(1e3, 0.3, 0.05, 1.0, "test_cr_shell");
  return s;
}

Tri random_triangle(std::mt19937& g) {
  const Mat3 q = rotation::exp_map(normal3(g));
  Tri X{Vec3(0.1, -0.2, 0.0), Vec3(1.2, 0.1, 0.0), Vec3(0.4, 0.9, 0.0)};
  for (auto& p : X) p = q * (p + normal3(g, 0.05)) + Vec3(0.3, -1.0, 2.0);
  return X;
}

CrShellTriangle with_random_element(const Tri& X, std::mt19937& g, FrameRule rule = FrameRule::best_fit) {
  return CrShellTriangle(X, std::make_unique<RandomLinearElement>(CrShellTriangle::initial_frame(X).area, g),
                         rule);
}

CrShellTriangle with_opt_dkt(const Tri& X, FrameRule rule = FrameRule::best_fit) {
  return CrShellTriangle(X, std::make_unique<OptDkt>(CrShellTriangle::initial_frame(X).xy, section()), rule);
}

// Deformed state: large rigid rotation q of X with a deformation of size s and
// nodal rotations q·exp(θ_i), |θ_i| ~ srot.
struct State {
  Tri x;
  Rots R;
};
State random_state(const Tri& X, std::mt19937& g, double s, double srot) {
  const Mat3 q = rotation::exp_map(normal3(g).normalized() * 2.5);
  State st;
  for (int i = 0; i < 3; ++i) {
    st.x[i] = q * (X[i] + normal3(g, s)) + Vec3(1.0, 2.0, -0.5);
    st.R[i] = q * rotation::exp_map(normal3(g, srot));
  }
  return st;
}

// Global DOF k perturbed by h: translations additively, rotations
// multiplicatively (R ← exp(h e_k) R, the spatial increment of the DOF).
State perturbed(const State& s, int k, double h) {
  State p = s;
  const int node = k / 6, c = k % 6;
  Vec3 d = Vec3::Zero();
  d[c % 3] = h;
  if (c < 3)
    p.x[node] += d;
  else
    p.R[node] = rotation::exp_map(d) * s.R[node];
  return p;
}

Mat18 fd_tangent(const CrShellTriangle& el, const State& s, double h) {
  Mat18 k;
  for (int j = 0; j < 18; ++j) {
    const State sp = perturbed(s, j, h), sm = perturbed(s, j, -h);
    k.col(j) = (el.internal_force(sp.x, sp.R) - el.internal_force(sm.x, sm.R)) / (2 * h);
  }
  return k;
}

double rel_error(const Mat18& k, const Mat18& ref) {
  return (k - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

Eigen::Matrix<double, 18, 18> block_rotation(const Mat3& q) {
  Mat18 b = Mat18::Zero();
  for (int i = 0; i < 6; ++i) b.block<3, 3>(3 * i, 3 * i) = q;
  return b;
}

TEST(CrShell, RigidMotionGivesZeroInternalForce) {
  std::mt19937 g(11);
  double worst_p = 0.0, worst_f = 0.0;
  for (FrameRule rule : {FrameRule::best_fit, FrameRule::side12}) {
    for (int t = 0; t < 10; ++t) {
      const Tri X = random_triangle(g);
      const CrShellTriangle el = t % 2 ? with_random_element(X, g, rule) : with_opt_dkt(X, rule);
      const Mat3 q = rotation::exp_map((0.3 + 2.8 * t / 9.0) * normal3(g).normalized());  // up to 3.1 rad
      Tri x;
      Rots R;
      for (int i = 0; i < 3; ++i) {
        x[i] = q * X[i] + Vec3(-4.0, 7.0, 3.0);
        R[i] = q;  // nodal rotations rotated with the body
      }
      Vec18 f;
      Mat18 k;
      el.force_and_tangent(x, R, f, k);
      worst_p = std::max(worst_p, el.local_displacements(x, R).cwiseAbs().maxCoeff());
      // Force relative to the force a unit local displacement would produce.
      worst_f = std::max(worst_f, f.cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff());
    }
  }
  // Coordinates O(7): local displacements are differences of O(1) numbers with
  // round-off ~ 10ε·|x|; the force inherits it through K.
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: rigid motion -> local displacements", "max |p_l|",
                                           worst_p, 1e-13));
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: rigid motion -> internal force", "max |f|/max |K|",
                                           worst_f, 1e-12));
}

TEST(CrShell, ForceIsTheGradientOfTheLocalEnergy) {
  // f_g = ∂Π/∂p_g with Π = ½ p_lᵀ K_l p_l (seed eq. 10): central FD of Π along
  // each global DOF (rotations multiplicative).
  std::mt19937 g(12);
  const double h = 1e-5;
  double worst = 0.0;
  for (FrameRule rule : {FrameRule::best_fit, FrameRule::side12}) {
    for (int t = 0; t < 4; ++t) {
      const Tri X = random_triangle(g);
      auto local = std::make_unique<RandomLinearElement>(CrShellTriangle::initial_frame(X).area, g);
      const RandomLinearElement* lp = local.get();
      const CrShellTriangle el(X, std::move(local), rule);
      const State s = random_state(X, g, 0.1, 0.6);
      const Vec18 f = el.internal_force(s.x, s.R);
      Vec18 fd;
      for (int j = 0; j < 18; ++j) {
        const State sp = perturbed(s, j, h), sm = perturbed(s, j, -h);
        fd[j] = (lp->energy(el.local_displacements(sp.x, sp.R)) -
                 lp->energy(el.local_displacements(sm.x, sm.R))) /
                (2 * h);
      }
      worst = std::max(worst, (f - fd).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff());
    }
  }
  // h = 1e-5 on O(1) geometry: truncation h²|Π'''| ~ 1e-10, round-off ε|Π|/h ~ 1e-11.
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: force vs FD of energy", "max rel. error", worst, 1e-7));
}

TEST(CrShell, TangentMatchesFiniteDifferencesAndCatchesPitfalls) {
  std::mt19937 g(13);
  const double h = 1e-5;
  double worst = 0.0, worst_opt = 0.0;
  double min_no_kh = 1e300, min_kh_no_tinv = 1e300, min_one_side = 1e300;
  for (FrameRule rule : {FrameRule::best_fit, FrameRule::side12}) {
    for (int t = 0; t < 6; ++t) {
      const Tri X = random_triangle(g);
      // Deformational rotations up to ~1.5 rad exercise T_s⁻¹ and K_h far from the linear range.
      const double srot = t < 3 ? 0.4 : 0.9;
      const State s = random_state(X, g, 0.1, srot);
      const CrShellTriangle el = with_random_element(X, g, rule);
      const Mat18 kfd = fd_tangent(el, s, h);
      Vec18 f;
      Mat18 k;
      el.force_and_tangent(s.x, s.R, f, k);
      worst = std::max(worst, rel_error(k, kfd));
      min_no_kh = std::min(min_no_kh, rel_error(el.tangent_variant(s.x, s.R, TangentForm::without_kh), kfd));
      min_kh_no_tinv = std::min(
          min_kh_no_tinv, rel_error(el.tangent_variant(s.x, s.R, TangentForm::kh_without_ts_inverse), kfd));
      min_one_side =
          std::min(min_one_side, rel_error(el.tangent_variant(s.x, s.R, TangentForm::ba_one_side), kfd));
      // The real local element at a moderately large deformation.
      const CrShellTriangle eo = with_opt_dkt(X, rule);
      const State so = random_state(X, g, 0.02, 0.3);
      Mat18 ko;
      eo.force_and_tangent(so.x, so.R, f, ko);
      worst_opt = std::max(worst_opt, rel_error(ko, fd_tangent(eo, so, h)));
    }
  }
  // Central FD with h = 1e-5 on O(1) geometry: truncation (h²/6)|f'''| ~ 1e-10
  // and round-off ε|f|/h ~ 1e-11 relative; 1e-6 leaves four orders above that for the
  // larger third derivatives at large rotations, and every known mistake below exceeds it
  // by at least 1000x.
  EXPECT_TRUE(
      fsi::testing::report_at_most("cr_shell: K_g vs FD (random local K)", "max rel. error", worst, 1e-6));
  EXPECT_TRUE(
      fsi::testing::report_at_most("cr_shell: K_g vs FD (OPT-DKT)", "max rel. error", worst_opt, 1e-6));
  // Each known mistake must be caught by the same check with a wide margin
  // (≥ 1000× its bound), otherwise the check above would prove nothing.
  EXPECT_TRUE(fsi::testing::report_at_least("cr_shell: FD check catches missing K_h", "min rel. error",
                                            min_no_kh, 1e-3));
  EXPECT_TRUE(fsi::testing::report_at_least("cr_shell: FD check catches K_h without T_s^-1", "min rel. error",
                                            min_kh_no_tinv, 1e-3));
  EXPECT_TRUE(fsi::testing::report_at_least("cr_shell: FD check catches T_s^-1 on one side only",
                                            "min rel. error", min_one_side, 1e-3));
}

TEST(CrShell, LinearLimitReproducesTheLocalStiffness) {
  // In the undeformed state f_l = 0 and K_l of a real element annihilates the
  // rigid modes, so K_g = E K_l Eᵀ with E = diag(R_0).
  std::mt19937 g(14);
  double worst = 0.0;
  for (int t = 0; t < 5; ++t) {
    const Tri X = random_triangle(g);
    const CrShellTriangle el = with_opt_dkt(X);
    Rots R;
    R.fill(Mat3::Identity());
    Vec18 f;
    Mat18 k;
    el.force_and_tangent(X, R, f, k);
    Vec18 p;
    Mat18 kl;
    el.local_element().force_and_tangent(Vec18::Zero(), p, kl);
    const Mat18 e = block_rotation(el.initial().R0);
    worst = std::max(worst, rel_error(k, e * kl * e.transpose()));
  }
  // Same arithmetic up to round-off in P (entries O(1)) times K_l.
  EXPECT_TRUE(
      fsi::testing::report_at_most("cr_shell: undeformed K_g = E K_l Eᵀ", "max rel. error", worst, 1e-12));
}

TEST(CrShell, ForceAndTangentAreObjective) {
  std::mt19937 g(15);
  double worst_f = 0.0, worst_k = 0.0;
  for (FrameRule rule : {FrameRule::best_fit, FrameRule::side12}) {
    for (int t = 0; t < 6; ++t) {
      const Tri X = random_triangle(g);
      const CrShellTriangle el = t % 2 ? with_random_element(X, g, rule) : with_opt_dkt(X, rule);
      const State s = random_state(X, g, 0.05, 0.5);
      const Mat3 q = rotation::exp_map(normal3(g).normalized() * 2.9);
      const Vec3 c(3.0, -2.0, 1.0);
      State r;
      for (int i = 0; i < 3; ++i) {
        r.x[i] = q * s.x[i] + c;
        r.R[i] = q * s.R[i];
      }
      Vec18 f, fr;
      Mat18 k, kr;
      el.force_and_tangent(s.x, s.R, f, k);
      el.force_and_tangent(r.x, r.R, fr, kr);
      const Mat18 qb = block_rotation(q);
      worst_f = std::max(worst_f, (fr - qb * f).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff());
      worst_k = std::max(worst_k, rel_error(kr, qb * k * qb.transpose()));
    }
  }
  // Round-off of the frame and log map (O(1) angles, coordinates O(5)) times the
  // conditioning of f ~ K p with small p: 1e-10 relative.
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: objectivity of f", "max rel. error", worst_f, 1e-10));
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: objectivity of K", "max rel. error", worst_k, 1e-10));
}

TEST(CrShell, BestFitFrameIsIndependentOfNodeNumbering) {
  // Cyclic renumbering (1,2,3) → (2,3,1): same physical element, same state.
  // With the best-fit frame the forces agree to round-off; the side12 rule of
  // seed eq. 8 differs at second order in the strain (reported, not asserted small).
  std::mt19937 g(16);
  double worst_bf = 0.0, worst_k = 0.0, min_side = 1e300;
  for (int t = 0; t < 6; ++t) {
    const Tri X = random_triangle(g);
    const State s = random_state(X, g, 0.03, 0.3);
    const Tri X2{X[1], X[2], X[0]};
    State s2;
    s2.x = {s.x[1], s.x[2], s.x[0]};
    s2.R = {s.R[1], s.R[2], s.R[0]};
    // Renumbered 18-vector: node i of the second element is node i+1 of the first.
    auto renumber = [](const Vec18& v) {
      Vec18 w;
      for (int i = 0; i < 3; ++i) w.segment<6>(6 * i) = v.segment<6>(6 * ((i + 1) % 3));
      return w;
    };
    for (FrameRule rule : {FrameRule::best_fit, FrameRule::side12}) {
      const CrShellTriangle a = with_opt_dkt(X, rule), b = with_opt_dkt(X2, rule);
      Vec18 fa, fb;
      Mat18 ka, kb;
      a.force_and_tangent(s.x, s.R, fa, ka);
      b.force_and_tangent(s2.x, s2.R, fb, kb);
      const double df = (renumber(fa) - fb).cwiseAbs().maxCoeff() / fa.cwiseAbs().maxCoeff();
      if (rule == FrameRule::best_fit) {
        worst_bf = std::max(worst_bf, df);
        Mat18 kp;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            kp.block<6, 6>(6 * i, 6 * j) = ka.block<6, 6>(6 * ((i + 1) % 3), 6 * ((j + 1) % 3));
        worst_k = std::max(worst_k, rel_error(kb, kp));
      } else {
        min_side = std::min(min_side, df);
      }
    }
  }
  // Round-off only (different summation order and a different R_0): 1e-10.
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: renumbering invariance of f (best_fit)",
                                           "max rel. diff.", worst_bf, 1e-10));
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: renumbering invariance of K (best_fit)",
                                           "max rel. diff.", worst_k, 1e-10));
  // The seed's side-1→2 frame is numbering dependent; this documents by how much.
  fsi::testing::report("cr_shell: renumbering dependence of f (side12, strain ~3%)", "min rel. diff.",
                       min_side, 1e-10, min_side > 1e-10);
  EXPECT_GT(min_side, 1e-10);
}

// Newton on one OPT-DKT triangle, nodes 1 and 2 clamped, node 3 loaded by a
// transverse and an in-plane force; returns the residual norms and the final
// rotation angle of node 3. R ← exp(Δφ) R (multiplicative update).
std::vector<double> newton_single_element(TangentForm form, double& angle) {
  const Tri X{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 1, 0)};
  const CrShellTriangle el = with_opt_dkt(X);
  Tri x = X;
  Rots R;
  R.fill(Mat3::Identity());
  Vec18 fext = Vec18::Zero();
  fext.segment<3>(12) = Vec3(0.05, 0.0, 0.004);
  fext.segment<3>(15) = Vec3(0.004, -0.002, 0.0);  // fixed spatial moment (K_h matters)
  std::vector<double> res;
  for (int it = 0; it < 40; ++it) {
    const Vec18 f = el.internal_force(x, R);
    const Mat18 k = el.tangent_variant(x, R, form);
    const Eigen::Matrix<double, 6, 1> r = (f - fext).segment<6>(12);
    res.push_back(r.norm());
    if (r.norm() < 1e-13 * fext.norm()) break;
    const Eigen::Matrix<double, 6, 1> d = k.block<6, 6>(12, 12).partialPivLu().solve(-r);
    x[2] += d.head<3>();
    R[2] = rotation::exp_map(d.tail<3>()) * R[2];
  }
  angle = rotation::log_map(R[2]).norm();
  return res;
}

// Quadratic-convergence constant max_k e_{k+1} e_0/e_k² over the asymptotic
// iterates (e_k < 1e-3 e_0) whose successor is above the round-off floor
// (1e-12 e_0; the floor itself is ~1e-13 e_0). Bounded for quadratic
// convergence; it grows like 1/e_k for linear convergence.
double quadratic_constant(const std::vector<double>& e) {
  double c = 0.0;
  for (std::size_t k = 0; k + 1 < e.size(); ++k)
    if (e[k] < 1e-3 * e[0] && e[k + 1] > 1e-12 * e[0]) c = std::max(c, e[k + 1] * e[0] / (e[k] * e[k]));
  return c;
}

TEST(CrShell, NewtonConvergesQuadraticallyWithMultiplicativeUpdates) {
  double angle = 0.0;
  const auto res = newton_single_element(TangentForm::consistent, angle);
  ASSERT_LT(res.back(), 1e-13 * res.front());  // converged to round-off
  EXPECT_GT(angle, 0.3);                       // the test is geometrically nonlinear
  double angle_bad = 0.0;
  const auto bad = newton_single_element(TangentForm::without_kh, angle_bad);
  // Measured: ~0.2 for the consistent tangent, ~6e8 without K_h (linear rate
  // ~0.1-0.3). 1e3 and 1e5 separate bounded from growing with two orders each side.
  EXPECT_TRUE(fsi::testing::report_at_most("cr_shell: Newton quadratic constant (consistent K)",
                                           "max e_{k+1} e_0/e_k^2", quadratic_constant(res), 1e3));
  EXPECT_TRUE(fsi::testing::report_at_least("cr_shell: Newton quadratic constant (K without K_h)",
                                            "max e_{k+1} e_0/e_k^2", quadratic_constant(bad), 1e5));
  EXPECT_LT(res.size(), bad.size());
}

TEST(CrShell, BadInputIsRejected) {
  std::mt19937 g(17);
  const Tri X = random_triangle(g);
  EXPECT_THROW(CrShellTriangle(X, nullptr), InputError);
  EXPECT_THROW(CrShellTriangle(X, std::make_unique<RandomLinearElement>(2.0, g)), InputError);  // wrong area
  const CrShellTriangle el = with_opt_dkt(X);
  Rots R;
  R.fill(Mat3::Identity());
  Tri x = X;
  x[2].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(el.internal_force(x, R), NumericalError);
  const Tri collapsed{X[0], X[1], 0.5 * (X[0] + X[1])};
  EXPECT_THROW(el.internal_force(collapsed, R), NumericalError);
}

}  // namespace
