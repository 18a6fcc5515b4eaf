// Dual time stepping (BDF2 + AF-ADI) on moving and deforming grids: freestream
// preservation by the discrete GCL (Thomas & Lombard 1979) and the error without it;
// BDF2 amplitude and phase per period on an ODE against the characteristic root;
// Galilean consistency of a translating grid; two-block residual = one-block
// residual on a moving grid; step/redo/restart API; bad input.
#include <gtest/gtest.h>

#include <complex>
#include <limits>
#include <memory>
#include <numbers>

#include "core/error.hpp"
#include "fluid/dual_time.hpp"
#include "support/report.hpp"
#include "unsteady_test_support.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

FreeStream free_stream(double mach, double reynolds) {
  FlowConditions fc;
  fc.mach = mach;
  fc.reynolds = reynolds;
  fc.angle_of_attack_deg = 20.0;
  fc.sideslip_deg = -10.0;
  return make_free_stream(fc);
}

BoxSpec distorted_spec(int n) {
  BoxSpec b;
  b.ni = b.nj = b.nk = n;
  b.distortion = 0.08;
  return b;
}

// Smooth deformation x = X + A sin(2π t) sin(πX) sin(πY) sin(πZ) (1, 0.7, 0.5) of the unit box.
NodeMap bubble_deformation(double amplitude) {
  return [amplitude](const Vec3& x, double t) -> Vec3 {
    const double pi = std::numbers::pi;
    const double s =
        amplitude * std::sin(2 * pi * t) * std::sin(pi * x.x()) * std::sin(pi * x.y()) * std::sin(pi * x.z());
    return x + s * Vec3(1.0, 0.7, 0.5);
  };
}

struct FlowRun {
  std::unique_ptr<MultiblockGrid> grid;
  std::unique_ptr<BoundaryConditions> bcs;
  std::unique_ptr<Residual> residual;
  std::unique_ptr<DualTimeSolver> solver;
};

FlowRun make_run(std::unique_ptr<MultiblockGrid> grid, const FreeStream& fs, const FlowField* initial,
                 DualTimeOptions o, bool precondition = false) {
  FlowRun r;
  r.grid = std::move(grid);
  SpatialOptions so;
  so.set_preconditioning(precondition);
  so.muscl.limiter = Limiter::none;
  r.bcs = std::make_unique<BoundaryConditions>(*r.grid, fs, so.preconditioner);
  r.residual = std::make_unique<Residual>(*r.grid, fs.gas, so);
  const FlowField q0 = initial ? *initial : FlowField(*r.grid, fs.primitive);
  r.solver = std::make_unique<DualTimeSolver>(*r.grid, *r.residual, *r.bcs, q0, o);
  return r;
}

// Scales of W per equation for a free stream: ρ, ρ|u| (three), ρE.
Vec5 conservative_scale(const FreeStream& fs) {
  const Vec5 w = conservative_from_primitive(fs.primitive, fs.gas);
  const double m = fs.density * fs.velocity.norm();
  Vec5 s;
  s << w[0], m, m, m, w[4];
  return s;
}

// max over cells of |R*_e| Δt / (V_c scale_e): the residual relative to the size of the
// physical-time term of a unit change of W.
double relative_unsteady_residual(const MultiblockGrid& g, const FlowField& r, const Vec5& wscale,
                                  double dt) {
  double worst = 0.0;
  for (int b = 0; b < g.block_count(); ++b) {
    const auto& blk = g.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const Vec5 rc = cell_q(r.block(b), blk.layout().index(i, j, k));
          worst = std::max(worst, rc.cwiseAbs().cwiseQuotient(wscale).maxCoeff() * dt / blk.volume(i, j, k));
        }
  }
  return worst;
}

struct FreestreamResult {
  double residual = 0.0;   // max relative R* over steps (before the inner iterations)
  double deviation = 0.0;  // max relative |Q − Q∞| over steps
  double volume_change = 0.0;
  double gcl_off = 0.0;  // relative R without the GCL (static volumes), largest over steps
};

