// Verification of fluid/multiblock_grid: one-to-one interfaces in a rotated
// index orientation, periodic pairs, a C-grid wake cut, and the input checks
// (non-matching interfaces, unknown patch types, uncovered faces). Every
// exchanged value is the donor cell's known global index, set by the test.
#include "fluid/multiblock_grid.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "fluid/grid_generators.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kUnset = -999.0;

// Global box split at I = 4 into block A (I < 4, same indices) and block B
// (I ≥ 4) with rotated indices: B node (i', j', k') = global (4 + k', NJ − i', NK − j').
constexpr int NI = 8, NJ = 5, NK = 4, ISPLIT = 4;
struct TwoBlocks {
  MultiblockGrid grid;
  std::vector<Vec3> global;
};
std::array<int, 3> b_to_global_cell(int i, int j, int k) {
  return {ISPLIT + k, NJ - 1 - i, NK - 1 - j};
}

TwoBlocks rotated_two_blocks() {
  BoxSpec s;
  s.ni = NI;
  s.nj = NJ;
  s.nk = NK;
  s.lx = 2.0;
  s.distortion = 0.05;
  s.jitter = 0.2;
  TwoBlocks t;
  t.global = box_nodes(s);
  const auto gnode = [&](int i, int j, int k) {
    return t.global[static_cast<std::size_t>(i + (NI + 1) * (j + (NJ + 1) * k))];
  };
  std::vector<Vec3> a, b;
  for (int k = 0; k <= NK; ++k)
    for (int j = 0; j <= NJ; ++j)
      for (int i = 0; i <= ISPLIT; ++i) a.push_back(gnode(i, j, k));
  // B: ni' = NJ, nj' = NK, nk' = NI − ISPLIT.
  for (int k = 0; k <= NI - ISPLIT; ++k)
    for (int j = 0; j <= NK; ++j)
      for (int i = 0; i <= NJ; ++i) b.push_back(gnode(ISPLIT + k, NJ - i, NK - j));
  t.grid.add_block(StructuredBlock("A", ISPLIT, NJ, NK, a));
  t.grid.add_block(StructuredBlock("B", NJ, NK, NI - ISPLIT, b));
  t.grid.connect(0, Face::i_max, {}, 1, Face::k_min, {}, "cut");
  for (Face f : kAllFaces) {
    if (f != Face::i_max) t.grid.add_boundary(0, f, "farfield");
    if (f != Face::k_min) t.grid.add_boundary(1, f, "farfield");
  }
  t.grid.finalize();
  return t;
}

// Fields holding the global cell index (I, J, K) in real cells, kUnset in ghosts.
std::vector<Field> global_index_fields(const MultiblockGrid& g) {
  auto f = g.make_fields(3, kUnset);
  for (int b = 0; b < g.block_count(); ++b) {
    const auto& blk = g.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const auto gi = b == 0 ? std::array<int, 3>{i, j, k} : b_to_global_cell(i, j, k);
          for (int v = 0; v < 3; ++v)
            f[static_cast<std::size_t>(b)](i, j, k, v) = gi[static_cast<std::size_t>(v)];
        }
  }
  return f;
}

bool holds(const Field& f, int i, int j, int k, const std::array<int, 3>& expected) {
  for (int v = 0; v < 3; ++v)
    if (f(i, j, k, v) != expected[static_cast<std::size_t>(v)]) return false;
  return true;
}

