// ExplicitRk: the Jameson-Schmidt-Turkel (1981) multistage scheme with
// α_m = 1/(s − m + 1) applied to a linear system dQ/dτ = −L Q advances Q by the
// truncated Taylor series of exp(−L Δτ):
//   Q_new = P_s(−L) Q,  P_s(z) = Σ_{k=0..s} z^k / k!
// (its stability polynomial; order s for linear problems). Checked on the
// linearisation of the preconditioned Euler residual about a uniform stream in a
// straight channel (an exact steady state: R(Q∞) = 0): a perturbation δ of size
// ε moves as P_s(−L) δ + O(ε²), where L δ is measured independently by one
// forward-Euler stage. So the s-stage step must match Σ (−L)^k δ / k! built from
// repeated single stages, for s = 1..4, up to the O(ε) nonlinearity.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/explicit_rk.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/residual.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;

namespace {

struct Channel {
  FreeStream fs;
  MultiblockGrid grid;
  BoundaryConditions bcs;
  Residual res;
  std::vector<Field> dt;
  Channel(const FreeStream& f, MultiblockGrid g)
      : fs(f), grid(std::move(g)), bcs(grid, fs), res(grid, fs.gas, SpatialOptions{}) {}
};

FreeStream stream() {
  FlowConditions fc;
  fc.mach = 0.3;                                          // preconditioning matrix far from the identity
  fc.reynolds = std::numeric_limits<double>::infinity();  // inviscid: slip walls
  return make_free_stream(fc);
}

MultiblockGrid channel() {
  BumpChannelSpec b;
  b.bump_height = 0.0;  // straight channel: the uniform stream satisfies every boundary exactly
  b.ni = 12;
  b.nj = 6;
  return bump_channel(b);
}

// x ← a x + c y over the real cells.
void axpby(double a, FlowField& x, double c, const FlowField& y, const MultiblockGrid& g) {
  for (int b = 0; b < g.block_count(); ++b) {
    const auto& blk = g.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i) {
          const auto cidx = blk.layout().index(i, j, k);
          cell_q(x.block(b), cidx) = a * cell_q(x.block(b), cidx) + c * cell_q(y.block(b), cidx);
        }
  }
}

double max_abs(const FlowField& x, const MultiblockGrid& g) {
  double m = 0;
  for (int b = 0; b < g.block_count(); ++b) {
    const auto& blk = g.block(b);
    for (int k = 0; k < blk.nk(); ++k)
      for (int j = 0; j < blk.nj(); ++j)
        for (int i = 0; i < blk.ni(); ++i)
          m = std::max(m, cell_q(x.block(b), blk.layout().index(i, j, k)).cwiseAbs().maxCoeff());
  }
  return m;
}

// Q∞ + δ, one s-stage step, minus Q∞ (the moved perturbation).
FlowField step_perturbation(Channel& s, const FlowField& delta, int stages) {
  FlowField q(s.grid, s.fs.primitive), r(s.grid, Vec5::Zero());
  axpby(1.0, q, 1.0, delta, s.grid);
  ExplicitRk rk(s.res, s.bcs, stages);
  s.bcs.apply(s.grid, q);
  s.res.evaluate(q, r);
  rk.step(q, r, s.dt);
  axpby(1.0, q, -1.0, FlowField(s.grid, s.fs.primitive), s.grid);
  return q;
}

// L v (one forward-Euler stage: v − step₁(v)), evaluated on v scaled to size eps so
// that the linearisation holds, and scaled back.
FlowField apply_l(Channel& s, const FlowField& v, double eps) {
  const double n = max_abs(v, s.grid);
  FlowField w = v;
  axpby(eps / n, w, 0.0, v, s.grid);
  FlowField lw = step_perturbation(s, w, 1);
  axpby(-1.0, lw, 1.0, w, s.grid);  // w − step₁(w)
  axpby(n / eps, lw, 0.0, w, s.grid);
  return lw;
}

}  // namespace

