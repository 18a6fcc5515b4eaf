#include "fluid/adi.hpp"

#include "core/parallel_errors.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <type_traits>

#include <fmt/format.h>

#include "core/error.hpp"

namespace fsi::fluid {

AdiSolver::AdiSolver(const Residual& residual, const BoundaryConditions& bcs)
    : residual_(residual), bcs_(bcs), diagonal_(residual) {
  const auto& grid = residual.grid();
  patch_of_.resize(static_cast<std::size_t>(grid.block_count()));
  for (int b = 0; b < grid.block_count(); ++b) {
    const auto& lay = grid.block(b).layout();
    for (Face f : kAllFaces) {
      const auto t = tangential_directions(f);
      patch_of_[static_cast<std::size_t>(b)][static_cast<std::size_t>(f)].assign(
          static_cast<std::size_t>(lay.n(t[0]) * lay.n(t[1])), -1);
    }
    x_.push_back(grid.block(b).make_field(5));
    d_.emplace_back();  // sized by build_diagonal (the diagonal form never needs it)
  }
  for (int p = 0; p < static_cast<int>(grid.patches().size()); ++p) {
    const auto& pt = grid.patches()[static_cast<std::size_t>(p)];
    const auto t = tangential_directions(pt.face);
    const int n0 = grid.block(pt.block).layout().n(t[0]);
    auto& map = patch_of_[static_cast<std::size_t>(pt.block)][static_cast<std::size_t>(pt.face)];
    for (int t1 = pt.range.lo[1]; t1 < pt.range.hi[1]; ++t1)
      for (int t0 = pt.range.lo[0]; t0 < pt.range.hi[0]; ++t0)
        map[static_cast<std::size_t>(t0 + n0 * t1)] = p;
  }
}

void AdiSolver::step(FlowField& q, const FlowField& r, const std::vector<Field>& dt, double time_coefficient,
                     double ur_floor) {
  const auto& grid = residual_.grid();
  if (form_ == AdiForm::diagonal)
    for_each_block(grid, [&](int b) {
      diagonal_.solve(b, q, dt[static_cast<std::size_t>(b)], time_coefficient, ur_floor, r.block(b),
                      x_[static_cast<std::size_t>(b)]);
    });
  else
    sweep(q, r, dt, time_coefficient, ur_floor);
  for_each_block(grid, [&](int b) {
    const auto& lay = grid.block(b).layout();
    const auto n = lay.counts();
    const Field& xb = x_[static_cast<std::size_t>(b)];
    // Q += ΔQ with a positivity safeguard.
    Field& qw = q.block(b);
    // arithmetic on stored doubles only: nothing in this loop can throw
#pragma omp parallel for collapse(2) schedule(static) if (parallel_worthwhile(lay))
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const std::ptrdiff_t c = lay.index(i, j, k);
          Vec5 dq = cell_q(xb, c);
          auto qc = cell_q(qw, c);
          double scale = 1.0;
          // allow at most a 50% decrease of p or T per iteration
          if (dq[kP] < -0.5 * qc[kP]) scale = std::min(scale, -0.5 * qc[kP] / dq[kP]);
          if (dq[kT] < -0.5 * qc[kT]) scale = std::min(scale, -0.5 * qc[kT] / dq[kT]);
          qc += scale * dq;
        }
  });
}

AdiSolver::LineWork::LineWork(int n)
    : lower(static_cast<std::size_t>(n)),
      diag(static_cast<std::size_t>(n)),
      upper(static_cast<std::size_t>(n)),
      d(static_cast<std::size_t>(n)),
      rhs(static_cast<std::size_t>(n)),
      jac(static_cast<std::size_t>(n + 1)) {}

// D = VΓ/Δτ (seed eq. 1: preconditioned pseudo-time term) + a₂V/Δt ∂W/∂Q (dual time:
// the derivative of the physical-time term a₂V^{n+1}W/Δt of R*) of cell c of block b.
// preconditioning_matrix refuses a non-finite or non-positive U_r (NumericalError).
Mat5 AdiSolver::diagonal_block(int b, std::ptrdiff_t c, const FlowField& q, const DiagonalInput& in) const {
  const auto& gas = residual_.gas();
  const double v = residual_.grid().block(b).volumes()[static_cast<std::size_t>(c)];
  const Vec5 qc = cell_q(q.block(b), c);
  const double ur = residual_.reference_velocity()[static_cast<std::size_t>(b)].cell(c)[0];
  Mat5 dc = (v / (*in.dt)[static_cast<std::size_t>(b)].cell(c)[0]) *
            preconditioning_matrix(qc, pseudo_time_reference_velocity(ur, in.ur_floor, qc, gas), gas);
  if (in.time_coefficient > 0.0) dc += (in.time_coefficient * v) * conservative_jacobian(qc, gas);
  return dc;
}