TEST(MultiblockGrid, RotatedInterfaceFindsOrientationAndExchangesTheRightCells) {
  const auto t = rotated_two_blocks();
  const auto& g = t.grid;
  ASSERT_EQ(g.connections().size(), 1u);
  const auto& c = g.connections()[0];
  // A's i_max tangentials (j, k) = global (J, K); B's k_min tangentials (i', j')
  // run along −J and −K by construction.
  EXPECT_EQ(c.perm, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(c.sign, (std::array<int, 2>{-1, -1}));

  auto f = global_index_fields(g);
  g.exchange(f);
  long wrong = 0, checked = 0;
  for (int m = 1; m <= kGhost; ++m)
    for (int k = 0; k < NK; ++k)
      for (int j = 0; j < NJ; ++j) {
        // A's ghost layer m beyond i_max holds global cell I = ISPLIT − 1 + m.
        wrong += !holds(f[0], ISPLIT - 1 + m, j, k, {ISPLIT - 1 + m, j, k});
        ++checked;
      }
  for (int m = 1; m <= kGhost; ++m)
    for (int j = 0; j < NK; ++j)
      for (int i = 0; i < NJ; ++i) {
        // B's ghost layer m below k_min holds global cell I = ISPLIT − m.
        const auto e = b_to_global_cell(i, j, -m);
        wrong += !holds(f[1], i, j, -m, e);
        ++checked;
      }
  EXPECT_EQ(checked, 2L * kGhost * NJ * NK);
  EXPECT_EQ(wrong, 0);
  // Ghosts of physical boundaries are left alone.
  EXPECT_EQ(f[0](-1, 0, 0, 0), kUnset);

  // Ghost geometry across the interface is the donor's geometry.
  double worst = 0.0;
  for (int m = 1; m <= kGhost; ++m)
    for (int k = 0; k < NK; ++k)
      for (int j = 0; j < NJ; ++j) {
        // global cell (ISPLIT − 1 + m, j, k) is B cell (i', j', k') with k' = m − 1, i' = NJ − 1 − j, j' = NK
        // − 1 − k
        const Vec3 donor = g.block(1).centre(NJ - 1 - j, NK - 1 - k, m - 1);
        worst = std::max(worst, (g.block(0).centre(ISPLIT - 1 + m, j, k) - donor).norm());
        worst = std::max(worst, std::abs(g.block(0).volume(ISPLIT - 1 + m, j, k) -
                                         g.block(1).volume(NJ - 1 - j, NK - 1 - k, m - 1)));
      }
  // Same nodes summed in another order: a few ε of the coordinates (~2).
  EXPECT_TRUE(fsi::testing::report_at_most("grid: ghost geometry across rotated interface = donor",
                                           "max difference", worst, 16 * kEps * 2.0));
}

TEST(MultiblockGrid, ExchangeWithEdgesFillsEdgeGhostsFromTheDonor) {
  const auto t = rotated_two_blocks();
  const auto& g = t.grid;
  auto f = g.make_fields(3, kUnset);
  // A: real cells hold their global index. B: every slot, ghosts included, holds
  // the global index its position continues to (as boundary conditions would
  // have filled its ghosts before the exchange).
  for (int k = 0; k < NK; ++k)
    for (int j = 0; j < NJ; ++j)
      for (int i = 0; i < ISPLIT; ++i)
        for (int v = 0; v < 3; ++v)
          f[0](i, j, k, v) = std::array<int, 3>{i, j, k}[static_cast<std::size_t>(v)];
  const auto& lb = g.block(1).layout();
  for (int k = -kGhost; k < lb.nk() + kGhost; ++k)
    for (int j = -kGhost; j < lb.nj() + kGhost; ++j)
      for (int i = -kGhost; i < lb.ni() + kGhost; ++i) {
        const auto e = b_to_global_cell(i, j, k);
        for (int v = 0; v < 3; ++v) f[1](i, j, k, v) = e[static_cast<std::size_t>(v)];
      }
  g.exchange(f, true);
  long wrong = 0, checked = 0;
  for (int m = 1; m <= kGhost; ++m)
    for (int k = -kGhost; k < NK + kGhost; ++k)
      for (int j = -kGhost; j < NJ + kGhost; ++j) {
        wrong += !holds(f[0], ISPLIT - 1 + m, j, k, {ISPLIT - 1 + m, j, k});
        ++checked;
      }
  EXPECT_EQ(checked, 1L * kGhost * (NJ + 2 * kGhost) * (NK + 2 * kGhost));
  EXPECT_EQ(wrong, 0);
}

TEST(MultiblockGrid, RigidMotionOfTheNodesRotatesTheMetrics) {
  // Moving-grid path: new real nodes, update_metrics(); a rigid motion must leave
  // volumes unchanged and rotate every face vector.
  auto t = rotated_two_blocks();
  auto& g = t.grid;
  const Mat3 rot = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const Vec3 shift(0.3, -1.2, 0.8);
  std::vector<std::vector<double>> vol;
  std::vector<std::array<std::vector<Vec3>, 3>> sv;
  for (int b = 0; b < g.block_count(); ++b) {
    vol.push_back(g.block(b).volumes());
    sv.push_back({g.block(b).face_vectors(0), g.block(b).face_vectors(1), g.block(b).face_vectors(2)});
    auto nodes = g.block(b).real_nodes();
    for (auto& x : nodes) x = rot * x + shift;
    g.block(b).set_real_nodes(nodes);
  }
  g.update_metrics();
  double worst_v = 0.0, worst_s = 0.0;
  for (int b = 0; b < g.block_count(); ++b) {
    const auto& blk = g.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const auto c = static_cast<std::size_t>(blk.layout().index(i, j, k));
          worst_v = std::max(worst_v, std::abs(blk.volume(i, j, k) - vol[static_cast<std::size_t>(b)][c]) /
                                          vol[static_cast<std::size_t>(b)][c]);
          for (int d = 0; d < 3; ++d)
            worst_s =
                std::max(worst_s, (blk.face_vectors(d)[c] -
                                   rot * sv[static_cast<std::size_t>(b)][static_cast<std::size_t>(d)][c])
                                      .norm());
        }
  }
  // The rotated coordinates carry ~ε|x| error each (|x| ≲ 3, h ≈ 0.2): volumes
  // to ~ε|x|/h relative, face vectors to ~ε|x|h absolute.
  EXPECT_TRUE(fsi::testing::report_at_most("grid: rigid motion keeps volumes", "max rel. change", worst_v,
                                           1000 * kEps));
  EXPECT_TRUE(fsi::testing::report_at_most("grid: rigid motion rotates face vectors", "max |S' - R S|",
                                           worst_s, 100 * kEps));
}

