// Verification of coupling/rbf_interpolation: exactness at the centres,
// reproduction of constants and linear fields (also on a flat, tilted point
// set with a dead axis), conservation of force and moment by the transpose map,
// and the convergence rate of a smooth field with the centre spacing.
// Round-off bounds are tied to the condition number of the interpolation
// system, computed here by an independent SVD of the assembled matrix.
#include "coupling/rbf_interpolation.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "core/log.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::coupling;
constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<Vec3> random_points(int n, std::mt19937& g) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(g), u(g), u(g));
  return p;
}

// A flat set: random points of the unit square mapped onto a tilted plane.
std::vector<Vec3> flat_points(int n, std::mt19937& g, const Mat3& rot, const Vec3& origin) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.push_back(origin + rot * Vec3(u(g), 0.5 * u(g), 0.0));
  return p;
}

Mat3 tilt() {
  return Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
}

// Condition number (2-norm) of the saddle-point matrix [Φ P; Pᵀ 0] built here
// from the kernel alone, with P = [1, x, y, z] restricted to the axes the
// points span (the same space as the unit's, but an independent assembly).
double saddle_condition(const std::vector<Vec3>& pts, const RbfOptions& o) {
  const auto n = static_cast<Eigen::Index>(pts.size());
  const std::vector<Vec3> axes = active_axes(pts);
  const auto m = static_cast<Eigen::Index>(axes.size()) + 1;
  MatX a = MatX::Zero(n + m, n + m);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) a(i, j) = rbf_value(o.kernel, (pts[i] - pts[j]).norm() / o.radius);
    a(i, n) = a(n, i) = 1.0;
    for (Eigen::Index k = 1; k < m; ++k) a(i, n + k) = a(n + k, i) = axes[k - 1].dot(pts[i]);
  }
  const Eigen::JacobiSVD<MatX> svd(a);
  const VecX s = svd.singularValues();
  return s(0) / s(s.size() - 1);
}

std::vector<RbfOptions> kernels() {
  return {{RbfKernel::wendland_c2, 1.5, true},
          {RbfKernel::thin_plate_spline, 1.0, true},
          {RbfKernel::gaussian, 0.25, true}};
}

TEST(RbfInterpolation, ExactAtTheCentres) {
  std::mt19937 g(11);
  const std::vector<Vec3> pts = random_points(60, g);
  for (const RbfOptions& o : kernels()) {
    const RbfInterpolation rbf(pts, pts, o);
    const double err = (rbf.matrix() - MatX::Identity(60, 60)).cwiseAbs().maxCoeff();
    // A backward-stable solve of a system of condition κ leaves ≲ κ ε relative error.
    const double bound = 10.0 * saddle_condition(pts, o) * kEps;
    EXPECT_TRUE(fsi::testing::report_at_most(
        std::string("rbf ") + rbf_kernel_name(o.kernel) + ": H at the centres = I", "max |H - I|", err,
        bound));
  }
}

void check_linear_reproduction(const std::vector<Vec3>& src, const std::vector<Vec3>& dst,
                               const std::string& label, bool flat) {
  const Vec3 a(0.3, -1.2, 2.0);
  const Mat3 b = (Mat3() << 1.0, 0.5, -0.25, 2.0, -1.0, 0.75, -0.5, 0.3, 1.5).finished();
  MatX values(static_cast<Eigen::Index>(src.size()), 3);
  for (std::size_t i = 0; i < src.size(); ++i)
    values.row(static_cast<Eigen::Index>(i)) = (a + b * src[i]).transpose();
  for (const RbfOptions& o : kernels()) {
    const RbfInterpolation rbf(src, dst, o);
    EXPECT_EQ(rbf.polynomial_terms(), flat ? 3 : 4);
    const MatX out = rbf.apply(values);
    const MatX ones = rbf.apply(MatX::Ones(static_cast<Eigen::Index>(src.size()), 1));
    double err = 0.0, err_const = 0.0;
    for (std::size_t i = 0; i < dst.size(); ++i) {
      err = std::max(err, (out.row(static_cast<Eigen::Index>(i)).transpose() - (a + b * dst[i])).norm());
      err_const = std::max(err_const, std::abs(ones(static_cast<Eigen::Index>(i), 0) - 1.0));
    }
    // The interpolant of a linear field is the polynomial part alone (α = 0):
    // error ≲ κ ε |f| with |f| ≤ |a| + |b| ≈ 5.
    const double kappa = saddle_condition(src, o);
    const std::string name = "rbf " + std::string(rbf_kernel_name(o.kernel)) + ", " + label;
    EXPECT_TRUE(fsi::testing::report_at_most(name + ": constant reproduced", "max |H 1 - 1|", err_const,
                                             10.0 * kappa * kEps));
    EXPECT_TRUE(fsi::testing::report_at_most(name + ": linear field reproduced", "max error", err,
                                             50.0 * kappa * kEps));
  }
}