// D of every real cell of block b into d_[b] (factor(): apply_factored has no state to
// recompute it from).
void AdiSolver::build_diagonal(int b, const FlowField& q, const DiagonalInput& in) {
  const auto& lay = residual_.grid().block(b).layout();
  auto& dstore = d_[static_cast<std::size_t>(b)];
  dstore.resize(lay.size() * 25);  // once (no reallocation after the first call)
  double* db = dstore.data();
  const auto n = lay.counts();
  ParallelErrors errors;
#pragma omp parallel for collapse(2) schedule(static) if (parallel_worthwhile(lay))
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      errors.run([&] {
        for (int i = 0; i < n[0]; ++i) {
          const std::ptrdiff_t c = lay.index(i, j, k);
          Eigen::Map<Mat5>(db + 25 * c) = diagonal_block(b, c, q, in);
        }
      });
  errors.rethrow();
}

std::ptrdiff_t AdiSolver::assemble_line(int b, int d, int b1, int b2, const FlowField& q,
                                        const DiagonalInput& in, LineWork& w) const {
  const auto& blk = residual_.grid().block(b);
  const auto& lay = blk.layout();
  const auto& gas = residual_.gas();
  const auto& ropt = residual_.options().roe;
  const bool visc = residual_.viscous();
  const double mu43 = 4.0 / 3.0 * gas.viscosity, kc = gas.conductivity();
  const Field& qb = q.block(b);
  const auto n = lay.counts();
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  const std::ptrdiff_t s = lay.stride(d);
  const int nl = n[static_cast<std::size_t>(d)];
  const auto& sv = blk.face_vectors(d);
  const auto tan = tangential_directions(make_face(d, false));
  std::array<int, 3> ijk{};
  ijk[static_cast<std::size_t>(t1)] = b1;
  ijk[static_cast<std::size_t>(t2)] = b2;
  const std::ptrdiff_t c0 = lay.index(ijk);
  // first-order face Jacobians along the line (faces 0..nl)
  for (int m = 0; m <= nl; ++m) {
    const std::ptrdiff_t c = c0 + m * s;
    const Vec3& area = sv[static_cast<std::size_t>(c)];
    auto& J = w.jac[static_cast<std::size_t>(m)];
    if (!(area.squaredNorm() > 0.0)) {
      J.left.setZero();
      J.right.setZero();
      continue;
    }
    const double urf = residual_.face_reference_velocity(b, c - s, c);
    J = roe_flux_jacobians(cell_q(qb, c - s), cell_q(qb, c), area, urf, gas, ropt,
                           residual_.face_speed(b, d, c));
    if (visc) {
      const double vf =
          0.5 * (blk.volumes()[static_cast<std::size_t>(c - s)] + blk.volumes()[static_cast<std::size_t>(c)]);
      const double g = area.squaredNorm() / vf;
      Vec5 dv;
      dv << 0.0, mu43 * g, mu43 * g, mu43 * g, kc * g;
      J.left.diagonal() += dv;
      J.right.diagonal() -= dv;
    }
  }
  for (int m = 0; m < nl; ++m) {
    const std::ptrdiff_t c = c0 + m * s;
    const auto& jl = w.jac[static_cast<std::size_t>(m)];
    const auto& jh = w.jac[static_cast<std::size_t>(m + 1)];
    // D along the line, recomputed rather than stored (25 doubles per cell) unless factor() has it
    w.d[static_cast<std::size_t>(m)] =
        in.stored ? Mat5(Eigen::Map<const Mat5>(d_[static_cast<std::size_t>(b)].data() + 25 * c))
                  : diagonal_block(b, c, q, in);
    w.diag[static_cast<std::size_t>(m)] = w.d[static_cast<std::size_t>(m)] + jh.left - jl.right;
    w.lower[static_cast<std::size_t>(m)] = -jl.left;
    w.upper[static_cast<std::size_t>(m)] = jh.right;
  }
  // boundary faces: fold ∂Q_ghost/∂Q_interior into the diagonal
  const std::size_t pidx =
      static_cast<std::size_t>(ijk[static_cast<std::size_t>(tan[0])] +
                               n[static_cast<std::size_t>(tan[0])] * ijk[static_cast<std::size_t>(tan[1])]);
  const auto& patches = patch_of_[static_cast<std::size_t>(b)];
  if (const int p = patches[static_cast<std::size_t>(make_face(d, false))][pidx]; p >= 0) {
    const Vec3& a = sv[static_cast<std::size_t>(c0)];
    if (a.squaredNorm() > 0.0)
      w.diag[0] += w.lower[0] *
                   bcs_.ghost_jacobian(p, cell_q(qb, c0), -a.normalized(), -residual_.face_speed(b, d, c0));
  }
  if (const int p = patches[static_cast<std::size_t>(make_face(d, true))][pidx]; p >= 0) {
    const std::ptrdiff_t cl = c0 + (nl - 1) * s;
    const Vec3& a = sv[static_cast<std::size_t>(cl + s)];
    if (a.squaredNorm() > 0.0)
      w.diag[static_cast<std::size_t>(nl - 1)] +=
          w.upper[static_cast<std::size_t>(nl - 1)] *
          bcs_.ghost_jacobian(p, cell_q(qb, cl), a.normalized(), residual_.face_speed(b, d, cl + s));
  }
  return c0;
}

