// Verification of structure/dkt_plate: Batoz, Bathe & Ho's (1980) discrete Kirchhoff
// triangle in Batoz's (1982) explicit form, the bending half of the seed's OPT-DKT
// (seed eq. 12). References: the discrete Kirchhoff constraints that define the
// element, finite differences of its own rotation field, rigid motions, quadratic
// (constant-curvature) deflections on distorted patches, Batoz's plate patch test
// (ONSAS examples/platePatchTest: w3 = −12.48) and Navier's series for a simply
// supported plate.
#include "structure/dkt_plate.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <cmath>
#include <limits>
#include <numbers>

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
constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d isotropic_d(double e, double nu, double t) {
  return IsotropicSection(e, nu, t, 0.0).D();
}
Eigen::Matrix3d anisotropic_d() {
  Eigen::Matrix3d d;
  d << 4.0, 1.1, 0.6, 1.1, 2.5, -0.3, 0.6, -0.3, 1.2;
  return d;
}

// Quadratic deflection w = c0 + c1 x + c2 y − ½(kxx x² + kyy y² + k2xy x y), i.e.
// constant curvature κ = (kxx, kyy, k2xy); nodal DOFs (w, θx = w,y, θy = −w,x).
struct QuadraticField {
  double c0, c1, c2, kxx, kyy, k2xy;
  Eigen::Vector3d at(const Eigen::Vector2d& p) const {
    const double x = p.x(), y = p.y();
    const double w = c0 + c1 * x + c2 * y - 0.5 * (kxx * x * x + kyy * y * y + k2xy * x * y);
    const double wx = c1 - kxx * x - 0.5 * k2xy * y, wy = c2 - kyy * y - 0.5 * k2xy * x;
    return {w, wy, -wx};
  }
  Eigen::Vector3d curvature() const { return {kxx, kyy, k2xy}; }
};

Vec9 nodal(const std::array<Eigen::Vector2d, 3>& xy, const QuadraticField& f) {
  Vec9 d;
  for (int i = 0; i < 3; ++i) d.segment<3>(3 * i) = f.at(xy[i]);
  return d;
}

TEST(DktPlate, SatisfiesTheDiscreteKirchhoffConstraints) {
  // The DKT rotation field is defined by: at the corners, the nodal rotations; at
  // each mid-side, the tangential slope w,s of the cubic Hermite edge deflection,
  //   w,s(mid) = 3(w_j − w_i)/(2ℓ) − (w,s_i + w,s_j)/4,
  // and the normal slope the mean of the corner values. With ∇w = (−θy, θx).
  const auto xy = generic_triangle();
  const DktPlate p(xy, isotropic_d(1.0, 0.3, 1.0));
  Vec9 d;
  d << 0.3, -0.7, 0.2, -0.4, 0.5, 1.1, 0.8, -0.2, -0.6;  // arbitrary nodal values
  double worst = 0.0;
  const double corner[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d th = p.rotation_operator(corner[i][0], corner[i][1]) * d;
    worst = std::max(worst, (th - d.segment<2>(3 * i + 1)).norm());
  }
  auto grad = [&](int i) { return Eigen::Vector2d(-d(3 * i + 2), d(3 * i + 1)); };  // ∇w at node i
  const int sides[3][2] = {{1, 2}, {2, 0}, {0, 1}};
  for (const auto& s : sides) {
    const int i = s[0], j = s[1];
    const Eigen::Vector2d e = xy[j] - xy[i];
    const double l = e.norm();
    const Eigen::Vector2d c = e / l, n(c.y(), -c.x());
    const double xi = 0.5 * (corner[i][0] + corner[j][0]), eta = 0.5 * (corner[i][1] + corner[j][1]);
    const Eigen::Vector2d th = p.rotation_operator(xi, eta) * d;
    const Eigen::Vector2d g(-th(1), th(0));  // interpolated ∇w at mid-side
    const double ws = 1.5 * (d(3 * j) - d(3 * i)) / l - 0.25 * (grad(i).dot(c) + grad(j).dot(c));
    const double wn = 0.5 * (grad(i).dot(n) + grad(j).dot(n));
    worst = std::max({worst, std::abs(g.dot(c) - ws), std::abs(g.dot(n) - wn)});
  }
  // O(1) values through ~20 operations: round-off.
  EXPECT_TRUE(report_at_most("DKT: Kirchhoff constraints at corners and mid-sides", "max abs. violation",
                             worst, 50 * kEps));
}

