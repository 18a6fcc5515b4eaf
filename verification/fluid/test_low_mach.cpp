// Low-Mach behaviour of the preconditioned scheme (Weiss & Smith 1995; seed §2.1:
// "reduce the condition number of the system for low Mach number flows and ...
// enhance the convergence"): inviscid flow over a smooth bump in a channel
// (grid_generators' bump_channel, 10% bump, slip walls, velocity inflow, pressure
// outflow).
//  1. accuracy: with preconditioning the C_p field is the same at M = 0.1, 0.01,
//     0.001 (to the O(M^2) compressibility effect); without it, at M = 0.01, it is
//     visibly wrong (the Roe dissipation scales with c instead of |u|);
//  2. convergence: pseudo-time iterations for a 10-order residual drop stay within a
//     factor 1.5 from M = 0.3 down to M = 0.01.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/residual.hpp"
#include "fluid/steady_solver.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;

namespace {

struct BumpRun {
  std::vector<double> cp;  // all cells
  int iterations = 0;
  double drop = 1;
};

BumpRun run_bump(double mach, bool precondition, int max_iterations, double drop) {
  FlowConditions fc;
  fc.mach = mach;
  fc.reynolds = std::numeric_limits<double>::infinity();
  const FreeStream fs = make_free_stream(fc);
  BumpChannelSpec b;
  b.ni = 48;
  b.nj = 16;
  b.lower_type = "symmetry";  // inviscid slip walls
  b.upper_type = "symmetry";
  const MultiblockGrid g = bump_channel(b);
  BoundaryConditions bcs(g, fs);
  SpatialOptions so;
  so.set_preconditioning(precondition);
  // kappa = 1/3 with van Albada's limiter (the default; its eps = (K h)^3 keeps it smooth,
  // so the residual falls the 10 orders asserted below with the limiter on).
  so.muscl.limiter = Limiter::van_albada;
  Residual res(g, fs.gas, so);
  FlowField q(g, fs.primitive);
  SteadyOptions o;
  o.cfl_start = 1.0;
  o.cfl = 20.0;
  o.cfl_ramp = 30;
  o.max_iterations = max_iterations;
  o.residual_drop = drop;
  o.label = fmt::format("bump M={}{}", mach, precondition ? "" : " (no preconditioning)");
  const SteadyResult r = solve_steady(bcs, res, q, o);
  BumpRun out;
  out.iterations = r.iterations;
  out.drop = r.drop;
  const auto& blk = g.block(0);
  const double qinf = 0.5 * fs.density * fs.velocity.squaredNorm();
  for (int j = 0; j < blk.nj(); ++j)
    for (int i = 0; i < blk.ni(); ++i)
      out.cp.push_back((cell_q(q.block(0), blk.layout().index(i, j, 0))[kP] - fs.pressure) / qinf);
  return out;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

TEST(LowMach, PreconditionedCpIndependentOfMachAndConvergenceUniform) {
  std::vector<double> machs = {0.3, 0.1, 0.03, 0.01};
  std::vector<BumpRun> runs;
  for (double m : machs) runs.push_back(run_bump(m, true, 1500, 1e-10));
  int lo = runs[0].iterations, hi = runs[0].iterations;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::printf("M = %g: %d iterations for a residual drop of %.2e\n", machs[i], runs[i].iterations,
                runs[i].drop);
    ASSERT_LE(runs[i].drop, 1e-10) << "M = " << machs[i] << " did not converge 10 orders";
    lo = std::min(lo, runs[i].iterations);
    hi = std::max(hi, runs[i].iterations);
  }
  // Preconditioning removes the Mach dependence of the convergence: without it the acoustic
  // stiffness grows as 1/M, i.e. 30x more iterations from M = 0.3 to 0.01. 1.5 admits the
  // residual differences of the grids' discrete solutions, not any 1/M growth.
  EXPECT_TRUE(fsi::testing::report_at_most("low Mach bump: iterations for 1e-10, M 0.3..0.01",
                                           "max/min iteration ratio", static_cast<double>(hi) / lo, 1.5));

  // M = 0.001: the residual floor is round-off, eps p_inf / (rho U^2) ~ 1e-10 relative to the
  // O(1) initial residual, so stop at 1e-8 (C_p has converged far below the tolerance then).
  const BumpRun m0001 = run_bump(0.001, true, 1500, 1e-8);
  const std::vector<double>& ref = runs[3].cp;  // M = 0.01
  const double cp_range =
      *std::max_element(ref.begin(), ref.end()) - *std::min_element(ref.begin(), ref.end());
  // Compressibility: C_p(M) - C_p(0) ~ (1/sqrt(1 - M^2) - 1) C_p ~ 0.5% of |C_p| at M = 0.1,
  // so 0.02 (about 2% of the C_p range) bounds it with margin; from 0.01 to 0.001 it is
  // 100x smaller, hence 0.002.
  EXPECT_TRUE(fsi::testing::report_at_most("low Mach bump: C_p(M=0.1) vs C_p(M=0.01), preconditioned",
                                           "max |dC_p|", max_difference(runs[1].cp, ref), 0.02));
  EXPECT_TRUE(fsi::testing::report_at_most("low Mach bump: C_p(M=0.001) vs C_p(M=0.01), preconditioned",
                                           "max |dC_p|", max_difference(m0001.cp, ref), 0.002));

  // Without preconditioning at M = 0.01 (1500 iterations: the stiff system is far from
  // converged then, and converged it is wrong too): the C_p field must differ by more
  // than 5x the tolerance above, i.e. visibly.
  const BumpRun plain = run_bump(0.01, false, 1500, 1e-10);
  EXPECT_TRUE(fsi::testing::report_at_least("low Mach bump: C_p without preconditioning (M=0.01)",
                                            "max |dC_p| vs preconditioned", max_difference(plain.cp, ref),
                                            0.1));
  std::printf("C_p range %.4f; max |dC_p|: M0.1 %.4f, M0.001 %.5f, unpreconditioned %.4f\n", cp_range,
              max_difference(runs[1].cp, ref), max_difference(m0001.cp, ref), max_difference(plain.cp, ref));
}