TEST(ExplicitRk, StagesGiveTheTaylorStabilityPolynomialOnALinearisedSystem) {
  Channel s(stream(), channel());
  const FlowField qinf(s.grid, s.fs.primitive);
  s.res.update_reference_velocity(qinf);
  // Pseudo-time step 0.2: |L δ| / |δ| = z ≈ 1.3 for this perturbation (measured), so every
  // Taylor term up to z^5/5! stands out of the linearisation error. The identity holds for
  // one step at any z, stable or not.
  for (const auto& blk : s.grid.blocks()) s.dt.push_back(blk.make_field(1, 0.2));
  {
    // The uniform stream is steady: R(Q∞) vanishes to round-off (flux ~ ρU² A ~ 0.1).
    FlowField q = qinf, r(s.grid, Vec5::Zero());
    s.bcs.apply(s.grid, q);
    s.res.evaluate(q, r);
    EXPECT_TRUE(fsi::testing::report_at_most("explicit RK: R(Q∞) in a straight channel", "max |R|",
                                             max_abs(r, s.grid), 1e-13));
  }
  // A smooth perturbation of all five variables, of relative size eps.
  const double eps = 1e-7;
  FlowField delta(s.grid, Vec5::Zero());
  delta.set_from_function(s.grid, [&](const fsi::Vec3& x) {
    const double a = std::sin(2.1 * x[0] + 0.3) * std::cos(2.9 * x[1]);
    Vec5 d;
    d << s.fs.pressure * a, 0.7 * a, -0.4 * std::cos(1.3 * x[0]), 0.0, 0.5 * std::sin(3.0 * x[1] + x[0]);
    return Vec5(eps * d);  // a Vec5, not an expression that refers to the local d
  });
  // Powers (−L)^k δ / k!.
  std::vector<FlowField> term{delta};
  for (int k = 1; k <= 4; ++k) {
    FlowField t = apply_l(s, term.back(), eps);
    axpby(-1.0 / k, t, 0.0, t, s.grid);
    term.push_back(t);
  }
  // The operator is not trivial on this perturbation: |L δ| / |δ| is of order the CFL number.
  const double z = max_abs(term[1], s.grid) / max_abs(delta, s.grid);
  EXPECT_GT(z, 0.1);
  for (int stages = 1; stages <= 4; ++stages) {
    const FlowField got = step_perturbation(s, delta, stages);
    FlowField want(s.grid, Vec5::Zero());
    for (int k = 0; k <= stages; ++k) axpby(1.0, want, 1.0, term[static_cast<std::size_t>(k)], s.grid);
    FlowField diff = got;
    axpby(1.0, diff, -1.0, want, s.grid);
    // The last term kept is z^s/s! of δ; the first one dropped (z^(s+1)/(s+1)!) must be visible
    // against the tolerance, so the check tells the stage coefficients apart.
    const double err = max_abs(diff, s.grid) / max_abs(delta, s.grid);
    const double dropped = [&] {
      FlowField t = apply_l(s, term[static_cast<std::size_t>(stages)], eps);
      return max_abs(t, s.grid) / (stages + 1) / max_abs(delta, s.grid);
    }();
    // 20 ε: the linearisation error is O(ε) relative (the fluxes' O(1) curvature; measured
    // 0.7 ε for one stage and 2.2 ε for 2..4); round-off, 1e-16/ε = 1e-9, is far below.
    const double tol = 20 * eps;
    EXPECT_TRUE(fsi::testing::report_at_most(fmt::format("explicit RK, {} stages", stages),
                                             "|step − P_s(−L) δ| / |δ|", err, tol));
    EXPECT_GT(dropped, 100 * tol) << "the next Taylor term is too small to tell the polynomials apart";
  }
}

TEST(ExplicitRk, StageCountOutsideOneToSixIsAnInputError) {
  Channel s(stream(), channel());
  EXPECT_THROW(ExplicitRk(s.res, s.bcs, 0), fsi::InputError);
  EXPECT_THROW(ExplicitRk(s.res, s.bcs, 7), fsi::InputError);
  EXPECT_NO_THROW(ExplicitRk(s.res, s.bcs, 6));
}
