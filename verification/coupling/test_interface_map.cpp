// Verification of coupling/interface_map on a Heathcote-like wing: a
// NACA0012 surface (chord 0.1, span 0.3) around a mid-plate that stops short
// of the leading and trailing edges (so some surface nodes attach to the
// plate's edge). Checked for the barycentric and the RBF foot interpolation:
// rigid motions are reproduced, linear fields of the plate carried to the
// surface, the section kept rigid about a twisting plate (not sheared), virtual
// work f_f·u_f = F·u + M·θ, and force and moment about arbitrary points kept.
#include "coupling/interface_map.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::coupling;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kChord = 0.1, kSpan = 0.3;

struct Wing {
  std::vector<Vec3> plate;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Vec3> surface;
  std::vector<double> span_lines;  // y of the plate's node rows
};

// Plate x ∈ [0.01, 0.09] × y ∈ [0, 0.3], nx × ny cells, two triangles each.
// Surface: NACA0012 half-thickness at 24 chord stations × upper/lower at each
// plate row y_j (sections on mesh lines) and between rows.
Wing make_wing(int nx = 8, int ny = 12) {
  Wing w;
  for (int j = 0; j <= ny; ++j) {
    w.span_lines.push_back(kSpan * j / ny);
    for (int i = 0; i <= nx; ++i) w.plate.emplace_back(0.01 + 0.08 * i / nx, kSpan * j / ny, 0.0);
  }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      w.triangles.push_back({a, b, d});
      w.triangles.push_back({a, d, c});
    }
  const auto half_thickness = [](double xc) {  // NACA0012, t = 0.12 c
    return 5.0 * 0.12 *
           (0.2969 * std::sqrt(xc) - 0.1260 * xc - 0.3516 * xc * xc + 0.2843 * xc * xc * xc -
            0.1015 * xc * xc * xc * xc);
  };
  for (int j = 0; j <= 2 * ny; ++j) {
    const double y = kSpan * j / (2.0 * ny);
    for (int i = 1; i < 24; ++i) {
      const double xc = 0.5 * (1.0 - std::cos(M_PI * i / 24.0));
      w.surface.emplace_back(kChord * xc, y, kChord * half_thickness(xc));
      w.surface.emplace_back(kChord * xc, y, -kChord * half_thickness(xc));
    }
  }
  return w;
}

std::vector<InterfaceMapOptions> foot_options() {
  InterfaceMapOptions bary;
  InterfaceMapOptions rbf;
  rbf.foot = FootInterpolation::rbf;
  rbf.rbf = {RbfKernel::wendland_c2, 0.15, true};
  InterfaceMapOptions tps = rbf;
  tps.rbf = {RbfKernel::thin_plate_spline, 0.1, true};
  return {bary, rbf, tps};
}
std::string label(const InterfaceMapOptions& o) {
  return o.foot == FootInterpolation::barycentric ? "barycentric"
                                                  : std::string("rbf ") + rbf_kernel_name(o.rbf.kernel);
}
// The RBF foot maps reproduce linear fields to ≈ κ ε, κ the condition number
// of the plate's RBF system: 1e-9 relative admits κ up to ~5e6 (observed
// errors are ~1e-14); barycentric weights are exact to a few ulps.
double map_tolerance(const InterfaceMapOptions& o) {
  return o.foot == FootInterpolation::barycentric ? 1e-14 : 1e-9;
}

TEST(InterfaceMap, AttachesEachSurfaceNodeToItsClosestPlatePoint) {
  const Wing w = make_wing();
  const InterfaceMap map(w.plate, w.triangles, w.surface);
  for (std::size_t i = 0; i < w.surface.size(); ++i) {
    const Attachment& a = map.attachments()[i];
    const Vec3& x = w.surface[i];
    // Closest point of the flat plate: clamp x, y to the plate; z = 0.
    const Vec3 expected(std::clamp(x.x(), 0.01, 0.09), x.y(), 0.0);
    // Coordinates of O(0.1): a few ulps (ε·0.1 ≈ 2e-17) from the barycentric sums.
    EXPECT_LE((a.foot - expected).norm(), 1e-15) << i;
    EXPECT_LE((a.foot + a.offset - x).norm(), 1e-16);  // p + (x − p) − x: one rounding of |x| ≤ 0.3
    EXPECT_NEAR(a.barycentric.sum(), 1.0, 4 * kEps);
    EXPECT_GE(a.barycentric.minCoeff(), -4 * kEps);
  }
}

