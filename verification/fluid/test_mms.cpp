// Order of accuracy of the steady 3D Navier-Stokes discretisation by the method of
// manufactured solutions (Roy et al. 2004, extended to 3D: manufactured_solution.hpp)
// on smoothly distorted curvilinear grids, at M = 0.5 and M = 0.05 with
// preconditioning on. Observed order between successive grids: log2(e_2h / e_h).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/manufactured_solution.hpp"
#include "fluid/residual.hpp"
#include "fluid/steady_solver.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

struct Errors {
  Vec5 l2 = Vec5::Zero();
  Vec5 linf = Vec5::Zero();
  int iterations = 0;
  double drop = 1;
};

Vec5 exact_q(const MmsParameters& m, const Vec3& x) {
  const auto r = mms_primitives(m, x[0], x[1], x[2]);
  return Vec5(r[4], r[1], r[2], r[3], r[4] / (r[0] * m.gas_constant));
}

Errors solve_level(int n, double mach, bool limited) {
  FlowConditions fc;
  fc.mach = mach;
  fc.reynolds = 50.0;  // viscous and convective terms both O(1) in the source
  const FreeStream fs = make_free_stream(fc);
  const MmsParameters m = mms_roy_3d(mach, fc.reynolds, fc.gamma, fc.prandtl);
  BoxSpec b;
  b.ni = b.nj = b.nk = n;
  b.distortion = 0.08;  // smooth curvilinear distortion, cells visibly skewed
  const MultiblockGrid g = cartesian_box(b);
  BoundaryConditions bcs(g, fs);
  auto exact = [&](const Vec3& x) { return exact_q(m, x); };
  bcs.set_all_dirichlet(exact);
  SpatialOptions so;
  so.set_preconditioning(true);
  so.muscl.limiter = limited ? Limiter::van_albada : Limiter::none;
  Residual res(g, fs.gas, so);
  res.set_source([&](const Vec3& x) {
    const auto s = mms_source(m, x[0], x[1], x[2]);
    return Vec5(s[0], s[1], s[2], s[3], s[4]);
  });
  FlowField q(g, fs.primitive);
  q.set_from_function(g, exact);
  SteadyOptions o;
  o.cfl_start = 5.0;  // the 3-factor AF error grows with CFL; 5 converges fastest here
  o.cfl = 5.0;
  // The iteration starts from the exact solution, so the initial iteration error is the
  // discretisation error itself; a residual drop of 1e-4 leaves an iteration error of
  // about 1e-4 of it (the problem is nearly linear at this amplitude), which moves an
  // observed order by < 1e-3.
  o.residual_drop = 1e-4;
  o.max_iterations = 1200;
  o.label = fmt::format("MMS {}^3 M={}", n, mach);
  const SteadyResult sr = solve_steady(bcs, res, q, o);
  Errors e;
  e.iterations = sr.iterations;
  e.drop = sr.drop;
  // Normalise each variable by its amplitude scale: p by rho0 |u0|^2 = 1, velocity by
  // |u0| = 1, T by T0 = 1 (flow_conditions scaling).
  const auto& blk = g.block(0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec5 d =
            (cell_q(q.block(0), blk.layout().index(i, j, k)) - exact(blk.centre(i, j, k))).cwiseAbs();
        e.l2 += d.cwiseAbs2();
        e.linf = e.linf.cwiseMax(d);
      }
  e.l2 = (e.l2 / (n * n * n)).cwiseSqrt();
  return e;
}

void order_study(double mach, const std::vector<int>& levels, bool limited) {
  std::vector<Errors> e;
  for (int n : levels) e.push_back(solve_level(n, mach, limited));
  const char* names[5] = {"p", "u", "v", "w", "T"};
  for (std::size_t l = 0; l < levels.size(); ++l) {
    std::string line =
        fmt::format("M={} {}^3 ({} it, drop {:.1e}):", mach, levels[l], e[l].iterations, e[l].drop);
    for (int v = 0; v < 5; ++v) line += fmt::format(" {} {:.3e}/{:.3e}", names[v], e[l].l2[v], e[l].linf[v]);
    std::printf("%s\n", line.c_str());
    ASSERT_LT(e[l].drop, 1e-4) << "level " << levels[l] << " did not converge";
  }
  const std::size_t f = levels.size() - 1;
  for (int v = 0; v < 5; ++v) {
    const double o2 = std::log2(e[f - 1].l2[v] / e[f].l2[v]);
    const double oi = std::log2(e[f - 1].linf[v] / e[f].linf[v]);
    const std::string tag = fmt::format("MMS 3D NS {}{} {}^3->{}^3 {}", limited ? "van Albada " : "", mach,
                                        levels[f - 1], levels[f], names[v]);
    // Design order 2. Between the two finest grids the higher-order terms still lower the
    // observed order by a few hundredths; 1.9 (L2) leaves that and cannot be met by a
    // first-order scheme (order ~1). L-inf sees the boundary cells and the grid's largest
    // skew, where the error converges last: 1.8.
    EXPECT_TRUE(fsi::testing::report_at_least(tag, "observed order L2", o2, 1.9));
    EXPECT_TRUE(fsi::testing::report_at_least(tag, "observed order Linf", oi, 1.8));
  }
}

bool long_run() {
  return std::getenv("FSI_LONG_TESTS") != nullptr;
}

// Default suite: 4^3..32^3 (about 30 s per Mach number on one core); the `long`
// variant (FSI_LONG_TESTS set) runs 8^3..64^3. FSI_MMS_MACH selects the Mach number
// (one test program per Mach keeps each program inside the default-suite budget).
#ifndef FSI_MMS_MACH
#define FSI_MMS_MACH 0.5
#endif
std::vector<int> levels() {
  return long_run() ? std::vector<int>{8, 16, 32, 64} : std::vector<int>{4, 8, 16, 32};
}

}  // namespace

// M = 0.5: preconditioning on (U_r = min(c, ...) is still below c there); M = 0.05:
// the low-Mach regime the preconditioning is for.
TEST(Mms, SecondOrderPreconditioned) {
  order_study(FSI_MMS_MACH, levels(), false);
}

// The same with van Albada's limiter on: with eps = (K h)^3 (reconstruction.hpp) it
// leaves smooth extrema alone, so the design order 2 is kept, and the residual falls.
TEST(Mms, SecondOrderPreconditionedVanAlbada) {
  // M = 0.5 only: it doubles the program's run time (measured at M = 0.05 as well:
  // L2 orders >= 1.9 there too).
  if (FSI_MMS_MACH != 0.5) GTEST_SKIP() << "van Albada MMS study runs in test_mms_m05";
  order_study(FSI_MMS_MACH, levels(), true);
}
