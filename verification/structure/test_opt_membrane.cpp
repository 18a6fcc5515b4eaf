// Verification of structure/opt_membrane: Felippa's (2003) OPT membrane triangle
// with drilling rotations, the membrane half of the seed's OPT-DKT (seed eq. 12).
// References are analytic: rigid motions, linear (constant-strain) fields on
// distorted patches, the rosette's definition, beam theory for in-plane bending.
#include "structure/opt_membrane.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "structure/patch_assembly.hpp"
#include "structure/shell_section.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi::structure;
using fsi::testing::generic_triangle;
using fsi::testing::report_at_least;
using fsi::testing::report_at_most;
constexpr double kEps = std::numeric_limits<double>::epsilon();

Eigen::Matrix3d isotropic_a(double e, double nu, double t) {
  return IsotropicSection(e, nu, t, 0.0).A();
}

// A fully populated symmetric positive definite membrane stiffness (an anisotropic
// laminate would look like this): patch tests must hold for any A.
Eigen::Matrix3d anisotropic_a() {
  Eigen::Matrix3d a;
  a << 5.0, 1.2, 0.7, 1.2, 3.0, -0.4, 0.7, -0.4, 1.5;
  return a;
}

// Exact linear field u = u0 + a·x + b·y, v = v0 + c·x + d·y, θz = ½(v,x − u,y).
struct LinearField {
  double u0, a, b, v0, c, d;
  Eigen::Vector3d at(const Eigen::Vector2d& p) const {
    return {u0 + a * p.x() + b * p.y(), v0 + c * p.x() + d * p.y(), 0.5 * (c - b)};
  }
  Eigen::Vector3d strain() const { return {a, d, b + c}; }
};

Vec9 nodal(const std::array<Eigen::Vector2d, 3>& xy, const LinearField& f) {
  Vec9 d;
  for (int i = 0; i < 3; ++i) d.segment<3>(3 * i) = f.at(xy[i]);
  return d;
}

TEST(OptMembrane, QMatricesSumToZero) {
  const OptMembrane m(generic_triangle(), isotropic_a(1.0, 0.3, 0.1), 0.1);
  const Eigen::Matrix3d sum = m.q(1) + m.q(2) + m.q(3);
  const double rel = sum.norm() / m.q(1).norm();
  // Entries are sums of three O(1) multiples of the same factor: a few ulps.
  EXPECT_TRUE(report_at_most("OPT: Felippa's check Q1+Q2+Q3 = 0", "|Q1+Q2+Q3|/|Q1|", rel, 8 * kEps));
}

TEST(OptMembrane, RosetteMapsSideStrainsToCartesian) {
  const auto xy = generic_triangle();
  const OptMembrane m(xy, isotropic_a(1.0, 0.3, 0.1), 0.1);
  std::mt19937 g(3);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d eps(n(g), n(g), n(g));  // ε_xx, ε_yy, γ_xy
    // Extensional strain along side i→j: c_x² ε_xx + c_y² ε_yy + c_x c_y γ_xy.
    auto along = [&](int i, int j) {
      const Eigen::Vector2d c = (xy[j] - xy[i]).normalized();
      return c.x() * c.x() * eps(0) + c.y() * c.y() * eps(1) + c.x() * c.y() * eps(2);
    };
    const Eigen::Vector3d nat(along(0, 1), along(1, 2), along(2, 0));  // sides 12, 23, 31
    worst = std::max(worst, (m.rosette() * nat - eps).norm() / eps.norm());
  }
  // Products of O(1) geometry divided by 4A² ≈ 0.7: round-off of ~10 operations.
  EXPECT_TRUE(report_at_most("OPT: strain-gauge rosette T_e", "max rel. error", worst, 50 * kEps));
}

TEST(OptMembrane, HierarchicalRotationsVanishForLinearFields) {
  const auto xy = generic_triangle();
  const OptMembrane m(xy, isotropic_a(1.0, 0.3, 0.1), 0.1);
  const LinearField f{0.3, 0.7, -1.1, -0.2, 0.4, 0.9};
  Vec9 d = nodal(xy, f);
  EXPECT_LT(m.hierarchical_rotation().operator*(d).norm(), 20 * kEps);  // O(1) sums: round-off
  // A nodal drilling rotation in excess of the continuum rotation shows up as θ̃.
  d(5) += 0.25;
  const Eigen::Vector3d th = m.hierarchical_rotation() * d;
  EXPECT_NEAR(th(1), 0.25, 20 * kEps);
  EXPECT_NEAR(th(0), 0.0, 20 * kEps);
  EXPECT_NEAR(th(2), 0.0, 20 * kEps);
}