TEST(RbfInterpolation, ReproducesConstantsAndLinearFields) {
  std::mt19937 g(12);
  check_linear_reproduction(random_points(50, g), random_points(40, g), "3-D set", false);
}

TEST(RbfInterpolation, FlatSetDropsTheDeadAxisAndReproducesInPlaneLinearFields) {
  std::mt19937 g(13);
  const Mat3 r = tilt();
  const Vec3 o(0.2, -0.1, 0.4);
  const std::vector<Vec3> src = flat_points(50, g, r, o);
  const std::vector<Vec3> dst = flat_points(40, g, r, o);  // targets in the plane: the field is linear there
  ASSERT_EQ(active_axes(src).size(), 2u);
  EXPECT_NEAR(std::abs(active_axes(src)[0].dot(r.col(2))), 0.0, 1e-12);  // kept axes lie in the plane
  check_linear_reproduction(src, dst, "flat tilted set", true);
  // A line keeps one axis, a single point none.
  std::vector<Vec3> line;
  for (int i = 0; i < 5; ++i) line.push_back(o + 0.1 * i * r.col(0));
  EXPECT_EQ(active_axes(line).size(), 1u);
  EXPECT_EQ(RbfInterpolation(line, line, {RbfKernel::thin_plate_spline, 1.0, true}).polynomial_terms(), 2);
  EXPECT_EQ(
      RbfInterpolation(std::vector<Vec3>{o}, line, {RbfKernel::wendland_c2, 1.0, true}).polynomial_terms(),
      1);
}

void check_conservation(const std::vector<Vec3>& src, const std::vector<Vec3>& dst,
                        const std::string& label) {
  std::mt19937 g(14);
  std::normal_distribution<double> nd(0.0, 1.0);
  const auto nt = static_cast<Eigen::Index>(dst.size());
  MatX f(nt, 3);
  for (Eigen::Index i = 0; i < nt; ++i) f.row(i) << nd(g), nd(g), nd(g);
  const Vec3 c(3.0, -2.0, 1.0);  // moments about an arbitrary point
  Vec3 force_t = Vec3::Zero(), moment_t = Vec3::Zero();
  double sum_f = 0.0, lever = 0.0;
  for (Eigen::Index i = 0; i < nt; ++i) {
    force_t += f.row(i).transpose();
    moment_t += (dst[i] - c).cross(Vec3(f.row(i).transpose()));
    sum_f += f.row(i).norm();
    lever = std::max(lever, (dst[i] - c).norm());
  }
  for (const RbfOptions& o : kernels()) {
    const RbfInterpolation rbf(src, dst, o);
    const MatX fs = rbf.apply_transpose(f);
    const double kappa = saddle_condition(src, o);
    // Hᵀ is the transpose of the explicit H (independent route through the solver).
    EXPECT_LE((fs - rbf.matrix().transpose() * f).cwiseAbs().maxCoeff(), 100.0 * kappa * kEps);
    Vec3 force_s = Vec3::Zero(), moment_s = Vec3::Zero();
    for (std::size_t i = 0; i < src.size(); ++i) {
      force_s += fs.row(static_cast<Eigen::Index>(i)).transpose();
      moment_s += (src[i] - c).cross(Vec3(fs.row(static_cast<Eigen::Index>(i)).transpose()));
    }
    // Σ Hᵀf = fᵀ(H 1) and Σ x × Hᵀf = Σ (H x) × f: round-off of the
    // reproduction of constants and linear fields (10 κ ε), times Σ|f| and the
    // lever arm max |x − c|.
    const double bound = 10.0 * kappa * kEps * sum_f * lever;
    const std::string name =
        "rbf " + std::string(rbf_kernel_name(o.kernel)) + ", " + label + ": conservative map";
    EXPECT_TRUE(fsi::testing::report_at_most(name + " conserves force", "|sum f_s - sum f_t|",
                                             (force_s - force_t).norm(), bound));
    EXPECT_TRUE(fsi::testing::report_at_most(name + " conserves moment", "|M_s - M_t|",
                                             (moment_s - moment_t).norm(), bound));
  }
}

TEST(RbfInterpolation, ConservativeMapConservesForceAndMoment) {
  std::mt19937 g(15);
  check_conservation(random_points(45, g), random_points(70, g), "3-D set");
  // Flat set (a mid-plate): the moment is kept for forces applied in its plane,
  // where H reproduces linear fields; forces off the plane need the offset
  // moments of the interface map.
  const Mat3 r = tilt();
  const Vec3 o(0.2, -0.1, 0.4);
  check_conservation(flat_points(45, g, r, o), flat_points(70, g, r, o), "flat tilted set");
}

