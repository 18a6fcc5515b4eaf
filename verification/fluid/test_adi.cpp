// AF-ADI (Beam & Warming 1978; Pulliam & Chaussee 1981): one ADI step equals the
// exact solution of the factored operator (D + L_i) D⁻¹ (D + L_j) D⁻¹ (D + L_k),
// assembled here explicitly as dense matrices on a tiny grid from the documented
// pieces (first-order Roe Jacobians, the thin-layer viscous diagonal, boundary ghost
// Jacobians folded into the diagonal, D = VΓ/Δτ + a V/Δt ∂W/∂Q), on a moving grid
// (face speeds); and the assembled unfactored operator Σ_d L_d against finite
// differences of the first-order residual at a uniform state (where it is exact).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "fluid/adi.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/local_time_step.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;
using fsi::MatX;
using fsi::Vec3;
using fsi::VecX;

namespace {

struct Tiny {
  MultiblockGrid grid;
  FreeStream fs;
};

Tiny tiny(double reynolds) {
  BoxSpec b;
  b.ni = 3;
  b.nj = 2;
  b.nk = 2;
  b.distortion = 0.05;
  b.jitter = 0.1;
  FlowConditions fc;
  fc.mach = 0.3;
  fc.reynolds = reynolds;
  fc.angle_of_attack_deg = 15.0;
  fc.sideslip_deg = 5.0;
  return Tiny{cartesian_box(b), make_free_stream(fc)};
}

int unknown(const BlockLayout& lay, int i, int j, int k) {
  return 5 * (i + lay.ni() * (j + lay.nj() * k));
}

// Patch index of the boundary cell face (block 0) on face f at cell (i, j, k), or −1.
int patch_at(const MultiblockGrid& g, Face f, const std::array<int, 3>& ijk) {
  const auto t = tangential_directions(f);
  for (int p = 0; p < static_cast<int>(g.patches().size()); ++p) {
    const auto& pt = g.patches()[static_cast<std::size_t>(p)];
    if (pt.face != f) continue;
    const int a = ijk[static_cast<std::size_t>(t[0])], b = ijk[static_cast<std::size_t>(t[1])];
    if (a >= pt.range.lo[0] && a < pt.range.hi[0] && b >= pt.range.lo[1] && b < pt.range.hi[1]) return p;
  }
  return -1;
}

// Dense D and L_d (d = 0, 1, 2) of block 0.
struct Operators {
  MatX d;
  std::array<MatX, 3> l;
};

Operators assemble(const Residual& res, const BoundaryConditions& bcs, const FlowField& q,
                   const std::vector<Field>& dtau, double time_coefficient) {
  const auto& blk = res.grid().block(0);
  const auto& lay = blk.layout();
  const auto& gas = res.gas();
  const int n = 5 * static_cast<int>(lay.cell_count());
  Operators op;
  op.d = MatX::Zero(n, n);
  for (auto& m : op.l) m = MatX::Zero(n, n);
  const Field& ur = res.reference_velocity()[0];
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i) {
        const auto c = lay.index(i, j, k);
        const double v = blk.volume(i, j, k);
        const Vec5 qc = cell_q(q.block(0), c);
        op.d.block<5, 5>(unknown(lay, i, j, k), unknown(lay, i, j, k)) =
            v / dtau[0].cell(c)[0] * preconditioning_matrix(qc, ur.cell(c)[0], gas) +
            time_coefficient * v * conservative_jacobian(qc, gas);
      }
  const double mu43 = 4.0 / 3.0 * gas.viscosity, kc = gas.conductivity();
  for (int d = 0; d < 3; ++d) {
    const auto s = lay.stride(d);
    std::array<int, 3> hi = lay.counts();
    hi[static_cast<std::size_t>(d)] += 1;
    for (int k = 0; k < hi[2]; ++k)
      for (int j = 0; j < hi[1]; ++j)
        for (int i = 0; i < hi[0]; ++i) {
          const auto c = lay.index(i, j, k);  // face between c − s and c
          const Vec3& area = blk.face_vectors(d)[static_cast<std::size_t>(c)];
          RoeJacobians jac = roe_flux_jacobians(cell_q(q.block(0), c - s), cell_q(q.block(0), c), area,
                                                res.face_reference_velocity(0, c - s, c), gas,
                                                res.options().roe, res.face_speed(0, d, c));
          if (res.viscous()) {
            const double g = area.squaredNorm() / (0.5 * (blk.volumes()[static_cast<std::size_t>(c - s)] +
                                                          blk.volumes()[static_cast<std::size_t>(c)]));
            Vec5 dv;
            dv << 0.0, mu43 * g, mu43 * g, mu43 * g, kc * g;
            jac.left.diagonal() += dv;
            jac.right.diagonal() -= dv;
          }
          std::array<int, 3> lo{i, j, k};
          lo[static_cast<std::size_t>(d)] -= 1;
          const std::array<int, 3> up{i, j, k};
          const bool has_lo = lo[static_cast<std::size_t>(d)] >= 0;
          const bool has_up = up[static_cast<std::size_t>(d)] < lay.n(d);
          auto& l = op.l[static_cast<std::size_t>(d)];
          if (has_lo && has_up) {  // R_lo += F, R_up −= F
            const int a = unknown(lay, lo[0], lo[1], lo[2]), b = unknown(lay, up[0], up[1], up[2]);
            l.block<5, 5>(a, a) += jac.left;
            l.block<5, 5>(a, b) += jac.right;
            l.block<5, 5>(b, a) -= jac.left;
            l.block<5, 5>(b, b) -= jac.right;
          } else if (has_up) {  // low boundary: ghost on the left, Q_g = B Q_up
            const int b = unknown(lay, up[0], up[1], up[2]);
            const int p = patch_at(res.grid(), make_face(d, false), up);
            const Mat5 bj =
                bcs.ghost_jacobian(p, cell_q(q.block(0), c), -area.normalized(), -res.face_speed(0, d, c));
            l.block<5, 5>(b, b) -= jac.left * bj + jac.right;
          } else {  // high boundary: ghost on the right
            const int a = unknown(lay, lo[0], lo[1], lo[2]);
            const int p = patch_at(res.grid(), make_face(d, true), lo);
            const Mat5 bj =
                bcs.ghost_jacobian(p, cell_q(q.block(0), c - s), area.normalized(), res.face_speed(0, d, c));
            l.block<5, 5>(a, a) += jac.left + jac.right * bj;
          }
        }
  }
  return op;
}