TEST(OptMembrane, ThreeRigidModesAndSymmetry) {
  const auto xy = generic_triangle();
  const OptMembrane m(xy, isotropic_a(2.0e5, 0.3, 0.01), 0.01);
  const Mat9& k = m.stiffness();
  EXPECT_TRUE(
      report_at_most("OPT: symmetry", "|K-K^T|/|K|", (k - k.transpose()).norm() / k.norm(), 4 * kEps));
  Eigen::SelfAdjointEigenSolver<Mat9> es(k);
  const auto& lam = es.eigenvalues();
  const double lmax = lam.maxCoeff();
  // Zero eigenvalues are round-off, ~1e-15·λmax; physical ones are ≥ ~1e-2·λmax
  // for this well-shaped triangle, so 1e-10·λmax separates them with margin.
  int zeros = 0;
  for (int i = 0; i < 9; ++i) zeros += std::abs(lam(i)) < 1e-10 * lmax;
  EXPECT_EQ(zeros, 3);
  EXPECT_TRUE(report_at_least("OPT: free element", "lambda_4/lambda_max", lam(3) / lmax, 1e-4));
  // The rigid motions themselves (translations; rotation u = −ωy, v = ωx, θz = ω).
  const LinearField tx{1, 0, 0, 0, 0, 0}, ty{0, 0, 0, 1, 0, 0}, rz{0, 0, -1, 0, 1, 0};
  double worst = 0.0;
  for (const auto& f : {tx, ty, rz}) worst = std::max(worst, (k * nodal(xy, f)).norm() / k.norm());
  EXPECT_TRUE(report_at_most("OPT: rigid motions", "|K r|/|K|", worst, 20 * kEps));
}

TEST(OptMembrane, Beta0FromPoissonRatio) {
  EXPECT_DOUBLE_EQ(OptMembrane::beta0_from(isotropic_a(1.0, 0.0, 1.0)), 0.5);
  EXPECT_NEAR(OptMembrane::beta0_from(isotropic_a(1.0, 0.3, 1.0)), 0.5 * (1.0 - 0.36), 4 * kEps);
  EXPECT_DOUBLE_EQ(OptMembrane::beta0_from(isotropic_a(1.0, 0.499, 1.0)), 0.01);  // guarded
  const OptMembrane m(generic_triangle(), isotropic_a(1.0, 0.3, 1.0), 1.0);
  EXPECT_NEAR(m.beta0(), 0.32, 4 * kEps);
  const OptMembrane m2(generic_triangle(), isotropic_a(1.0, 0.3, 1.0), 1.0, 0.7);
  EXPECT_DOUBLE_EQ(m2.beta0(), 0.7);
  // The higher-order stiffness is linear in β0; the basic one does not depend on it.
  EXPECT_NEAR((m2.higher_order_stiffness() * 0.32 / 0.7 - m.higher_order_stiffness()).norm(), 0.0,
              1e-14 * m.stiffness().norm());
  EXPECT_EQ((m2.basic_stiffness() - m.basic_stiffness()).norm(), 0.0);
}

