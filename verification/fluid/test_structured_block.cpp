// Verification of fluid/structured_block (seed §2.1: cell-centred finite volumes):
// closure of every cell, volumes against an independent quadrature of the
// trilinear map, the exact domain volume, Green-Gauss exactness for linear
// fields, mirrored ghost geometry, collapsed lines and inverted-cell errors.
#include "fluid/structured_block.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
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

// Outward face vectors and face centres of cell (i, j, k), in the order
// −i, +i, −j, +j, −k, +k.
struct CellFaces {
  std::array<Vec3, 6> s;
  std::array<Vec3, 6> x;
};
CellFaces cell_faces(const StructuredBlock& b, int i, int j, int k) {
  CellFaces f;
  for (int d = 0; d < 3; ++d) {
    std::array<int, 3> up{i, j, k};
    up[static_cast<std::size_t>(d)] += 1;
    f.s[static_cast<std::size_t>(2 * d)] = -b.face_vector(d, i, j, k);
    f.x[static_cast<std::size_t>(2 * d)] = b.face_centre(d, i, j, k);
    f.s[static_cast<std::size_t>(2 * d + 1)] = b.face_vector(d, up[0], up[1], up[2]);
    f.x[static_cast<std::size_t>(2 * d + 1)] = b.face_centre(d, up[0], up[1], up[2]);
  }
  return f;
}

// Largest |coordinate| and longest edge of a cell, for round-off bounds.
std::pair<double, double> cell_scales(const StructuredBlock& b, int i, int j, int k) {
  double xmax = 0.0, h = 0.0;
  for (int dk = 0; dk <= 1; ++dk)
    for (int dj = 0; dj <= 1; ++dj)
      for (int di = 0; di <= 1; ++di) {
        const Vec3& x = b.node(i + di, j + dj, k + dk);
        xmax = std::max(xmax, x.cwiseAbs().maxCoeff());
        if (di == 0) h = std::max(h, (b.node(i + 1, j + dj, k + dk) - x).norm());
        if (dj == 0) h = std::max(h, (b.node(i + di, j + 1, k + dk) - x).norm());
        if (dk == 0) h = std::max(h, (b.node(i + di, j + dj, k + 1) - x).norm());
      }
  return {xmax, h};
}

// Independent volume: 2×2×2 Gauss quadrature of det(∂x/∂ξ) of the trilinear
// map, exact because det J has degree ≤ 2 in each reference coordinate.
double trilinear_volume(const StructuredBlock& b, int i, int j, int k) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0.0;
  for (double z : g)
    for (double y : g)
      for (double x : g) {
        Mat3 jac = Mat3::Zero();
        for (int dk = 0; dk <= 1; ++dk)
          for (int dj = 0; dj <= 1; ++dj)
            for (int di = 0; di <= 1; ++di) {
              const double nx = di ? x : 1 - x, ny = dj ? y : 1 - y, nz = dk ? z : 1 - z;
              const double sx = di ? 1 : -1, sy = dj ? 1 : -1, sz = dk ? 1 : -1;
              const Vec3& p = b.node(i + di, j + dj, k + dk);
              jac.col(0) += sx * ny * nz * p;
              jac.col(1) += nx * sy * nz * p;
              jac.col(2) += nx * ny * sz * p;
            }
        v += jac.determinant() / 8.0;
      }
  return v;
}

BoxSpec strong_box(int n) {
  BoxSpec s;
  s.name = "strong";
  s.lx = 2.0;
  s.ly = 1.0;
  s.lz = 0.5;
  s.ni = n;
  s.nj = n + 1;
  s.nk = n - 1;
  s.distortion = 0.1;  // shears cells by up to ~60% of their size
  s.jitter = 0.3;      // and moves interior nodes by up to 30% of a cell at random
  s.seed = 7;
  return s;
}

TEST(StructuredBlock, LayoutIndexRoundTripAndStrides) {
  const BlockLayout l(3, 4, 2);
  EXPECT_EQ(l.size(), static_cast<std::size_t>((3 + 5) * (4 + 5) * (2 + 5)));
  for (int k = -kGhost; k <= 2 + kGhost; ++k)
    for (int j = -kGhost; j <= 4 + kGhost; ++j)
      for (int i = -kGhost; i <= 3 + kGhost; ++i) {
        const auto c = l.index(i, j, k);
        ASSERT_GE(c, 0);
        ASSERT_LT(static_cast<std::size_t>(c), l.size());
        EXPECT_EQ(l.ijk(c), (std::array<int, 3>{i, j, k}));
        if (i < 3 + kGhost) {
          EXPECT_EQ(l.index(i + 1, j, k) - c, l.stride(0));
        }
        if (j < 4 + kGhost) {
          EXPECT_EQ(l.index(i, j + 1, k) - c, l.stride(1));
        }
        if (k < 2 + kGhost) {
          EXPECT_EQ(l.index(i, j, k + 1) - c, l.stride(2));
        }
      }
  Field f(l, 5, 0.0);
  f(1, 2, 1, 3) = 4.5;
  EXPECT_EQ(f.cell(l.index(1, 2, 1))[3], 4.5);
  EXPECT_EQ(f.values().size(), l.size() * 5);
}