TEST(DktPlate, CurvaturesAreDerivativesOfTheRotationField) {
  // κ = (θy,x, −θx,y, θy,y − θx,x); the rotation field is quadratic in (x, y), so
  // central differences are exact up to round-off ε·|θ|/h.
  const auto xy = generic_triangle();
  const DktPlate p(xy, isotropic_d(1.0, 0.3, 1.0));
  Eigen::Matrix2d jac;  // (x, y) = x1 + [x21 x31; y21 y31] (ξ, η)
  jac.col(0) = xy[1] - xy[0];
  jac.col(1) = xy[2] - xy[0];
  const Eigen::Matrix2d inv = jac.inverse();  // (ξ, η) per (x, y)
  const double h = 1e-3;
  double worst = 0.0;
  for (const auto& q :
       {std::array<double, 2>{0.2, 0.3}, std::array<double, 2>{0.6, 0.1}, std::array<double, 2>{0.05, 0.9}}) {
    auto rot = [&](double dx, double dy) {
      const Eigen::Vector2d dxi = inv * Eigen::Vector2d(dx, dy);
      return Eigen::Matrix<double, 2, 9>(p.rotation_operator(q[0] + dxi(0), q[1] + dxi(1)));
    };
    const Eigen::Matrix<double, 2, 9> ddx = (rot(h, 0) - rot(-h, 0)) / (2 * h);
    const Eigen::Matrix<double, 2, 9> ddy = (rot(0, h) - rot(0, -h)) / (2 * h);
    Eigen::Matrix<double, 3, 9> fd;
    fd.row(0) = ddx.row(1);
    fd.row(1) = -ddy.row(0);
    fd.row(2) = ddy.row(1) - ddx.row(0);
    const Eigen::Matrix<double, 3, 9> bb = p.curvature_operator(q[0], q[1]);
    worst = std::max(worst, (fd - bb).norm() / bb.norm());
  }
  // Round-off of the differences: ~ε/h ≈ 2e-13, times the entries' dynamic range.
  EXPECT_TRUE(
      report_at_most("DKT: curvature operator vs FD of the rotation field", "max rel. error", worst, 1e-10));
}

TEST(DktPlate, ThreeRigidModesAndSymmetry) {
  const auto xy = generic_triangle();
  const DktPlate p(xy, isotropic_d(2e5, 0.3, 0.01));
  const Mat9& k = p.stiffness();
  EXPECT_TRUE(
      report_at_most("DKT: symmetry", "|K-K^T|/|K|", (k - k.transpose()).norm() / k.norm(), 4 * kEps));
  Eigen::SelfAdjointEigenSolver<Mat9> es(k);
  const auto& lam = es.eigenvalues();
  // Round-off zeros ~1e-15·λmax; physical eigenvalues ≥ ~1e-2·λmax here.
  int zeros = 0;
  for (int i = 0; i < 9; ++i) zeros += std::abs(lam(i)) < 1e-10 * lam(8);
  EXPECT_EQ(zeros, 3);
  EXPECT_TRUE(report_at_least("DKT: free element", "lambda_4/lambda_max", lam(3) / lam(8), 1e-4));
  double worst = 0.0;
  for (const QuadraticField& f :
       {QuadraticField{1, 0, 0, 0, 0, 0}, QuadraticField{0, 1, 0, 0, 0, 0}, QuadraticField{0, 0, 1, 0, 0, 0}})
    worst = std::max(worst, (k * nodal(xy, f)).norm() / k.norm());
  EXPECT_TRUE(report_at_most("DKT: rigid motions", "|K r|/|K|", worst, 20 * kEps));
}

TEST(DktPlate, CurvatureExactForQuadraticDeflection) {
  const auto xy = generic_triangle();
  const DktPlate p(xy, anisotropic_d());
  const QuadraticField f{0.1, -0.3, 0.2, 0.7, -0.4, 0.9};
  const Vec9 d = nodal(xy, f);
  double worst = 0.0;
  for (const auto& q :
       {std::array<double, 2>{0.2, 0.3}, std::array<double, 2>{0.0, 0.0}, std::array<double, 2>{0.5, 0.5}})
    worst = std::max(worst, (p.curvature(d, q[0], q[1]) - f.curvature()).norm());
  EXPECT_LT(worst, 100 * kEps);  // O(1) values: round-off
  EXPECT_LT((p.moment(d) - anisotropic_d() * f.curvature()).norm(), 100 * kEps);
}