VecX gather(const MultiblockGrid& g, const FlowField& f) {
  const auto& blk = g.block(0);
  VecX x(5 * static_cast<int>(blk.layout().cell_count()));
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i)
        x.segment<5>(unknown(blk.layout(), i, j, k)) = cell_q(f.block(0), blk.layout().index(i, j, k));
  return x;
}

Vec5 wavy(const FreeStream& fs, const Vec3& x) {
  Vec5 q = fs.primitive;
  q[kP] *= 1.0 + 0.05 * std::sin(3.0 * x.x() + x.y());
  q[kU] += 0.2 * std::cos(2.0 * x.y() - x.z());
  q[kV] -= 0.1 * std::sin(2.0 * x.z());
  q[kW] += 0.1 * std::cos(x.x() + 2.0 * x.y());
  q[kT] *= 1.0 + 0.04 * std::cos(x.x() - x.z());
  return q;
}

// Random face speeds (a moving grid) on every face slot.
std::vector<std::array<std::vector<double>, 3>> random_speeds(const MultiblockGrid& g, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> r(-0.3, 0.3);
  std::vector<std::array<std::vector<double>, 3>> out(1);
  for (auto& v : out[0]) {
    v.resize(g.block(0).layout().size());
    for (auto& x : v) x = r(gen);
  }
  return out;
}

// The boundary conditions see the same moving faces: v_f = w_f S/|S| on every patch face.
void set_patch_velocities(const MultiblockGrid& g, const Residual& res, BoundaryConditions& bcs) {
  const auto& blk = g.block(0);
  for (int p = 0; p < static_cast<int>(g.patches().size()); ++p) {
    const auto& pt = g.patches()[static_cast<std::size_t>(p)];
    const int d = face_direction(pt.face), normal = face_is_max(pt.face) ? blk.layout().n(d) : 0;
    std::vector<Vec3> v;
    for (int t1 = pt.range.lo[1]; t1 < pt.range.hi[1]; ++t1)
      for (int t0 = pt.range.lo[0]; t0 < pt.range.hi[0]; ++t0) {
        const auto c = blk.layout().index(MultiblockGrid::face_ijk(pt.face, normal, t0, t1));
        v.push_back(res.face_speed(0, d, c) * blk.face_vectors(d)[static_cast<std::size_t>(c)].normalized());
      }
    bcs.set_face_velocities(g, p, v);
  }
}

}  // namespace