TEST(StructuredBlock, EveryCellIsClosedOnDistortedAndRandomGrids) {
  for (double jitter : {0.0, 0.3}) {
    BoxSpec s = strong_box(6);
    s.jitter = jitter;
    s.origin = Vec3(3.0, -2.0, 1.0);
    const auto g = cartesian_box(s);
    const auto& b = g.block(0);
    double worst = 0.0;  // |Σ S| in units of ε · x_max · h
    for (int k = -kGhost; k < b.nk() + kGhost; ++k)
      for (int j = -kGhost; j < b.nj() + kGhost; ++j)
        for (int i = -kGhost; i < b.ni() + kGhost; ++i) {
          const auto f = cell_faces(b, i, j, k);
          Vec3 sum = Vec3::Zero();
          for (const auto& v : f.s) sum += v;
          const auto [xmax, h] = cell_scales(b, i, j, k);
          worst = std::max(worst, sum.norm() / (kEps * xmax * h));
        }
    // Each face vector is ½ d₁ × d₂ of node differences; a difference of
    // coordinates of size x_max carries ≤ ε x_max error, so each face is off by
    // ≲ 2 ε x_max h and the six faces by ≲ 12 ε x_max h. Bound 24 (factor 2 margin).
    EXPECT_TRUE(fsi::testing::report_at_most(
        jitter > 0 ? "block: closure, distorted + 30% random jitter" : "block: closure, smoothly distorted",
        "max |sum of 6 face vectors| / (eps x_max h)", worst, 24.0));
  }
}

TEST(StructuredBlock, VolumesEqualTrilinearQuadratureAndSumToTheBox) {
  const BoxSpec s = strong_box(6);
  const auto g = cartesian_box(s);
  const auto& b = g.block(0);
  double worst = 0.0, total = 0.0;
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        const double ref = trilinear_volume(b, i, j, k);
        worst = std::max(worst, std::abs(b.volume(i, j, k) - ref) / ref);
        total += b.volume(i, j, k);
      }
  // Both are sums of O(10²) products of O(h) differences: a few hundred ε relative.
  EXPECT_TRUE(fsi::testing::report_at_most("block: volume vs 2x2x2 Gauss of trilinear det J",
                                           "max rel. error", worst, 500 * kEps));
  // Interior distortion and jitter keep the six boundary planes flat, so the
  // cells tile the box exactly; summing N volumes adds ≤ N ε relative.
  const double exact = s.lx * s.ly * s.lz;
  const double n = static_cast<double>(b.layout().cell_count());
  EXPECT_TRUE(fsi::testing::report_at_most("block: sum of volumes = box volume (distorted + jitter)",
                                           "rel. error", std::abs(total - exact) / exact, 10 * n * kEps));
}

TEST(StructuredBlock, BoundaryFaceVectorsCloseAndMatchThePlaneAreas) {
  const BoxSpec s = strong_box(6);
  const auto g = cartesian_box(s);
  const auto& b = g.block(0);
  const std::array<double, 3> area{s.ly * s.lz, s.lx * s.lz, s.lx * s.ly};
  Vec3 closed = Vec3::Zero();
  double worst_plane = 0.0;
  for (int d = 0; d < 3; ++d) {
    const auto t = tangential_directions(make_face(d, false));
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    for (int q1 = 0; q1 < b.layout().n(t[1]); ++q1)
      for (int q0 = 0; q0 < b.layout().n(t[0]); ++q0) {
        std::array<int, 3> p{};
        p[static_cast<std::size_t>(t[0])] = q0;
        p[static_cast<std::size_t>(t[1])] = q1;
        p[static_cast<std::size_t>(d)] = 0;
        lo -= b.face_vector(d, p[0], p[1], p[2]);
        p[static_cast<std::size_t>(d)] = b.layout().n(d);
        hi += b.face_vector(d, p[0], p[1], p[2]);
      }
    closed += lo + hi;
    Vec3 e = Vec3::Zero();
    e[d] = area[static_cast<std::size_t>(d)];
    worst_plane = std::max({worst_plane, (hi - e).norm() / e.norm(), (lo + e).norm() / e.norm()});
  }
  // Sums of ~50 face vectors of size ~0.02 with ~ε relative error each.
  EXPECT_TRUE(fsi::testing::report_at_most("block: sum over boundary faces of S", "|sum| / boundary area",
                                           closed.norm() / (2 * (area[0] + area[1] + area[2])), 100 * kEps));
  EXPECT_TRUE(fsi::testing::report_at_most("block: boundary plane face vectors = plane area x normal",
                                           "max rel. error", worst_plane, 100 * kEps));
}