FreestreamResult freestream_run(std::unique_ptr<MultiblockGrid> grid, const NodeMap& map, int steps,
                                double dt) {
  const FreeStream fs = free_stream(0.5, 100.0);  // viscous: the auxiliary-cell weights move too
  DualTimeOptions o;
  o.dt = dt;
  // Always take ADI updates (the residual is round-off from the start): the field
  // deviation then measures what the iterations do with it.
  o.max_inner = 3;
  o.absolute_tolerance = 0.0;
  o.relative_tolerance = 0.999;
  std::vector<std::vector<double>> v0;
  for (const auto& blk : grid->blocks()) v0.push_back(blk.volumes());
  FlowRun run = make_run(std::move(grid), fs, nullptr, o);
  const Vec5 ws = conservative_scale(fs);
  FreestreamResult out;
  FlowField q(*run.grid, fs.primitive), r = q;
  for (int n = 0; n < steps; ++n) {
    run.solver->set_trial_grid(map);
    q = run.solver->trial();
    run.solver->unsteady_residual(q, r);
    out.residual = std::max(out.residual, relative_unsteady_residual(*run.grid, r, ws, dt));
    // GCL off: the time term with static volumes V^{n+1} = V^n = V^{n−1} vanishes for a
    // uniform W, leaving R = −W Σ(w|S|)_f ≠ 0 (the fluxes through moving faces).
    run.residual->evaluate(q, r);
    out.gcl_off = std::max(out.gcl_off, relative_unsteady_residual(*run.grid, r, ws, dt));
    run.solver->iterate();
    run.solver->commit();
    out.deviation = std::max(
        out.deviation, test::max_difference(*run.grid, run.solver->solution(),
                                            FlowField(*run.grid, fs.primitive), test::free_stream_scale(fs)));
    for (int b = 0; b < run.grid->block_count(); ++b) {
      const auto& blk = run.grid->block(b);
      for (int k = 0; k < blk.nk(); ++k)
        for (int j = 0; j < blk.nj(); ++j)
          for (int i = 0; i < blk.ni(); ++i) {
            const auto c = static_cast<std::size_t>(blk.layout().index(i, j, k));
            out.volume_change = std::max(out.volume_change, std::abs(blk.volumes()[c] / v0[b][c] - 1.0));
          }
    }
  }
  return out;
}

void expect_freestream(const std::string& name, const FreestreamResult& r, bool check_gcl_off = true) {
  // Round-off: the residual is a sum of ~10 fluxes of size |W| |u| h² and a BDF sum of
  // size |W| V/Δt, each with relative error ~1e-16, i.e. ~1e-15; 1e-12 allows for its
  // accumulation in Q over 50 steps (a GCL error would be ΔV/V ~ 1e-2, see below).
  EXPECT_TRUE(fsi::testing::report_at_most("GCL freestream " + name, "max relative R*", r.residual, 1e-12));
  EXPECT_TRUE(fsi::testing::report_at_most("GCL freestream " + name, "max relative |Q - Qinf| over 50 steps",
                                           r.deviation, 1e-12));
  // Without the GCL the error is the relative volume rate, ΔV/V per step: many orders
  // larger. (Rigid motion changes no volume, so there the GCL terms vanish identically.)
  if (check_gcl_off) {
    EXPECT_TRUE(
        fsi::testing::report_at_least("GCL off " + name, "max relative R (static volumes)", r.gcl_off, 1e-4));
  }
}

}  // namespace

TEST(DualTimeGcl, FreestreamOnARigidlyTranslatingAndRotatingGrid) {
  const NodeMap rigid = compose_motions(pitch_motion(Vec3(0.5, 0.5, 0.5), Vec3(0.3, 1.0, 0.2), 0.25, 1.0),
                                        plunge_motion(Vec3(0.2, 0.1, 1.0), 0.3, 1.0, 0.5));
  auto g = test::split_box(distorted_spec(5), 1);
  const FreestreamResult r = freestream_run(std::move(g), rigid, 50, 0.02);
  expect_freestream("rigid", r, false);
}

TEST(DualTimeGcl, FreestreamOnASinusoidallyDeformingDistortedGrid) {
  BoxSpec s = distorted_spec(6);
  s.jitter = 0.1;
  const FreestreamResult r = freestream_run(test::split_box(s, 1), bubble_deformation(0.06), 50, 0.02);
  EXPECT_GE(r.volume_change, 0.1);  // a deformation the GCL terms must see: volumes change by >= 10% (a test
                                    // that turns them off shows 2e-2)
  expect_freestream("deforming", r);
}

TEST(DualTimeGcl, FreestreamOnTwoBlocksWithADeformingInterface) {
  BoxSpec s = distorted_spec(6);
  // the interface at x = 0.5 is where the deformation is largest
  const FreestreamResult r = freestream_run(test::split_box(s, 2), bubble_deformation(0.06), 50, 0.02);
  EXPECT_GE(r.volume_change, 0.1);
  expect_freestream("two blocks", r);
}