// Constant-strain patch test (test B of MacNeal & Harder): the exact linear field
// on the boundary nodes, the interior nodes solved for, must reproduce the field
// and the strain everywhere to round-off.
void patch_test(const fsi::testing::PatchMesh& mesh, const Eigen::Matrix3d& a, const std::string& name) {
  const int nn = static_cast<int>(mesh.nodes.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3 * nn, 3 * nn);
  std::vector<OptMembrane> el;
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
    el.emplace_back(mesh.corners(static_cast<int>(e)), a, 0.05);
    fsi::testing::scatter(k, mesh.triangles[e], 3, el.back().stiffness());
  }
  const LinearField f{1e-3, 2e-3, -1e-3, 0.5e-3, 3e-3, -2e-3};
  Eigen::VectorXd exact(3 * nn);
  for (int i = 0; i < nn; ++i) exact.segment<3>(3 * i) = f.at(mesh.nodes[i]);
  std::vector<int> fixed;
  for (int i : mesh.boundary)
    for (int c = 0; c < 3; ++c) fixed.push_back(3 * i + c);
  const Eigen::VectorXd x = fsi::testing::solve_prescribed(k, Eigen::VectorXd::Zero(3 * nn), fixed, exact);
  const double disp_err = (x - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
  double strain_err = 0.0, stress_err = 0.0;
  for (std::size_t e = 0; e < el.size(); ++e) {
    const Vec9 d = fsi::testing::gather(x, mesh.triangles[e], 3);
    strain_err = std::max(strain_err, (el[e].strain(d) - f.strain()).norm() / f.strain().norm());
    stress_err = std::max(stress_err, (el[e].resultant(d) - a * f.strain()).norm() / (a * f.strain()).norm());
  }
  // Round-off of a dense solve with condition number ~1e2-1e4 for these small
  // distorted patches: measured 1e-16..1e-14; 1e-12 is still round-off.
  EXPECT_TRUE(report_at_most("OPT: constant-strain patch, " + name, "max rel. nodal error", disp_err, 1e-12));
  EXPECT_TRUE(
      report_at_most("OPT: constant-strain patch, " + name, "max rel. strain error", strain_err, 1e-12));
  EXPECT_LT(stress_err, 1e-12);
}

TEST(OptMembrane, ConstantStrainPatchMacNealHarder) {
  patch_test(fsi::testing::macneal_harder_patch(), isotropic_a(1e6, 0.25, 0.001),
             "MacNeal-Harder, isotropic");
  patch_test(fsi::testing::macneal_harder_patch(), anisotropic_a(), "MacNeal-Harder, anisotropic A");
}

TEST(OptMembrane, ConstantStrainPatchJitteredGrid) {
  patch_test(fsi::testing::jittered_grid(4, 2.0, 1.0, 0.25, 7), isotropic_a(70e9, 0.33, 0.002),
             "jittered 4x4 grid");
}

// Felippa's (2003) bending test, the sense in which OPT is "optimal": a rectangular
// mesh unit (two triangles) given the exact plane-stress pure-bending field
//   x-bending: u = −κxy, v = ½κ(x² + νy²), θz = κx;  y-bending: u = ½κ(y² + νx²), v = −κxy, θz = −κy
// stores exactly the energy of the continuum, ½ E h κ² ∫ y² dA (resp. x²), for any
// aspect ratio, with β0 = ½(1 − 4ν²).
double bending_energy_ratio(double lx, double ly, double nu, bool y_bending, bool flip, double beta0 = -1.0) {
  const double e = 1000.0, h = 0.1, kap = 0.01;
  const Eigen::Matrix3d a = isotropic_a(e, nu, h);
  const std::array<Eigen::Vector2d, 4> p = {Eigen::Vector2d(-lx / 2, -ly / 2),
                                            Eigen::Vector2d(lx / 2, -ly / 2), Eigen::Vector2d(lx / 2, ly / 2),
                                            Eigen::Vector2d(-lx / 2, ly / 2)};
  auto mode = [&](const Eigen::Vector2d& q) {
    const double x = q.x(), y = q.y();
    if (y_bending) return Eigen::Vector3d(0.5 * kap * (y * y + nu * x * x), -kap * x * y, -kap * y);
    return Eigen::Vector3d(-kap * x * y, 0.5 * kap * (x * x + nu * y * y), kap * x);
  };
  std::array<std::array<int, 3>, 2> tris = {{{0, 1, 2}, {0, 2, 3}}};
  if (flip) tris = {{{0, 1, 3}, {1, 2, 3}}};
  double u = 0.0;
  for (const auto& t : tris) {
    const std::array<Eigen::Vector2d, 3> xy = {p[t[0]], p[t[1]], p[t[2]]};
    const OptMembrane m = beta0 > 0.0 ? OptMembrane(xy, a, h, beta0) : OptMembrane(xy, a, h);
    Vec9 d;
    for (int i = 0; i < 3; ++i) d.segment<3>(3 * i) = mode(xy[i]);
    u += 0.5 * d.dot(m.stiffness() * d);
  }
  const double exact = 0.5 * e * h * kap * kap * lx * ly * (y_bending ? lx * lx : ly * ly) / 12.0;
  return u / exact;
}