namespace {

// Line (b1, b2) of direction d: b1, b2 along the directions (d + 1) % 3, (d + 2) % 3.
std::array<int, 2> line_counts(const BlockLayout& lay, int d) {
  return {lay.n((d + 1) % 3), lay.n((d + 2) % 3)};
}

// Offset of line (b1, b2)'s first row in the factors of its direction.
std::size_t line_offset(const BlockLayout& lay, int d, int b1, int b2) {
  const auto n = line_counts(lay, d);
  return (static_cast<std::size_t>(b2) * static_cast<std::size_t>(n[0]) + static_cast<std::size_t>(b1)) *
         static_cast<std::size_t>(lay.n(d));
}

// Right-hand side of the factor along d from the previous factor's result x: −R for
// the first factor (x holds it), D x for the others; dmat(m, c) is D of the line's m-th cell c.
template <class DMat>
void gather_line(const Field& x, DMat&& dmat, int d, std::ptrdiff_t c0, std::ptrdiff_t s, int nl,
                 std::vector<Vec5>& rhs) {
  for (int m = 0; m < nl; ++m) {
    const std::ptrdiff_t c = c0 + m * s;
    rhs[static_cast<std::size_t>(m)] = d == 0 ? Vec5(cell_q(x, c)) : Vec5(dmat(m, c) * cell_q(x, c));
  }
}

void scatter_line(const std::vector<Vec5>& rhs, std::ptrdiff_t c0, std::ptrdiff_t s, int nl, Field& x) {
  for (int m = 0; m < nl; ++m) cell_q(x, c0 + m * s) = rhs[static_cast<std::size_t>(m)];
}

}  // namespace

template <class Body>
void AdiSolver::for_each_line(const BlockLayout& lay, int d, Body&& body) const {
  const auto n = line_counts(lay, d);
  ParallelErrors errors;
#pragma omp parallel if (parallel_worthwhile(lay))
  {
    LineWork w(lay.n(d));
#pragma omp for collapse(2) schedule(static)
    for (int b2 = 0; b2 < n[1]; ++b2)
      for (int b1 = 0; b1 < n[0]; ++b1) errors.run([&] { body(w, b1, b2); });
  }
  errors.rethrow();  // e.g. a singular line pivot: reach the solver, not std::terminate
}

// The three factors in turn: (D + L_i) X₁ = −R, (D + L_j) X₂ = D X₁, (D + L_k) ΔQ = D X₂.
void AdiSolver::sweep(const FlowField& q, const FlowField& r, const std::vector<Field>& dt,
                      double time_coefficient, double ur_floor) {
  const auto& grid = residual_.grid();
  // blocks are independent within a sweep (interfaces lagged): small ones side by side
  for_each_block(grid, [&](int b) {
    const auto& lay = grid.block(b).layout();
    const DiagonalInput in{&dt, time_coefficient, ur_floor};
    Field& xb = x_[static_cast<std::size_t>(b)];
    xb = r.block(b);  // X = −R (same layout: no reallocation)
    for (double& v : xb.values()) v = -v;
    for (int d = 0; d < 3; ++d)
      for_each_line(lay, d, [&](LineWork& w, int b1, int b2) {
        const std::ptrdiff_t c0 = assemble_line(b, d, b1, b2, q, in, w);
        gather_line(
            xb, [&](int m, std::ptrdiff_t) -> const Mat5& { return w.d[static_cast<std::size_t>(m)]; }, d, c0,
            lay.stride(d), lay.n(d), w.rhs);
        solve_block_tridiagonal(w.lower, w.diag, w.upper, w.rhs);
        scatter_line(w.rhs, c0, lay.stride(d), lay.n(d), xb);
      });
  });
}