// Σ_f (a·x_f) S_f − V a, relative to V |a|, worst over the real cells.
double green_gauss_error(const StructuredBlock& b, const Vec3& a) {
  double worst = 0.0;
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        const auto f = cell_faces(b, i, j, k);
        const Vec3 o = b.node(i, j, k);  // φ = a·(x − o): the same gradient, no cancellation
        Vec3 sum = Vec3::Zero();
        for (std::size_t q = 0; q < 6; ++q) sum += a.dot(f.x[q] - o) * f.s[q];
        const double v = b.volume(i, j, k);
        worst = std::max(worst, (sum - v * a).norm() / (v * a.norm()));
      }
  return worst;
}

TEST(StructuredBlock, GreenGaussIsExactForLinearFieldsOnPlanarFacedCells) {
  // Extruded 2D grid (distorted + jittered in x, y; straight in z), then a general
  // affine map: every face is planar but no face is a rectangle or parallel to an axis.
  BoxSpec s;
  s.ni = 7;
  s.nj = 6;
  s.nk = 3;
  s.jitter = 0.3;
  std::vector<Vec3> nodes = box_nodes(s);
  Mat3 a_map;
  a_map << 1.0, 0.3, -0.2, 0.1, 0.8, 0.4, -0.3, 0.2, 1.2;
  const Vec3 shift(0.5, -1.0, 2.0);
  for (int k = 0; k <= s.nk; ++k)
    for (int j = 0; j <= s.nj; ++j)
      for (int i = 0; i <= s.ni; ++i) {
        Vec3& x = nodes[static_cast<std::size_t>(i + (s.ni + 1) * (j + (s.nj + 1) * k))];
        // same x, y for every k: the jitter of the interior plane k = 1 is extruded
        const Vec3 base = nodes[static_cast<std::size_t>(i + (s.ni + 1) * (j + (s.nj + 1) * 1))];
        x = Vec3(base.x(), base.y(), static_cast<double>(k) / s.nk);
      }
  for (auto& x : nodes) x = a_map * x + shift;
  MultiblockGrid g;
  g.add_block(StructuredBlock("extruded", s.ni, s.nj, s.nk, nodes));
  for (Face f : kAllFaces) g.add_boundary(0, f, "farfield");
  g.finalize();
  const double err = green_gauss_error(g.block(0), Vec3(0.7, -1.3, 2.1));
  // Six terms of size |a| x h² cancel to V|a| ~ |a| h³; with the origin at the
  // cell (x ~ h) round-off is a few tens of ε relative.
  EXPECT_TRUE(
      fsi::testing::report_at_most("block: Green-Gauss of linear field, planar faces (affine extruded)",
                                   "max |sum phi_f S_f - V a| / (V |a|)", err, 200 * kEps));
}

TEST(StructuredBlock, GreenGaussErrorOnWarpedFacesIsSecondOrder) {
  // With warped (non-planar) faces one face point cannot integrate x n exactly;
  // the defect is the face twist, O(h²) relative on a smooth grid.
  std::vector<double> err;
  for (int n : {6, 12, 24}) {
    BoxSpec s;
    s.ni = s.nj = s.nk = n;
    s.distortion = 0.08;
    const auto g = cartesian_box(s);
    err.push_back(green_gauss_error(g.block(0), Vec3(0.7, -1.3, 2.1)));
  }
  const double rate = std::log2(err[1] / err[2]);
  EXPECT_TRUE(fsi::testing::report_at_least("block: Green-Gauss defect on warped faces (smooth distortion)",
                                            "observed order", rate, 1.8));
  EXPECT_LT(err[2], 1e-2);
}