TEST(MultiblockGrid, PhysicalBoundaryFaceVectorsOfTwoBlocksClose) {
  const auto t = rotated_two_blocks();
  const auto& g = t.grid;
  Vec3 sum = Vec3::Zero();
  double area = 0.0;
  for (const auto& p : g.patches()) {
    if (p.connection >= 0) continue;
    const auto& b = g.block(p.block);
    const int d = face_direction(p.face);
    const int n = face_is_max(p.face) ? b.layout().n(d) : 0;
    for (int q1 = p.range.lo[1]; q1 < p.range.hi[1]; ++q1)
      for (int q0 = p.range.lo[0]; q0 < p.range.hi[0]; ++q0) {
        const auto ijk = MultiblockGrid::face_ijk(p.face, n, q0, q1);
        const Vec3 s = b.face_vector(d, ijk[0], ijk[1], ijk[2]);
        sum += face_is_max(p.face) ? s : Vec3(-s);
        area += s.norm();
      }
  }
  // ~200 face vectors with ~ε relative error each.
  EXPECT_TRUE(
      fsi::testing::report_at_most("grid: sum of outward S over all physical boundary faces (2 blocks)",
                                   "|sum| / total area", sum.norm() / area, 100 * kEps));
}

TEST(MultiblockGrid, PeriodicPairCopiesAcrossTheDomainWithTranslation) {
  for (int nk : {3, 1}) {
    BoxSpec s;
    s.ni = 4;
    s.nj = 3;
    s.nk = nk;
    s.lz = 0.7;
    s.jitter = 0.25;
    s.periodic = {false, false, true};
    const auto g = cartesian_box(s);
    ASSERT_EQ(g.connections().size(), 1u);
    EXPECT_TRUE(g.connections()[0].periodic);
    auto f = g.make_fields(3, kUnset);
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < s.nj; ++j)
        for (int i = 0; i < s.ni; ++i)
          for (int v = 0; v < 3; ++v)
            f[0](i, j, k, v) = std::array<int, 3>{i, j, k}[static_cast<std::size_t>(v)];
    g.exchange(f);
    long wrong = 0;
    double worst = 0.0;
    const auto& b = g.block(0);
    for (int m = 1; m <= kGhost; ++m)
      for (int j = 0; j < s.nj; ++j)
        for (int i = 0; i < s.ni; ++i) {
          // Ghost k = −m is cell k = nk − m modulo nk; ghost k = nk − 1 + m is cell (m − 1) modulo nk.
          const int lo = ((nk - m) % nk + nk) % nk;
          const int hi = (m - 1) % nk;
          wrong += !holds(f[0], i, j, -m, {i, j, lo});
          wrong += !holds(f[0], i, j, nk - 1 + m, {i, j, hi});
          // Ghost layer m sits m·lz/nk... i.e. it is the donor cell shifted by one period.
          const int shift_lo = (lo - (-m)) / nk;  // periods between ghost and donor
          worst =
              std::max(worst, (b.centre(i, j, -m) + Vec3(0, 0, shift_lo * s.lz) - b.centre(i, j, lo)).norm());
          const int shift_hi = (nk - 1 + m - hi) / nk;
          worst = std::max(
              worst, (b.centre(i, j, nk - 1 + m) - Vec3(0, 0, shift_hi * s.lz) - b.centre(i, j, hi)).norm());
        }
    EXPECT_EQ(wrong, 0) << "nk = " << nk;
    // Translated copies of the same nodes: a few ε of the coordinates (≲ 2).
    EXPECT_TRUE(fsi::testing::report_at_most(
        nk == 1 ? "grid: periodic ghost geometry, one cell in k" : "grid: periodic ghost geometry",
        "max centre difference", worst, 16 * kEps * 2.0));
  }
}