TEST(OptMembrane, BendingExactMeshUnitsOfAnyAspectRatio) {
  double worst = 0.0;
  for (double aspect : {0.125, 0.5, 1.0, 2.0, 8.0})
    for (double nu : {0.0, 0.3})
      for (bool yb : {false, true})
        for (bool flip : {false, true}) {
          const double r = bending_energy_ratio(aspect, 1.0, nu, yb, flip);
          worst = std::max(worst, std::abs(r - 1.0));
        }
  // Exact by design: round-off of the 9×9 quadratic form, whose entries span the
  // aspect ratio squared (64): measured 6e-13 at aspect 1/8, bound 5e-12.
  EXPECT_TRUE(report_at_most("OPT: bending test, mesh units of aspect 1/8..8, nu = 0, 0.3", "max |r - 1|",
                             worst, 5e-12));
  // The check can fail: a β0 that is not Felippa's optimum breaks it (β0 = ½ is
  // optimal only for ν = 0).
  EXPECT_GT(std::abs(bending_energy_ratio(2.0, 1.0, 0.3, false, false, 0.5) - 1.0), 0.05);
}

// In-plane pure bending of a cantilever L × b (ν = 0), n layers deep and 4n units
// long, tip moment M applied as the consistent nodal loads of the linear tip stress
// σ = −M y / I; root u = v = 0. Beam theory (exact in plane stress for ν = 0:
// u = −Mxy/EI, v = Mx²/2EI) gives v_tip = M L²/(2EI). OPT is bending-exact only in
// the energy sense above: its nodal drilling rotations are free and the exact field
// is not the discrete solution, so the tip deflection carries an error that must
// vanish at second order under refinement.
double tip_error(int ny, double aspect) {
  const double e = 1000.0, h = 0.1, moment = 2.0, depth = 1.0;
  const int nx = 4 * ny;
  const double length = nx * aspect * depth / ny;
  const Eigen::Matrix3d a = isotropic_a(e, 0.0, h);
  const int nn = (nx + 1) * (ny + 1);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  std::vector<Eigen::Vector2d> xy(nn);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) xy[id(i, j)] = {length * i / nx, depth * (double(j) / ny - 0.5)};
  std::vector<Eigen::Triplet<double>> trip;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n00 = id(i, j), n10 = id(i + 1, j), n11 = id(i + 1, j + 1), n01 = id(i, j + 1);
      for (const std::array<int, 3>& t :
           {std::array<int, 3>{n00, n10, n11}, std::array<int, 3>{n00, n11, n01}}) {
        const OptMembrane el({xy[t[0]], xy[t[1]], xy[t[2]]}, a, h);
        for (int p = 0; p < 9; ++p)
          for (int q = 0; q < 9; ++q)
            trip.emplace_back(3 * t[p / 3] + p % 3, 3 * t[q / 3] + q % 3, el.stiffness()(p, q));
      }
    }
  const double inertia = h * depth * depth * depth / 12.0;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * nn);
  for (int j = 0; j < ny; ++j) {  // linear traction on each tip segment: F = h ℓ (2 t_a + t_b)/6
    const double ya = xy[id(nx, j)].y(), yb = xy[id(nx, j + 1)].y(), seg = yb - ya;
    const double ta = -moment * ya / inertia, tb = -moment * yb / inertia;
    f(3 * id(nx, j)) += h * seg * (2.0 * ta + tb) / 6.0;
    f(3 * id(nx, j + 1)) += h * seg * (ta + 2.0 * tb) / 6.0;
  }
  // Root u = v = 0 by penalty-free elimination: replace those rows/columns by identity.
  std::vector<char> fixed(3 * nn, 0);
  for (int j = 0; j <= ny; ++j) fixed[3 * id(0, j)] = fixed[3 * id(0, j) + 1] = 1;
  std::vector<Eigen::Triplet<double>> kept;
  for (const auto& tr : trip)
    if (!fixed[tr.row()] && !fixed[tr.col()]) kept.push_back(tr);
  for (int i = 0; i < 3 * nn; ++i)
    if (fixed[i]) kept.emplace_back(i, i, 1.0);
  Eigen::SparseMatrix<double> k(3 * nn, 3 * nn);
  k.setFromTriplets(kept.begin(), kept.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
  const Eigen::VectorXd x = solver.solve(f);
  const double exact = moment * length * length / (2.0 * e * inertia);
  double v_tip = 0.0;
  for (int j = 0; j <= ny; ++j) v_tip += x(3 * id(nx, j) + 1) / (ny + 1);
  return std::abs(v_tip - exact) / exact;
}