TEST(StructuredBlock, GhostCellsMirrorTheBoundaryCellsAtFlatBoundaries) {
  BoxSpec s = strong_box(5);
  s.jitter = 0.0;  // smooth distortion: grid lines meet the walls at an angle
  const auto g = cartesian_box(s);
  const auto& b = g.block(0);
  double worst = 0.0;
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int m = 1; m <= kGhost; ++m) {
        const Vec3 in = b.centre(m - 1, j, k);
        const Vec3 gh = b.centre(-m, j, k);
        worst = std::max(worst, (gh - Vec3(-in.x(), in.y(), in.z())).norm());
        worst = std::max(worst, std::abs(b.volume(-m, j, k) - b.volume(m - 1, j, k)) / b.volume(m - 1, j, k));
      }
  EXPECT_EQ(b.ghost_cells_inverted(), 0);  // face ghosts only; corners may fold on this sheared grid
  // Mirroring in the plane x = 0 with a normal exact to round-off: a few ε.
  EXPECT_TRUE(fsi::testing::report_at_most("block: ghost cells = mirror images at a flat boundary",
                                           "max centre / rel. volume difference", worst, 100 * kEps));
}

TEST(StructuredBlock, CollapsedAxisGivesZeroAreaFacesAndValidCells) {
  // Quarter-cylinder sector r ∈ [0, R]: the whole i_min face is the axis (a line).
  const int ni = 4, nj = 6, nk = 2;
  const double r_out = 1.5, lz = 0.4, dth = std::numbers::pi / 2 / nj;
  std::vector<Vec3> nodes;
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        const double r = r_out * i / ni;
        nodes.emplace_back(r * std::cos(j * dth), r * std::sin(j * dth), lz * k / nk);
      }
  MultiblockGrid g;
  g.add_block(StructuredBlock("sector", ni, nj, nk, nodes));
  for (Face f : kAllFaces) g.add_boundary(0, f, f == Face::i_min ? "symmetry" : "farfield");
  g.finalize();
  const auto& b = g.block(0);
  double total = 0.0;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j) {
      EXPECT_EQ(b.face_vector(0, 0, j, k).norm(), 0.0);
      EXPECT_TRUE(b.face_centre(0, 0, j, k).allFinite());
      for (int i = 0; i < ni; ++i) {
        EXPECT_GT(b.volume(i, j, k), 0.0);
        total += b.volume(i, j, k);
      }
    }
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i <= ni; ++i) ASSERT_TRUE(b.face_centre(0, i, j, k).allFinite());
  for (double v : b.volumes()) ASSERT_TRUE(std::isfinite(v));
  EXPECT_EQ(b.ghost_cells_inverted(), 0);
  // The cells tile the polygon of nj chords exactly: nj · ½ R² sin(Δθ) · lz.
  const double exact = nj * 0.5 * r_out * r_out * std::sin(dth) * lz;
  EXPECT_TRUE(fsi::testing::report_at_most("block: collapsed axis, sum of volumes = polygon prism",
                                           "rel. error", std::abs(total - exact) / exact, 100 * kEps));
}

TEST(StructuredBlock, InvertedCellIsReportedWithBlockAndIndices) {
  BoxSpec s;
  s.name = "bad";
  s.ni = 4;
  s.nj = 3;
  s.nk = 2;
  auto nodes = box_nodes(s);
  // Node (ni, 0, 0) belongs only to real cell (3, 0, 0). The trilinear volume is
  // linear in each node with ∂V/∂x = h²/4 here, so pulling it back by 6h leaves
  // V = h³ − 6h·h²/4 < 0.
  nodes[static_cast<std::size_t>(s.ni)].x() -= 6.0 * s.lx / s.ni;
  MultiblockGrid g;
  g.add_block(StructuredBlock("bad", s.ni, s.nj, s.nk, nodes));
  for (Face f : kAllFaces) g.add_boundary(0, f, "wall");
  try {
    g.finalize();
    FAIL() << "inverted cell not detected";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block 'bad'"), std::string::npos) << what;
    EXPECT_NE(what.find("cell (3, 0, 0)"), std::string::npos) << what;
  }
}

TEST(StructuredBlock, RejectsWrongNodeCountAndNonFiniteNodes) {
  std::vector<Vec3> nodes(7, Vec3::Zero());
  EXPECT_THROW(StructuredBlock("x", 1, 1, 1, nodes), InputError);
  nodes.resize(8, Vec3::Zero());
  nodes[3].y() = std::nan("");
  EXPECT_THROW(StructuredBlock("x", 1, 1, 1, nodes), InputError);
  EXPECT_THROW(StructuredBlock("x", 0, 1, 1, nodes), InputError);
}

}  // namespace
