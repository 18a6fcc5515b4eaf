// Residual of the finite-volume operator: freestream preservation on strongly
// distorted grids (Thomas & Lombard 1979: a uniform state must give R = 0 to
// round-off, because every cell's outward face vectors sum to zero).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/residual.hpp"
#include "fluid/steady_solver.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

MultiblockGrid distorted_box(int n) {
  BoxSpec b;
  b.ni = b.nj = b.nk = n;
  b.distortion = 0.1;  // the generator's documented limit for valid cells: strongly distorted
  b.jitter = 0.15;     // plus random node noise: no smoothness to hide behind
  return cartesian_box(b);
}

// max over cells and equations of |R_e| / (scale_e * max face area), scale_e the
// magnitude of one face flux of that equation (rho|u|, p + rho|u|^2, rho H |u|).
double relative_residual(const MultiblockGrid& g, const FreeStream& fs, const FlowField& r) {
  const double rho = fs.density, u = fs.velocity.norm();
  const double h = fs.gas.cp() * fs.temperature + 0.5 * u * u;
  const Vec5 scale(rho * u, fs.pressure + rho * u * u, fs.pressure + rho * u * u, fs.pressure + rho * u * u,
                   rho * h * u);
  double worst = 0;
  const auto& blk = g.block(0);
  const double area = std::cbrt(blk.volume(0, 0, 0)) * std::cbrt(blk.volume(0, 0, 0));
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i) {
        const Vec5 rc = cell_q(r.block(0), blk.layout().index(i, j, k));
        worst = std::max(worst, (rc.cwiseAbs().cwiseQuotient(scale)).maxCoeff() / area);
      }
  return worst;
}

}  // namespace

TEST(Residual, FreestreamPreservedOnDistortedGrid) {
  for (double mach : {0.5, 0.01}) {
    FlowConditions fc;
    fc.mach = mach;
    fc.reynolds = 100.0;
    fc.angle_of_attack_deg = 17.0;
    fc.sideslip_deg = -9.0;
    const FreeStream fs = make_free_stream(fc);
    const MultiblockGrid g = distorted_box(10);
    BoundaryConditions bcs(g, fs);
    SpatialOptions so;
    Residual res(g, fs.gas, so);
    FlowField q(g, fs.primitive), r(g, fs.primitive);
    bcs.apply(g, q);
    res.evaluate(q, r);
    // Sums of 6 face fluxes of size O(1) each: round-off ~ 10 eps ~ 2e-15 relative; the
    // bound 1e-12 is 500x above round-off and far below any metric inconsistency, which
    // would be O(h) ~ 1e-1.
    EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("freestream on distorted grid, M={}", mach),
                                             "max |R| / (flux scale x face area)",
                                             relative_residual(g, fs, r), 1e-12));
    // The state stays uniform over ADI iterations.
    SteadyOptions o;
    o.max_iterations = 20;
    o.residual_drop = 1e-30;  // cannot be reached from a round-off residual: all 20 iterations run
    o.absolute_tolerance = -1.0;
    solve_steady(bcs, res, q, o);
    double dev = 0;
    const auto& blk = g.block(0);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const Vec5 d = cell_q(q.block(0), blk.layout().index(i, j, k)) - fs.primitive;
          dev = std::max({dev, std::abs(d[kP]) / fs.pressure, d.segment<3>(kU).norm() / fs.velocity.norm(),
                          std::abs(d[kT]) / fs.temperature});
        }
    // Round-off of the momentum balance is eps (p + rho u^2) |S|, so velocity noise is
    // eps/(gamma M^2) relative to |u| (about 7e-13 at M = 0.01); 20 iterations of it,
    // with margin: 1e-12 + 100 eps/(gamma M^2). A non-preserving scheme drifts O(h).
    const double bound = 1e-12 + 100 * 2.2e-16 / (fc.gamma * mach * mach);
    EXPECT_TRUE(
        fsi::testing::report_at_most(fmt::format("freestream state after 20 ADI iterations, M={}", mach),
                                     "max relative deviation", dev, bound));
  }
}

// Failure injection into each OpenMP loop of the residual (issue 8 item 5): an
// inadmissible state (p < 0) is met first in update_reference_velocity, an
// overflowing but admissible one (|u| = 1e200) in face_fluxes. Both must reach
// the caller as NumericalError; an exception leaving an OpenMP region would
// call std::terminate and kill this test. Large enough for the threaded path
// (parallel_worthwhile) and run on the serial one as well.
TEST(Residual, FailuresInsideOpenMpLoopsReachTheCaller) {
  for (const int n : {4, 40}) {
    BoxSpec b;
    b.ni = b.nj = n;
    b.nk = 16;
    const MultiblockGrid g = cartesian_box(b);
    FlowConditions fc;
    fc.mach = 0.3;
    fc.reynolds = 100.0;
    const FreeStream fs = make_free_stream(fc);
    Residual res(g, fs.gas, SpatialOptions{});
    FlowField r(g, fs.primitive);
    const auto c = g.block(0).layout().index(2, 3, 1);
    for (const auto& [var, value] : {std::pair{kP, -1.0}, std::pair{kU, 1e200}}) {
      FlowField q(g, fs.primitive);
      BoundaryConditions(g, fs).apply(g, q);
      q.block(0).cell(c)[var] = value;
      EXPECT_THROW(res.evaluate(q, r), fsi::NumericalError) << "n = " << n << ", variable " << var;
    }
  }
}

// FrozenReferenceVelocity (the Jacobian products of Newton-Krylov): while it holds,
// evaluate() keeps the U_r of the last update however the state changes; outside it (and
// with enabled = false) U_r follows the state again. U_r is a pure function of the state
// (preconditioner.hpp), so "kept" and "followed" are exact equalities.
TEST(Residual, FrozenReferenceVelocityHoldsUrUntilReleased) {
  BoxSpec b;
  b.ni = b.nj = b.nk = 6;
  const MultiblockGrid g = cartesian_box(b);
  FlowConditions fc;
  fc.mach = 0.05;
  fc.reynolds = 100.0;
  const FreeStream fs = make_free_stream(fc);
  SpatialOptions so;
  so.set_preconditioning(true);
  Residual res(g, fs.gas, so);
  BoundaryConditions bcs(g, fs, so.preconditioner);
  FlowField q1(g, fs.primitive), q2(g, fs.primitive), r(g, fs.primitive);
  const auto c = g.block(0).layout().index(2, 3, 1);
  q2.block(0).cell(c)[kU] *= 3.0;  // U_r = |u| here (above the free-stream floor)
  bcs.apply(g, q1);
  bcs.apply(g, q2);
  const auto ur_at = [&] { return res.reference_velocity()[0].cell(c)[0]; };
  res.evaluate(q1, r);
  const double ur1 = ur_at();
  res.evaluate(q2, r);
  const double ur2 = ur_at();
  ASSERT_GT(std::abs(ur2 - ur1), 0.5 * ur1);  // the test needs a U_r that moves with the state
  res.evaluate(q1, r);
  {
    const FrozenReferenceVelocity hold(res, true);
    res.evaluate(q2, r);
    EXPECT_EQ(ur_at(), ur1);
    const FrozenReferenceVelocity off(res, false);  // a disabled guard leaves the hold
    res.evaluate(q2, r);
    EXPECT_EQ(ur_at(), ur1);
  }
  EXPECT_FALSE(res.reference_velocity_frozen());
  res.evaluate(q2, r);
  EXPECT_EQ(ur_at(), ur2);
}