TEST(InterfaceMap, RigidMotionOfThePlateMovesTheSurfaceRigidly) {
  const Wing w = make_wing();
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(0.3, 1.0, -0.4).normalized()).toRotationMatrix();
  const Vec3 c(0.02, -0.05, 0.08), theta = rotation::log_map(r);
  std::vector<Vec3> u, th(w.plate.size(), theta);
  for (const Vec3& x : w.plate) u.push_back((r - Mat3::Identity()) * x + c);
  for (const InterfaceMapOptions& o : foot_options()) {
    const InterfaceMap map(w.plate, w.triangles, w.surface, o);
    const std::vector<Vec3> uf = map.surface_displacements(u, th);
    double err = 0.0;
    for (std::size_t i = 0; i < uf.size(); ++i)
      err = std::max(err, (uf[i] - ((r - Mat3::Identity()) * w.surface[i] + c)).norm());
    // Relative to the motion's size |u| ≈ 0.1.
    EXPECT_TRUE(fsi::testing::report_at_most("interface map (" + label(o) + "): rigid plate motion",
                                             "max |u_f - u_rigid|", err, map_tolerance(o) * 0.1 * 10.0));
  }
}

TEST(InterfaceMap, ConstantAndLinearPlateFieldsReachTheFootPoints) {
  // θ = 0: u_f = u(p) exactly for u = A X + b (the offset translates with the
  // foot; a plate membrane strain does not strain the thickness fibre).
  const Wing w = make_wing();
  const Mat3 a = (Mat3() << 0.01, 0.02, -0.03, 0.005, -0.01, 0.02, 0.03, 0.01, 0.0).finished();
  const Vec3 b(0.001, -0.002, 0.003);
  std::vector<Vec3> u, zero(w.plate.size(), Vec3::Zero()), constant(w.plate.size(), b);
  for (const Vec3& x : w.plate) u.push_back(a * x + b);
  for (const InterfaceMapOptions& o : foot_options()) {
    const InterfaceMap map(w.plate, w.triangles, w.surface, o);
    const std::vector<Vec3> uf = map.surface_displacements(u, zero),
                            uc = map.surface_displacements(constant, zero);
    double err = 0.0, err_c = 0.0;
    for (std::size_t i = 0; i < uf.size(); ++i) {
      err = std::max(err, (uf[i] - (a * map.attachments()[i].foot + b)).norm());
      err_c = std::max(err_c, (uc[i] - b).norm());
    }
    EXPECT_TRUE(fsi::testing::report_at_most("interface map (" + label(o) + "): constant plate displacement",
                                             "max error", err_c, map_tolerance(o) * b.norm() * 10.0));
    EXPECT_TRUE(fsi::testing::report_at_most("interface map (" + label(o) + "): linear plate displacement",
                                             "max error", err, map_tolerance(o) * 0.01 * 10.0));
  }
}

