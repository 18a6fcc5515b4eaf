// TriangleGeometry: the signed area against the shoelace formula's answer for
// known triangles (a right triangle of legs 3 and 4: 6; the generic test triangle
// by Heron's formula from its side lengths, an independent route), the 1-based
// differences x_ij, y_ij and squared lengths ℓ_ij², the longest side, and an
// InputError for clockwise and degenerate triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "patch_assembly.hpp"
#include "structure/triangle_geometry.hpp"

using fsi::structure::TriangleGeometry;
using V = Eigen::Vector2d;

TEST(TriangleGeometry, AreaSidesAndDifferences) {
  const TriangleGeometry right({V(1, 1), V(4, 1), V(1, 5)});
  EXPECT_DOUBLE_EQ(right.area, 6.0);
  EXPECT_DOUBLE_EQ(right.longest_side, 5.0);
  EXPECT_DOUBLE_EQ(right.x(2, 1), 3.0);
  EXPECT_DOUBLE_EQ(right.y(3, 1), 4.0);
  EXPECT_DOUBLE_EQ(right.x(1, 3), 0.0);
  EXPECT_DOUBLE_EQ(right.l2(2, 3), 25.0);
  EXPECT_DOUBLE_EQ(right.l2(3, 2), 25.0);

  // Heron's formula from the three side lengths: an independent route to the area.
  const TriangleGeometry g(fsi::testing::generic_triangle());
  const double a = std::sqrt(g.l2(2, 3)), b = std::sqrt(g.l2(3, 1)), c = std::sqrt(g.l2(1, 2));
  const double s = 0.5 * (a + b + c);
  const double heron = std::sqrt(s * (s - a) * (s - b) * (s - c));
  // Heron's formula loses digits to cancellation in s − a etc.: a few hundred ε relative.
  EXPECT_NEAR(g.area, heron, 1e-13 * heron);
  EXPECT_DOUBLE_EQ(g.longest_side, std::max({a, b, c}));
}

TEST(TriangleGeometry, ClockwiseAndDegenerateAreInputErrors) {
  EXPECT_THROW(TriangleGeometry({V(0, 0), V(0, 1), V(1, 0)}), fsi::InputError);  // clockwise
  EXPECT_THROW(TriangleGeometry({V(0, 0), V(1, 1), V(2, 2)}), fsi::InputError);  // collinear
  EXPECT_THROW(TriangleGeometry({V(0, 0), V(0, 0), V(1, 0)}), fsi::InputError);  // repeated node
  EXPECT_THROW(TriangleGeometry({V(0, 0), V(1, 0), V(0.5, 1e-15)}),
               fsi::InputError);                                        // area 5e-16 < 1e-14 ℓ²
  EXPECT_NO_THROW(TriangleGeometry({V(0, 0), V(1, 0), V(0.5, 1e-6)}));  // thin but valid
}
