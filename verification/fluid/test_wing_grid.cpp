// Verification of fluid/wing_grid (the Heathcote NACA0012 wing, seed §4.1):
//   - every real cell is closed (outward face vectors sum to zero) and has a
//     positive volume, on every level (coarse here; medium and seed in the
//     `long` variant, FSI_LONG_TESTS set);
//   - the steady residual of a uniform state is zero to round-off (Thomas &
//     Lombard 1979), inviscid and viscous, through the wake cut, the tip sheet
//     and the collapsed lines;
//   - the wing surface against the analytic NACA0012 (Abbott & von Doenhoff
//     1959): the surface area of the untapered part converges to 2 × arc length
//     × span at second order, the section polygon's distance from the curve at
//     second order, the closed-surface identity Σ S_wall = −S_root exactly, and
//     the root section area at second order;
//   - y+ of the first cell at Re = 3e4 (flat-plate estimate) and the named levels;
//   - bad input (a level that does not exist, invalid counts).
#include "fluid/wing_grid.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_quality.hpp"
#include "fluid/residual.hpp"
#include "support/report.hpp"

namespace {
using namespace fsi;
using namespace fsi::fluid;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

bool long_tests() {
  return std::getenv("FSI_LONG_TESTS") != nullptr;
}
std::vector<std::string> levels_to_check() {
  if (long_tests()) return wing_levels();
  return {"coarse"};
}

// Half arc length of the unit-chord NACA0012 (x from 0 to 1), by Gauss-Legendre
// quadrature in t = √x (which makes the integrand smooth): ∫ √(4t² + (dz/dt)²) dt.
double half_arc_length() {
  const auto dzdt = [](double t) {
    // z = 0.6 (0.2969 t − 0.1260 t² − 0.3516 t⁴ + 0.2843 t⁶ − 0.1036 t⁸)
    return 0.6 *
           (0.2969 - 0.2520 * t - 1.4064 * t * t * t + 1.7058 * std::pow(t, 5) - 0.8288 * std::pow(t, 7));
  };
  // 5-point Gauss-Legendre on 400 panels: error far below 1e-14 for this analytic integrand.
  const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                        0.9061798459386640};
  const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                        0.2369268850561891};
  const int panels = 400;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double a = static_cast<double>(p) / panels, h = 1.0 / panels;
    for (int q = 0; q < 5; ++q) {
      const double t = a + 0.5 * h * (1.0 + xg[q]);
      sum += 0.5 * h * wg[q] * std::hypot(2.0 * t, dzdt(t));
    }
  }
  return sum;
}

// Section area of the unit-chord section, 2 ∫ z_t dx in closed form.
double section_area() {
  return 2.0 * 0.6 * (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0);
}

// Distance from x to the upper unit-chord curve (x(θ) = (1 − cos θ)/2, z = z_t), by golden-section
// search over θ ∈ [θa, θb] (the curve between the two nodes the point lies between).
double distance_to_curve(double px, double pz, double ta, double tb) {
  const auto d2 = [&](double t) {
    const double x = 0.5 * (1.0 - std::cos(t));
    return std::pow(x - px, 2) + std::pow(naca0012_half_thickness(x) - pz, 2);
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = ta, b = tb;
  for (int it = 0; it < 200; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    (d2(c) < d2(d) ? b : a) = (d2(c) < d2(d) ? d : c);
  }
  return std::sqrt(d2(0.5 * (a + b)));
}

const BoundaryPatch& patch(const MultiblockGrid& g, const std::string& name) {
  for (const auto& p : g.patches())
    if (p.name == name) return p;
  throw std::runtime_error("no patch " + name);
}

// Section-only family for the convergence studies: only the surface count changes.
WingGridSpec family(int n_surface) {
  WingGridSpec s;
  s.n_surface = n_surface;
  s.n_wake = n_surface / 4;  // wake and normal counts grow with it, so every member is a valid grid
  s.n_normal = 12;
  s.n_span = 2;
  s.n_tip = 2;
  s.n_outboard = 2;
  return s;
}

TEST(WingGrid, LevelsHaveTheDocumentedSizes) {
  const auto c = wing_grid_indices(wing_level("coarse"));
  EXPECT_EQ(c.ni * c.nj * c.nk, 49280);
  const auto m = wing_grid_indices(wing_level("medium"));
  EXPECT_EQ(m.ni * m.nj * m.nk, 167552);
  const auto s = wing_grid_indices(wing_level("seed"));
  EXPECT_EQ(s.ni * s.nj * s.nk, 389400);  // seed §4.1
  try {
    (void)wing_level("fine");
    ADD_FAILURE() << "no error for an unknown level";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'fine'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("coarse, medium, seed"), std::string::npos) << msg;
  }
  WingGridSpec bad = wing_level("coarse");
  bad.n_surface = 7;
  EXPECT_THROW((void)wing_grid(bad), InputError);
  bad = wing_level("coarse");
  bad.first_height = -1.0;
  EXPECT_THROW((void)wing_grid(bad), InputError);
}

