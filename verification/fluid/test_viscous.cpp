// Verification of fluid/viscous (seed eq. 2 viscous flux; seed §2.1
// auxiliary-cell gradient theorem): exact Couette and general linear-field
// fluxes, auxiliary-cell gradients equal to central differences on a uniform
// grid, exactness for linear fields on distorted hexahedra.
#include "fluid/viscous.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
constexpr double kEps = std::numeric_limits<double>::epsilon();

IdealGas gas() {
  IdealGas g;
  g.gamma = 1.4;
  g.gas_constant = 1.0 / (1.4 * 0.01);  // M∞ = 0.1 scaling
  g.viscosity = 1.0e-3;
  g.prandtl = 0.72;
  return g;
}

// A linear primitive field Q(x) = a + B x (rows p, u, v, w, T).
struct Linear {
  Vec5 a;
  Grad5 b;
  Vec5 operator()(const Vec3& x) const { return a + b * x; }
};

Linear random_linear(std::mt19937& g) {
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  Linear f;
  f.a << 70.0, 1.0, 0.2, -0.1, 1.0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) f.b(i, j) = r(g) * (i == 0 ? 10.0 : 1.0);
  return f;
}

// Cell of a structured grid with node positions x(i, j, k) and cell centres
// at the averages of their 8 nodes.
template <class NodeFn>
Vec3 centre(const NodeFn& x, int i, int j, int k) {
  Vec3 c = Vec3::Zero();
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int d = 0; d < 2; ++d) c += x(i + a, j + b, k + d);
  return c / 8.0;
}

// Auxiliary cell of the x-direction face between cells (i, j, k) and (i + 1, j, k).
template <class NodeFn>
HexahedronGeometry aux_geometry_x(const NodeFn& x, int i, int j, int k) {
  std::array<Vec3, 4> face, left, right;
  for (int b = 0; b < 2; ++b)
    for (int c = 0; c < 2; ++c) {
      face[b + 2 * c] = x(i + 1, j + b, k + c);
      left[b + 2 * c] = x(i, j + b, k + c);
      right[b + 2 * c] = x(i + 2, j + b, k + c);
    }
  return hexahedron_geometry(auxiliary_cell_vertices(face, left, right));
}

template <class CellFn>
AuxiliaryStencil stencil_x(const CellFn& q, int i, int j, int k) {
  AuxiliaryStencil s;
  s.left = q(i, j, k);
  s.right = q(i + 1, j, k);
  s.left_t1 = {q(i, j - 1, k), q(i, j + 1, k)};
  s.right_t1 = {q(i + 1, j - 1, k), q(i + 1, j + 1, k)};
  s.left_t2 = {q(i, j, k - 1), q(i, j, k + 1)};
  s.right_t2 = {q(i + 1, j, k - 1), q(i + 1, j, k + 1)};
  return s;
}

TEST(Viscous, CouetteFluxIsExact) {
  // u = (U y/h, 0, 0), T = T0 + θ y on a uniform grid: τ_xy = μU/h,
  // F_v·S for S = A ŷ: (0, μU/h A, 0, 0, u μU/h A + k θ A).
  const IdealGas g = gas();
  const double h = 0.05, big_u = 0.8, th = 0.3, area = h * h;
  auto node = [&](int i, int j, int k) { return Vec3(i * h, j * h, k * h); };
  auto cell = [&](int i, int j, int k) {
    const Vec3 c = centre(node, i, j, k);
    Vec5 q;
    q << 70.0, big_u * c.y() / h, 0.0, 0.0, 1.0 + th * c.y();
    return q;
  };
  // y-direction face between cells (0, 0, 0) and (0, 1, 0): use the x-face
  // machinery on the permuted grid (x, y, z) → (y, z, x).
  auto pnode = [&](int a, int b, int c) { return node(c, a, b); };
  auto pcell = [&](int a, int b, int c) { return cell(c, a, b); };
  const HexahedronGeometry aux = aux_geometry_x(pnode, 0, 0, 0);
  const Grad5 grad =
      green_gauss_gradient(aux.face_areas, auxiliary_cell_face_values(stencil_x(pcell, 0, 0, 0)), aux.volume);
  const Vec5 qf = 0.5 * (pcell(0, 0, 0) + pcell(1, 0, 0));
  const Vec5 f = viscous_flux(qf, grad, Vec3(0, area, 0), g);
  const double tau = g.viscosity * big_u / h;
  Vec5 ref;
  ref << 0.0, tau * area, 0.0, 0.0, qf[kU] * tau * area + g.conductivity() * th * area;
  // Linear data, exact gradient: only rounding. The gradients are differences
  // of O(1) values that differ by O(0.01) (e.g. T = 1 + 0.3y), which costs
  // two decimal digits; 1e3 ε leaves a further factor of ~5.
  double err = 0.0;
  for (int c = 1; c < 5; ++c)
    if (ref[c] != 0.0) err = std::max(err, std::abs(f[c] - ref[c]) / std::abs(ref[c]));
  err = std::max({err, std::abs(f[0]), std::abs(f[2]) / (tau * area), std::abs(f[3]) / (tau * area)});
  EXPECT_TRUE(fsi::testing::report_at_most("viscous: Couette flux exact", "max rel. error", err, 1e3 * kEps));
}

