// Diagonalised AF-ADI (Pulliam & Chaussee 1981 with the Weiss-Smith eigenvectors,
// diagonal_adi.hpp), against answers it does not produce:
//  - the combined pseudo-time term s Γ(U_e) against the matrix sum VΓ(U_τ)/Δτ + aV ∂W/∂Q;
//  - the closed-form Γ⁻¹ against Γ itself (backward error);
//  - the characteristic transforms: inverse of each other, T Λ T⁻¹ = Γ_e⁻¹A_n with A_n the
//    flux Jacobian of gas.hpp, eigenvalues equal to preconditioned_eigensystem's;
//  - one line's implied operator Γ_e T (s + δΛ) T⁻¹ against the block operator of adi.hpp
//    (Roe face Jacobians): equal for a uniform state, different at first order in the
//    state's variation along the line (the Pulliam-Chaussee approximation), rate asserted;
//  - the applied factors (AdiSolver with AdiForm::diagonal) against the composition of the
//    documented pieces, assembled densely on a tiny distorted moving grid;
//  - solve_steady with the diagonal form converges to the block form's steady state.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "fluid/adi.hpp"
#include "fluid/diagonal_adi.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/local_time_step.hpp"
#include "fluid/preconditioner.hpp"
#include "fluid/roe.hpp"
#include "fluid/steady_solver.hpp"
#include "support/report.hpp"

using namespace fsi::fluid;
using fsi::MatX;
using fsi::Vec3;
using fsi::VecX;
using fsi::testing::report_at_least;
using fsi::testing::report_at_most;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

IdealGas gas() {
  IdealGas g;
  g.viscosity = 0.01;
  return g;
}

// A state with Mach number m (c² = γRT, R = 1) and a flow direction off the axes.
Vec5 state(double mach) {
  Vec5 q;
  const double t = 2.5, c = std::sqrt(1.4 * t);
  const Vec3 dir = Vec3(0.8, -0.5, 0.33).normalized();
  q << 0.9, mach * c * dir, t;
  return q;
}

// T⁻¹ (6×5) and T (5×6) as matrices, column by column from the transforms.
MatX left_matrix(const CharacteristicBasis& b, const IdealGas& g) {
  MatX m(6, 5);
  for (int j = 0; j < 5; ++j) m.col(j) = to_characteristic(b, Vec5::Unit(j), g);
  return m;
}
MatX right_matrix(const CharacteristicBasis& b, const IdealGas& g) {
  MatX m(5, 6);
  for (int j = 0; j < 6; ++j) m.col(j) = from_characteristic(b, Vec6::Unit(j), g);
  return m;
}
// diag of a scalar coefficient per group over the six characteristic unknowns
MatX group_diagonal(const std::array<double, 3>& v) {
  MatX m = MatX::Zero(6, 6);
  for (int e = 0; e < 6; ++e)
    m(e, e) = v[static_cast<std::size_t>(kCharacteristicGroup[static_cast<std::size_t>(e)])];
  return m;
}

}  // namespace

TEST(DiagonalAdi, CombinedPseudoTimeTermIsOneScaledPreconditioningMatrix) {
  const IdealGas g = gas();
  for (double mach : {0.001, 0.05, 0.5})
    for (double a : {0.0, 30.0, 3000.0}) {  // steady; dual time Δt = 0.05 and 5e-4 (BDF2 a₂ = 1.5)
      const Vec5 q = state(mach);
      const double c = sound_speed(q, g), ut = std::max(1.5 * velocity(q).norm(), 1e-3 * c);
      const double v = 0.37, dtau = 0.02;
      const auto term = combined_pseudo_time_term(q, v, dtau, a, ut, g);
      const Mat5 expected = v / dtau * preconditioning_matrix(q, ut, g) + a * v * conservative_jacobian(q, g);
      const Mat5 got = term.scale * preconditioning_matrix(q, term.reference_velocity, g);
      const double err = (got - expected).norm() / expected.norm();
      // a handful of roundings in Θ_e and in each entry: 50 ε
      EXPECT_TRUE(report_at_most("diagonal ADI: s Gamma(U_e) vs V Gamma/dtau + aV dW/dQ", "relative error",
                                 err, 50 * kEps))
          << "M " << mach << " a " << a;
      EXPECT_GE(term.reference_velocity, ut * (1 - 1e-14));  // U_e between U_τ and c
      EXPECT_LE(term.reference_velocity, c * (1 + 1e-14));
      if (a == 0.0) {
        EXPECT_NEAR(term.reference_velocity, ut, 1e-13 * ut);
      }
    }
  EXPECT_THROW(combined_pseudo_time_term(state(0.1), 1.0, 0.0, 0.0, 0.1, g), fsi::NumericalError);
  EXPECT_THROW(combined_pseudo_time_term(state(0.1), 1.0, 0.1, -1.0, 0.1, g), fsi::NumericalError);
}

