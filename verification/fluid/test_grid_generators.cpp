// Verification of fluid/grid_generators: patch types, the exact domain
// volumes (box, bump channel by the trapezoidal rule, which is exact for sin²
// over whole periods), wall clustering of the flat plate, reproducible jitter.
#include "fluid/grid_generators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

double total_volume(const StructuredBlock& b) {
  double v = 0.0;
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) v += b.volume(i, j, k);
  return v;
}

const BoundaryPatch* find_patch(const MultiblockGrid& g, const std::string& name) {
  for (const auto& p : g.patches())
    if (p.name == name) return &p;
  return nullptr;
}

TEST(GridGenerators, BoxVolumesTypesAndReproducibleJitter) {
  BoxSpec s;
  s.lx = 1.5;
  s.ly = 0.5;
  s.lz = 2.0;
  s.ni = 5;
  s.nj = 4;
  s.nk = 6;
  s.patch_types = {"inflow", "outflow", "wall", "farfield", "symmetry", "symmetry"};
  const auto plain = cartesian_box(s);
  // Undistorted: every cell is the same rectangular box, to round-off of h.
  const double h3 = (s.lx / s.ni) * (s.ly / s.nj) * (s.lz / s.nk);
  for (double v : {plain.block(0).volume(0, 0, 0), plain.block(0).volume(4, 3, 5)})
    EXPECT_NEAR(v, h3, 8 * kEps * h3);
  ASSERT_EQ(plain.patches().size(), 6u);
  for (const auto& p : plain.patches()) EXPECT_EQ(p.type, s.patch_types[static_cast<std::size_t>(p.face)]);

  s.distortion = 0.1;
  s.jitter = 0.3;
  s.seed = 11;
  const auto a = cartesian_box(s);
  const auto b = cartesian_box(s);
  s.seed = 12;
  const auto c = cartesian_box(s);
  EXPECT_EQ(a.block(0).real_nodes(), b.block(0).real_nodes());
  EXPECT_NE(a.block(0).real_nodes(), c.block(0).real_nodes());
  const double exact = s.lx * s.ly * s.lz;
  // 120 cells, each volume with a few ε relative error.
  EXPECT_TRUE(fsi::testing::report_at_most("generators: distorted jittered box volume", "rel. error",
                                           std::abs(total_volume(a.block(0)) - exact) / exact, 1000 * kEps));
  s.periodic = {true, false, true};
  const auto p = cartesian_box(s);
  EXPECT_EQ(p.connections().size(), 2u);
  EXPECT_THROW(cartesian_box(BoxSpec{.ni = 0}), InputError);
}

TEST(GridGenerators, FlatPlateClustersAtTheWallAndSplitsTheLowerFace) {
  FlatPlateSpec s;
  s.first_height = 1e-3;
  s.nj = 24;
  const auto g = flat_plate(s);
  const auto& b = g.block(0);
  const int ile = s.ni_upstream;
  EXPECT_EQ(b.node(ile, 0, 0).x(), 0.0);
  EXPECT_EQ(b.node(0, 0, 0).x(), -s.upstream);
  EXPECT_EQ(b.node(b.ni(), 0, 0).x(), s.plate_length);
  EXPECT_EQ(b.node(0, s.nj, 0).y(), s.height);
  // First cell height as asked (the distribution is rescaled by ~1e-15 to end exactly at H).
  EXPECT_NEAR(b.node(3, 1, 0).y(), s.first_height, 1e-12);
  // Constant growth ratio of a geometric distribution.
  const double r = (b.node(3, 2, 0).y() - b.node(3, 1, 0).y()) / b.node(3, 1, 0).y();
  for (int j = 2; j < s.nj; ++j) {
    const double rj =
        (b.node(3, j + 1, 0).y() - b.node(3, j, 0).y()) / (b.node(3, j, 0).y() - b.node(3, j - 1, 0).y());
    EXPECT_NEAR(rj, r, 1e-10);
  }
  EXPECT_GT(r, 1.0);
  for (int i = 0; i < b.ni(); ++i) EXPECT_GT(b.node(i + 1, 0, 0).x(), b.node(i, 0, 0).x());
  const auto* plate = find_patch(g, "plate");
  const auto* up = find_patch(g, "upstream");
  ASSERT_TRUE(plate && up);
  EXPECT_EQ(plate->type, "wall");
  EXPECT_EQ(up->type, "symmetry");
  EXPECT_EQ(plate->range.lo[0], ile);
  EXPECT_EQ(up->range.hi[0], ile);
  EXPECT_EQ(find_patch(g, "inflow")->type, "inflow");
  EXPECT_EQ(find_patch(g, "top")->type, "farfield");
  // tanh variant: monotone, first cell smaller than uniform.
  FlatPlateSpec t;
  const auto gt = flat_plate(t);
  EXPECT_LT(gt.block(0).node(0, 1, 0).y(), t.height / t.nj);
  const double exact = (s.upstream + s.plate_length) * s.height * s.depth;
  EXPECT_NEAR(total_volume(b), exact, 1000 * kEps * exact);
}