TEST(InterfaceMap, SectionStaysRigidAboutATwistingPlateInsteadOfShearing) {
  // Twist φ(y) = 0.5 y/s about the span axis x = 0.05, plus a bending w(y):
  // along each plate row (y = const) u is linear in x and θ constant, so the
  // sections on the rows must move rigidly: distances between their surface
  // nodes are kept. A translation-only map (u_f = u_p) would shear them.
  const Wing w = make_wing();
  std::vector<Vec3> u, th;
  for (const Vec3& x : w.plate) {
    const double phi = 0.5 * x.y() / kSpan, bend = 0.05 * (x.y() / kSpan) * (x.y() / kSpan);
    const Mat3 r = Eigen::AngleAxisd(phi, Vec3::UnitY()).toRotationMatrix();
    u.push_back(r * Vec3(x.x() - 0.05, 0.0, 0.0) - Vec3(x.x() - 0.05, 0.0, 0.0) + Vec3(0.0, 0.0, bend));
    th.emplace_back(0.0, phi, 0.0);
  }
  const InterfaceMap map(w.plate, w.triangles, w.surface);
  const std::vector<Vec3> uf = map.surface_displacements(u, th);
  double worst = 0.0, worst_shear = 0.0;
  const MatX up = [&] {
    MatX m(static_cast<Eigen::Index>(w.surface.size()), 3);
    const std::vector<Vec3> zero(w.plate.size(), Vec3::Zero());
    const std::vector<Vec3> t = map.surface_displacements(u, zero);  // θ = 0: u_f = u_p
    for (std::size_t i = 0; i < t.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = t[i].transpose();
    return m;
  }();
  for (double y : w.span_lines) {
    std::vector<std::size_t> section;
    for (std::size_t i = 0; i < w.surface.size(); ++i)
      if (std::abs(w.surface[i].y() - y) < 1e-12) section.push_back(i);
    ASSERT_EQ(section.size(), 46u);
    for (std::size_t i : section)
      for (std::size_t j : section) {
        const double d0 = (w.surface[i] - w.surface[j]).norm();
        worst = std::max(worst, std::abs((w.surface[i] + uf[i] - w.surface[j] - uf[j]).norm() - d0));
        const Vec3 si = w.surface[i] + Vec3(up.row(i).transpose()),
                   sj = w.surface[j] + Vec3(up.row(j).transpose());
        worst_shear = std::max(worst_shear, std::abs((si - sj).norm() - d0));
      }
  }
  // Rigid section: distances of O(0.1) kept to a few ulps of the coordinates.
  EXPECT_TRUE(
      fsi::testing::report_at_most("interface map: section rigid about the twisted plate (NACA0012 kept)",
                                   "max change of a distance", worst, 100 * kEps * 0.1));
  // The shear-only alternative distorts the section by ~φ·t (0.5 × 0.012).
  EXPECT_GT(worst_shear, 1e-3);
}

TEST(InterfaceMap, LoadsAreTheTransposeOfTheDisplacementMap) {
  const Wing w = make_wing();
  std::mt19937 g(31);
  std::normal_distribution<double> nd(0.0, 1.0);
  const auto random_vectors = [&](std::size_t n, double s) {
    std::vector<Vec3> v(n);
    for (Vec3& x : v) x = s * Vec3(nd(g), nd(g), nd(g));
    return v;
  };
  const std::vector<Vec3> u = random_vectors(w.plate.size(), 1e-3), th = random_vectors(w.plate.size(), 1e-2);
  const std::vector<Vec3> f = random_vectors(w.surface.size(), 1.0);
  for (const InterfaceMapOptions& o : foot_options()) {
    const InterfaceMap map(w.plate, w.triangles, w.surface, o);
    const std::vector<Vec3> uf = map.surface_displacements_linear(u, th);
    const PlateLoads loads = map.plate_loads(f);
    double fluid_work = 0.0, plate_work = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < uf.size(); ++i) {
      fluid_work += f[i].dot(uf[i]);
      scale += f[i].norm() * uf[i].norm();
    }
    for (std::size_t a = 0; a < u.size(); ++a)
      plate_work += loads.force[a].dot(u[a]) + loads.moment[a].dot(th[a]);
    // The same sums in another order: round-off ≈ ε Σ|f||u_f| (barycentric);
    // the RBF route adds its κ ε.
    EXPECT_TRUE(
        fsi::testing::report_at_most("interface map (" + label(o) + "): virtual work f_f.u_f = F.u + M.theta",
                                     "|W_f - W_s| / sum|f||u_f|", std::abs(fluid_work - plate_work) / scale,
                                     o.foot == FootInterpolation::barycentric ? 100 * kEps : 1e-9));
  }
}

