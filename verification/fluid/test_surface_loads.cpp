// Surface loads (issue 11 item 3): tractions on wall faces, force, moment, power.
// Checked against answers the unit does not produce: the divergence theorem on a
// closed surface (uniform and linear pressure), the Couette shear stress μU/H and
// its energy balance, and the discrete momentum balance of the residual.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/residual.hpp"
#include "fluid/surface_loads.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;
using fsi::Mat3;
using fsi::Vec3;
using fsi::testing::report_at_least;
using fsi::testing::report_at_most;

namespace {

// A box whose six faces are walls; distortion moves nodes within the (flat) faces.
BoxSpec wall_box(int n, double distortion) {
  BoxSpec b;
  b.ni = n;
  b.nj = n + 1;
  b.nk = n + 2;
  b.lx = 1.0;
  b.ly = 0.7;
  b.lz = 1.3;
  b.origin = Vec3(0.2, -0.1, 0.3);
  b.distortion = distortion;
  b.jitter = 0.2;  // interior nodes only: the faces stay planar
  b.patch_types = {"wall", "wall", "wall", "wall", "wall", "wall"};
  return b;
}

// The same box with the nodes of the x = x0 face moved within that plane by a smooth
// field that vanishes on the face's edges, so that this face's cell layout differs
// from the opposite face's (breaks the pairwise cancellation, see LinearPressure).
MultiblockGrid skewed_face_box(int n) {
  const BoxSpec b = wall_box(n, 0.0);
  std::vector<Vec3> x = box_nodes(b);
  for (int k = 0; k <= b.nk; ++k)
    for (int j = 0; j <= b.nj; ++j) {
      const double eta = double(j) / b.nj, zeta = double(k) / b.nk;
      const double bubble = std::sin(std::numbers::pi * eta) * std::sin(std::numbers::pi * zeta);
      Vec3& p = x[static_cast<std::size_t>((k * (b.nj + 1) + j) * (b.ni + 1))];
      p.y() += 0.15 * b.ly * bubble * std::sin(std::numbers::pi * zeta);
      p.z() += 0.15 * b.lz * bubble * std::cos(std::numbers::pi * eta);
    }
  MultiblockGrid g;
  g.add_block(StructuredBlock("skewed", b.ni, b.nj, b.nk, x));
  for (Face f : kAllFaces) g.add_boundary(0, f, "wall", "wall");
  g.finalize();
  return g;
}

FreeStream free_stream(double mach, double reynolds) {
  FlowConditions fc;
  fc.mach = mach;
  fc.reynolds = reynolds;
  return make_free_stream(fc);
}

// A fluid at rest (uniform p∞, T∞, u = 0) on g with its residual evaluated once, so
// that the wall-face fluxes hold exactly p∞ S (no velocity, gradient or dissipation).
struct FluidAtRest {
  FreeStream fs;
  BoundaryConditions bcs;
  Residual res;
  FlowField q, r;
  FluidAtRest(const MultiblockGrid& g, double mach)
      : fs(at_rest(free_stream(mach, 100.0))),
        bcs(g, fs),
        res(g, fs.gas, SpatialOptions{}),
        q(g, fs.primitive),
        r(g, fs.primitive) {
    bcs.apply(g, q);
    res.evaluate(q, r);
  }
  static FreeStream at_rest(FreeStream f) {
    f.primitive.segment<3>(kU).setZero();
    return f;
  }
};

}  // namespace