// y' = iωy with y = ρu + iρv in one periodic cell (source S = (0, −ωρv, ωρu, 0, 0),
// no work done, R(Q) = 0 for the uniform cell): BDF2 advances y by the root g of
// (3 − 2iθ)g² − 4g + 1 = 0, θ = ωΔt = 2π/N, after the start-up transient (the second
// root, |g₂| ≈ 1/3, decays by 3⁻ᴺ in N steps).
TEST(DualTime, Bdf2AmplitudeAndPhasePerPeriodOnAnOscillatingSource) {
  std::vector<double> phase_err, amp_loss;
  for (int n_per : {25, 50, 100}) {
    BoxSpec s;
    s.ni = s.nj = s.nk = 1;
    s.periodic = {true, true, true};
    const FreeStream fs = free_stream(0.5, std::numeric_limits<double>::infinity());  // inviscid
    DualTimeOptions o;
    o.dt = 0.01;
    o.max_inner = 80;
    o.relative_tolerance = 1e-13;
    // round-off of R*/V in the energy equation: ρE/Δt ~ 700 times 1e-16 per term
    o.absolute_tolerance = 1e-11;
    FlowRun run = make_run(test::split_box(s, 1), fs, nullptr, o);
    const double omega = 2.0 * std::numbers::pi / (n_per * o.dt);
    run.solver->set_state_source([omega, &fs](const Vec3&, const Vec5& q) {
      const double rho = density(q, fs.gas);
      Vec5 src;
      src << 0.0, -omega * rho * q[kV], omega * rho * q[kU], 0.0, 0.0;
      return src;
    });
    std::vector<std::complex<double>> y;
    for (int n = 0; n <= 2 * n_per; ++n) {
      const Vec5 w = conservative_from_primitive(
          cell_q(run.solver->solution().block(0), run.grid->block(0).layout().index(0, 0, 0)), fs.gas);
      y.emplace_back(w[1], w[2]);
      if (n < 2 * n_per) {
        const StepReport rep = run.solver->advance();
        ASSERT_TRUE(rep.converged) << "step " << rep.step;
      }
    }
    const std::complex<double> ratio =
        y[static_cast<std::size_t>(2 * n_per)] / y[static_cast<std::size_t>(n_per)];
    const double theta = 2.0 * std::numbers::pi / n_per;
    const std::complex<double> i1(0.0, 1.0);
    const std::complex<double> g = (2.0 + std::sqrt(1.0 + 2.0 * i1 * theta)) / (3.0 - 2.0 * i1 * theta);
    const std::complex<double> gn = std::pow(g, n_per);
    const double amp = std::abs(ratio), amp_exact = std::abs(gn);
    const double ph = std::arg(ratio), ph_exact = std::arg(gn);  // phase error per period (exact: 0)
    // Inner tolerance 1e-13 per step over N steps and the transient 3⁻ᴺ: ≤ 1e-9 in both.
    EXPECT_NEAR(amp, amp_exact, 1e-9) << "N = " << n_per;
    EXPECT_NEAR(ph, ph_exact, 1e-9) << "N = " << n_per;
    fsi::testing::report("BDF2 oscillator N=" + std::to_string(n_per), "amplitude per period", amp, amp_exact,
                         true);
    fsi::testing::report("BDF2 oscillator N=" + std::to_string(n_per), "phase error per period (deg)",
                         ph * 180.0 / std::numbers::pi, ph_exact * 180.0 / std::numbers::pi, true);
    phase_err.push_back(-ph);
    amp_loss.push_back(1.0 - amp);
  }
  // Second order in phase (error ∝ N⁻²), amplitude loss ∝ N⁻³ (BDF2's leading error is dispersive).
  for (std::size_t m = 0; m + 1 < phase_err.size(); ++m) {
    EXPECT_NEAR(std::log2(phase_err[m] / phase_err[m + 1]), 2.0, 0.1);
    EXPECT_GE(std::log2(amp_loss[m] / amp_loss[m + 1]), 2.7);  // 2.83 for N 25 → 50, → 3 as N grows
  }
}