// Rotational periodicity: an annular sector r ∈ [1, 2], θ ∈ [0, 60°], z ∈ [0, 1]
// (i = r, j = θ, k = z), its θ faces paired by a 60° rotation about the z axis.
// The field is equivariant under that rotation (u(Rx) = R u(x)): a swirl plus a
// radial and an axial part, and the scalar |x_⊥|. After the exchange every ghost
// cell must hold the field at its own centre: the vector rotated, the scalar copied.
TEST(MultiblockGrid, RotatedPeriodicPairRotatesVectorComponents) {
  const int nr = 3, nt = 4, nz = 2;
  const double span = std::numbers::pi / 3.0;
  std::vector<Vec3> nodes;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= nt; ++j)
      for (int i = 0; i <= nr; ++i) {
        const double r = 1.0 + static_cast<double>(i) / nr, t = span * j / nt;
        nodes.emplace_back(r * std::cos(t), r * std::sin(t), static_cast<double>(k) / nz);
      }
  MultiblockGrid g;
  g.add_block(StructuredBlock("sector", nr, nt, nz, nodes));
  g.connect_periodic(0, Face::j_min, {}, 0, Face::j_max, {},
                     PeriodicTransform::rotation_about(Vec3::UnitZ(), span), "rot");
  for (Face f : {Face::i_min, Face::i_max, Face::k_min, Face::k_max}) g.add_boundary(0, f, "farfield");
  g.finalize();
  ASSERT_TRUE(g.connections()[0].transform.rotates());
  const auto field = [](const Vec3& x) {
    const Vec3 perp(x.x(), x.y(), 0.0);
    const Vec3 u = Vec3(-x.y(), x.x(), 0.0) * 2.0 + 0.5 * perp + Vec3(0, 0, 0.3 + x.z());
    return std::array<double, 4>{perp.norm(), u.x(), u.y(), u.z()};
  };
  const auto& b = g.block(0);
  for (int vector_first : {1, -1}) {
    auto f = g.make_fields(4, kUnset);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < nt; ++j)
        for (int i = 0; i < nr; ++i) {
          const auto v = field(b.centre(i, j, k));
          for (int q = 0; q < 4; ++q) f[0](i, j, k, q) = v[static_cast<std::size_t>(q)];
        }
    g.exchange(f, false, vector_first);
    double worst = 0.0;
    for (int m = 1; m <= kGhost; ++m)
      for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nr; ++i)
          for (int j : {-m, nt - 1 + m}) {
            const auto v = field(b.centre(i, j, k));
            for (int q = 0; q < 4; ++q)
              worst = std::max(worst, std::abs(f[0](i, j, k, q) - v[static_cast<std::size_t>(q)]));
          }
    if (vector_first == 1) {
      // Ghost centres are rotated donor centres (rotation of the nodes): a few eps of
      // |x| ~ 2 and |u| ~ 5 per operation.
      EXPECT_TRUE(fsi::testing::report_at_most("grid: rotated periodic exchange of a vector field",
                                               "max |ghost value - field at ghost centre|", worst,
                                               64 * kEps * 5.0));
    } else {
      // Without rotation the copied vector points the wrong way by 60°: an O(|u|) error.
      EXPECT_GT(worst, 1.0);
    }
  }
  // The rotated ghost cells have the donor's geometry: volumes equal.
  EXPECT_NEAR(b.volume(1, -1, 0), b.volume(1, nt - 1, 0), 64 * kEps * b.volume(1, nt - 1, 0));
}