TEST(Viscous, GeneralLinearFieldFlux) {
  // τ written out component by component (Stokes: λ = −⅔μ).
  std::mt19937 gen(51);
  const IdealGas g = gas();
  double worst = 0.0;
  for (int t = 0; t < 20; ++t) {
    const Linear f = random_linear(gen);
    const Mat3 du = f.b.block<3, 3>(kU, 0);
    const Vec3 dt = f.b.row(kT).transpose();
    const Vec3 u(0.3, -0.2, 0.5);
    const Vec3 s(0.1, -0.4, 0.25);
    const double mu = g.viscosity, div = du(0, 0) + du(1, 1) + du(2, 2);
    Mat3 tau;
    tau(0, 0) = mu * (2 * du(0, 0) - 2.0 / 3.0 * div);
    tau(1, 1) = mu * (2 * du(1, 1) - 2.0 / 3.0 * div);
    tau(2, 2) = mu * (2 * du(2, 2) - 2.0 / 3.0 * div);
    tau(0, 1) = tau(1, 0) = mu * (du(0, 1) + du(1, 0));
    tau(0, 2) = tau(2, 0) = mu * (du(0, 2) + du(2, 0));
    tau(1, 2) = tau(2, 1) = mu * (du(1, 2) + du(2, 1));
    Vec5 ref;
    ref << 0.0, tau * s, u.dot(tau * s) + g.conductivity() * dt.dot(s);
    const Vec5 fv = viscous_flux(u, du, dt, s, g);
    worst = std::max(worst, (fv - ref).cwiseAbs().maxCoeff() / (mu * du.norm() * s.norm() + 1e-300));
  }
  // Same arithmetic in another order: tens of ulps.
  EXPECT_TRUE(
      fsi::testing::report_at_most("viscous: flux of a linear field", "max rel. error", worst, 1e3 * kEps));
}

TEST(Viscous, AuxiliaryCellGradientIsCentralDifferenceOnUniformGrid) {
  std::mt19937 gen(52);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  const double h = 0.1;
  // Random cell values on the stencil.
  Vec5 val[4][5][5];
  for (auto& a : val)
    for (auto& b : a)
      for (auto& c : b) c = Vec5::NullaryExpr([&] { return r(gen); });
  auto cell = [&](int i, int j, int k) { return val[i + 1][j + 2][k + 2]; };
  auto node = [&](int i, int j, int k) { return Vec3(i * h, j * h, k * h); };
  const HexahedronGeometry aux = aux_geometry_x(node, 0, 0, 0);
  const Grad5 gg =
      green_gauss_gradient(aux.face_areas, auxiliary_cell_face_values(stencil_x(cell, 0, 0, 0)), aux.volume);
  Grad5 cd;
  cd.col(0) = (cell(1, 0, 0) - cell(0, 0, 0)) / h;
  cd.col(1) = (cell(0, 1, 0) - cell(0, -1, 0) + cell(1, 1, 0) - cell(1, -1, 0)) / (4 * h);
  cd.col(2) = (cell(0, 0, 1) - cell(0, 0, -1) + cell(1, 0, 1) - cell(1, 0, -1)) / (4 * h);
  // Both are sums of O(1) values divided by h: a few ulps of 1/h.
  const double err = (gg - cd).cwiseAbs().maxCoeff() * h;
  EXPECT_TRUE(
      fsi::testing::report_at_most("viscous: auxiliary-cell gradient = central differences (uniform grid)",
                                   "max |error| h", err, 20 * kEps));
  EXPECT_NEAR(aux.volume, h * h * h, 10 * kEps * h * h * h);
  const Grad5 gl =
      green_gauss_gradient_linear_exact(aux, auxiliary_cell_face_values(stencil_x(cell, 0, 0, 0)));
  EXPECT_TRUE(
      fsi::testing::report_at_most("viscous: linear-exact variant = central differences (uniform grid)",
                                   "max |error| h", (gl - cd).cwiseAbs().maxCoeff() * h, 20 * kEps));
}