TEST(WingGrid, CellsAreClosedAndPositiveOnEveryLevel) {
  for (const auto& level : levels_to_check()) {
    const auto t0 = std::chrono::steady_clock::now();
    const WingGridSpec spec = wing_level(level);
    const MultiblockGrid g = wing_grid(spec);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& b = g.block(0);
    double worst = 0.0;
    for (int k = 0; k < b.nk(); ++k)
      for (int j = 0; j < b.nj(); ++j)
        for (int i = 0; i < b.ni(); ++i) {
          Vec3 sum = Vec3::Zero();
          double mag = 0.0;
          for (int d = 0; d < 3; ++d) {
            const std::array<int, 3> hi{i + (d == 0), j + (d == 1), k + (d == 2)};
            const Vec3& lo = b.face_vector(d, i, j, k);
            const Vec3& up = b.face_vector(d, hi[0], hi[1], hi[2]);
            sum += up - lo;
            mag += lo.norm() + up.norm();
          }
          worst = std::max(worst, sum.norm() / mag);
        }
    const GridQuality q = grid_quality(g);
    const auto ix = wing_grid_indices(spec);
    const long surface_nodes = static_cast<long>(ix.i_te_lower - ix.i_te_upper + 1) * (ix.k_tip + 1);
    const WallSpacing w = wall_spacing(g, wing_surface_patches(), 3e4, spec.chord, Vec3::UnitX());
    std::printf("level %s: %zu cells, %ld wing surface nodes, built in %.2f s\n%s\n%s\n", level.c_str(),
                g.cell_count(), surface_nodes, secs, quality_report(q).c_str(),
                wall_spacing_report(w, 3e4).c_str());
    // Each face vector is formed from the same node differences for both cells sharing
    // it, so the sum is round-off of a few additions: 16 eps relative.
    EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("wing {}: closed cells", level),
                                             "max |sum S_out| / sum |S|", worst, 16 * kEps));
    EXPECT_TRUE(fsi::testing::report_at_least(fmt::format("wing {}: positive volumes", level),
                                              "min volume / max volume", q.min_volume / q.max_volume,
                                              1e-300));
    // Design target of the wall spacing (Re = 3e4 laminar, header): y+ <= 1 for x >= 0.01 c,
    // on the resolved levels; "tiny" is the coupled-case test grid, far from resolved by
    // design (wing_grid.hpp; measured y+ 5.7), so its y+ is reported, not bounded.
    if (level == "tiny")
      fsi::testing::report(fmt::format("wing {}: first-cell y+", level), "max flat-plate y+ (x >= 0.01 c)",
                           w.max_yplus, 0.0, true);
    else
      EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("wing {}: first-cell y+", level),
                                               "max flat-plate y+ (x >= 0.01 c)", w.max_yplus, 1.0));
  }
}

// max over real cells and equations of |R| / (flux scale × Σ|S| of the cell).
double relative_residual(const MultiblockGrid& g, const FreeStream& fs, const FlowField& r) {
  const double rho = fs.density, u = fs.velocity.norm();
  const double h = fs.gas.cp() * fs.temperature + 0.5 * u * u;
  const Vec5 scale(rho * u, fs.pressure + rho * u * u, fs.pressure + rho * u * u, fs.pressure + rho * u * u,
                   rho * h * u);
  double worst = 0.0;
  const auto& b = g.block(0);
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      for (int i = 0; i < b.ni(); ++i) {
        double mag = 0.0;
        for (int d = 0; d < 3; ++d)
          mag += b.face_vector(d, i, j, k).norm() +
                 b.face_vector(d, i + (d == 0), j + (d == 1), k + (d == 2)).norm();
        const Vec5 rc = cell_q(r.block(0), b.layout().index(i, j, k));
        worst = std::max(worst, rc.cwiseAbs().cwiseQuotient(scale).maxCoeff() / mag);
      }
  return worst;
}