TEST(MultiblockGrid, WakeCutConnectsAFaceToItselfReversed) {
  // C-grid from the conformal map z = w², w = ξ + iη, ξ ∈ [−1, 1], η ∈ [0, 1]:
  // η = 0 folds onto the positive real axis (ξ and −ξ meet), so node i of
  // j = 0 coincides with node ni − i. Cells i < 4 and i ≥ ni − 4 form the wake
  // cut; the middle is a zero-thickness plate (wall).
  const int ni = 12, nj = 4, nk = 2, nw = 4;
  std::vector<Vec3> nodes;
  for (int k = 0; k <= nk; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        const std::complex<double> w(-1.0 + 2.0 * i / ni, static_cast<double>(j) / nj);
        const auto z = w * w;
        nodes.emplace_back(z.real(), z.imag(), 0.2 * k / nk);
      }
  MultiblockGrid g;
  g.add_block(StructuredBlock("cgrid", ni, nj, nk, nodes));
  g.connect(0, Face::j_min, PatchRange{{0, 0}, {nw, nk}}, 0, Face::j_min, PatchRange{{ni - nw, 0}, {ni, nk}},
            "wake");
  g.add_boundary(0, Face::j_min, "wall", "plate", PatchRange{{nw, 0}, {ni - nw, nk}});
  for (Face f : {Face::i_min, Face::i_max, Face::j_max}) g.add_boundary(0, f, "farfield");
  for (Face f : {Face::k_min, Face::k_max}) g.add_boundary(0, f, "symmetry");
  g.finalize();
  const auto& c = g.connections()[0];
  EXPECT_EQ(c.perm, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(c.sign, (std::array<int, 2>{-1, 1}));
  auto f = g.make_fields(3, kUnset);
  const auto& b = g.block(0);
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
        for (int v = 0; v < 3; ++v)
          f[0](i, j, k, v) = std::array<int, 3>{i, j, k}[static_cast<std::size_t>(v)];
  g.exchange(f);
  long wrong = 0;
  double worst = 0.0;
  for (int m = 1; m <= kGhost; ++m)
    for (int k = 0; k < nk; ++k)
      for (int i = 0; i < ni; ++i) {
        if (i >= nw && i < ni - nw) {
          EXPECT_EQ(f[0](i, -m, k, 0), kUnset);  // the plate's ghosts belong to the wall condition
          continue;
        }
        // Across the cut: cell (ni − 1 − i, m − 1, k).
        wrong += !holds(f[0], i, -m, k, {ni - 1 - i, m - 1, k});
        worst = std::max(worst, (b.centre(i, -m, k) - b.centre(ni - 1 - i, m - 1, k)).norm());
      }
  EXPECT_EQ(wrong, 0);
  EXPECT_TRUE(fsi::testing::report_at_most("grid: wake-cut ghost geometry = cells across the cut",
                                           "max centre difference", worst, 16 * kEps * 2.0));
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) ASSERT_GT(b.volume(i, j, k), 0.0);
}