namespace {

// A smooth non-uniform state on the unit box (all five variables vary).
Vec5 wavy_state(const FreeStream& fs, const Vec3& x) {
  const double pi = std::numbers::pi;
  Vec5 q = fs.primitive;
  q[kP] *= 1.0 + 0.05 * std::sin(2 * pi * x.x()) * std::cos(pi * x.y());
  q[kU] += 0.2 * std::cos(pi * x.y()) * std::sin(pi * x.z());
  q[kV] += 0.1 * std::sin(pi * x.x() + 0.3);
  q[kW] += 0.15 * std::cos(pi * x.x()) * std::sin(2 * pi * x.y());
  q[kT] *= 1.0 + 0.03 * std::cos(pi * (x.x() + x.y() + x.z()));
  return q;
}

}  // namespace

// Multi-block: on a deforming grid (face speeds, refreshed gradient weights) the residual
// of a two-block split equals the single-block residual cell by cell, viscous terms at
// block edges included (edge ghosts next to the interface come from the donor).
TEST(DualTime, TwoBlockResidualEqualsOneBlockResidualOnAMovingGrid) {
  const FreeStream fs = free_stream(0.3, 50.0);
  BoxSpec s = distorted_spec(6);
  s.jitter = 0.1;
  DualTimeOptions o;
  o.dt = 0.05;
  std::vector<FlowRun> runs;
  std::vector<FlowField> r;
  for (int blocks : {1, 2}) {
    auto g = test::split_box(s, blocks);
    FlowField q0(*g, fs.primitive);
    q0.set_from_function(*g, [&](const Vec3& x) { return wavy_state(fs, x); });
    runs.push_back(make_run(std::move(g), fs, &q0, o));
    auto& run = runs.back();
    run.solver->set_trial_grid(bubble_deformation(0.06));
    FlowField q = run.solver->trial(), rr = q;
    run.solver->unsteady_residual(q, rr);
    r.push_back(rr);
  }
  const auto& g1 = *runs[0].grid;
  const auto& g2 = *runs[1].grid;
  double worst = 0.0, size = 0.0;
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const Vec5 a = cell_q(r[0].block(0), g1.block(0).layout().index(i, j, k));
        const int b = i / 3;
        const Vec5 c = cell_q(r[1].block(b), g2.block(b).layout().index(i - 3 * b, j, k));
        worst = std::max(worst, (a - c).cwiseAbs().maxCoeff());
        size = std::max(size, a.cwiseAbs().maxCoeff());
      }
  // Round-off of sums of O(10) face fluxes of the size of the largest residual entry.
  EXPECT_TRUE(fsi::testing::report_at_most("two-block vs one-block residual (moving, viscous)",
                                           "max |difference| / max |R*|", worst / size, 1e-12));
}

// Galilean consistency: flow Q on a grid translating with V equals, in the moving frame,
// the flow with the free stream u∞ − V on the fixed grid (without preconditioning the
// scheme is frame-invariant: fluxes relative to the faces, dissipation from relative
// eigenvalues, Γ and ∂W/∂Q transform together). Periodic box: no boundary conditions.
TEST(DualTime, TranslatingGridEqualsFixedGridWithRelativeFreeStream) {
  const Vec3 v(0.4, -0.3, 0.0);
  BoxSpec s;
  s.ni = s.nj = 8;
  s.nk = 1;
  s.lx = s.ly = 2.0;
  s.lz = 0.25;
  s.origin = Vec3(-1, -1, 0);
  s.distortion = 0.05;
  s.periodic = {true, true, true};
  DualTimeOptions o;
  o.dt = 0.05;
  o.max_inner = 60;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  std::vector<FlowField> results;
  for (bool moving : {true, false}) {
    FreeStream fs = free_stream(0.5, 200.0);
    fs.velocity = Vec3(1.0, 0.2, 0.0);
    if (!moving) fs.velocity -= v;
    fs.primitive.segment<3>(kU) = fs.velocity;
    test::IsentropicVortex vortex{fs, 0.5};
    vortex.lx = vortex.ly = 2.0;
    auto g = test::split_box(s, 1);
    FlowField q0(*g, fs.primitive);
    q0.set_from_function(*g, [&](const Vec3& x) { return vortex(x, 0.0); });
    FlowRun run = make_run(std::move(g), fs, &q0, o);
    const NodeMap map = translation_motion(v);
    for (int n = 0; n < 6; ++n) ASSERT_TRUE(run.solver->advance(moving ? &map : nullptr).converged);
    FlowField q = run.solver->solution();
    if (!moving)  // fixed-grid velocities into the frame of the moving grid's observer
      for (auto& f : q.blocks())
        for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(f.layout().size()); ++c)
          cell_q(f, c).segment<3>(kU) += v;
    results.push_back(q);
    if (results.size() == 2) {
      FreeStream ref = free_stream(0.5, 200.0);
      const double d = test::max_difference(*run.grid, results[0], results[1], test::free_stream_scale(ref));
      // inner tolerance 1e-10 relative on R*: the states agree to ~1e-10 (measured ~1e-14: the
      // ADI path is frame-invariant too)
      EXPECT_TRUE(fsi::testing::report_at_most("translating grid vs relative free stream",
                                               "max relative |dQ|", d, 1e-9));
    }
  }
}