TEST(DiagonalAdi, ClosedFormInverseOfGammaHasRoundOffBackwardError) {
  const IdealGas g = gas();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double mach : {0.001, 0.1, 0.8}) {
    const Vec5 q = state(mach);
    const double ur = std::max(velocity(q).norm(), 1e-3 * sound_speed(q, g));
    const Mat5 gamma = preconditioning_matrix(q, ur, g);
    for (int t = 0; t < 5; ++t) {
      Vec5 r;
      for (int e = 0; e < 5; ++e) r[e] = u(gen);
      const Vec5 x = solve_preconditioning_matrix(q, ur, g, r);
      // backward stability: |Γx − r| ≤ C ε |Γ| |x| (C = 20 for the few operations per entry)
      const double err = (gamma * x - r).norm() / (gamma.norm() * x.norm());
      EXPECT_TRUE(report_at_most("diagonal ADI: closed-form Gamma^-1", "backward error", err, 20 * kEps));
    }
  }
}

TEST(DiagonalAdi, CharacteristicTransformsDiagonaliseGammaInverseA) {
  const IdealGas g = gas();
  for (double mach : {0.001, 0.05, 0.6})
    for (double w : {0.0, 0.3}) {  // at rest and a moving face
      const Vec5 q = state(mach);
      const double c = sound_speed(q, g);
      const double ue = std::max(velocity(q).norm(), 1e-3 * c);
      const Vec3 area = 2.5 * Vec3(0.2, 0.9, -0.4).normalized();  // |S̄| = 2.5
      const CellCharacteristics cc = cell_characteristics(q, area, w * c, ue, 1.0, false, g);
      const MatX tl = left_matrix(cc.basis, g), tr = right_matrix(cc.basis, g);
      // T T⁻¹ = I (5×5): the transforms invert each other on primitive vectors
      const double inv_err = (tr * tl - MatX::Identity(5, 5)).norm();
      EXPECT_TRUE(report_at_most("diagonal ADI: T T^-1 - I", "norm", inv_err, 100 * kEps)) << "M " << mach;
      // T Λ T⁻¹ = Γ_e⁻¹ A_n, A_n = ∂(F·n̂ − w_f W)/∂Q (gas.hpp), Λ = eigenvalues/|S̄|
      std::array<double, 3> lam{};
      for (std::size_t k = 0; k < 3; ++k) lam[k] = cc.lambda[k] / area.norm();
      const Mat5 an = inviscid_flux_jacobian(q, area / area.norm(), g, w * c);
      const Mat5 expected = preconditioning_matrix(q, ue, g).fullPivLu().solve(an);
      const MatX got = tr * group_diagonal(lam) * tl;
      const double err = (got - expected).norm() / expected.norm();
      // U_e ≥ |u|: the preconditioned eigenvectors are well conditioned (Darmofal & Schmid
      // 1996), the error that of a few products and one LU: 1e3 ε
      EXPECT_TRUE(
          report_at_most("diagonal ADI: T Lambda T^-1 vs Gamma_e^-1 A_n", "relative error", err, 1e3 * kEps))
          << "M " << mach << " w " << w;
      const auto es = preconditioned_eigensystem(q, area / area.norm(), ue, g, w * c);
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(lam[static_cast<std::size_t>(k)], es.eigenvalues[k == 0 ? 0 : k + 2], 1e-14 * c);
    }
}