TEST(MultiblockGrid, NonMatchingInterfaceNamesBothBlocksAndFaces) {
  BoxSpec s;
  s.ni = s.nj = s.nk = 3;
  auto left = box_nodes(s);
  s.origin = Vec3(1.0, 0.1, 0.0);  // one third of a cell off in y
  auto right = box_nodes(s);
  {
    MultiblockGrid g;
    g.add_block(StructuredBlock("left", 3, 3, 3, left));
    g.add_block(StructuredBlock("right", 3, 3, 3, right));
    try {
      g.connect(0, Face::i_max, {}, 1, Face::i_min, {}, "shifted");
      FAIL() << "shifted interface accepted";
    } catch (const InputError& e) {
      const std::string w = e.what();
      for (const char* part : {"'left'", "'right'", "i_max", "i_min", "do not match"})
        EXPECT_NE(w.find(part), std::string::npos) << part << " missing in: " << w;
    }
    // The failed connection left no patches behind: the faces can still be used.
    EXPECT_TRUE(g.patches().empty());
  }
  {
    MultiblockGrid g;
    BoxSpec t;
    t.ni = 3;
    t.nj = 4;
    t.nk = 3;
    t.origin = Vec3(1.0, 0.0, 0.0);
    g.add_block(StructuredBlock("left", 3, 3, 3, left));
    g.add_block(StructuredBlock("fine", 3, 4, 3, box_nodes(t)));
    try {
      g.connect(0, Face::i_max, {}, 1, Face::i_min, {}, "sizes");
      FAIL() << "interface of different sizes accepted";
    } catch (const InputError& e) {
      const std::string w = e.what();
      for (const char* part : {"'left'", "'fine'", "i_max", "i_min", "sizes differ"})
        EXPECT_NE(w.find(part), std::string::npos) << part << " missing in: " << w;
    }
  }
  {
    // Matching within the tolerance: 1e-10 of a cell passes the default 1e-8.
    MultiblockGrid g;
    BoxSpec t;
    t.ni = t.nj = t.nk = 3;
    t.origin = Vec3(1.0, 1e-10 / 3.0, 0.0);
    g.add_block(StructuredBlock("left", 3, 3, 3, left));
    g.add_block(StructuredBlock("right", 3, 3, 3, box_nodes(t)));
    EXPECT_NO_THROW(g.connect(0, Face::i_max, {}, 1, Face::i_min, {}, "close"));
  }
}

TEST(MultiblockGrid, PatchTypeAndCoverageErrors) {
  BoxSpec s;
  s.ni = s.nj = s.nk = 2;
  MultiblockGrid g;
  g.add_block(StructuredBlock("box", 2, 2, 2, box_nodes(s)));
  try {
    g.add_boundary(0, Face::i_min, "slipwall");
    FAIL() << "unknown type accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("'slipwall'"), std::string::npos) << w;
    EXPECT_NE(w.find("wall, farfield, symmetry, inflow, outflow, periodic, interface"), std::string::npos)
        << w;
  }
  EXPECT_THROW(g.add_boundary(0, Face::i_min, "interface"), InputError);
  g.add_boundary(0, Face::i_min, "wall", "half", PatchRange{{0, 0}, {1, 2}});
  EXPECT_THROW(g.add_boundary(0, Face::i_min, "wall", "overlap", PatchRange{{0, 1}, {2, 2}}), InputError);
  EXPECT_THROW(g.add_boundary(0, Face::i_min, "wall", "outside", PatchRange{{1, 0}, {3, 2}}), InputError);
  for (Face f : kAllFaces)
    if (f != Face::i_min) g.add_boundary(0, f, "farfield");
  try {
    g.finalize();
    FAIL() << "uncovered boundary cells accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("i_min"), std::string::npos) << e.what();
  }
  g.add_boundary(0, Face::i_min, "symmetry", "rest", PatchRange{{1, 0}, {2, 2}});
  EXPECT_NO_THROW(g.finalize());
}

}  // namespace