TEST(OptMembrane, CantileverEndMomentConvergesAtSecondOrder) {
  // Measured: aspect 1: 5.9e-3, 1.7e-3, 4.6e-4 (ny = 8, 16, 32), local orders 1.81,
  // 1.87; aspect 4: 8.6e-5, 2.9e-5, 9.0e-6, orders 1.57, 1.69 — both rising towards
  // 2 (the error is the load-introduction layer at the tip, whose share shrinks
  // pre-asymptotically); bounds sit just below the last measured order.
  const std::array<std::pair<double, double>, 2> cases = {{{1.0, 1.8}, {4.0, 1.6}}};
  for (const auto& [aspect, bound] : cases) {
    const double e16 = tip_error(16, aspect), e32 = tip_error(32, aspect);
    const std::string name = fmt::format("OPT: cantilever under end moment, element aspect {:g}", aspect);
    EXPECT_TRUE(report_at_most(name, "rel. tip error (ny = 32)", e32, aspect == 1.0 ? 1e-3 : 2e-5));
    EXPECT_TRUE(report_at_least(name, "observed order (ny 16->32)", std::log2(e16 / e32), bound));
  }
}

TEST(OptMembrane, InvariantUnderInPlaneRotation) {
  // Rotating the triangle by φ and the nodal vectors with it leaves the stiffness
  // unchanged for an isotropic A: K(φ) = T K(0) Tᵀ with T = diag(R, 1) per node.
  const auto xy = generic_triangle();
  const Eigen::Matrix3d a = isotropic_a(1.0, 0.3, 0.1);
  const OptMembrane m0(xy, a, 0.1);
  const double phi = 0.7;
  Eigen::Matrix2d r;
  r << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  const OptMembrane m1({r * xy[0], r * xy[1], r * xy[2]}, a, 0.1);
  Mat9 t = Mat9::Zero();
  for (int i = 0; i < 3; ++i) {
    t.block<2, 2>(3 * i, 3 * i) = r;
    t(3 * i + 2, 3 * i + 2) = 1.0;
  }
  const double rel = (m1.stiffness() - t * m0.stiffness() * t.transpose()).norm() / m0.stiffness().norm();
  // Round-off of the assembly (~100 operations on O(1) numbers).
  EXPECT_TRUE(report_at_most("OPT: invariance under in-plane rotation", "rel. difference", rel, 1e-13));
}

TEST(OptMembrane, RejectsBadInput) {
  const Eigen::Matrix3d a = isotropic_a(1.0, 0.3, 0.1);
  // Degenerate (collinear) triangle: InputError naming the area and the nodes.
  try {
    OptMembrane({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0)}, a, 0.1);
    FAIL() << "no error for a degenerate triangle";
  } catch (const fsi::InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("area = 0"), std::string::npos) << w;
    EXPECT_NE(w.find("(2, 0)"), std::string::npos) << w;
  }
  // Clockwise triangle.
  EXPECT_THROW(OptMembrane({Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 0)}, a, 0.1),
               fsi::InputError);
  EXPECT_THROW(OptMembrane(generic_triangle(), a, 0.0), fsi::InputError);
  EXPECT_THROW(OptMembrane(generic_triangle(), a, 0.1, 0.0), fsi::InputError);
  Eigen::Matrix3d bad = a;
  bad(0, 2) = 0.1;
  EXPECT_THROW(OptMembrane(generic_triangle(), bad, 0.1), fsi::InputError);
  bad = a;
  bad(1, 1) = std::nan("");
  EXPECT_THROW(OptMembrane(generic_triangle(), bad, 0.1), fsi::InputError);
}

}  // namespace