TEST(SurfaceLoads, UniformPressureOnClosedSurfaceGivesNoForceOrMoment) {
  const MultiblockGrid g = cartesian_box(wall_box(6, 0.1));
  SurfaceLoads loads(g);
  ASSERT_EQ(loads.faces().size(), 2u * (6 * 7 + 7 * 8 + 6 * 8));
  const double p = 71.4;  // 1/(γM²) at M = 0.1
  const Vec3 x0(0.3, 0.1, -0.2);
  // (a) p at the face centres. Σ_f S_f = 0 for any closed surface of quads (each S_f is
  // the exact ∫ n dA of its bilinear face), and Σ_f x_f × S_f = 0 for planar faces with
  // area centroids: both are sums of O(1) terms, so round-off ~ 1e-15 × p × area.
  loads.from_fields([p](const Vec3&) { return p; });
  LoadTotals t = loads.totals(x0);
  const double scale = p * t.area;
  EXPECT_TRUE(report_at_most("uniform p, face-centre values", "|F| / (p A)", t.force.norm() / scale, 1e-13));
  EXPECT_TRUE(
      report_at_most("uniform p, face-centre values", "|M| / (p A L)", t.moment.norm() / scale, 1e-13));
  // (b) through the residual: a fluid at rest, uniform p and T, viscous, no-slip walls.
  const FluidAtRest rest(g, 0.1);
  const FreeStream& fs = rest.fs;
  loads.from_residual(rest.res, rest.q);
  t = loads.totals(x0);
  EXPECT_TRUE(report_at_most("uniform p, residual fluxes", "|F| / (p A)", t.force.norm() / scale, 1e-13));
  EXPECT_TRUE(report_at_most("uniform p, residual fluxes", "|M| / (p A L)", t.moment.norm() / scale, 1e-13));
  // Each face: t = p n exactly (no velocity, no gradient, no Roe dissipation).
  double worst = 0;
  for (std::size_t f = 0; f < loads.faces().size(); ++f)
    worst =
        std::max(worst, (loads.tractions()[f] - fs.pressure * loads.faces()[f].normal).norm() / fs.pressure);
  EXPECT_TRUE(report_at_most("uniform p, residual fluxes", "max |t - p n| / p", worst, 1e-14));
}

// Linear p = p0 + g·x on a closed surface (the fluid inside): by the divergence theorem
// F = ∮ p n dA = V g and M = ∮ (x − x0) × p n dA = V (x_c − x0) × g (buoyancy).
// Why face-centre values are exact for F: on a planar face ∫ p dA = p(x̄) A for linear p
// when x̄ is the area centroid (quad_centre is, for planar faces). For M the face
// integral is [p(x̄)(x̄ − x0) + J ∇p] × n A with J the face's second-moment tensor about
// x̄: the face-centre rule misses J ∇p × n A, which cancels between opposite box faces
// with the same cell layout (exact there) and is O(h²) per unit area otherwise.
TEST(SurfaceLoads, LinearPressureGivesBuoyancyForceAndMoment) {
  const Vec3 grad(3.0, -2.0, 5.0);
  const Vec3 x0(0.1, 0.4, -0.3);
  const auto pressure = [&](const Vec3& x) { return 10.0 + grad.dot(x); };
  // Both grids fill the box exactly (their boundary nodes move within the flat faces), so
  // V and the centroid are those of the box.
  const BoxSpec box = wall_box(1, 0.0);
  const double v = box.lx * box.ly * box.lz;
  const Vec3 centroid = box.origin + 0.5 * Vec3(box.lx, box.ly, box.lz);
  const Vec3 f_exact = v * grad, m_exact = v * (centroid - x0).cross(grad);
  const auto errors = [&](const MultiblockGrid& g) {
    SurfaceLoads loads(g);
    loads.from_fields(pressure);
    const LoadTotals t = loads.totals(x0);
    return std::pair{(t.force - f_exact).norm() / f_exact.norm(),
                     (t.moment - m_exact).norm() / m_exact.norm()};
  };
  // Box with distorted (planar) faces, opposite faces with the same layout: both exact.
  // Round-off: sums of ~500 face terms of size |p| A ~ 10 × |F|: ~1e-13 relative.
  const auto [ef, em] = errors(cartesian_box(wall_box(6, 0.1)));
  EXPECT_TRUE(report_at_most("linear p, distorted box", "rel. force error", ef, 1e-12));
  EXPECT_TRUE(report_at_most("linear p, distorted box", "rel. moment error", em, 1e-12));
  // One face re-meshed in its plane: force still exact, moment second order.
  std::vector<double> em_levels;
  for (int n : {4, 8, 16, 32}) {
    const auto [f_err, m_err] = errors(skewed_face_box(n));
    EXPECT_TRUE(
        report_at_most(fmt::format("linear p, skewed face n={}", n), "rel. force error", f_err, 1e-12));
    em_levels.push_back(m_err);
  }
  ASSERT_GT(em_levels[0], 1e-8) << "the skewed face must make the face-centre moment inexact";
  // Second-moment term ∝ h²: the observed orders (1.39, 1.70, 1.86 when written) rise
  // towards 2 as the smooth in-plane remapping is resolved; assert the finest pair and
  // that the order increases (pre-asymptotic coarse levels, not a lower rate).
  std::vector<double> orders;
  for (std::size_t l = 1; l < em_levels.size(); ++l)
    orders.push_back(std::log2(em_levels[l - 1] / em_levels[l]));
  EXPECT_TRUE(
      report_at_least("linear p, skewed face, moment order (n = 16 -> 32)", "order", orders.back(), 1.8));
  for (std::size_t l = 1; l < orders.size(); ++l) EXPECT_GT(orders[l], orders[l - 1]);
}