// Max error of interpolating a smooth field from an (n+1)² grid on a flat plate
// (z = 0.3, a dead axis) to off-grid points.
double grid_error(int n, const RbfOptions& o) {
  const auto field = [](const Vec3& x) {
    return std::sin(2.0 * x.x() + 0.5) * std::cos(1.5 * x.y()) + x.x() * x.y();
  };
  std::vector<Vec3> src;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) src.emplace_back(double(i) / n, double(j) / n, 0.3);
  std::vector<Vec3> dst;
  for (int j = 0; j < 23; ++j)
    for (int i = 0; i < 23; ++i) dst.emplace_back((i + 0.37) / 23.0, (j + 0.61) / 23.0, 0.3);
  MatX v(static_cast<Eigen::Index>(src.size()), 1);
  for (std::size_t i = 0; i < src.size(); ++i) v(static_cast<Eigen::Index>(i), 0) = field(src[i]);
  const MatX out = RbfInterpolation(src, dst, o).apply(v);
  double err = 0.0;
  for (std::size_t i = 0; i < dst.size(); ++i)
    err = std::max(err, std::abs(out(static_cast<Eigen::Index>(i), 0) - field(dst[i])));
  return err;
}

TEST(RbfInterpolation, SmoothFieldConvergesWithCentreSpacing) {
  // Fixed support (non-stationary) Wendland C2 and thin-plate spline; spacing h = 1/8, 1/16, 1/32.
  struct Case {
    RbfOptions options;
    double min_rate;
    const char* why;
  };
  const std::vector<Case> cases = {{{RbfKernel::wendland_c2, 1.0, true},
                                    1.4,
                                    "C2 Wendland restricted to a plane: native space H^2.5(R^2), L-inf rate "
                                    "h^(2.5-1) = h^1.5 (Wendland 2005, "
                                    "Scattered Data Approximation, ch. 11)"},
                                   {{RbfKernel::thin_plate_spline, 1.0, true},
                                    0.9,
                                    "thin-plate spline in 2-D: Beppo-Levi space of order 2, L-inf rate "
                                    "h^(2-1) = h^1 (Duchon 1978; Wendland "
                                    "2005, ch. 11)"}};
  for (const Case& c : cases) {
    std::vector<double> errors;
    for (int n : {8, 16, 32}) errors.push_back(grid_error(n, c.options));
    const double rate = std::log2(errors[1] / errors[2]);
    fsi::log::info("rbf {}: errors {:.3e} {:.3e} {:.3e}, rates {:.2f} {:.2f}",
                   rbf_kernel_name(c.options.kernel), errors[0], errors[1], errors[2],
                   std::log2(errors[0] / errors[1]), rate);
    EXPECT_TRUE(fsi::testing::report_at_least(std::string("rbf ") + rbf_kernel_name(c.options.kernel) +
                                                  ": convergence rate with centre spacing (" + c.why + ")",
                                              "observed order h/2 -> h/4", rate, c.min_rate));
  }
}

TEST(RbfInterpolation, BadInputGetsClearErrors) {
  const std::vector<Vec3> ok = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const RbfOptions o;
  EXPECT_THROW(RbfInterpolation(std::vector<Vec3>{}, ok, o), InputError);
  EXPECT_THROW(RbfInterpolation(ok, std::vector<Vec3>{}, o), InputError);
  std::vector<Vec3> nan = ok;
  nan[1].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RbfInterpolation(nan, ok, o), InputError);
  EXPECT_THROW(RbfInterpolation(ok, nan, o), InputError);
  std::vector<Vec3> dup = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 1e-14)};
  try {
    RbfInterpolation r(dup, ok, o);
    ADD_FAILURE() << "coincident points accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("points 1"), std::string::npos) << m;
    EXPECT_NE(m.find("and 3"), std::string::npos) << m;
  }
  EXPECT_THROW(RbfInterpolation(ok, ok, {RbfKernel::wendland_c2, 0.0, true}), InputError);
  EXPECT_THROW(RbfInterpolation(ok, ok, {RbfKernel::wendland_c2, std::nan(""), true}), InputError);
  EXPECT_THROW(parse_rbf_kernel("multiquadric"), InputError);
  EXPECT_EQ(parse_rbf_kernel("thin_plate_spline"), RbfKernel::thin_plate_spline);
  const RbfInterpolation r(ok, ok, o);
  EXPECT_THROW(r.apply(MatX::Zero(2, 1)), InputError);
  EXPECT_THROW(r.apply_transpose(MatX::Zero(4, 1)), InputError);
}

}  // namespace