TEST(WingGrid, UniformFlowIsPreservedInviscidAndViscous) {
  for (const auto& level : levels_to_check()) {
    const MultiblockGrid g = wing_grid(wing_level(level));
    for (bool viscous : {false, true}) {
      FlowConditions fc;
      fc.mach = 0.1;
      fc.reynolds = viscous ? 3e4 : std::numeric_limits<double>::infinity();
      fc.reference_length = 0.1;
      fc.angle_of_attack_deg = 7.0;  // in the x-z plane: parallel to the root symmetry plane
      const FreeStream fs = make_free_stream(fc);
      BoundaryConditions bcs(g, fs);
      // A uniform state does not satisfy a wall: the wing patches take the far-field state,
      // so the check sees the metrics of the whole grid (wake cut, sheet, collapsed lines).
      for (const auto& name : wing_surface_patches()) {
        PatchCondition pc;
        pc.kind = BcKind::farfield;
        pc.farfield_state = fs.primitive;
        ASSERT_EQ(bcs.set_by_name(name, pc), 1);
      }
      Residual res(g, fs.gas, SpatialOptions{});
      ASSERT_EQ(res.viscous(), viscous);  // the viscous fluxes (auxiliary-cell gradients) are exercised
      FlowField q(g, fs.primitive), r(g, fs.primitive);
      bcs.apply(g, q);
      res.evaluate(q, r);
      // Six face fluxes of O(1) summed per cell: round-off ~ 10 eps; 1e-12 leaves margin
      // for the ~50 additions of the viscous auxiliary-cell gradients and is far below
      // a metric inconsistency (O(h) ~ 1e-2).
      EXPECT_TRUE(fsi::testing::report_at_most(
          fmt::format("wing {}: free stream, {}", level, viscous ? "viscous" : "inviscid"),
          "max |R| / (flux scale x sum |S|)", relative_residual(g, fs, r), 1e-12));
    }
  }
}

TEST(WingGrid, SurfaceConvergesToTheAnalyticSectionAtSecondOrder) {
  const double arc = half_arc_length();
  std::vector<double> area_err, shape_err, root_err;
  for (int n : {32, 64, 128, 256}) {
    const WingGridSpec s = family(n);
    const MultiblockGrid g = wing_grid(s);
    const auto ix = wing_grid_indices(s);
    const auto& b = g.block(0);
    const double c = s.chord;
    const double lt = 0.06 * c;  // default tip length
    // Area of the wall faces inboard of the tip rounding.
    double area = 0.0;
    Vec3 total = Vec3::Zero();
    double total_mag = 0.0;
    for (const auto& name : wing_surface_patches()) {
      const auto& p = patch(g, name);
      for (int k = p.range.lo[1]; k < p.range.hi[1]; ++k)
        for (int i = p.range.lo[0]; i < p.range.hi[0]; ++i) {
          const Vec3& f = b.face_vector(1, i, 0, k);
          if (k < ix.k_tip_start) area += f.norm();
          total += f;
          total_mag += f.norm();
        }
    }
    const double exact = 2.0 * arc * c * (s.semi_span - lt);
    area_err.push_back(std::abs(area - exact) / exact);
    // Root section polygon (shoelace, in the x-z plane) from the wall nodes at k = 0.
    double poly = 0.0;
    for (int i = ix.i_te_upper; i < ix.i_te_lower; ++i) {
      const Vec3& a = b.node(i, 0, 0);
      const Vec3& e = b.node(i + 1, 0, 0);
      poly += a.x() * e.z() - e.x() * a.z();
    }
    poly = 0.5 * std::abs(poly);
    // The wall and the root polygon close the wing: the wall's vector area is the root's.
    EXPECT_LE(std::abs(total.x()) + std::abs(total.z()), 64 * kEps * total_mag);
    EXPECT_NEAR(std::abs(total.y()), poly, 64 * kEps * total_mag);
    EXPECT_GT(total.y(), 0.0);  // S of j_min faces points out of the body: the tip cap along +y
    root_err.push_back(std::abs(poly - section_area() * c * c) / (section_area() * c * c));
    // Section shape: distance of each upper-surface edge midpoint from the curve.
    double shape = 0.0;
    const int ns = n / 2;
    for (int m = 0; m < ns; ++m) {
      const Vec3& a = b.node(ix.i_le - m, 0, 0);
      const Vec3& e = b.node(ix.i_le - m - 1, 0, 0);
      const Vec3 mid = 0.5 * (a + e) / c;
      shape = std::max(shape, distance_to_curve(mid.x(), mid.z(), kPi * m / ns, kPi * (m + 1) / ns));
    }
    shape_err.push_back(shape);
  }
  for (std::size_t q = 1; q < area_err.size(); ++q) {
    const double ra = std::log2(area_err[q - 1] / area_err[q]);
    const double rs = std::log2(shape_err[q - 1] / shape_err[q]);
    const double rr = std::log2(root_err[q - 1] / root_err[q]);
    std::printf(
        "n_surface %d: area err %.3e (rate %.2f), shape err %.3e c (rate %.2f), root area err %.3e "
        "(rate %.2f)\n",
        32 << q, area_err[q], ra, shape_err[q], rs, root_err[q], rr);
    // Chords of a smooth curve (smooth in θ): length and distance errors O(h²);
    // 1.8 allows for the pre-asymptotic drift of the first pair (1.86 from 32 to 64).
    EXPECT_TRUE(fsi::testing::report_at_least(fmt::format("wing surface area, n = {}", 32 << q),
                                              "observed order", ra, 1.8));
    EXPECT_TRUE(fsi::testing::report_at_least(fmt::format("wing section shape, n = {}", 32 << q),
                                              "observed order", rs, 1.8));
    EXPECT_TRUE(fsi::testing::report_at_least(fmt::format("wing root section area, n = {}", 32 << q),
                                              "observed order", rr, 1.8));
  }
}

}  // namespace