// A moved grid (rigid rotation + translation): update_geometry refreshes areas, normals
// and centres, so the linear-pressure force and moment are again the exact ones of the
// moved box (the moment arms follow the rotated, translated faces).
TEST(SurfaceLoads, UpdateGeometryFollowsAMovedGrid) {
  const Vec3 grad(3.0, -2.0, 5.0);
  const Vec3 x0(0.1, 0.4, -0.3);
  const auto pressure = [&](const Vec3& x) { return 10.0 + grad.dot(x); };
  const BoxSpec box = wall_box(1, 0.0);
  MultiblockGrid g = cartesian_box(wall_box(6, 0.1));
  SurfaceLoads loads(g);
  const Mat3 rot = Eigen::AngleAxisd(0.4, Vec3(1, 2, -1).normalized()).toRotationMatrix();
  const Vec3 shift(0.5, -0.2, 0.7);
  auto nodes = g.block(0).real_nodes();
  for (auto& x : nodes) x = rot * x + shift;
  g.block(0).set_real_nodes(nodes);
  g.update_metrics();
  loads.update_geometry(g);
  loads.from_fields(pressure);
  const LoadTotals t = loads.totals(x0);
  const double v = box.lx * box.ly * box.lz;
  const Vec3 centroid = rot * (box.origin + 0.5 * Vec3(box.lx, box.ly, box.lz)) + shift;
  const Vec3 f_exact = v * grad, m_exact = v * (centroid - x0).cross(grad);
  // as for the unmoved distorted box: round-off of ~500 face terms
  EXPECT_TRUE(report_at_most("linear p, moved box", "rel. force error",
                             (t.force - f_exact).norm() / f_exact.norm(), 1e-12));
  EXPECT_TRUE(report_at_most("linear p, moved box", "rel. moment error",
                             (t.moment - m_exact).norm() / m_exact.norm(), 1e-12));
}

// Plane Couette flow between a wall at rest (y = 0) and one moving at U (y = H):
// u = U y/H, uniform p and T, periodic in x and z. The face gradient of the auxiliary
// cell is exact for linear fields and the ghost u_g = 2u_w − u_i continues u linearly,
// so the viscous traction is exactly τ_xy = μU/H; the Roe flux adds nothing (u·n = 0
// on both sides, equal p: the shear wave's speed u·n = 0 carries no dissipation).
TEST(SurfaceLoads, CouetteShearStressAndPowerBalance) {
  BoxSpec b;
  b.ni = 4;
  b.nj = 8;
  b.nk = 2;
  b.lx = 1.0;
  b.ly = 0.5;
  b.lz = 0.3;
  b.patch_types = {"periodic", "periodic", "wall", "wall", "periodic", "periodic"};
  b.periodic = {true, false, true};
  MultiblockGrid g = cartesian_box(b);
  std::vector<std::string> names;
  for (const auto& p : g.patches())
    if (p.type == "wall") names.push_back(p.name);
  ASSERT_EQ(names.size(), 2u);
  const FreeStream fs = free_stream(0.2, 50.0);
  const double mu = fs.gas.viscosity, U = 0.8, H = b.ly;
  BoundaryConditions bcs(g, fs);
  int top = -1;
  for (int p = 0; p < static_cast<int>(g.patches().size()); ++p)
    if (g.patches()[static_cast<std::size_t>(p)].face == Face::j_max) top = p;
  ASSERT_GE(top, 0);
  bcs.patch(top).wall_velocity = Vec3(U, 0, 0);
  Residual res(g, fs.gas, SpatialOptions{});
  FlowField q(g, fs.primitive), r(g, fs.primitive);
  q.set_from_function(g, [&](const Vec3& x) {
    Vec5 s = fs.primitive;
    s.segment<3>(kU) = Vec3(U * x.y() / H, 0, 0);
    return s;
  });
  bcs.apply(g, q);
  res.evaluate(q, r);
  SurfaceLoads loads(g);
  loads.from_residual(res, q);
  const double tau = mu * U / H;
  double worst = 0;
  std::vector<Vec3> wall_velocity;
  for (std::size_t f = 0; f < loads.faces().size(); ++f) {
    const WallFace& w = loads.faces()[f];
    const bool lower = w.normal.y() < 0;  // fluid's outward normal points into the wall
    const Vec3 expected(lower ? tau : -tau, fs.pressure * w.normal.y(), 0.0);  // t = (p I - tau) n
    worst = std::max(
        worst,
        (loads.tractions()[f] - expected).cwiseAbs().cwiseQuotient(Vec3(tau, fs.pressure, tau)).maxCoeff());
    wall_velocity.push_back(lower ? Vec3::Zero() : Vec3(U, 0, 0));
  }
  // Exact up to the round-off of differencing O(U) velocities over h ~ 0.06 and of p ~ 18:
  // ~1e-14 relative to τ and p.
  EXPECT_TRUE(
      report_at_most("Couette wall traction", "max |t - (±mu U/H, p n_y, 0)| / (tau, p)", worst, 1e-10));
  // Energy balance: the moving wall's work rate on the fluid equals the viscous
  // dissipation ∫ μ (du/dy)² dV = μ U²/H × (wall area).
  const LoadTotals t = loads.totals(Vec3::Zero(), wall_velocity);
  const double dissipation = mu * U * U / H * b.lx * b.lz;
  EXPECT_TRUE(report_at_most("Couette power", "|P - mu U^2 A / H| / (mu U^2 A / H)",
                             std::abs(t.power - dissipation) / dissipation, 1e-10));
  // Net force: the two walls' shear cancels, and so does the pressure.
  EXPECT_LT(std::abs(t.force.x()) / (tau * b.lx * b.lz), 1e-10);
}

