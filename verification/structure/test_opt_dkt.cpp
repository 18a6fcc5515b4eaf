// Verification of structure/opt_dkt: the seed's local flat-shell triangle OPT-DKT
// (seed eq. 12, K_L; Khosravi, Ganesan & Sedaghati 2007) = Felippa's OPT membrane +
// Batoz's DKT plate, with membrane-bending coupling B. References are analytic:
// the six rigid motions, exact energies and patch fields of constant membrane
// strain and curvature (also with B ≠ 0), invariance under in-plane rotation.
#include "structure/opt_dkt.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "structure/patch_assembly.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi::structure;
using fsi::testing::generic_triangle;
using fsi::testing::report_at_least;
using fsi::testing::report_at_most;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// A section with membrane-bending coupling, as an unsymmetric laminate would have.
class CoupledSection final : public ShellSection {
 public:
  CoupledSection() {
    a_ << 5.0, 1.2, 0.7, 1.2, 3.0, -0.4, 0.7, -0.4, 1.5;
    b_ << 0.3, 0.1, 0.0, 0.1, -0.2, 0.05, 0.0, 0.05, 0.1;
    d_ << 0.4, 0.11, 0.06, 0.11, 0.25, -0.03, 0.06, -0.03, 0.12;
  }
  Eigen::Matrix3d A() const override { return a_; }
  Eigen::Matrix3d B() const override { return b_; }
  Eigen::Matrix3d D() const override { return d_; }
  double thickness() const override { return 0.2; }
  double mass_per_area() const override { return 1.0; }
  double rotary_inertia_per_area() const override { return 1.0; }
  Eigen::Matrix3d a_, b_, d_;
};

// Linear membrane field + quadratic deflection: constant ε and κ.
struct ShellField {
  Eigen::Vector3d eps{1e-3, -2e-3, 1.5e-3};  // ε_xx, ε_yy, γ_xy
  Eigen::Vector3d kap{0.5, -0.3, 0.8};       // κ_xx, κ_yy, 2κ_xy
  double omega = 0.2e-3, u0 = 1e-3, v0 = -2e-3, w0 = 3e-3, wx = 0.1, wy = -0.2;
  Eigen::Matrix<double, 6, 1> at(const Eigen::Vector2d& p) const {
    const double x = p.x(), y = p.y();
    // u,y = ½γ − ω, v,x = ½γ + ω
    const double u = u0 + eps(0) * x + (0.5 * eps(2) - omega) * y;
    const double v = v0 + (0.5 * eps(2) + omega) * x + eps(1) * y;
    const double w = w0 + wx * x + wy * y - 0.5 * (kap(0) * x * x + kap(1) * y * y + kap(2) * x * y);
    const double w_x = wx - kap(0) * x - 0.5 * kap(2) * y, w_y = wy - kap(1) * y - 0.5 * kap(2) * x;
    Eigen::Matrix<double, 6, 1> d;
    d << u, v, w, w_y, -w_x, omega;
    return d;
  }
};

Vec18 nodal(const std::array<Eigen::Vector2d, 3>& xy, const ShellField& f) {
  Vec18 p;
  for (int i = 0; i < 3; ++i) p.segment<6>(6 * i) = f.at(xy[i]);
  return p;
}