TEST(Adi, OneStepSolvesTheFactoredOperatorExactly) {
  for (double time_coefficient : {0.0, 1.5 / 0.05}) {  // steady, and dual time with Δt = 0.05 (BDF2)
    Tiny t = tiny(50.0);
    SpatialOptions so;
    BoundaryConditions bcs(t.grid, t.fs);
    Residual res(t.grid, t.fs.gas, so);
    res.set_face_speeds(random_speeds(t.grid, 3));
    set_patch_velocities(t.grid, res, bcs);
    FlowField q(t.grid, t.fs.primitive);
    q.set_from_function(t.grid, [&](const Vec3& x) { return wavy(t.fs, x); });
    bcs.apply(t.grid, q);
    FlowField r = q;
    res.evaluate(q, r);  // also the reference velocities used by the operator
    std::vector<Field> dtau;
    local_time_steps(res, q, 5.0, dtau);
    // a small right-hand side keeps the positivity safeguard inactive
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& f : r.blocks())
      for (auto& x : f.values()) x = 1e-4 * u(gen);
    const Operators op = assemble(res, bcs, q, dtau, time_coefficient);
    const MatX dinv = op.d.inverse();
    const MatX factored = (op.d + op.l[0]) * dinv * (op.d + op.l[1]) * dinv * (op.d + op.l[2]);
    const VecX expected = factored.fullPivLu().solve(-gather(t.grid, r));
    FlowField q1 = q;
    AdiSolver adi(res, bcs);
    adi.step(q1, r, dtau, time_coefficient);
    const VecX got = gather(t.grid, q1) - gather(t.grid, q);
    const double err = (got - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
    // dense LU of a 60×60 system with condition ~1e3 and the cancellation in q1 − q (|q| ~ p∞
    // ≈ 8, |ΔQ| ~ 1e-4): ~1e-16 · 8/1e-4 ≈ 1e-11
    EXPECT_TRUE(
        fsi::testing::report_at_most("ADI step vs exact factored solve", "max relative error", err, 1e-9))
        << "time coefficient " << time_coefficient;
    // Factored once, applied twice (the Newton-Krylov preconditioner): the same map with
    // no cancellation against q (dense LU of condition ~1e3: ~1e-13), and the second
    // application of the same r repeats the first bit for bit.
    AdiSolver frozen(res, bcs);
    frozen.factor(q, dtau, time_coefficient, 0.0);
    FlowField dq = q, dq2 = q;
    frozen.apply_factored(r, dq);
    frozen.apply_factored(r, dq2);
    const VecX got_f = gather(t.grid, dq);
    const double err_f = (got_f - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
    EXPECT_TRUE(fsi::testing::report_at_most("factored ADI apply vs exact factored solve",
                                             "max relative error", err_f, 1e-11))
        << "time coefficient " << time_coefficient;
    EXPECT_TRUE(got_f == gather(t.grid, dq2));
    frozen.release_factors();
    EXPECT_THROW(frozen.apply_factored(r, dq), fsi::InputError);
  }
}

TEST(Adi, UnfactoredOperatorMatchesFiniteDifferencesOfTheResidual) {
  // Inviscid with first-order reconstruction, at a uniform state: there the first-order
  // Roe Jacobians (dissipation frozen at q̂; its derivative multiplies ΔQ̃ = 0) and the
  // far-field ghost Jacobian are the exact linearisation of R.
  Tiny t = tiny(std::numeric_limits<double>::infinity());
  SpatialOptions so;
  so.muscl.limiter = Limiter::first_order;
  BoundaryConditions bcs(t.grid, t.fs);
  Residual res(t.grid, t.fs.gas, so);
  res.set_face_speeds(random_speeds(t.grid, 9));
  set_patch_velocities(t.grid, res, bcs);
  FlowField q(t.grid, t.fs.primitive);
  bcs.apply(t.grid, q);
  FlowField r = q;
  res.evaluate(q, r);
  std::vector<Field> dtau;
  local_time_steps(res, q, 1.0, dtau);
  const Operators op = assemble(res, bcs, q, dtau, 0.0);
  const MatX l = op.l[0] + op.l[1] + op.l[2];
  const auto& lay = t.grid.block(0).layout();
  const int n = static_cast<int>(l.rows());
  MatX fd(n, n);
  const Vec5 scale(t.fs.pressure, 1.0, 1.0, 1.0, 1.0);
  for (int col = 0; col < n; ++col) {
    const int cell = col / 5, var = col % 5;
    const int i = cell % lay.ni(), j = (cell / lay.ni()) % lay.nj(), k = cell / (lay.ni() * lay.nj());
    const double h = 1e-5 * scale[var];
    VecX rp, rm;
    for (double sgn : {1.0, -1.0}) {
      FlowField qp = q, rr = q;
      qp.block(0)(i, j, k, var) += sgn * h;
      bcs.apply(t.grid, qp);
      res.evaluate(qp, rr);
      (sgn > 0 ? rp : rm) = gather(t.grid, rr);
    }
    fd.col(col) = (rp - rm) / (2.0 * h);
  }
  double err = 0.0;
  for (int row = 0; row < n; ++row)
    err = std::max(err, (l.row(row) - fd.row(row)).cwiseAbs().maxCoeff() / fd.row(row).cwiseAbs().maxCoeff());
  // central differences: O(h²) truncation ~1e-10 and round-off ~1e-16 |R|/h ~ 1e-11; but
  // |λ| has a kink where V = u·n − w_f ≈ 0 on a face (random face speeds), and a central
  // difference across it errs by O(h/|V|): measured 7e-7
  EXPECT_TRUE(fsi::testing::report_at_most("ADI operator vs FD of R (uniform, moving faces)",
                                           "max row-relative error", err, 1e-5));
}
