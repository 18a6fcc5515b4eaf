// Verification of coupling/mesh_deformation on a structured box grid around a
// zero-thickness plate (chord 0.1, span 0.3, the Heathcote planform) whose
// nodes are grid nodes: rigid motions are reproduced exactly, the surface
// error stays below the greedy tolerance, nodes beyond the compact support do
// not move, and a bending + twisting plate up to a tip deflection of half a
// chord keeps every hexahedral cell positive (trilinear volumes and corner
// Jacobians computed here).
#include "coupling/mesh_deformation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::coupling;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kChord = 0.1, kSpan = 0.3;

// Box x ∈ [−0.2, 0.6], y ∈ [0, 0.45], z ∈ [−0.25, 0.25]; spacing 0.02 ×
// 0.025 × 0.0125; the plate x ∈ [0, 0.1], y ∈ [0, 0.3], z = 0 on grid lines.
struct BoxGrid {
  int ni = 41, nj = 19, nk = 41;  // x to 0.6: beyond R = 0.4 of the plate
  std::vector<Vec3> nodes;
  std::vector<int> plate;  // node indices on the plate
  int index(int i, int j, int k) const { return (k * nj + j) * ni + i; }
  BoxGrid() {
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) {
          const Vec3 x(-0.2 + 0.02 * i, 0.025 * j, -0.25 + 0.0125 * k);
          nodes.push_back(x);
          if (k == 20 && x.x() > -1e-12 && x.x() < kChord + 1e-12 && x.y() < kSpan + 1e-12)
            plate.push_back(index(i, j, k));
        }
  }
  std::vector<Vec3> plate_points() const {
    std::vector<Vec3> p;
    for (int n : plate) p.push_back(nodes[n]);
    return p;
  }
};

// Bending w = δ (y/s)² and twist φ = φ_tip y/s about x = c/2 (body frame).
std::vector<Vec3> bend_twist(const std::vector<Vec3>& p, double tip, double twist_tip) {
  std::vector<Vec3> d;
  for (const Vec3& x : p) {
    const double eta = x.y() / kSpan;
    const Mat3 r = Eigen::AngleAxisd(twist_tip * eta, Vec3::UnitY()).toRotationMatrix();
    const Vec3 arm(x.x() - 0.5 * kChord, 0.0, 0.0);
    d.push_back(r * arm - arm + Vec3(0.0, 0.0, tip * eta * eta));
  }
  return d;
}

// Trilinear hexahedron: volume by 2×2×2 Gauss quadrature of det J (exact: det J
// is of degree ≤ 2 in each coordinate) and the minimum corner Jacobian.
struct HexQuality {
  double volume, min_corner_jacobian;
};
HexQuality hex_quality(const std::array<Vec3, 8>& x) {  // x[a + 2b + 4c] at (a, b, c) ∈ {0,1}³
  const auto jac = [&](double u, double v, double w) {
    Mat3 j = Mat3::Zero();
    for (int c = 0; c < 2; ++c)
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) {
          const Vec3& p = x[a + 2 * b + 4 * c];
          const double su = a ? 1.0 : -1.0, sv = b ? 1.0 : -1.0, sw = c ? 1.0 : -1.0;
          const double fu = a ? u : 1.0 - u, fv = b ? v : 1.0 - v, fw = c ? w : 1.0 - w;
          j.col(0) += su * fv * fw * p;
          j.col(1) += fu * sv * fw * p;
          j.col(2) += fu * fv * sw * p;
        }
    return j.determinant();
  };
  const double g0 = 0.5 - 0.5 / std::sqrt(3.0), g1 = 0.5 + 0.5 / std::sqrt(3.0);
  double vol = 0.0, jmin = INFINITY;
  for (double u : {g0, g1})
    for (double v : {g0, g1})
      for (double w : {g0, g1}) vol += 0.125 * jac(u, v, w);
  for (double u : {0.0, 1.0})
    for (double v : {0.0, 1.0})
      for (double w : {0.0, 1.0}) jmin = std::min(jmin, jac(u, v, w));
  return {vol, jmin};
}

HexQuality worst_cell(const BoxGrid& g, const std::vector<Vec3>& x, const std::vector<Vec3>& x0) {
  HexQuality worst{INFINITY, INFINITY};
  for (int k = 0; k + 1 < g.nk; ++k)
    for (int j = 0; j + 1 < g.nj; ++j)
      for (int i = 0; i + 1 < g.ni; ++i) {
        std::array<Vec3, 8> c, c0;
        for (int n = 0; n < 8; ++n) {
          const int id = g.index(i + (n & 1), j + ((n >> 1) & 1), k + ((n >> 2) & 1));
          c[n] = x[id];
          c0[n] = x0[id];
        }
        const HexQuality q = hex_quality(c), q0 = hex_quality(c0);
        worst.volume = std::min(worst.volume, q.volume / q0.volume);
        worst.min_corner_jacobian =
            std::min(worst.min_corner_jacobian, q.min_corner_jacobian / q0.min_corner_jacobian);
      }
  return worst;
}

MeshDeformationOptions options() {
  MeshDeformationOptions o;
  o.radius = 0.4;
  o.relative_tolerance = 1e-3;
  return o;
}