TEST(GridGenerators, BumpChannelWallAndExactVolume) {
  BumpChannelSpec s;  // x0 = 1, L = 1 on 48 cells over 3: bump ends fall on nodes
  const auto g = bump_channel(s);
  const auto& b = g.block(0);
  double worst = 0.0;
  for (int i = 0; i <= s.ni; ++i) {
    const double x = s.length * i / s.ni;
    const double ref = (x > s.bump_start && x < s.bump_start + s.bump_length)
                           ? s.bump_height * std::pow(std::sin(kPi * (x - s.bump_start) / s.bump_length), 2)
                           : 0.0;
    worst = std::max(worst, std::abs(b.node(i, 0, 0).y() - ref));
    EXPECT_EQ(b.node(i, s.nj, 1).y(), s.height);
  }
  EXPECT_LE(worst, 4 * kEps * s.bump_height);
  // Cells between vertical lines are planar trapezoids: Σ V = depth × trapezoidal
  // area, and the trapezoidal rule integrates sin² exactly over whole periods, so
  // Σ V = depth (H·length − hL/2) to round-off.
  const double exact = s.depth * (s.height * s.length - 0.5 * s.bump_height * s.bump_length);
  EXPECT_TRUE(fsi::testing::report_at_most("generators: bump channel volume = depth (H l - h L / 2)",
                                           "rel. error", std::abs(total_volume(b) - exact) / exact,
                                           1000 * kEps));
  EXPECT_EQ(find_patch(g, "lower_wall")->type, "wall");
  EXPECT_EQ(find_patch(g, "side_min")->type, "symmetry");
  s.side_type = "periodic";
  s.nk = 2;
  const auto gp = bump_channel(s);
  ASSERT_EQ(gp.connections().size(), 1u);
  EXPECT_EQ(gp.connections()[0].translation, Vec3(0.0, 0.0, s.depth));
  s.bump_height = 1.5;
  EXPECT_THROW(bump_channel(s), InputError);
}

TEST(GridGenerators, GeometricDistribution) {
  const auto y = geometric_distribution(10, 2.0, 0.05);
  EXPECT_EQ(y.front(), 0.0);
  EXPECT_EQ(y.back(), 2.0);
  EXPECT_NEAR(y[1], 0.05, 1e-14);
  EXPECT_THROW(geometric_distribution(10, 1.0, 2.0), InputError);
}