static void redo_and_restart(bool extrapolated) {
  const FreeStream fs = free_stream(0.3, 100.0);
  BoxSpec s = distorted_spec(4);
  DualTimeOptions o;
  o.dt = 0.05;
  o.max_inner = 10;
  o.extrapolated_start = extrapolated;
  const auto init = [&](const MultiblockGrid& g) {
    FlowField q(g, fs.primitive);
    q.set_from_function(g, [&](const Vec3& x) { return wavy_state(fs, x); });
    return q;
  };
  const NodeMap a = bubble_deformation(0.05), b = bubble_deformation(-0.03);
  auto g1 = test::split_box(s, 1);
  const FlowField q1 = init(*g1);
  FlowRun direct = make_run(std::move(g1), fs, &q1, o);
  auto g2 = test::split_box(s, 1);
  const FlowField q2 = init(*g2);
  FlowRun redo = make_run(std::move(g2), fs, &q2, o);
  for (int n = 0; n < 3; ++n) {
    direct.solver->set_trial_grid(b);
    direct.solver->iterate();
    direct.solver->commit();
    // the coupling's path: a first guess of the grid, then the corrected one
    redo.solver->set_trial_grid(a);
    const StepReport guess = redo.solver->iterate();
    // the step's first call extrapolates (from the second step on): it starts elsewhere
    // than Qⁿ, whose residual stays the reference
    EXPECT_EQ(guess.start == guess.first, !extrapolated || n == 0) << "step " << n + 1;
    const StepReport again = redo.solver->iterate();  // the same trial: from its iterate
    EXPECT_EQ(again.start, again.first);
    redo.solver->set_trial_grid(b);
    redo.solver->restart_trial();
    redo.solver->iterate();
    redo.solver->commit();
  }
  const Vec5 sc = test::free_stream_scale(fs);
  // bit for bit: the committed levels were not touched by the discarded trial
  EXPECT_EQ(test::max_difference(*direct.grid, direct.solver->solution(), redo.solver->solution(), sc), 0.0);
  EXPECT_EQ(test::max_difference(*direct.grid, direct.solver->previous(), redo.solver->previous(), sc), 0.0);
  // restart: a new solver restored from the state continues identically
  const DualTimeState st = direct.solver->state();
  for (int n = 0; n < 2; ++n) direct.solver->advance(&b);
  auto g3 = test::split_box(s, 1);
  const FlowField q3 = init(*g3);
  FlowRun restarted = make_run(std::move(g3), fs, &q3, o);
  restarted.solver->restore(st);
  for (int n = 0; n < 2; ++n) restarted.solver->advance(&b);
  EXPECT_EQ(restarted.solver->step(), 5);
  EXPECT_EQ(test::max_difference(*direct.grid, direct.solver->solution(), restarted.solver->solution(), sc),
            0.0);
}

// With extrapolated_start too: restart_trial() makes the redo extrapolate again from
// the committed levels (bit for bit as the direct path), and a second iterate() on the
// same trial continues from its iterate (no second extrapolation: start = first).
TEST(DualTime, RedoOfAStepAndRestartReproduceTheCommittedPath) {
  for (bool extrapolated : {false, true}) {
    SCOPED_TRACE(extrapolated ? "extrapolated start" : "start from Q^n");
    redo_and_restart(extrapolated);
  }
}