void AdiSolver::factor(const FlowField& q, const std::vector<Field>& dt, double time_coefficient,
                       double ur_floor) {
  const auto& grid = residual_.grid();
  if (form_ == AdiForm::diagonal) {
    factors_ = {};
    factors_single_ = {};
    for_each_block(grid, [&](int b) {
      diagonal_.factor(b, q, dt[static_cast<std::size_t>(b)], time_coefficient, ur_floor);
    });
    return;
  }
  diagonal_.release();
  const auto blocks = static_cast<std::size_t>(grid.block_count());
  auto factor_into = [&](auto& store) {
    using Row = typename std::remove_reference_t<decltype(store)>::value_type::value_type::value_type;
    store.resize(blocks);
    for_each_block(grid, [&](int b) {
      const auto& lay = grid.block(b).layout();
      DiagonalInput in{&dt, time_coefficient, ur_floor};
      build_diagonal(b, q, in);
      in.stored = true;
      for (int d = 0; d < 3; ++d) {
        auto& rows = store[static_cast<std::size_t>(b)][static_cast<std::size_t>(d)];
        rows.resize(static_cast<std::size_t>(lay.cell_count()));
        for_each_line(lay, d, [&](LineWork& w, int b1, int b2) {
          assemble_line(b, d, b1, b2, q, in, w);
          factor_block_tridiagonal(
              w.lower, w.diag, w.upper,
              std::span<Row>(rows).subspan(line_offset(lay, d, b1, b2), static_cast<std::size_t>(lay.n(d))));
        });
      }
    });
  };
  // The other precision's factors are freed; this one's storage is reused (no
  // reallocation per Newton step).
  if (precision_ == FactorPrecision::single_precision) {
    factors_ = {};
    factor_into(factors_single_);
  } else {
    factors_single_ = {};
    factor_into(factors_);
  }
}

void AdiSolver::apply_factored(const FlowField& r, FlowField& dq) {
  const auto& grid = residual_.grid();
  const auto blocks = static_cast<std::size_t>(grid.block_count());
  auto apply_with = [&](const auto& store) {
    using Row = typename std::remove_reference_t<decltype(store)>::value_type::value_type::value_type;
    for_each_block(grid, [&](int b) {
      const auto& lay = grid.block(b).layout();
      Field& xb = x_[static_cast<std::size_t>(b)];
      xb = r.block(b);  // X = −R (same layout: no reallocation)
      for (double& v : xb.values()) v = -v;
      const double* db = d_[static_cast<std::size_t>(b)].data();
      for (int d = 0; d < 3; ++d) {
        const auto& rows = store[static_cast<std::size_t>(b)][static_cast<std::size_t>(d)];
        for_each_line(lay, d, [&](LineWork& w, int b1, int b2) {
          std::array<int, 3> ijk{};
          ijk[static_cast<std::size_t>((d + 1) % 3)] = b1;
          ijk[static_cast<std::size_t>((d + 2) % 3)] = b2;
          const std::ptrdiff_t c0 = lay.index(ijk);
          gather_line(
              xb, [&](int, std::ptrdiff_t c) { return Eigen::Map<const Mat5>(db + 25 * c); }, d, c0,
              lay.stride(d), lay.n(d), w.rhs);
          solve_factored_block_tridiagonal(
              std::span<const Row>(rows).subspan(line_offset(lay, d, b1, b2),
                                                 static_cast<std::size_t>(lay.n(d))),
              w.rhs);
          scatter_line(w.rhs, c0, lay.stride(d), lay.n(d), xb);
        });
      }
      dq.block(b) = xb;
    });
  };
  if (diagonal_.factored())
    for_each_block(grid, [&](int b) {
      Field& xb = x_[static_cast<std::size_t>(b)];
      diagonal_.apply(b, r.block(b), xb);
      dq.block(b) = xb;
    });
  else if (factors_.size() == blocks)
    apply_with(factors_);
  else if (factors_single_.size() == blocks)
    apply_with(factors_single_);
  else
    throw InputError("AdiSolver::apply_factored: factor() was not called");
}

void AdiSolver::release_factors() {
  factors_.clear();
  factors_.shrink_to_fit();
  factors_single_.clear();
  factors_single_.shrink_to_fit();
  for (auto& d : d_) std::vector<double>().swap(d);
  diagonal_.release();
}

}  // namespace fsi::fluid