namespace {

// The implied operator of one line (n cells, face vector S on every face, volumes 1) in
// primitive unknowns: row blocks Γ_e,m T_m (lower, diagonal, upper)_m T_{m'}⁻¹ of the
// diagonal form, and −J_{m−½}.left, D + J_{m+½}.left − J_{m−½}.right, J_{m+½}.right of
// the block form (adi.hpp), both without the boundary terms (interior rows compared).
struct LineOperators {
  MatX diagonal, block;
};

LineOperators line_operators(const std::vector<Vec5>& q, const Vec3& s, double dtau, const IdealGas& g) {
  const int n = static_cast<int>(q.size());
  std::vector<CellCharacteristics> cc(q.size());
  std::vector<double> scale(q.size());
  std::vector<double> ue(q.size());
  for (std::size_t m = 0; m < q.size(); ++m) {
    ue[m] = std::max(velocity(q[m]).norm(), 0.01 * sound_speed(q[m], g));
    const auto term = combined_pseudo_time_term(q[m], 1.0, dtau, 0.0, ue[m], g);
    scale[m] = term.scale;
    cc[m] = cell_characteristics(q[m], s, 0.0, term.reference_velocity, 1.0, false, g);
  }
  std::vector<ScalarLineRow> rows(q.size());
  assemble_scalar_line(cc.data(), scale.data(), n, rows.data());
  LineOperators op{MatX::Zero(5 * n, 5 * n), MatX::Zero(5 * n, 5 * n)};
  RoeOptions ro;
  ro.entropy_fraction = 0.0;
  for (int m = 0; m < n; ++m) {
    const auto mi = static_cast<std::size_t>(m);
    const MatX gt = preconditioning_matrix(q[mi], ue[mi], g) * right_matrix(cc[mi].basis, g);
    op.diagonal.block(5 * m, 5 * m, 5, 5) =
        gt * group_diagonal(rows[mi].diagonal) * left_matrix(cc[mi].basis, g);
    if (m > 0)
      op.diagonal.block(5 * m, 5 * (m - 1), 5, 5) =
          gt * group_diagonal(rows[mi].lower) * left_matrix(cc[mi - 1].basis, g);
    if (m + 1 < n)
      op.diagonal.block(5 * m, 5 * (m + 1), 5, 5) =
          gt * group_diagonal(rows[mi].upper) * left_matrix(cc[mi + 1].basis, g);
    // block form: faces m − ½ (to the previous cell) and m + ½ (to the next); the end
    // faces see the cell itself on both sides (their ghost coupling is left out)
    const std::size_t lo = m > 0 ? mi - 1 : mi, hi = m + 1 < n ? mi + 1 : mi;
    const double ur_lo = std::max(ue[lo], ue[mi]), ur_hi = std::max(ue[mi], ue[hi]);
    const RoeJacobians jl = roe_flux_jacobians(q[lo], q[mi], s, ur_lo, g, ro);
    const RoeJacobians jh = roe_flux_jacobians(q[mi], q[hi], s, ur_hi, g, ro);
    op.block.block(5 * m, 5 * m, 5, 5) =
        scale[mi] * preconditioning_matrix(q[mi], ue[mi], g) + jh.left - jl.right;
    if (m > 0) op.block.block(5 * m, 5 * (m - 1), 5, 5) = -jl.left;
    if (m + 1 < n) op.block.block(5 * m, 5 * (m + 1), 5, 5) = jh.right;
  }
  return op;
}

}  // namespace

TEST(DiagonalAdi, LineOperatorEqualsTheBlockOperatorForAUniformState) {
  const IdealGas g = gas();
  const Vec3 s(0.3, 1.1, -0.2);
  for (double mach : {0.01, 0.3}) {
    const LineOperators op = line_operators(std::vector<Vec5>(6, state(mach)), s, 0.05, g);
    // interior rows (the end rows differ by the boundary faces' ghost terms)
    const MatX d = op.diagonal.middleRows(5, 20), b = op.block.middleRows(5, 20);
    const double err = (d - b).norm() / b.norm();
    // same eigen-decomposition of the same matrix (condition ≤ 1/M): 1e4 ε
    EXPECT_TRUE(
        report_at_most("diagonal ADI line vs block line (uniform state)", "relative error", err, 1e4 * kEps))
        << "M " << mach;
  }
}

