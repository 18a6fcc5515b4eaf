// Verification of fluid/grid_quality against grids whose figures are known in
// closed form: a uniform box (Jacobian 1, skewness 0, stretching 1), a sheared
// box (corner angle 90° − β: skewness β/90°, scaled Jacobian cos β), a
// geometric wall distribution (stretching = its ratio), and the first-cell
// height and flat-plate y+ of a plate with a known first cell.
#include "fluid/grid_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "fluid/grid_generators.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(GridQuality, UniformBoxIsPerfect) {
  BoxSpec s;
  s.ni = 4;
  s.nj = 5;
  s.nk = 3;
  s.lx = 2.0;
  const GridQuality q = grid_quality(cartesian_box(s));
  EXPECT_EQ(q.cells, 60u);
  const double v = (2.0 / 4) * (1.0 / 5) * (1.0 / 3);
  EXPECT_NEAR(q.min_volume, v, 16 * kEps * v);
  EXPECT_NEAR(q.max_volume, v, 16 * kEps * v);
  // Rectangular cells: exact up to round-off of the node coordinates.
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 16 * kEps);
  EXPECT_NEAR(q.max_skewness, 0.0, 1e-7);  // acos near 90°: error ~ eps / sin(90°), times 1/90° scaling
  EXPECT_NEAR(q.max_stretching, 1.0, 16 * kEps);
}

TEST(GridQuality, ShearedBoxGivesTheShearAngle) {
  const double beta = 20.0 * std::numbers::pi / 180.0;
  const int n = 3;
  std::vector<Vec3> nodes;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        nodes.emplace_back(static_cast<double>(i) + std::tan(beta) * j, static_cast<double>(j),
                           static_cast<double>(k));
  MultiblockGrid g;
  g.add_block(StructuredBlock("shear", n, n, n, nodes));
  for (Face f : kAllFaces) g.add_boundary(0, f, "farfield");
  g.finalize();
  const GridQuality q = grid_quality(g);
  // The i-j faces have corner angles 90° ± β: skewness β/90°.
  EXPECT_NEAR(q.max_skewness, 20.0 / 90.0, 1e-12);
  // e_i · (e_j × e_k) = 1 with |e_j| = 1/cos β: scaled Jacobian cos β.
  EXPECT_NEAR(q.min_scaled_jacobian, std::cos(beta), 1e-12);
  EXPECT_NEAR(q.max_stretching, 1.0, 1e-12);
}

TEST(GridQuality, StretchingAndWallSpacingOfAGeometricPlateGrid) {
  FlatPlateSpec p;
  p.first_height = 1e-3;
  p.nj = 20;
  p.height = 0.5;
  p.ni_plate = 16;
  p.ni_upstream = 4;
  p.streamwise_stretching = 1e-9;  // uniform in x: the wall-normal ratio dominates
  const MultiblockGrid g = flat_plate(p);
  const auto y = geometric_distribution(p.nj, p.height, p.first_height);
  const double r = (y[2] - y[1]) / (y[1] - y[0]);
  const GridQuality q = grid_quality(g);
  // Widths of neighbouring j cells are consecutive geometric terms.
  EXPECT_NEAR(q.max_stretching, r, 1e-10 * r);
  // Rectangular plate cells: first-cell height V/|S| is the first height.
  const double re = 1e5;
  const WallSpacing w = wall_spacing(g, {"plate"}, re, 1.0, Vec3::UnitX(), 0.01);
  EXPECT_EQ(w.faces, static_cast<std::size_t>(p.ni_plate * p.nk));
  EXPECT_NEAR(w.min_height, p.first_height, 1e-12);
  EXPECT_NEAR(w.max_height, p.first_height, 1e-12);
  // Blasius: y+ = h Re √(0.332) Re_x^(-1/4), largest at the most upstream face with x >= 0.01 L.
  // With 16 uniform cells on a unit plate the face centres are at x = (m + 1/2)/16.
  const double x1 = 0.5 / 16.0;
  const double expect = p.first_height * re * std::sqrt(0.332) * std::pow(re * x1, -0.25);
  EXPECT_NEAR(w.max_yplus, expect, 1e-9 * expect);
  EXPECT_NEAR(w.leading_edge_yplus, expect, 1e-9 * expect);
  EXPECT_THROW((void)wall_spacing(g, {"nothing"}, re, 1.0, Vec3::UnitX()), InputError);
}

}  // namespace