TEST(InterfaceMap, TotalForceAndMomentAreConservedInTheDeformedConfiguration) {
  // A large deformation (rigid rotation of 0.6 rad + bending + twist): the
  // loads use the deformed offsets, so Σ F = Σ f and Σ (x_a − c) × F_a + M_a
  // = Σ (x_f − c) × f about any c, with x the deformed positions.
  const Wing w = make_wing();
  const Mat3 r0 = Eigen::AngleAxisd(0.6, Vec3(0.2, 1.0, 0.3).normalized()).toRotationMatrix();
  std::vector<Vec3> u, th;
  for (const Vec3& x : w.plate) {
    const double phi = 0.3 * x.y() / kSpan;
    const Mat3 r = r0 * Eigen::AngleAxisd(phi, Vec3::UnitY()).toRotationMatrix();
    u.push_back(r * (x - Vec3(0.05, 0.0, 0.0)) + Vec3(0.05, 0.0, 0.0) - x +
                Vec3(0.0, 0.0, 0.1 * x.y() * x.y()));
    th.push_back(rotation::log_map(r));
  }
  std::mt19937 g(32);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<Vec3> f(w.surface.size());
  for (Vec3& x : f) x = Vec3(nd(g), nd(g), nd(g));
  for (const InterfaceMapOptions& o : foot_options()) {
    const InterfaceMap map(w.plate, w.triangles, w.surface, o);
    const std::vector<Vec3> uf = map.surface_displacements(u, th);
    const PlateLoads loads = map.plate_loads(f, th);
    for (const Vec3& c : {Vec3(0.0, 0.0, 0.0), Vec3(1.0, -2.0, 0.5), Vec3(0.05, 0.15, -0.3)}) {
      Vec3 ff = Vec3::Zero(), mf = Vec3::Zero(), fs = Vec3::Zero(), ms = Vec3::Zero();
      double scale = 0.0;
      for (std::size_t i = 0; i < f.size(); ++i) {
        ff += f[i];
        mf += (w.surface[i] + uf[i] - c).cross(f[i]);
        scale += f[i].norm() * (w.surface[i] + uf[i] - c).norm();
      }
      for (std::size_t a = 0; a < u.size(); ++a) {
        fs += loads.force[a];
        ms += (w.plate[a] + u[a] - c).cross(loads.force[a]) + loads.moment[a];
      }
      const double tol = (o.foot == FootInterpolation::barycentric ? 100 * kEps : 1e-9) * scale;
      EXPECT_TRUE(fsi::testing::report_at_most("interface map (" + label(o) + "): total force conserved",
                                               "|sum F - sum f|", (fs - ff).norm(), tol));
      EXPECT_TRUE(
          fsi::testing::report_at_most("interface map (" + label(o) + "): total moment conserved (any point)",
                                       "|M_s - M_f|", (ms - mf).norm(), tol));
    }
  }
}

TEST(InterfaceMap, BadInputGetsClearErrors) {
  const Wing w = make_wing(2, 2);
  std::vector<std::array<int, 3>> bad = w.triangles;
  bad[1][2] = 99;
  EXPECT_THROW(InterfaceMap(w.plate, bad, w.surface), InputError);
  bad = w.triangles;
  bad[0] = {0, 1, 2};  // collinear nodes of the first row
  EXPECT_THROW(InterfaceMap(w.plate, bad, w.surface), InputError);
  EXPECT_THROW(InterfaceMap(w.plate, w.triangles, std::vector<Vec3>{}), InputError);
  const InterfaceMap map(w.plate, w.triangles, w.surface);
  EXPECT_THROW(map.surface_displacements(std::vector<Vec3>(3), std::vector<Vec3>(w.plate.size())),
               InputError);
  EXPECT_THROW(map.plate_loads(std::vector<Vec3>(3)), InputError);
}

}  // namespace