// The force the flow puts on the walls is the momentum leaving through the wall faces.
// With walls all around, every other face is interior, so Σ_cells R (telescoping sums of
// the same face fluxes) equals the wall momentum outflow: Σ_c R_c = Σ_wall F_out = F.
// A nonuniform viscous flow on a distorted grid, so every face contributes.
TEST(SurfaceLoads, WallForceEqualsMomentumBalanceOfTheResidual) {
  const MultiblockGrid g = cartesian_box(wall_box(6, 0.1));
  const FreeStream fs = free_stream(0.3, 40.0);
  BoundaryConditions bcs(g, fs);
  Residual res(g, fs.gas, SpatialOptions{});
  FlowField q(g, fs.primitive), r(g, fs.primitive);
  q.set_from_function(g, [&](const Vec3& x) {
    Vec5 s;
    s << fs.pressure * (1.0 + 0.05 * std::sin(3 * x.x() + x.z())), std::cos(2 * x.y()),
        0.4 * std::sin(x.x() * x.z()), 0.3 * std::cos(x.x() + 2 * x.y()), 1.0 + 0.1 * x.y() * x.z();
    return s;
  });
  bcs.apply(g, q);
  res.evaluate(q, r);
  Vec3 sum = Vec3::Zero(), magnitude = Vec3::Zero();
  const auto& blk = g.block(0);
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i) {
        const Vec5 rc = cell_q(r.block(0), blk.layout().index(i, j, k));
        sum += rc.segment<3>(1);
        magnitude += rc.segment<3>(1).cwiseAbs();
      }
  SurfaceLoads loads(g);
  loads.from_residual(res, q);
  const LoadTotals t = loads.totals(Vec3::Zero());
  double pa = 0;
  for (std::size_t f = 0; f < loads.faces().size(); ++f)
    pa += loads.tractions()[f].norm() * loads.faces()[f].area;
  // Round-off of ~2000 face fluxes of size p A_f (p ~ 8): ~1e-14 of Σ |t| A.
  EXPECT_TRUE(
      report_at_most("momentum balance", "|sum_c R_c - F| / sum |t| A", (sum - t.force).norm() / pa, 1e-12));
  // The check is not empty: the flow loads the walls unevenly.
  EXPECT_GT(t.force.norm() / pa, 1e-3);
}