TEST(OptDkt, ExactlySixZeroEnergyModes) {
  const auto xy = generic_triangle();
  const IsotropicSection s(2e5, 0.3, 0.05, 1.0);
  const OptDkt el(xy, s);
  const Mat18& k = el.stiffness();
  Eigen::SelfAdjointEigenSolver<Mat18> es(k);
  const auto& lam = es.eigenvalues();
  const double lmax = lam(17);
  // Threshold 1e-10·λmax: round-off zeros are ~1e-16·λmax; the smallest physical
  // eigenvalue (bending, ∝ t²/12ℓ² ≈ 2e-4 of membrane) is ~1e-6·λmax.
  int zeros = 0;
  for (int i = 0; i < 18; ++i) zeros += std::abs(lam(i)) < 1e-10 * lmax;
  EXPECT_EQ(zeros, 6);
  EXPECT_TRUE(
      report_at_most("OPT-DKT: free element", "|lambda_6|/lambda_max", std::abs(lam(5)) / lmax, 1e-13));
  EXPECT_TRUE(report_at_least("OPT-DKT: free element", "lambda_7/lambda_max", lam(6) / lmax, 1e-8));
  // The six rigid motions: translations and rotations about x, y, z (u = ω × r,
  // nodal rotation = ω).
  double worst = 0.0;
  for (int m = 0; m < 6; ++m) {
    Vec18 r;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d x(xy[i].x(), xy[i].y(), 0.0);
      Eigen::Vector3d t = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
      if (m < 3)
        t(m) = 1.0;
      else
        w(m - 3) = 1.0;
      r.segment<3>(6 * i) = t + w.cross(x);
      r.segment<3>(6 * i + 3) = w;
    }
    worst = std::max(worst, (k * r).norm() / k.norm());
  }
  EXPECT_TRUE(report_at_most("OPT-DKT: six rigid motions", "max |K r|/|K|", worst, 20 * kEps));
  EXPECT_TRUE(
      report_at_most("OPT-DKT: symmetry", "|K-K^T|/|K|", (k - k.transpose()).norm() / k.norm(), 4 * kEps));
}

TEST(OptDkt, EnergyOfConstantStrainAndCurvatureIsExactWithCoupling) {
  // For constant ε and κ (θz = continuum rotation) all three parts are exact:
  // ½ pᵀKp = ½ A (εᵀAε + 2εᵀBκ + κᵀDκ).
  const CoupledSection s;
  const auto xy = generic_triangle();
  const OptDkt el(xy, s);
  const ShellField f;
  const Vec18 p = nodal(xy, f);
  const double u = 0.5 * p.dot(el.stiffness() * p);
  const double exact =
      0.5 * el.area() * (f.eps.dot(s.a_ * f.eps) + 2.0 * f.eps.dot(s.b_ * f.kap) + f.kap.dot(s.d_ * f.kap));
  // Coupling energy alone (the part a wrong coupling block would spoil) is ~40% of u.
  EXPECT_TRUE(report_at_most("OPT-DKT: energy of constant (eps, kappa) with B != 0", "rel. error",
                             std::abs(u - exact) / exact, 1e-13));  // round-off of the quadratic form
  const StressResultants r = el.resultants(p);
  EXPECT_LT((r.membrane - (s.a_ * f.eps + s.b_ * f.kap)).norm(), 1e-13);
  EXPECT_LT((r.bending - (s.b_ * f.eps + s.d_ * f.kap)).norm(), 1e-13);
  EXPECT_LT((el.membrane_strain(p) - f.eps).norm(), 1e-15);
  EXPECT_LT((el.curvature(p) - f.kap).norm(), 1e-14);
}