TEST(DualTime, UnconvergedStepIsReportedNotSilentlyAccepted) {
  const FreeStream fs = free_stream(0.3, 100.0);
  DualTimeOptions o;
  o.dt = 0.05;
  o.max_inner = 1;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 0.0;
  auto g = test::split_box(distorted_spec(4), 1);
  FlowField q0(*g, fs.primitive);
  q0.set_from_function(*g, [&](const Vec3& x) { return wavy_state(fs, x); });
  FlowRun run = make_run(std::move(g), fs, &q0, o);
  const StepReport rep = run.solver->iterate();
  EXPECT_FALSE(rep.converged);
  EXPECT_EQ(rep.inner_iterations, 1);
  EXPECT_GT(rep.drop(), 1e-12);  // how far it got
  o.fail_on_unconverged = true;
  auto g2 = test::split_box(distorted_spec(4), 1);
  FlowRun strict = make_run(std::move(g2), fs, &q0, o);
  try {
    strict.solver->iterate();
    FAIL() << "no error";
  } catch (const fsi::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not converged after 1 inner iterations"), std::string::npos)
        << e.what();
  }
}

// relative_to_step_start: a redo of a step (a coupling sub-iteration) measures its drop
// from the step's first residual. Redone on the same grid from its own converged
// state, the step is then converged at once; measured from the redo's own (already
// small) start it needs further inner iterations. With min_inner = 1 the redo does
// exactly one update, and that update lowers the residual (the fluid responds to a
// sub-iteration even when the step-start criterion alone would accept it unchanged).
TEST(DualTime, RelativeCriterionAgainstTheStepStartAcceptsAConvergedRedo) {
  const FreeStream fs = free_stream(0.3, 100.0);
  const NodeMap b = bubble_deformation(0.05);
  const auto redo = [&](bool step_start, int min_inner) {
    DualTimeOptions o;
    o.dt = 0.05;
    o.max_inner = 40;
    o.min_inner = min_inner;
    o.relative_tolerance = 1e-3;
    o.absolute_tolerance = 0.0;
    o.rounding_floor = 0.0;
    o.relative_to_step_start = step_start;
    auto g = test::split_box(distorted_spec(4), 1);
    FlowField q0(*g, fs.primitive);
    q0.set_from_function(*g, [&](const Vec3& x) { return wavy_state(fs, x); });
    FlowRun run = make_run(std::move(g), fs, &q0, o);
    run.solver->set_trial_grid(b);
    EXPECT_TRUE(run.solver->iterate().converged);
    run.solver->set_trial_grid(b);  // the same grid again: the trial is already converged
    const StepReport r = run.solver->iterate();
    EXPECT_TRUE(r.converged);
    return r;
  };
  EXPECT_EQ(redo(true, 0).inner_iterations, 0);
  EXPECT_GT(redo(false, 0).inner_iterations, 0);
  const StepReport once = redo(true, 1);
  EXPECT_EQ(once.inner_iterations, 1);
  // One ADI iteration at CFL 20 reduces every equation's residual (it reduced them
  // by 1e-3 within the first call); a factor 0.9 is far from that contraction.
  for (int e = 0; e < 5; ++e) EXPECT_LT(once.last[e], 0.9 * once.first[e]) << "equation " << e;
}

TEST(DualTime, BadInputIsNamed) {
  const FreeStream fs = free_stream(0.3, 100.0);
  const auto expect_input_error = [&](DualTimeOptions o, const std::string& key) {
    try {
      make_run(test::split_box(distorted_spec(2), 1), fs, nullptr, o);
      FAIL() << "no error for " << key;
    } catch (const fsi::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  DualTimeOptions o;
  o.dt = 0.0;
  expect_input_error(o, "dt = 0");
  o.dt = -0.1;
  expect_input_error(o, "dt = -0.1");
  o.dt = 0.1;
  o.max_inner = 0;
  expect_input_error(o, "max_inner = 0");
  o.max_inner = 5;
  o.min_inner = 6;
  expect_input_error(o, "min_inner = 6");
  o.min_inner = -1;
  expect_input_error(o, "min_inner = -1");
  o.min_inner = 0;
  o.relative_tolerance = 1.5;
  expect_input_error(o, "relative_tolerance");
  // a motion that inverts a cell: named block, cell and step; the solver keeps its state
  o = DualTimeOptions{};
  o.dt = 0.1;
  FlowRun run = make_run(test::split_box(distorted_spec(4), 2), fs, nullptr, o);
  run.solver->advance();
  const NodeMap squash = [](const Vec3& x, double) {
    return Vec3(x.x() > 0.6 ? 1.2 - x.x() : x.x(), x.y(), x.z());
  };
  try {
    run.solver->set_trial_grid(squash);
    FAIL() << "no error";
  } catch (const fsi::NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("block 'box1'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cell ("), std::string::npos) << msg;
  }
  EXPECT_TRUE(run.solver->iterate().converged);  // still usable on the grid at rest
}