// An open wall surface (one face of a box, the others far field): the uniform pressure
// integrates to p A n there, a net force that a closed body would not feel. With the
// reference pressure p_ref = p every traction is the gauge one: exactly zero at rest,
// and a linear field gives (p(x̄) − p_ref) A n. The wing grid's open root is this case
// (surface_loads.hpp).
TEST(SurfaceLoads, ReferencePressureGivesGaugeLoadsOnAnOpenSurface) {
  BoxSpec b = wall_box(6, 0.1);
  b.patch_types = {"wall", "farfield", "farfield", "farfield", "farfield", "farfield"};
  const MultiblockGrid g = cartesian_box(b);
  SurfaceLoads loads(g);
  const FluidAtRest rest(g, 0.05);
  const FreeStream& fs = rest.fs;
  loads.from_residual(rest.res, rest.q);
  const double area = b.ly * b.lz;
  LoadTotals t = loads.totals(Vec3::Zero());
  // Absolute: F = p A (−e_x) (the x-min face's normal out of the fluid); round-off of
  // the sum of 42 face vectors of size p A_f.
  EXPECT_TRUE(report_at_most("open face, absolute p", "|F + p A e_x| / (p A)",
                             (t.force + fs.pressure * area * Vec3::UnitX()).norm() / (fs.pressure * area),
                             1e-13));
  loads.set_reference_pressure(fs.pressure);
  loads.from_residual(rest.res, rest.q);
  t = loads.totals(Vec3::Zero());
  // Gauge: each traction is p n − p n of the same face normal, exactly representable
  // differences of equal numbers: zero up to one rounding of p (~1e-16 p).
  EXPECT_TRUE(
      report_at_most("open face, gauge p", "|F| / (p A)", t.force.norm() / (fs.pressure * area), 1e-14));
  // A linear field through from_fields: (p0 + g·x̄ − p_ref) A (−e_x), x̄ the face centroid.
  const Vec3 grad(3.0, -2.0, 5.0);
  const double p0 = 10.0;
  loads.set_reference_pressure(7.5);
  loads.from_fields([&](const Vec3& x) { return p0 + grad.dot(x); });
  t = loads.totals(Vec3::Zero());
  const Vec3 centroid = b.origin + Vec3(0.0, 0.5 * b.ly, 0.5 * b.lz);
  const double gauge = p0 + grad.dot(centroid) - 7.5;
  EXPECT_TRUE(report_at_most("open face, linear p - p_ref", "rel. force error",
                             (t.force + gauge * area * Vec3::UnitX()).norm() / (std::abs(gauge) * area),
                             1e-12));
  EXPECT_THROW(loads.set_reference_pressure(std::nan("")), fsi::InputError);
}

TEST(SurfaceLoads, CoefficientsFromHandValues) {
  LoadTotals t;
  t.force = Vec3(-0.3, 0.2, 1.5);
  t.moment = Vec3(0.1, -0.4, 0.2);
  t.power = 2.0;
  LoadReference ref;
  ref.density = 1000.0;
  ref.speed = 0.3;
  ref.area = 0.1 * 0.3;
  ref.length = 0.1;
  const double q = 0.5 * 1000.0 * 0.09 * 0.03;  // ½ρU²A = 1.35
  const LoadCoefficients c = coefficients(t, ref);
  EXPECT_NEAR(c.thrust, 0.3 / q, 1e-15);
  EXPECT_NEAR(c.drag, -0.3 / q, 1e-15);
  EXPECT_NEAR(c.lift, 1.5 / q, 1e-15);
  EXPECT_NEAR(c.side, 0.2 / q, 1e-15);  // e_L × e_D = z × x = y
  EXPECT_NEAR(c.moment.y(), -0.4 / (q * 0.1), 1e-14);
  EXPECT_NEAR(c.power, 2.0 / (q * 0.3), 1e-14);
  EXPECT_NEAR(c.efficiency, (0.3 / q) / (2.0 / (q * 0.3)), 1e-15);
  t.power = -1.0;  // energy extraction: no propulsive efficiency
  EXPECT_EQ(coefficients(t, ref).efficiency, 0.0);
}

TEST(SurfaceLoads, BadInputIsNamed) {
  BoxSpec b;
  b.ni = b.nj = b.nk = 2;
  b.patch_types = {"wall", "farfield", "farfield", "farfield", "farfield", "farfield"};
  const MultiblockGrid g = cartesian_box(b);
  std::string wall, farfield;
  for (const auto& p : g.patches()) (p.type == "wall" ? wall : farfield) = p.name;
  auto message = [&](const std::vector<std::string>& names) {
    try {
      SurfaceLoads l(g, names);
    } catch (const fsi::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"no_such_patch"}).find("no_such_patch"), std::string::npos);
  EXPECT_NE(message({farfield}).find("not a wall"), std::string::npos);
  EXPECT_NE(message({farfield}).find(wall), std::string::npos);  // lists the wall patches
  SurfaceLoads l(g, {wall});
  EXPECT_EQ(l.faces().size(), 4u);
  const std::vector<Vec3> v(3, Vec3::Zero());
  EXPECT_THROW(l.totals(Vec3::Zero(), v), fsi::InputError);
  LoadReference ref;
  ref.area = 0.0;
  EXPECT_THROW(validate(ref), fsi::InputError);
  ref.area = 1.0;
  ref.lift_direction = Vec3(1, 1, 0).normalized();
  EXPECT_THROW(validate(ref), fsi::InputError);
}