TEST(DiagonalAdi, LineOperatorDiffersFromTheBlockOneAtFirstOrderInTheStateVariation) {
  const IdealGas g = gas();
  const Vec3 s(0.3, 1.1, -0.2);
  auto difference = [&](double eps) {
    std::vector<Vec5> q;
    for (int m = 0; m < 6; ++m) {
      Vec5 v = state(0.2);
      v[kP] *= 1.0 + eps * std::sin(1.3 * m);
      v[kU] += eps * std::cos(0.7 * m);
      v[kW] -= 0.5 * eps * std::sin(0.4 * m + 1.0);
      v[kT] *= 1.0 + 0.3 * eps * std::cos(m);
      q.push_back(v);
    }
    const LineOperators op = line_operators(q, s, 0.05, g);
    return (op.diagonal.middleRows(5, 20) - op.block.middleRows(5, 20)).norm() / op.block.norm();
  };
  const double e1 = difference(1e-2), e2 = difference(5e-3), e3 = difference(2.5e-3);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  // frozen eigenvectors and cell-centred eigenvalues: O(ΔQ) along the line, so order 1
  // (±0.1: the O(ε²) terms at ε = 1e-2 relative to O(ε))
  EXPECT_TRUE(report_at_least("diagonal ADI - block ADI vs state variation", "order", std::min(p1, p2), 0.9));
  EXPECT_TRUE(report_at_most("diagonal ADI - block ADI vs state variation", "order", std::max(p1, p2), 1.1));
  EXPECT_GT(e1, 1e3 * kEps);  // the difference is real, not round-off
}

namespace {

// 5N-vector of block 0's real cells, i fastest.
VecX gather(const MultiblockGrid& g, const FlowField& f) {
  const auto& blk = g.block(0);
  VecX x(5 * static_cast<int>(blk.layout().cell_count()));
  int row = 0;
  for (int k = 0; k < blk.nk(); ++k)
    for (int j = 0; j < blk.nj(); ++j)
      for (int i = 0; i < blk.ni(); ++i, row += 5)
        x.segment<5>(row) = cell_q(f.block(0), blk.layout().index(i, j, k));
  return x;
}

// The applied map of AdiForm::diagonal composed from the documented pieces:
//   ΔQ = T_k A_k⁻¹ T_k⁻¹ S T_j A_j⁻¹ T_j⁻¹ S T_i A_i⁻¹ T_i⁻¹ Γ_e⁻¹ (−r),
// T_d⁻¹ (6N × 5N) and T_d (5N × 6N) block-diagonal, A_d (6N × 6N) the scalar line systems,
// S = diag(s), dense.
VecX composed_map(const Residual& res, const FlowField& q, const std::vector<Field>& dtau, double a,
                  double floor, const VecX& r) {
  const auto& blk = res.grid().block(0);
  const auto& lay = blk.layout();
  const IdealGas& g = res.gas();
  const int n = static_cast<int>(lay.cell_count());
  auto id = [&](int i, int j, int k) { return i + lay.ni() * (j + lay.nj() * k); };
  std::vector<double> scale(static_cast<std::size_t>(n)), ue(static_cast<std::size_t>(n));
  std::vector<Vec5> qs(static_cast<std::size_t>(n));
  for (int k = 0; k < lay.nk(); ++k)
    for (int j = 0; j < lay.nj(); ++j)
      for (int i = 0; i < lay.ni(); ++i) {
        const auto c = lay.index(i, j, k);
        const auto m = static_cast<std::size_t>(id(i, j, k));
        qs[m] = cell_q(q.block(0), c);
        const auto term = combined_pseudo_time_term(
            qs[m], blk.volume(i, j, k), dtau[0].cell(c)[0], a,
            pseudo_time_reference_velocity(res.reference_velocity()[0].cell(c)[0], floor, qs[m], g), g);
        scale[m] = term.scale;
        ue[m] = term.reference_velocity;
      }
  VecX x(5 * n);
  for (int m = 0; m < n; ++m)
    x.segment<5>(5 * m) =
        preconditioning_matrix(qs[static_cast<std::size_t>(m)], ue[static_cast<std::size_t>(m)], g)
            .fullPivLu()
            .solve(Vec5(-r.segment<5>(5 * m)));
  for (int d = 0; d < 3; ++d) {
    MatX tl = MatX::Zero(6 * n, 5 * n), tr = MatX::Zero(5 * n, 6 * n), aw = MatX::Zero(6 * n, 6 * n);
    const auto s = lay.stride(d);
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3, nl = lay.n(d);
    for (int b2 = 0; b2 < lay.n(t2); ++b2)
      for (int b1 = 0; b1 < lay.n(t1); ++b1) {
        std::vector<CellCharacteristics> cc(static_cast<std::size_t>(nl));
        std::vector<double> sc(static_cast<std::size_t>(nl));
        std::vector<int> cell(static_cast<std::size_t>(nl));
        for (int m = 0; m < nl; ++m) {
          std::array<int, 3> ijk{};
          ijk[static_cast<std::size_t>(d)] = m;
          ijk[static_cast<std::size_t>(t1)] = b1;
          ijk[static_cast<std::size_t>(t2)] = b2;
          const auto c = lay.index(ijk);
          const auto mi = static_cast<std::size_t>(m);
          cell[mi] = id(ijk[0], ijk[1], ijk[2]);
          const Vec3 area = 0.5 * (blk.face_vectors(d)[static_cast<std::size_t>(c)] +
                                   blk.face_vectors(d)[static_cast<std::size_t>(c + s)]);
          const double w = 0.5 * (res.face_speed(0, d, c) + res.face_speed(0, d, c + s));
          cc[mi] = cell_characteristics(qs[static_cast<std::size_t>(cell[mi])], area, w,
                                        ue[static_cast<std::size_t>(cell[mi])],
                                        blk.volume(ijk[0], ijk[1], ijk[2]), res.viscous(), g);
          sc[mi] = scale[static_cast<std::size_t>(cell[mi])];
        }
        std::vector<ScalarLineRow> rows(static_cast<std::size_t>(nl));
        assemble_scalar_line(cc.data(), sc.data(), nl, rows.data());
        for (int m = 0; m < nl; ++m) {
          const auto mi = static_cast<std::size_t>(m);
          const int u = cell[mi];
          tl.block(6 * u, 5 * u, 6, 5) = left_matrix(cc[mi].basis, g);
          tr.block(5 * u, 6 * u, 5, 6) = right_matrix(cc[mi].basis, g);
          aw.block(6 * u, 6 * u, 6, 6) = group_diagonal(rows[mi].diagonal);
          if (m > 0) aw.block(6 * u, 6 * cell[mi - 1], 6, 6) = group_diagonal(rows[mi].lower);
          if (m + 1 < nl) aw.block(6 * u, 6 * cell[mi + 1], 6, 6) = group_diagonal(rows[mi].upper);
        }
      }
    if (d > 0)
      for (int m = 0; m < n; ++m) x.segment<5>(5 * m) *= scale[static_cast<std::size_t>(m)];
    x = tr * aw.fullPivLu().solve(tl * x);
  }
  return x;
}

}  // namespace