// The 2D section slab (wing_section_grid): closed, positive cells; the uniform flow is
// preserved; the wall patches cover the section's perimeter × depth (the polygon of
// the surface nodes approaches the analytic arc length at second order: the coarse
// level's cosine spacing leaves a relative deficit of a few 1e-4).
TEST(WingGrid, SectionSlabIsClosedPreservesFreeStreamAndHasThePerimeter) {
  const WingGridSpec spec = wing_level("coarse");
  const double depth = 0.05;
  const MultiblockGrid g = wing_section_grid(spec, depth);
  const auto& b = g.block(0);
  const auto ix = wing_grid_indices(spec);
  EXPECT_EQ(b.nk(), 1);
  EXPECT_EQ(b.ni(), ix.ni);
  double worst = 0.0, min_volume = 1e300, wall_area = 0.0;
  for (int j = 0; j < b.nj(); ++j)
    for (int i = 0; i < b.ni(); ++i) {
      Vec3 sum = Vec3::Zero();
      double mag = 0.0;
      for (int d = 0; d < 3; ++d) {
        const Vec3& lo = b.face_vector(d, i, j, 0);
        const Vec3& up = b.face_vector(d, i + (d == 0), j + (d == 1), (d == 2));
        sum += up - lo;
        mag += lo.norm() + up.norm();
      }
      worst = std::max(worst, sum.norm() / mag);
      min_volume = std::min(min_volume, b.volumes()[static_cast<std::size_t>(b.layout().index(i, j, 0))]);
    }
  for (int i = ix.i_te_upper; i < ix.i_te_lower; ++i) wall_area += b.face_vector(1, i, 0, 0).norm();
  EXPECT_TRUE(fsi::testing::report_at_most("wing section: closed cells", "max |sum S_out| / sum |S|", worst,
                                           16 * kEps));  // as the 3D levels
  EXPECT_GT(min_volume, 0.0);
  const double perimeter = 2.0 * half_arc_length() * spec.chord;
  EXPECT_TRUE(fsi::testing::report_at_most("wing section: wall area / (perimeter x depth)", "|ratio - 1|",
                                           std::abs(wall_area / (perimeter * depth) - 1.0), 1e-3));
  FlowConditions fc;
  fc.mach = 0.1;
  fc.reynolds = 3e4;
  fc.reference_length = 0.1;
  fc.angle_of_attack_deg = 7.0;
  const FreeStream fs = make_free_stream(fc);
  BoundaryConditions bcs(g, fs);
  for (const auto& name : wing_surface_patches()) {
    PatchCondition pc;
    pc.kind = BcKind::farfield;
    pc.farfield_state = fs.primitive;
    ASSERT_EQ(bcs.set_by_name(name, pc), 1);
  }
  Residual res(g, fs.gas, SpatialOptions{});
  FlowField q(g, fs.primitive), r(g, fs.primitive);
  bcs.apply(g, q);
  res.evaluate(q, r);
  EXPECT_TRUE(fsi::testing::report_at_most("wing section: free stream, viscous",
                                           "max |R| / (flux scale x sum |S|)", relative_residual(g, fs, r),
                                           1e-12));  // as the 3D levels
  EXPECT_THROW(wing_section_grid(spec, 0.0), fsi::InputError);
}