TEST(Viscous, VelocityTemperatureGradientByViewEqualsTheGrad5Path) {
  // The residual's in-place form (pointers to the ten cells, weights w_f = M⁻¹S_f with
  // M = Σ_f S_f x̄_fᵀ of the faces d+, t1±, t2± as Residual::build_gradient_weights stores
  // them) against green_gauss_gradient_linear_exact (an LU solve of the same M on the
  // assembled face values): rows u, v, w, T, on randomly distorted auxiliary cells with
  // random cell values; weights in double and, as the residual keeps them, in float.
  std::mt19937 gen(54);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  const double h = 0.1;
  double worst = 0.0, worst_float = 0.0, uniform = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    Vec3 jitter[3][2][2];
    for (auto& a : jitter)
      for (auto& b : a)
        for (auto& c : b) c = 0.25 * h * Vec3(r(gen), r(gen), r(gen));
    auto node = [&](int i, int j, int k) -> Vec3 { return Vec3(i * h, j * h, k * h) + jitter[i][j][k]; };
    Vec5 val[2][3][3];
    for (auto& a : val)
      for (auto& b : a)
        for (auto& c : b) c = Vec5::NullaryExpr([&] { return r(gen); });
    auto cell = [&](int i, int j, int k) { return val[i][j + 1][k + 1]; };
    const HexahedronGeometry aux = aux_geometry_x(node, 0, 0, 0);
    const AuxiliaryStencil st = stencil_x(cell, 0, 0, 0);
    const Grad5 ref = green_gauss_gradient_linear_exact(aux, auxiliary_cell_face_values(st));
    Mat3 m = Mat3::Zero();
    for (int f = 0; f < 6; ++f) m += aux.face_areas[f] * aux.face_centres[f].transpose();
    const Mat3 minv = m.inverse();
    double w[15];
    float wf[15];
    for (int f = 1; f < 6; ++f) {
      const Vec3 v = minv * aux.face_areas[f];
      for (int c = 0; c < 3; ++c) {
        w[3 * (f - 1) + c] = v[c];
        wf[3 * (f - 1) + c] = static_cast<float>(v[c]);
      }
    }
    const AuxiliaryStencilView view{st.left.data(),
                                    st.right.data(),
                                    {st.left_t1[0].data(), st.left_t1[1].data()},
                                    {st.right_t1[0].data(), st.right_t1[1].data()},
                                    {st.left_t2[0].data(), st.left_t2[1].data()},
                                    {st.right_t2[0].data(), st.right_t2[1].data()}};
    worst = std::max(
        worst,
        (auxiliary_cell_velocity_temperature_gradient(view, w) - ref.bottomRows<4>()).cwiseAbs().maxCoeff() *
            h);
    worst_float = std::max(
        worst_float,
        (auxiliary_cell_velocity_temperature_gradient(view, wf) - ref.bottomRows<4>()).cwiseAbs().maxCoeff() *
            h);
    // a uniform field: every difference φ_f − φ_L is zero, so exactly zero with float weights
    const Vec5 q0 = Vec5::NullaryExpr([&] { return r(gen); });
    const AuxiliaryStencilView flat{q0.data(),
                                    q0.data(),
                                    {q0.data(), q0.data()},
                                    {q0.data(), q0.data()},
                                    {q0.data(), q0.data()},
                                    {q0.data(), q0.data()}};
    uniform = std::max(uniform, auxiliary_cell_velocity_temperature_gradient(flat, wf).cwiseAbs().maxCoeff());
  }
  // Double weights: O(1) values over O(h) distances, summed as differences and through an
  // explicit inverse instead of LU: a few ulps of 1/h, 40 allows M's conditioning.
  EXPECT_TRUE(fsi::testing::report_at_most("viscous: in-place u, T gradient = Grad5 path (distorted cells)",
                                           "max |error| h", worst, 40 * kEps));
  // Float weights: each weight rounded to 2^-24 relative, five of them times O(1)
  // differences: a few float ulps (6e-8) of 1/h; 4e-7 leaves a factor of ~7 for M's
  // conditioning. The viscous flux then carries a relative error of that size, far below
  // the discretisation error of any grid the MMS studies use (test_mms: orders unchanged).
  EXPECT_TRUE(fsi::testing::report_at_most("viscous: in-place u, T gradient, float weights (distorted cells)",
                                           "max |error| h", worst_float, 4e-7));
  EXPECT_EQ(uniform, 0.0);
}

