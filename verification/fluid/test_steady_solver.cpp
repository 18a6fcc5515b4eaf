// The two pseudo-time schemes solve the same discrete problem: explicit multistage
// RK and AF-ADI must reach the same steady state (the implicit operator only changes
// the path), and ADI must need far fewer iterations. Plus the CFL ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/error.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/local_time_step.hpp"
#include "fluid/residual.hpp"
#include "fluid/steady_solver.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;

namespace {

struct SchemeRun {
  FlowField q;
  int iterations = 0;
  double drop = 1;
};

SchemeRun solve(PseudoTimeScheme scheme, const MultiblockGrid& g, const FreeStream& fs) {
  BoundaryConditions bcs(g, fs);
  SpatialOptions so;
  so.muscl.limiter = Limiter::none;
  Residual res(g, fs.gas, so);
  SchemeRun r{FlowField(g, fs.primitive)};
  SteadyOptions o;
  o.scheme = scheme;
  o.cfl_start = 1.0;
  o.cfl = scheme == PseudoTimeScheme::adi ? 20.0 : 2.0;  // RK4 stability limit ~2.8
  o.cfl_ramp = scheme == PseudoTimeScheme::adi ? 30 : 0;
  o.max_iterations = 20000;
  o.residual_drop = 1e-10;
  const SteadyResult s = solve_steady(bcs, res, r.q, o);
  r.iterations = s.iterations;
  r.drop = s.drop;
  return r;
}

}  // namespace

TEST(SteadySolver, RkAndAdiReachTheSameSteadyState) {
  FlowConditions fc;
  fc.mach = 0.3;
  fc.reynolds = 200.0;  // viscous terms active (laminar channel flow over the bump)
  const FreeStream fs = make_free_stream(fc);
  BumpChannelSpec b;
  b.ni = 24;
  b.nj = 8;
  const MultiblockGrid g = bump_channel(b);
  const SchemeRun adi = solve(PseudoTimeScheme::adi, g, fs);
  const SchemeRun rk = solve(PseudoTimeScheme::rk, g, fs);
  ASSERT_LE(adi.drop, 1e-10);
  ASSERT_LE(rk.drop, 1e-10);
  double dp = 0, du = 0;
  const auto& blk = g.block(0);
  for (int j = 0; j < blk.nj(); ++j)
    for (int i = 0; i < blk.ni(); ++i) {
      const auto c = blk.layout().index(i, j, 0);
      const Vec5 d = cell_q(adi.q.block(0), c) - cell_q(rk.q.block(0), c);
      dp = std::max(dp, std::abs(d[kP]));
      du = std::max(du, d.segment<3>(kU).norm());
    }
  // Both are converged 10 orders from an O(1) (rho U^2 = 1 scaled) initial residual, so
  // they agree to ~1e-9 in p / (rho U^2) and u / U; 1e-7 leaves room for the conditioning.
  EXPECT_TRUE(fsi::testing::report_at_most("RK vs ADI steady state (bump, M 0.3, Re 200)",
                                           "max |dp|/(rho U^2)", dp, 1e-7));
  EXPECT_TRUE(
      fsi::testing::report_at_most("RK vs ADI steady state (bump, M 0.3, Re 200)", "max |du|/U", du, 1e-7));
  // The implicit scheme's reason to exist: several times fewer iterations.
  EXPECT_TRUE(fsi::testing::report_at_least("ADI vs RK iterations (bump, M 0.3, Re 200)",
                                            "RK/ADI iteration ratio",
                                            static_cast<double>(rk.iterations) / adi.iterations, 3.0));
  std::printf("ADI %d iterations, RK %d iterations\n", adi.iterations, rk.iterations);
}

TEST(SteadySolver, CflRampIsGeometric) {
  EXPECT_DOUBLE_EQ(ramped_cfl(0, 1.0, 100.0, 10), 1.0);
  EXPECT_NEAR(ramped_cfl(5, 1.0, 100.0, 10), 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(ramped_cfl(10, 1.0, 100.0, 10), 100.0);
  EXPECT_DOUBLE_EQ(ramped_cfl(3, 1.0, 100.0, 0), 100.0);
}

TEST(SteadySolver, BadOptionsAreRejected) {
  SteadyOptions o;
  o.cfl = -1;
  EXPECT_THROW(validate(o), fsi::InputError);
  o = SteadyOptions{};
  o.residual_drop = 2.0;
  EXPECT_THROW(validate(o), fsi::InputError);
}

namespace {

// A small inviscid bump problem and a cell inside it, for the failure tests.
struct Divergence {
  FreeStream fs = make_free_stream([] {
    FlowConditions fc;
    fc.mach = 0.3;
    fc.reynolds = std::numeric_limits<double>::infinity();
    return fc;
  }());
  MultiblockGrid g = bump_channel([] {
    BumpChannelSpec b;
    b.ni = 16;
    b.nj = 8;
    return b;
  }());
  CellLocation seen{-9, "", -9, -9, -9};

  std::string run(PseudoTimeScheme scheme, double cfl, const std::function<void(FlowField&)>& perturb) {
    BoundaryConditions bcs(g, fs);
    Residual res(g, fs.gas, SpatialOptions{});
    FlowField q(g, fs.primitive);
    perturb(q);
    SteadyOptions o;
    o.scheme = scheme;
    o.cfl = o.cfl_start = cfl;
    o.max_iterations = 200;
    o.on_failure = [&](const FlowField&, const CellLocation& loc, int) { seen = loc; };
    try {
      (void)solve_steady(bcs, res, q, o);
    } catch (const fsi::NumericalError& e) {
      return e.what();
    }
    return "";
  }
  bool real(const CellLocation& l) const {
    const auto& blk = g.block(0);
    return l.block == 0 && l.i >= 0 && l.i < blk.ni() && l.j >= 0 && l.j < blk.nj() && l.k >= 0 &&
           l.k < blk.nk();
  }
};

}  // namespace

// Explicit RK at CFL 1000 (stability limit ~2.8) meets an inadmissible state
// inside Residual::update_reference_velocity, an OpenMP loop: the failure must
// reach the caller as a NumericalError, not std::terminate (issue 8 item 5).
TEST(SteadySolver, RkDivergenceInsideAnOpenMpLoopReachesTheCaller) {
  Divergence d;
  const std::string e = d.run(PseudoTimeScheme::rk, 1000.0, [](FlowField&) {});
  EXPECT_NE(e.find("diverged"), std::string::npos) << e;
  EXPECT_TRUE(d.real(d.seen)) << d.seen.text();
}

// A state that is admissible (finite, p, T > 0) but makes the flux overflow:
// the failure is met in face_fluxes with no inadmissible cell to point at. The
// report must still name a real cell, here the one perturbed (issue 8 item 6:
// it said cell (-1, -1, -1), a ghost).
TEST(SteadySolver, DivergenceWithAnAdmissibleStateNamesARealCell) {
  Divergence d;
  const auto c = d.g.block(0).layout().index(5, 3, 0);
  for (const auto scheme : {PseudoTimeScheme::adi, PseudoTimeScheme::rk}) {
    const std::string e = d.run(scheme, 1.0, [&](FlowField& q) { q.block(0).cell(c)[kU] = 1e200; });
    EXPECT_NE(e.find("diverged"), std::string::npos) << e;
    EXPECT_EQ(e.find("-1"), std::string::npos) << e;
    EXPECT_TRUE(d.real(d.seen)) << d.seen.text();
    EXPECT_EQ(d.seen.i, 5) << d.seen.text();
    EXPECT_EQ(d.seen.j, 3) << d.seen.text();
  }
}