void patch_test(const ShellSection& s, const std::string& name) {
  const auto mesh = fsi::testing::macneal_harder_patch();
  const int nn = static_cast<int>(mesh.nodes.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(6 * nn, 6 * nn);
  std::vector<OptDkt> el;
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
    el.emplace_back(mesh.corners(static_cast<int>(e)), s);
    fsi::testing::scatter(k, mesh.triangles[e], 6, el.back().stiffness());
  }
  const ShellField f;
  Eigen::VectorXd exact(6 * nn);
  for (int i = 0; i < nn; ++i) exact.segment<6>(6 * i) = f.at(mesh.nodes[i]);
  std::vector<int> fixed;
  for (int i : mesh.boundary)
    for (int c = 0; c < 6; ++c) fixed.push_back(6 * i + c);
  const Eigen::VectorXd x = fsi::testing::solve_prescribed(k, Eigen::VectorXd::Zero(6 * nn), fixed, exact);
  const double disp_err = (x - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
  const Eigen::Vector3d n_ex = s.A() * f.eps + s.B() * f.kap, m_ex = s.B() * f.eps + s.D() * f.kap;
  double res_err = 0.0;
  for (std::size_t e = 0; e < el.size(); ++e) {
    const StressResultants r = el[e].resultants(fsi::testing::gather(x, mesh.triangles[e], 6));
    res_err = std::max(
        {res_err, (r.membrane - n_ex).norm() / n_ex.norm(), (r.bending - m_ex).norm() / m_ex.norm()});
  }
  // Dense solve, condition ~1e4-1e6 (membrane and bending scales differ): round-off.
  EXPECT_TRUE(
      report_at_most("OPT-DKT: membrane+bending patch, " + name, "max rel. nodal error", disp_err, 1e-11));
  EXPECT_TRUE(
      report_at_most("OPT-DKT: membrane+bending patch, " + name, "max rel. resultant error", res_err, 1e-10));
}

TEST(OptDkt, PatchTestMacNealHarder) {
  patch_test(IsotropicSection(1e4, 0.3, 0.01, 1.0), "isotropic");
  patch_test(CoupledSection(), "coupled laminate-like A, B, D");
}

TEST(OptDkt, InvariantUnderInPlaneRotation) {
  const auto xy = generic_triangle();
  const IsotropicSection s(1.0, 0.3, 0.1, 1.0);
  const OptDkt e0(xy, s);
  const double phi = -1.1;
  Eigen::Matrix2d r;
  r << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  const OptDkt e1({r * xy[0], r * xy[1], r * xy[2]}, s);
  Mat18 t = Mat18::Zero();
  for (int i = 0; i < 3; ++i) {
    t.block<2, 2>(6 * i, 6 * i) = r;          // (u, v)
    t(6 * i + 2, 6 * i + 2) = 1.0;            // w
    t.block<2, 2>(6 * i + 3, 6 * i + 3) = r;  // (θx, θy)
    t(6 * i + 5, 6 * i + 5) = 1.0;            // θz
  }
  const double rel = (e1.stiffness() - t * e0.stiffness() * t.transpose()).norm() / e0.stiffness().norm();
  EXPECT_TRUE(report_at_most("OPT-DKT: invariance under in-plane rotation", "rel. difference", rel, 1e-13));
}

TEST(OptDkt, LinearForceAndTangent) {
  const OptDkt el(generic_triangle(), IsotropicSection(1.0, 0.3, 0.1, 1.0));
  Vec18 p = Vec18::LinSpaced(18, -1.0, 1.0), f;
  Mat18 k;
  el.force_and_tangent(p, f, k);
  EXPECT_EQ((k - el.stiffness()).norm(), 0.0);
  EXPECT_LT((f - el.stiffness() * p).norm(), 1e-15 * f.norm() + 1e-300);
  p(7) = std::nan("");
  EXPECT_THROW(el.force_and_tangent(p, f, k), fsi::NumericalError);
  EXPECT_THROW(el.resultants(p), fsi::NumericalError);
}

TEST(OptDkt, Beta0PassesThrough) {
  const IsotropicSection s(1.0, 0.3, 0.1, 1.0);
  EXPECT_NEAR(OptDkt(generic_triangle(), s).membrane().beta0(), 0.32, 4 * kEps);
  EXPECT_DOUBLE_EQ(OptDkt(generic_triangle(), s, 0.5).membrane().beta0(), 0.5);
}

TEST(OptDkt, RejectsDegenerateTriangleAndBadSection) {
  const IsotropicSection s(1.0, 0.3, 0.1, 1.0);
  try {
    OptDkt({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0.5, 1e-15)}, s);
    FAIL() << "no error for a sliver triangle";
  } catch (const fsi::InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("area = 5e-16"), std::string::npos) << w;
    EXPECT_NE(w.find("(0.5, 1e-15)"), std::string::npos) << w;
  }
  // A still valid but thin triangle just above the threshold is accepted.
  EXPECT_NO_THROW(OptDkt({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0.5, 1e-6)}, s));
  CoupledSection bad;
  bad.b_(0, 1) = 0.5;  // B ≠ Bᵀ
  EXPECT_THROW(OptDkt(generic_triangle(), bad), fsi::InputError);
}

}  // namespace