TEST(DiagonalAdi, AppliedFactorsEqualTheComposedMapOnAMovingDistortedGrid) {
  BoxSpec b;
  b.ni = 3;
  b.nj = 4;
  b.nk = 2;
  b.distortion = 0.05;
  b.jitter = 0.1;
  const MultiblockGrid grid = cartesian_box(b);
  FlowConditions fc;
  fc.mach = 0.2;
  fc.reynolds = 50.0;
  fc.angle_of_attack_deg = 10.0;
  const FreeStream fs = make_free_stream(fc);
  BoundaryConditions bcs(grid, fs);
  Residual res(grid, fs.gas, SpatialOptions{});
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<std::vector<double>, 3>> speeds(1);
  for (auto& v : speeds[0]) {
    v.resize(grid.block(0).layout().size());
    for (auto& x : v) x = 0.2 * u(gen);
  }
  res.set_face_speeds(speeds);
  FlowField q(grid, fs.primitive);
  q.set_from_function(grid, [&](const Vec3& x) {
    Vec5 v = fs.primitive;
    v[kP] *= 1.0 + 0.05 * std::sin(3.0 * x.x() + x.y());
    v[kU] += 0.2 * std::cos(2.0 * x.y() - x.z());
    v[kW] += 0.1 * std::cos(x.x() + 2.0 * x.y());
    v[kT] *= 1.0 + 0.04 * std::cos(x.x() - x.z());
    return v;
  });
  bcs.apply(grid, q);
  FlowField r = q;
  res.evaluate(q, r);  // the reference velocities of the operator
  std::vector<Field> dtau;
  local_time_steps(res, q, 5.0, dtau);
  for (auto& f : r.blocks())
    for (auto& x : f.values()) x = 1e-4 * u(gen);  // small: the step's positivity safeguard stays off
  for (const auto& [a, floor] :
       {std::pair{0.0, 0.0}, std::pair{1.5 / 0.05, 0.3}}) {  // steady; BDF2 with floor
    const VecX expected = composed_map(res, q, dtau, a, floor, gather(grid, r));
    AdiSolver adi(res, bcs);
    adi.set_form(AdiForm::diagonal);
    adi.factor(q, dtau, a, floor);
    FlowField dq = q;
    adi.apply_factored(r, dq);
    const double err = (gather(grid, dq) - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
    // dense LU on 144 unknowns of condition ≲ 1e3 against scalar Thomas: ~1e3 ε
    EXPECT_TRUE(report_at_most("diagonal ADI apply vs composed dense map", "max relative error", err, 1e-11))
        << "a " << a;
    FlowField q1 = q;
    adi.step(q1, r, dtau, a, floor);
    const double err_step = (gather(grid, q1) - gather(grid, q) - expected).cwiseAbs().maxCoeff() /
                            expected.cwiseAbs().maxCoeff();
    // as above plus the cancellation in q1 − q (|q| ~ 50 |ΔQ| / 1e-4): 1e-16 · 5e5
    EXPECT_TRUE(
        report_at_most("diagonal ADI step vs composed dense map", "max relative error", err_step, 1e-9));
    adi.release_factors();
    EXPECT_THROW(adi.apply_factored(r, dq), fsi::InputError);
  }
}

TEST(DiagonalAdi, SteadySolverConvergesToTheBlockFormsState) {
  // The low-Mach bump of cases/fluid/bump_low_mach.toml (inviscid M 0.01, walls, inflow,
  // outflow): the implicit operator changes the path, not the steady state.
  BumpChannelSpec bs;
  const MultiblockGrid grid = bump_channel(bs);
  FlowConditions fc;
  fc.mach = 0.01;
  fc.reynolds = std::numeric_limits<double>::infinity();
  const FreeStream fs = make_free_stream(fc);
  BoundaryConditions bcs(grid, fs);
  SpatialOptions so;
  so.set_preconditioning(true);
  Residual res(grid, fs.gas, so);
  std::array<FlowField, 2> q{FlowField(grid, fs.primitive), FlowField(grid, fs.primitive)};
  std::array<SteadyResult, 2> sr;
  for (int f = 0; f < 2; ++f) {
    SteadyOptions o;
    o.adi_form = f == 0 ? AdiForm::block : AdiForm::diagonal;
    o.cfl_start = 1.0;
    o.cfl = 20.0;
    o.cfl_ramp = 30;
    o.max_iterations = 3000;
    o.residual_drop = 1e-9;  // the diagonal form levels off at 2.6e-10 (round-off of the M 0.01 state)
    sr[static_cast<std::size_t>(f)] = solve_steady(bcs, res, q[static_cast<std::size_t>(f)], o);
    EXPECT_TRUE(sr[static_cast<std::size_t>(f)].converged) << (f == 0 ? "block" : "diagonal");
  }
  ::testing::Test::RecordProperty("block_iterations", sr[0].iterations);  // 266 to 1e-9 when written
  ::testing::Test::RecordProperty("diagonal_iterations", sr[1].iterations);
  const VecX a = gather(grid, q[0]), d = gather(grid, q[1]);
  double err = 0.0;
  for (int e = 0; e < a.size(); ++e) {
    const double ref = e % 5 == 0 || e % 5 == 4 ? std::abs(a[e]) : fs.velocity.norm();  // p, T; or |u∞|
    err = std::max(err, std::abs(d[e] - a[e]) / ref);
  }
  // both at a 1e-9 residual drop: the states differ by ~1e-9 of the initial error (the
  // free stream's O(1) velocity defect over the bump), times the conditioning of the steady
  // Jacobian at M 0.01 (~1e2 with preconditioning): 1e-7 (measured 1e-10 with both at 1e-10)
  EXPECT_TRUE(
      report_at_most("bump: diagonal vs block ADI steady state", "max relative difference", err, 1e-7));
}