// Cylinder O-grid: every cell closed (outward face vectors sum to zero) with a positive
// volume, the cut at θ = 0 matched node for node, the first cell height as asked, and the
// annulus area and wall perimeter converging to π(R_o² − R²) and 2πR at second order in
// 1/ni: the grid is the annulus between two inscribed ni-gons, whose area is
// (ni/2) r² sin(2π/ni) = πr²(1 − (2π/ni)²/6 + ...) exactly (independent of nj).
TEST(GridGenerators, CylinderOGridClosedCellsAndSecondOrderArea) {
  std::vector<double> area_err, perimeter_err;
  const std::vector<int> levels{32, 64, 128};
  for (int ni : levels) {
    CylinderOGridSpec s;
    s.ni = ni;
    s.nj = ni / 2;
    s.radius = 0.5;
    s.farfield_radius = 30.0;
    s.first_height = 0.02;
    s.depth = 0.25;
    const auto g = cylinder_o_grid(s);
    const auto& b = g.block(0);
    ASSERT_EQ(g.connections().size(), 1u);
    // The cut's nodes are the same doubles (the last node line repeats the first).
    EXPECT_EQ(g.connections()[0].max_mismatch, 0.0);
    EXPECT_NEAR(b.node(0, 1, 0).x() - b.node(0, 0, 0).x(), s.first_height, 1e-14);
    double worst_closure = 0.0, min_volume = 1e300;
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        Vec3 sum = Vec3::Zero();
        double smax = 0.0;
        for (int d = 0; d < 3; ++d) {
          std::array<int, 3> hi{i, j, 0};
          hi[static_cast<std::size_t>(d)] += 1;
          sum += b.face_vector(d, hi[0], hi[1], hi[2]) - b.face_vector(d, i, j, 0);
          smax = std::max(smax, b.face_vector(d, i, j, 0).norm());
        }
        worst_closure = std::max(worst_closure, sum.norm() / smax);
        min_volume = std::min(min_volume, b.volume(i, j, 0));
      }
    // Six face vectors of size ≤ smax: round-off a few eps of smax.
    EXPECT_LT(worst_closure, 64 * kEps) << "ni = " << ni;
    EXPECT_GT(min_volume, 0.0);
    const double exact = kPi * (s.farfield_radius * s.farfield_radius - s.radius * s.radius);
    area_err.push_back(std::abs(total_volume(b) / s.depth - exact) / exact);
    double perimeter = 0.0;
    for (int i = 0; i < b.ni(); ++i) perimeter += b.face_vector(1, i, 0, 0).norm() / s.depth;
    perimeter_err.push_back(std::abs(perimeter - 2 * kPi * s.radius) / (2 * kPi * s.radius));
    // The polygon formula itself: the generator's area equals it to round-off of the sum.
    const double polygon =
        0.5 * ni * std::sin(2 * kPi / ni) * (s.farfield_radius * s.farfield_radius - s.radius * s.radius);
    EXPECT_NEAR(total_volume(b) / s.depth, polygon, 1e-12 * polygon);
  }
  for (std::size_t l = 1; l < levels.size(); ++l) {
    // Leading error (2π/ni)²/6, next term O(ni⁻⁴): the order is 2 to ~1e-3 at ni ≥ 32.
    const double area_order = std::log2(area_err[l - 1] / area_err[l]);
    const double perimeter_order = std::log2(perimeter_err[l - 1] / perimeter_err[l]);
    EXPECT_TRUE(
        fsi::testing::report_at_least("cylinder O-grid annulus area", "order in 1/ni", area_order, 1.99));
    EXPECT_TRUE(fsi::testing::report_at_least("cylinder O-grid wall perimeter", "order in 1/ni",
                                              perimeter_order, 1.99));
  }
  // Patches by name and type.
  const auto g = cylinder_o_grid(CylinderOGridSpec{});
  ASSERT_NE(find_patch(g, "cylinder"), nullptr);
  EXPECT_EQ(find_patch(g, "cylinder")->type, "wall");
  EXPECT_EQ(find_patch(g, "farfield")->type, "farfield");
  EXPECT_EQ(find_patch(g, "side_min")->type, "symmetry");
}

TEST(GridGenerators, CylinderOGridRejectsBadSizes) {
  CylinderOGridSpec s;
  s.farfield_radius = 10.0;  // 10 diameters: too close
  EXPECT_THROW(cylinder_o_grid(s), InputError);
  s = CylinderOGridSpec{};
  s.ni = 3;
  EXPECT_THROW(cylinder_o_grid(s), InputError);
  s = CylinderOGridSpec{};
  s.first_height = 0.0;
  EXPECT_THROW(cylinder_o_grid(s), InputError);
  s = CylinderOGridSpec{};
  s.radius = -1.0;
  EXPECT_THROW(cylinder_o_grid(s), InputError);
}

}  // namespace