// Constant-moment patch test (test B): the exact quadratic deflection on the
// boundary nodes, interior nodes solved for.
void patch_test(const fsi::testing::PatchMesh& mesh, const Eigen::Matrix3d& dmat, const std::string& name) {
  const int nn = static_cast<int>(mesh.nodes.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3 * nn, 3 * nn);
  std::vector<DktPlate> el;
  for (std::size_t e = 0; e < mesh.triangles.size(); ++e) {
    el.emplace_back(mesh.corners(static_cast<int>(e)), dmat);
    fsi::testing::scatter(k, mesh.triangles[e], 3, el.back().stiffness());
  }
  const QuadraticField f{1e-3, 2e-3, -1e-3, 0.5, -0.3, 0.8};
  Eigen::VectorXd exact(3 * nn);
  for (int i = 0; i < nn; ++i) exact.segment<3>(3 * i) = f.at(mesh.nodes[i]);
  std::vector<int> fixed;
  for (int i : mesh.boundary)
    for (int c = 0; c < 3; ++c) fixed.push_back(3 * i + c);
  const Eigen::VectorXd x = fsi::testing::solve_prescribed(k, Eigen::VectorXd::Zero(3 * nn), fixed, exact);
  const double disp_err = (x - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
  double moment_err = 0.0;
  const Eigen::Vector3d m_exact = dmat * f.curvature();
  for (std::size_t e = 0; e < el.size(); ++e) {
    const Vec9 d = fsi::testing::gather(x, mesh.triangles[e], 3);
    for (const auto& q : {std::array<double, 2>{1.0 / 3, 1.0 / 3}, std::array<double, 2>{0.0, 0.0},
                          std::array<double, 2>{0.5, 0.5}})
      moment_err = std::max(moment_err, (el[e].moment(d, q[0], q[1]) - m_exact).norm() / m_exact.norm());
  }
  // Dense solve of a small patch, condition ~1e2-1e4: measured 1e-16..1e-13;
  // 1e-12 is still round-off.
  EXPECT_TRUE(report_at_most("DKT: constant-moment patch, " + name, "max rel. nodal error", disp_err, 1e-12));
  EXPECT_TRUE(
      report_at_most("DKT: constant-moment patch, " + name, "max rel. moment error", moment_err, 1e-12));
}

TEST(DktPlate, ConstantMomentPatchMacNealHarder) {
  patch_test(fsi::testing::macneal_harder_patch(), isotropic_d(1e6, 0.25, 0.001),
             "MacNeal-Harder, isotropic");
  patch_test(fsi::testing::macneal_harder_patch(), anisotropic_d(), "MacNeal-Harder, anisotropic D");
}

TEST(DktPlate, ConstantMomentPatchJitteredGrid) {
  patch_test(fsi::testing::jittered_grid(4, 2.0, 1.0, 0.25, 11), isotropic_d(70e9, 0.33, 0.002),
             "jittered 4x4 grid");
}

// Batoz's plate patch test as set up in ONSAS examples/platePatchTest: the plate
// [0, 2a] × [0, 2b], a = 20, b = 10, E = 1e3, ν = 0.3, t = 1, corner nodes 1-4
// (0,0), (40,0), (40,20), (0,20), interior node 5 at (3a/4, 3b/2) = (15, 15);
// triangles (1,2,5), (2,3,5), (3,4,5), (1,5,4); w = 0 at nodes 1, 2, 4.
// Loads (Mx, My) at nodes 1..4: (a, −b), (a, b), (−a, b), (−a, −b); Fz = −2 at node 3.
//
// Derivation. These are the consistent loads of the constant moment field
// M = (M_xx, M_yy, M_xy) = (1, 1, 1). On an edge with outward normal n the moment
// per unit length is m = M_xx e_y − M_xy e_x (n = +e_x) or M_xy e_y − M_yy e_x
// (n = +e_y). The normal bending part works on the normal rotation, linear along a
// DKT edge, so each end node gets m·ℓ/2: at node 2 (40, 0), edge x = 40 (ℓ/2 = 10)
// gives 10 M_xx e_y, edge y = 0 (n = −e_y, ℓ/2 = 20) gives 20 M_yy e_x, i.e.
// (Mx, My) = (20, 10) = (a, b). The twisting part works on the tangential rotation
// θ_s = w,s, which DKT interpolates exactly along an edge (w,s of the Hermite cubic
// is quadratic), so ∫ M_xy w,s ds = M_xy (w_j − w_i): Kirchhoff corner forces
// −2M_xy at nodes 1, 3 and +2M_xy at nodes 2, 4, the last three being reactions
// of the supports. Exact deflection: κ = D⁻¹M, and with w(1) = w(2) = w(4) = 0,
//   w = −½κxx x² − ½κyy y² − κxy xy + 20κxx x + 10κyy y  (2κxy = κ_3),
// so w3 = −800 κxy = −800 M_xy / (D(1 − ν)) = −800·12(1 − ν²)/(E(1 − ν)) = −12.48.
TEST(DktPlate, BatozPatchTestOnsas) {
  const double a = 20.0, b = 10.0;
  const Eigen::Matrix3d dmat = isotropic_d(1e3, 0.3, 1.0);
  const std::vector<Eigen::Vector2d> nodes = {
      {0, 0}, {2 * a, 0}, {2 * a, 2 * b}, {0, 2 * b}, {0.75 * a, 1.5 * b}};
  const std::vector<std::array<int, 3>> tris = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {0, 4, 3}};
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(15, 15);
  std::vector<DktPlate> el;
  for (const auto& t : tris) {
    el.emplace_back(std::array<Eigen::Vector2d, 3>{nodes[t[0]], nodes[t[1]], nodes[t[2]]}, dmat);
    fsi::testing::scatter(k, t, 3, el.back().stiffness());
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(15);
  const double mx[4] = {a, a, -a, -a}, my[4] = {-b, b, b, -b};
  for (int i = 0; i < 4; ++i) {
    f(3 * i + 1) = mx[i];
    f(3 * i + 2) = my[i];
  }
  f(3 * 2) = -2.0;
  const Eigen::VectorXd x = fsi::testing::solve_prescribed(k, f, {0, 3, 9}, Eigen::VectorXd::Zero(15));
  EXPECT_TRUE(report_at_most("DKT: Batoz/ONSAS plate patch test", "|w3 - (-12.48)|", std::abs(x(6) + 12.48),
                             1e-10));  // w3 ≈ 12: round-off of a 12×12 solve (condition ~1e3)
  // All nodal values against the exact field, moments (1, 1, 1) in every element.
  const Eigen::Vector3d kap = dmat.inverse() * Eigen::Vector3d(1, 1, 1);
  const QuadraticField exact{0.0, 20.0 * kap(0), 10.0 * kap(1), kap(0), kap(1), kap(2)};
  double worst = 0.0, mworst = 0.0;
  for (int i = 0; i < 5; ++i) worst = std::max(worst, (x.segment<3>(3 * i) - exact.at(nodes[i])).norm());
  for (std::size_t e = 0; e < el.size(); ++e)
    mworst = std::max(
        mworst,
        (el[e].moment(fsi::testing::gather(x, tris[e], 3), 0.2, 0.3) - Eigen::Vector3d(1, 1, 1)).norm());
  EXPECT_LT(worst, 1e-10);   // deflections ~10, rotations ~1: round-off
  EXPECT_LT(mworst, 1e-10);  // moments of order 1: round-off
}

// Navier's series for the centre deflection of a simply supported square plate
// (side L) under uniform pressure q: w = (16q/(π⁶D)) Σ_{m,n odd} (−1)^((m+n)/2−1) /
// (mn (m² + n²)² / L⁴).
double navier_centre(double q, double side, double d) {
  double sum = 0.0;
  for (int m = 1; m < 400; m += 2)
    for (int n = 1; n < 400; n += 2) {
      const double sign = (((m + n) / 2 - 1) % 2 == 0) ? 1.0 : -1.0;
      const double s = (double(m) * m + double(n) * n) / (side * side);
      sum += sign / (double(m) * n * s * s);
    }
  return 16.0 * q / (std::pow(kPi, 6) * d) * sum;
}

// Quarter of the plate, n × n units (alternating diagonals), symmetry at x, y = L/2
// (θy = 0 on x = L/2, θx = 0 on y = L/2), hard simple support w = 0 and tangential
// rotation 0 on the outer edges; load lumped as q·A/3 per node.
double centre_error(int n) {
  const double side = 1.0, e = 1e4, nu = 0.3, t = 0.01, q = 1.0;
  const Eigen::Matrix3d dmat = isotropic_d(e, nu, t);
  const double dflex = e * t * t * t / (12.0 * (1.0 - nu * nu));
  const auto mesh = fsi::testing::jittered_grid(n, side / 2, side / 2, 0.0, 1);
  const int nn = static_cast<int>(mesh.nodes.size());
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * nn);
  for (std::size_t el = 0; el < mesh.triangles.size(); ++el) {
    const auto& tr = mesh.triangles[el];
    const DktPlate p(mesh.corners(static_cast<int>(el)), dmat);
    for (int a = 0; a < 3; ++a) {
      f(3 * tr[a]) += q * p.area() / 3.0;
      for (int i = 0; i < 3; ++i)
        for (int b = 0; b < 3; ++b)
          for (int j = 0; j < 3; ++j)
            trip.emplace_back(3 * tr[a] + i, 3 * tr[b] + j, p.stiffness()(3 * a + i, 3 * b + j));
    }
  }
  std::vector<char> fixed(3 * nn, 0);
  for (int i = 0; i < nn; ++i) {
    const double x = mesh.nodes[i].x(), y = mesh.nodes[i].y(), tol = 1e-12;
    if (x < tol) fixed[3 * i] = fixed[3 * i + 1] = 1;  // edge x = 0: w = 0, θx = w,y = 0
    if (y < tol) fixed[3 * i] = fixed[3 * i + 2] = 1;  // edge y = 0: w = 0, θy = −w,x = 0
    if (x > side / 2 - tol) fixed[3 * i + 2] = 1;      // symmetry: w,x = 0
    if (y > side / 2 - tol) fixed[3 * i + 1] = 1;      // symmetry: w,y = 0
  }
  std::vector<Eigen::Triplet<double>> kept;
  for (const auto& tr : trip)
    if (!fixed[tr.row()] && !fixed[tr.col()]) kept.push_back(tr);
  for (int i = 0; i < 3 * nn; ++i)
    if (fixed[i]) {
      kept.emplace_back(i, i, 1.0);
      f(i) = 0.0;
    }
  Eigen::SparseMatrix<double> k(3 * nn, 3 * nn);
  k.setFromTriplets(kept.begin(), kept.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
  const Eigen::VectorXd x = solver.solve(f);
  const double w_fe = x(3 * (nn - 1));  // last node is the plate centre (L/2, L/2)
  const double w_ex = navier_centre(q, side, dflex);
  return std::abs(w_fe - w_ex) / w_ex;
}

TEST(DktPlate, SimplySupportedPlateConvergesAtSecondOrder) {
  // Navier's series truncated at m, n < 400: relative truncation ~1e-10, far below
  // the discretisation errors measured here (1e-3..1e-5).
  const double e8 = centre_error(8), e16 = centre_error(16), e32 = centre_error(32);
  const double rate = std::log2(e16 / e32);
  EXPECT_TRUE(
      report_at_most("DKT: SS square plate, uniform load, quarter 32x32", "rel. centre error", e32, 1e-3));
  EXPECT_TRUE(report_at_least("DKT: SS square plate, uniform load", "observed order (16->32)", rate, 1.9));
  EXPECT_GT(std::log2(e8 / e16), 1.8);
}

TEST(DktPlate, RejectsBadInput) {
  EXPECT_THROW(
      DktPlate({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2)}, isotropic_d(1, 0.3, 1)),
      fsi::InputError);
  Eigen::Matrix3d bad = isotropic_d(1, 0.3, 1);
  bad(0, 1) += 0.1;
  EXPECT_THROW(DktPlate(generic_triangle(), bad), fsi::InputError);
  bad(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(DktPlate(generic_triangle(), bad), fsi::InputError);
}

}  // namespace