TEST(MeshDeformation, RigidMotionIsAppliedExactly) {
  const BoxGrid g;
  MeshDeformation def(g.plate_points(), g.nodes, options());
  RigidMotion rigid;
  rigid.rotation = Eigen::AngleAxisd(0.3, Vec3(1.0, 0.2, 0.1).normalized()).toRotationMatrix();
  rigid.translation = Vec3(0.0, 0.0, 0.05);  // a plunge
  rigid.centre = Vec3(0.05, 0.0, 0.0);
  const std::vector<Vec3> zero(g.plate.size(), Vec3::Zero());
  const std::vector<Vec3> x = def.deform(zero, rigid);
  double err = 0.0;
  for (std::size_t n = 0; n < x.size(); ++n) err = std::max(err, (x[n] - rigid.apply(g.nodes[n])).norm());
  EXPECT_EQ(err, 0.0);  // no elastic part: the same rigid formula, bit for bit
  // With an elastic part: deform(d, rigid) = rigid(deform(d)) exactly.
  const std::vector<Vec3> d = bend_twist(g.plate_points(), 0.02, 0.1);
  const std::vector<Vec3> elastic = def.deform(d), both = def.deform(d, rigid);
  double err2 = 0.0;
  for (std::size_t n = 0; n < x.size(); ++n)
    err2 = std::max(err2, (both[n] - rigid.apply(elastic[n])).norm());
  EXPECT_TRUE(fsi::testing::report_at_most("mesh deformation: rigid part exact on top of the elastic part",
                                           "max |x - rigid(x_elastic)|", err2, 0.0));
}

TEST(MeshDeformation, SurfaceErrorBelowTheGreedyToleranceAndFarNodesFixed) {
  const BoxGrid g;
  MeshDeformation def(g.plate_points(), g.nodes, options());
  const std::vector<Vec3> d = bend_twist(g.plate_points(), 0.05, 0.17);
  const std::vector<Vec3> x = def.deform(d);
  const DeformationReport& rep = def.last_report();
  double err = 0.0;
  for (std::size_t s = 0; s < g.plate.size(); ++s)
    err = std::max(err, (x[g.plate[s]] - g.nodes[g.plate[s]] - d[s]).norm());
  const double tol = options().relative_tolerance * rep.max_surface_displacement;
  fsi::log::info(
      "mesh deformation: {} of {} surface points as centres, surface error {:.3e} (tolerance {:.3e})",
      rep.centres, g.plate.size(), err, tol);
  EXPECT_TRUE(rep.tolerance_met);
  EXPECT_TRUE(fsi::testing::report_at_most("mesh deformation: surface error of the greedy RBF (tip 0.5 c)",
                                           "max |x_s - (X_s + d)|", err, tol));
  EXPECT_LT(rep.centres, static_cast<int>(g.plate.size()));  // data reduction took place
  // Nodes farther than R from every centre do not move (compact support).
  int far = 0;
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    bool outside = true;
    for (int c : def.centres())
      outside = outside && (g.nodes[n] - g.nodes[g.plate[c]]).norm() >= options().radius;
    if (outside) {
      ++far;
      EXPECT_EQ(x[n], g.nodes[n]);
    }
  }
  EXPECT_GT(far, 0);
  // A second, slightly larger deformation reuses the centres (few or none added).
  def.deform(bend_twist(g.plate_points(), 0.051, 0.17));
  EXPECT_LE(def.last_report().added_centres, 3);
  EXPECT_LE(def.last_report().max_surface_error,
            options().relative_tolerance * def.last_report().max_surface_displacement);
}

TEST(MeshDeformation, BendingAndTwistingPlateKeepsCellsPositive) {
  // Tip deflection up to half a chord (beyond the Heathcote sweep's largest
  // tip amplitudes) with 10° of tip twist: every cell keeps a positive volume
  // and positive corner Jacobians.
  const BoxGrid g;
  MeshDeformation def(g.plate_points(), g.nodes, options());
  for (double tip : {0.01, 0.025, 0.05}) {
    const std::vector<Vec3> x = def.deform(bend_twist(g.plate_points(), tip, 0.17));
    const HexQuality q = worst_cell(g, x, g.nodes);
    fsi::log::info(
        "mesh deformation tip {:.3f}: min volume ratio {:.3f}, min corner Jacobian ratio {:.3f}, {} centres",
        tip, q.volume, q.min_corner_jacobian, def.last_report().centres);
    EXPECT_TRUE(
        fsi::testing::report_at_least("mesh deformation: min cell volume ratio, tip " + std::to_string(tip),
                                      "V/V0 (> 0: positive cells)", q.volume, 1e-3));
    EXPECT_GT(q.min_corner_jacobian, 0.0);
  }
}

TEST(MeshDeformation, BadInputGetsClearErrors) {
  const BoxGrid g;
  MeshDeformationOptions o = options();
  o.kernel = RbfKernel::thin_plate_spline;
  EXPECT_THROW(MeshDeformation(g.plate_points(), g.nodes, o), InputError);
  o = options();
  o.radius = -1.0;
  EXPECT_THROW(MeshDeformation(g.plate_points(), g.nodes, o), InputError);
  o = options();
  o.relative_tolerance = 0.0;
  EXPECT_THROW(MeshDeformation(g.plate_points(), g.nodes, o), InputError);
  MeshDeformation def(g.plate_points(), g.nodes, options());
  EXPECT_THROW(def.deform(std::vector<Vec3>(3)), InputError);
  std::vector<Vec3> d(g.plate.size(), Vec3::Zero());
  d[4].x() = std::nan("");
  EXPECT_THROW(def.deform(d), NumericalError);
}

}  // namespace