TEST(Viscous, ExactForLinearFieldsOnDistortedHexahedra) {
  std::mt19937 gen(53);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  double worst_pp = 0.0, worst_le = 0.0, worst_vol = 0.0;
  auto id = [](int a, int b, int c) { return a + 2 * b + 4 * c; };
  for (int t = 0; t < 20; ++t) {
    const Linear f = random_linear(gen);
    // (1) Parallelepiped: an affine image of the unit cube, sheared and stretched.
    Mat3 j;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) j(a, b) = (a == b ? 1.0 : 0.0) + 0.4 * r(gen);
    if (j.determinant() < 0.2) continue;
    const Vec3 x0(r(gen), r(gen), r(gen));
    std::array<Vec3, 8> v;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < 2; ++c) v[id(a, b, c)] = x0 + j * Vec3(a, b, c);
    HexahedronGeometry hx = hexahedron_geometry(v);
    worst_vol = std::max(worst_vol, std::abs(hx.volume - j.determinant()) / j.determinant());
    std::array<Vec5, 6> phi;
    for (int k = 0; k < 6; ++k) phi[k] = f(hx.face_centres[k]);
    const double scale = f.b.cwiseAbs().maxCoeff();
    worst_pp = std::max(
        worst_pp, (green_gauss_gradient(hx.face_areas, phi, hx.volume) - f.b).cwiseAbs().maxCoeff() / scale);
    // (2) General hexahedron: every vertex moved independently (warped faces).
    for (auto& p : v) p += 0.2 * Vec3(r(gen), r(gen), r(gen));
    hx = hexahedron_geometry(v);
    for (int k = 0; k < 6; ++k) phi[k] = f(hx.face_centres[k]);
    worst_le =
        std::max(worst_le, (green_gauss_gradient_linear_exact(hx, phi) - f.b).cwiseAbs().maxCoeff() / scale);
  }
  // Rounding in sums of six O(1) terms (parallelepiped: exact face centroids
  // and areas, so Σ_f x̄_f S_fᵀ = V I); a 3×3 solve for the general case.
  EXPECT_TRUE(fsi::testing::report_at_most("viscous: hexahedron volume (parallelepiped) vs det J",
                                           "max rel. error", worst_vol, 100 * kEps));
  EXPECT_TRUE(fsi::testing::report_at_most("viscous: Green-Gauss exact for linear fields (parallelepiped)",
                                           "max rel. error", worst_pp, 1e3 * kEps));
  EXPECT_TRUE(fsi::testing::report_at_most("viscous: linear-exact Green-Gauss on warped hexahedra",
                                           "max rel. error", worst_le, 1e3 * kEps));
}

TEST(Viscous, PlainGreenGaussErrorOnWarpedCellsIsSecondOrderInTheWarp) {
  // On a hexahedron with warped faces Σ_f x̄_f S_fᵀ ≠ V I, so the six-face
  // gradient theorem is not exact for linear fields (why the linear-exact
  // variant exists). Its error is quadratic in the vertex perturbation:
  // measure that it falls by 4 when the warp is halved.
  std::mt19937 gen(54);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  auto id = [](int a, int b, int c) { return a + 2 * b + 4 * c; };
  std::array<Vec3, 8> d;
  for (auto& p : d) p = Vec3(r(gen), r(gen), r(gen));
  const Linear f = random_linear(gen);
  double e[2];
  for (int k = 0; k < 2; ++k) {
    const double amp = 0.1 / (1 << k);
    std::array<Vec3, 8> v;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        for (int c = 0; c < 2; ++c) v[id(a, b, c)] = Vec3(a, b, c) + amp * d[id(a, b, c)];
    const HexahedronGeometry hx = hexahedron_geometry(v);
    std::array<Vec5, 6> phi;
    for (int q = 0; q < 6; ++q) phi[q] = f(hx.face_centres[q]);
    e[k] = (green_gauss_gradient(hx.face_areas, phi, hx.volume) - f.b).cwiseAbs().maxCoeff();
  }
  const double rate = std::log2(e[0] / e[1]);
  // Leading term quadratic in the warp amplitude (the first-order parts of
  // Σ x̄_f S_fᵀ are isotropic); the cubic part at 10% warp can shift the rate
  // by ~0.1 either way, hence [1.8, 2.2].
  EXPECT_TRUE(fsi::testing::report_at_least("viscous: plain Green-Gauss error vs warp", "order", rate, 1.8));
  EXPECT_TRUE(
      fsi::testing::report_at_most("viscous: plain Green-Gauss error vs warp", "order (upper)", rate, 2.2));
}

TEST(Viscous, RejectsInvertedCells) {
  std::array<Vec3, 8> v;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) v[a + 2 * b + 4 * c] = Vec3(-a, b, c);  // mirrored: negative volume
  EXPECT_THROW(hexahedron_geometry(v), NumericalError);
  std::array<Vec3, 6> s{};
  std::array<Vec5, 6> phi{};
  EXPECT_THROW(green_gauss_gradient(s, phi, 0.0), NumericalError);
}

}  // namespace
