// Local pseudo-time steps against values computed by hand from the formula
//   Δτ = CFL V / Σ_d (λ_d |S̄_d| + 2 ν_eff |S̄_d|²/V),  ν_eff = max(4/3, γ/Pr) μ/ρ,
// λ_d = |u'| + c' (Weiss & Smith 1995) with V = u·n̂ − w (moving faces), on a uniform
// Cartesian cell; and the geometric CFL ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/local_time_step.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

struct Case {
  MultiblockGrid grid;
  FreeStream fs;
};

// 4 × 2 × 2 cells of h = (0.5, 0.25, 0.125): |S_x| = 1/32, |S_y| = 1/16, |S_z| = 1/8, V = 1/64.
Case box(double reynolds) {
  BoxSpec b;
  b.ni = 4;
  b.nj = 2;
  b.nk = 2;
  b.lx = 2.0;
  b.ly = 0.5;
  b.lz = 0.25;
  FlowConditions fc;
  fc.mach = 0.5;
  fc.reynolds = reynolds;
  return Case{cartesian_box(b), make_free_stream(fc)};  // u∞ = (1, 0, 0), c = 2, ρ = 1
}

double dtau_of_cell(const Residual& res, const FlowField& q, double cfl) {
  std::vector<Field> dt;
  local_time_steps(res, q, cfl, dt);
  return dt[0].cell(res.grid().block(0).layout().index(1, 1, 0))[0];
}

}  // namespace

TEST(LocalTimeStep, UnpreconditionedViscousCellByHand) {
  Case c = box(10.0);  // μ = 0.1
  SpatialOptions so;
  so.set_preconditioning(false);
  Residual res(c.grid, c.fs.gas, so);
  FlowField q(c.grid, c.fs.primitive);
  FlowField r = q;
  res.evaluate(q, r);
  // λ_x = |u| + c = 3, λ_y = λ_z = c = 2; ν_eff = max(4/3, 1.4/0.72) · 0.1 = 0.19444…
  const double v = 1.0 / 64.0, nu = 1.4 / 0.72 * 0.1;
  const double sx = 1.0 / 32.0, sy = 1.0 / 16.0, sz = 1.0 / 8.0;
  const double sum = 3.0 * sx + 2.0 * sy + 2.0 * sz + 2.0 * nu * (sx * sx + sy * sy + sz * sz) / v;
  EXPECT_NEAR(dtau_of_cell(res, q, 7.0), 7.0 * v / sum, 1e-15);  // a few roundings of O(1) terms
}

TEST(LocalTimeStep, PreconditionedInviscidCellOnMovingFacesByHand) {
  Case c = box(std::numeric_limits<double>::infinity());
  SpatialOptions so;  // preconditioned: U_r = max(|u|, 0.5|u∞|, …) = |u| = 1 for the uniform flow
  Residual res(c.grid, c.fs.gas, so);
  // faces moving: w = 0.4 on every x-face, 0.3 on y-faces, −0.2 on z-faces (along S)
  std::vector<std::array<std::vector<double>, 3>> w(1);
  const double ws[3] = {0.4, 0.3, -0.2};
  for (int d = 0; d < 3; ++d)
    w[0][static_cast<std::size_t>(d)].assign(c.grid.block(0).layout().size(), ws[d]);
  res.set_face_speeds(w);
  FlowField q(c.grid, c.fs.primitive);
  FlowField r = q;
  res.evaluate(q, r);
  const double ur = 1.0, cs = 2.0, alpha = 0.5 * (1.0 - ur * ur / (cs * cs));
  const auto lambda = [&](double vn) {  // |u'| + c', u' = V(1 − α), c' = √(α²V² + U_r²)
    return std::abs(vn * (1.0 - alpha)) + std::sqrt(alpha * alpha * vn * vn + ur * ur);
  };
  const double v = 1.0 / 64.0;
  const double sum = lambda(1.0 - 0.4) / 32.0 + lambda(0.0 - 0.3) / 16.0 + lambda(0.0 + 0.2) / 8.0;
  EXPECT_NEAR(dtau_of_cell(res, q, 3.0), 3.0 * v / sum, 1e-15);
}

TEST(LocalTimeStep, CflRampIsGeometric) {
  EXPECT_DOUBLE_EQ(ramped_cfl(0, 1.0, 100.0, 10), 1.0);
  EXPECT_NEAR(ramped_cfl(5, 1.0, 100.0, 10), 10.0, 1e-12);  // halfway in log: √(1·100)
  EXPECT_DOUBLE_EQ(ramped_cfl(10, 1.0, 100.0, 10), 100.0);
  EXPECT_DOUBLE_EQ(ramped_cfl(3, 1.0, 100.0, 0), 100.0);     // no ramp
  EXPECT_DOUBLE_EQ(ramped_cfl(3, 200.0, 100.0, 10), 100.0);  // start above the target: none
}
