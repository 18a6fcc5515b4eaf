#include "fluid/diagonal_adi.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/parallel_errors.hpp"
#include "fluid/preconditioner.hpp"
#include "fluid/residual.hpp"

namespace fsi::fluid {

// D = VΓ(U_τ)/Δτ + aV ∂W/∂Q: both matrices have the columns ∂W/∂u, ∂W/∂T in common and
// the first columns Θ(1, u, H)ᵀ − e₅ and ρ_p(1, u, H)ᵀ − e₅, so the weighted sum is
// (1/Δτ + a)V Γ with Θ_e the weighted mean of Θ_τ and ρ_p (adi.hpp's build_diagonal
// forms the same D as a matrix).
CombinedPseudoTimeTerm combined_pseudo_time_term(const Vec5& q, double volume, double dtau,
                                                 double time_coefficient, double pseudo_time_ur,
                                                 const IdealGas& gas) {
  if (!(dtau > 0.0) || !std::isfinite(dtau) || !(time_coefficient >= 0.0) ||
      !std::isfinite(time_coefficient) || !(volume > 0.0))
    throw NumericalError(
        fmt::format("diagonal ADI: pseudo-time step {}, time coefficient {}, volume {}: need "
                    "dtau > 0, a >= 0 and a positive volume",
                    dtau, time_coefficient, volume));
  const double inv = 1.0 / dtau;
  const double rho_p = 1.0 / (gas.gas_constant * q[kT]);  // Θ at U_r = c (ideal gas)
  const double theta_e =
      (theta(q, pseudo_time_ur, gas) * inv + rho_p * time_coefficient) / (inv + time_coefficient);
  // 1/U_e² = Θ_e + ρ_T/(ρ c_p), ρ_T/ρ = −1/T; ≥ 1/c² since Θ_e ≥ ρ_p for U_τ ≤ c
  const double inv_ue2 = theta_e - 1.0 / (q[kT] * gas.cp());
  if (!(inv_ue2 > 0.0) || !std::isfinite(inv_ue2))
    throw NumericalError(
        fmt::format("diagonal ADI: effective 1/U_r^2 = {} (U_tau = {})", inv_ue2, pseudo_time_ur));
  return {volume * (inv + time_coefficient), 1.0 / std::sqrt(inv_ue2)};
}

Vec5 solve_preconditioning_matrix(const Vec5& q, double ur, const IdealGas& gas, const Vec5& r) {
  const double rho = density(q, gas);
  const Vec3 u = velocity(q);
  const Vec3 m = r.segment<3>(kU) - u * r[0];
  const double e = r[4] - total_enthalpy(q, gas) * r[0] - u.dot(m);
  Vec5 out;
  out[kP] = ur * ur * (r[0] + e / (q[kT] * gas.cp()));  // ρ_T/(ρc_p) = −1/(T c_p)
  out.segment<3>(kU) = m / rho;
  out[kT] = (e + out[kP]) / (rho * gas.cp());
  return out;
}

CellCharacteristics cell_characteristics(const Vec5& q, const Vec3& mean_area, double face_speed, double ur,
                                         double volume, bool viscous, const IdealGas& gas) {
  check_primitive(q, "diagonal ADI");
  if (!(ur > 0.0) || !std::isfinite(ur))
    throw NumericalError(fmt::format("diagonal ADI: reference velocity U_e = {} must be finite and > 0", ur));
  CellCharacteristics out;
  const double area = mean_area.norm();
  const double rho = density(q, gas);
  const double c = sound_speed(q, gas);
  const double alpha = 0.5 * (1.0 - (ur * ur) / (c * c));
  out.basis.density = rho;
  if (!(area > 0.0)) {  // collapsed cell: no flux in this direction
    out.basis.c_prime = ur;
    return out;
  }
  out.basis.normal = mean_area / area;
  const double vn = velocity(q).dot(out.basis.normal) - face_speed;
  out.basis.alpha_v = alpha * vn;
  out.basis.c_prime = std::sqrt(alpha * alpha * vn * vn + ur * ur);
  const double u_prime = vn * (1.0 - alpha);
  out.lambda = {vn * area, (u_prime + out.basis.c_prime) * area, (u_prime - out.basis.c_prime) * area};
  if (viscous)
    out.viscous =
        area * area / volume * std::max(4.0 / 3.0 * gas.viscosity, gas.conductivity() / gas.cp()) / rho;
  return out;
}

// Left eigenvectors of preconditioner.hpp, the two tangential rows replaced by the
// projection (I − n̂n̂ᵀ)δu (both have eigenvalue V).
Vec6 to_characteristic(const CharacteristicBasis& c, const Vec5& dq, const IdealGas& gas) {
  const Vec3 du = dq.segment<3>(kU);
  const double un = c.normal.dot(du);
  const double pr = dq[kP] / (2.0 * c.density * c.c_prime);
  const double h = 0.5 / c.c_prime;
  Vec6 w;
  w[0] = dq[kT] - dq[kP] / (c.density * gas.cp());
  w.segment<3>(1) = du - un * c.normal;
  w[4] = pr + (c.c_prime + c.alpha_v) * h * un;
  w[5] = -pr + (c.c_prime - c.alpha_v) * h * un;
  return w;
}

// Right eigenvectors r_T = e_T, r_t = (0, t, 0), r± = (ρd±, n̂, d±/c_p), d± = −αV ± c'.
Vec5 from_characteristic(const CharacteristicBasis& c, const Vec6& w, const IdealGas& gas) {
  const double s = (c.c_prime - c.alpha_v) * w[4] - (c.c_prime + c.alpha_v) * w[5];  // d₊w₊ + d₋w₋
  const Vec3 wt = w.segment<3>(1);
  Vec5 dq;
  dq[kP] = c.density * s;
  dq.segment<3>(kU) = wt + (w[4] + w[5] - c.normal.dot(wt)) * c.normal;
  dq[kT] = w[0] + s / gas.cp();
  return dq;
}

void assemble_scalar_line(const CellCharacteristics* cells, const double* scales, int n,
                          ScalarLineRow* rows) {
  for (int m = 0; m < n; ++m) {
    const CellCharacteristics& c = cells[m];
    ScalarLineRow& row = rows[m];
    for (int g = 0; g < 3; ++g) {
      const std::size_t gi = static_cast<std::size_t>(g);
      row.diagonal[gi] = scales[m] + std::abs(c.lambda[gi]) + 2.0 * c.viscous;
      row.lower[gi] = m > 0 ? -(std::max(cells[m - 1].lambda[gi], 0.0) + cells[m - 1].viscous) : 0.0;
      row.upper[gi] = m + 1 < n ? std::min(cells[m + 1].lambda[gi], 0.0) - cells[m + 1].viscous : 0.0;
    }
  }
}

DiagonalAdi::DiagonalAdi(const Residual& residual)
    : residual_(residual),
      rows_(static_cast<std::size_t>(residual.grid().block_count())),
      cells_(static_cast<std::size_t>(residual.grid().block_count())) {}

namespace {

std::array<int, 3> line_start(int d, int b1, int b2) {
  std::array<int, 3> ijk{};
  ijk[static_cast<std::size_t>((d + 1) % 3)] = b1;
  ijk[static_cast<std::size_t>((d + 2) % 3)] = b2;
  return ijk;
}

}  // namespace

DiagonalAdi::LineWork::LineWork(int n)
    : chars(static_cast<std::size_t>(n)),
      scales(static_cast<std::size_t>(n)),
      line(static_cast<std::size_t>(n)),
      rows(static_cast<std::size_t>(n)),
      w(static_cast<std::size_t>(n)) {}

template <class Body>
void DiagonalAdi::for_each_line(const BlockLayout& lay, int d, Body&& body) const {
  const int n1 = lay.n((d + 1) % 3), n2 = lay.n((d + 2) % 3);
  ParallelErrors errors;
#pragma omp parallel if (parallel_worthwhile(lay))
  {
    std::optional<LineWork> work;
    errors.run([&] { work.emplace(lay.n(d)); });  // a failed allocation: every later run() is skipped
#pragma omp for collapse(2) schedule(static)
    for (int b2 = 0; b2 < n2; ++b2)
      for (int b1 = 0; b1 < n1; ++b1)
        errors.run([&] {
          body(*work, lay.index(line_start(d, b1, b2)),
               (static_cast<std::size_t>(b2) * static_cast<std::size_t>(n1) + static_cast<std::size_t>(b1)) *
                   static_cast<std::size_t>(lay.n(d)));
        });
  }
  errors.rethrow();  // a non-positive pivot or an inadmissible state: reach the solver
}

void DiagonalAdi::prepare_cells(int b, const FlowField& q, const Field& dt, double time_coefficient,
                                double ur_floor) {
  const auto bs = static_cast<std::size_t>(b);
  const auto& blk = residual_.grid().block(b);
  const auto& lay = blk.layout();
  const auto& gas = residual_.gas();
  const Field& qb = q.block(b);
  const Field& ur = residual_.reference_velocity()[bs];
  auto& cells = cells_[bs];
  cells.resize(lay.size());  // once (no reallocation after the first call)
  const auto n = lay.counts();
  ParallelErrors errors;
#pragma omp parallel for collapse(2) schedule(static) if (parallel_worthwhile(lay))
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      errors.run([&] {
        for (int i = 0; i < n[0]; ++i) {
          const std::ptrdiff_t c = lay.index(i, j, k);
          const Vec5 qc = cell_q(qb, c);
          const auto term = combined_pseudo_time_term(
              qc, blk.volumes()[static_cast<std::size_t>(c)], dt.cell(c)[0], time_coefficient,
              pseudo_time_reference_velocity(ur.cell(c)[0], ur_floor, qc, gas), gas);
          cells[static_cast<std::size_t>(c)] = {qc, term.reference_velocity, term.scale};
        }
      });
  errors.rethrow();
}

void DiagonalAdi::factor_line(int b, int d, std::ptrdiff_t c0, LineWork& w, Row* rows) const {
  const auto& blk = residual_.grid().block(b);
  const auto& lay = blk.layout();
  const auto& cells = cells_[static_cast<std::size_t>(b)];
  const std::ptrdiff_t s = lay.stride(d);
  const int nl = lay.n(d);
  const auto& sv = blk.face_vectors(d);
  const bool visc = residual_.viscous();
  for (int m = 0; m < nl; ++m) {
    const std::ptrdiff_t c = c0 + m * s;
    const CellTerm& t = cells[static_cast<std::size_t>(c)];
    const Vec3 mean_area = 0.5 * (sv[static_cast<std::size_t>(c)] + sv[static_cast<std::size_t>(c + s)]);
    const double speed = 0.5 * (residual_.face_speed(b, d, c) + residual_.face_speed(b, d, c + s));
    w.chars[static_cast<std::size_t>(m)] = cell_characteristics(
        t.q, mean_area, speed, t.ur, blk.volumes()[static_cast<std::size_t>(c)], visc, residual_.gas());
    w.scales[static_cast<std::size_t>(m)] = t.scale;
  }
  assemble_scalar_line(w.chars.data(), w.scales.data(), nl, w.line.data());
  // scalar Thomas factors: pivot_m = diag_m − lower_m · reduced_upper_{m−1}
  for (int m = 0; m < nl; ++m) {
    const auto mi = static_cast<std::size_t>(m);
    Row& row = rows[mi];
    row.basis = w.chars[mi].basis;
    for (std::size_t g = 0; g < 3; ++g) {
      const double prev = m > 0 ? rows[mi - 1].reduced_upper[g] : 0.0;
      const double pivot = w.line[mi].diagonal[g] - w.line[mi].lower[g] * prev;
      if (!(pivot > 0.0) || !std::isfinite(pivot)) {
        const auto at = lay.ijk(c0 + m * s);
        throw NumericalError(
            fmt::format("diagonal ADI: line pivot {} along {} in block '{}' cell ({}, {}, {}) "
                        "(need > 0)",
                        pivot, "ijk"[d], blk.name(), at[0], at[1], at[2]));
      }
      row.lower[g] = w.line[mi].lower[g];
      row.inverse_pivot[g] = 1.0 / pivot;
      row.reduced_upper[g] = w.line[mi].upper[g] * row.inverse_pivot[g];
    }
  }
}

void DiagonalAdi::solve_line(int b, int d, std::ptrdiff_t c0, const Row* rows, std::vector<Vec6>& w,
                             Field& x) const {
  const auto& lay = residual_.grid().block(b).layout();
  const auto& gas = residual_.gas();
  const auto& cells = cells_[static_cast<std::size_t>(b)];
  const std::ptrdiff_t s = lay.stride(d);
  const int nl = lay.n(d);
  // forward: y_m = (T_m⁻¹ s_m x_m − lower_m y_{m−1}) / pivot_m (s_m = 1 for the first factor)
  for (int m = 0; m < nl; ++m) {
    const auto mi = static_cast<std::size_t>(m);
    const Row& row = rows[mi];
    const std::ptrdiff_t c = c0 + m * s;
    const double scale = d == 0 ? 1.0 : cells[static_cast<std::size_t>(c)].scale;
    Vec6 v = to_characteristic(row.basis, scale * Vec5(cell_q(x, c)), gas);
    for (int e = 0; e < 6; ++e) {
      const auto g = static_cast<std::size_t>(kCharacteristicGroup[static_cast<std::size_t>(e)]);
      const double prev = m > 0 ? w[mi - 1][e] : 0.0;
      v[e] = (v[e] - row.lower[g] * prev) * row.inverse_pivot[g];
    }
    w[mi] = v;
  }
  // back: x_m = y_m − reduced_upper_m x_{m+1}, then δQ = T_m x_m
  for (int m = nl - 2; m >= 0; --m) {
    const auto mi = static_cast<std::size_t>(m);
    for (int e = 0; e < 6; ++e)
      w[mi][e] -=
          rows[mi]
              .reduced_upper[static_cast<std::size_t>(kCharacteristicGroup[static_cast<std::size_t>(e)])] *
          w[mi + 1][e];
  }
  for (int m = 0; m < nl; ++m)
    cell_q(x, c0 + m * s) =
        from_characteristic(rows[static_cast<std::size_t>(m)].basis, w[static_cast<std::size_t>(m)], gas);
}

// x = Γ_e⁻¹(−r) on the real cells; the ghosts carry −r like adi.cpp's.
void DiagonalAdi::start(int b, const Field& r, Field& x) const {
  const auto& lay = residual_.grid().block(b).layout();
  const auto& gas = residual_.gas();
  const auto& cells = cells_[static_cast<std::size_t>(b)];
  x = r;  // same layout: no reallocation
  for (double& v : x.values()) v = -v;
  const auto n = lay.counts();
#pragma omp parallel for collapse(2) schedule(static) if (parallel_worthwhile(lay))
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::ptrdiff_t c = lay.index(i, j, k);
        const CellTerm& t = cells[static_cast<std::size_t>(c)];
        cell_q(x, c) = solve_preconditioning_matrix(t.q, t.ur, gas, cell_q(x, c));
      }
}

void DiagonalAdi::factor(int b, const FlowField& q, const Field& dt, double time_coefficient,
                         double ur_floor) {
  prepare_cells(b, q, dt, time_coefficient, ur_floor);
  const auto& lay = residual_.grid().block(b).layout();
  for (int d = 0; d < 3; ++d) {
    auto& rows = rows_[static_cast<std::size_t>(b)][static_cast<std::size_t>(d)];
    rows.resize(static_cast<std::size_t>(lay.cell_count()));
    for_each_line(lay, d, [&](LineWork& w, std::ptrdiff_t c0, std::size_t first) {
      factor_line(b, d, c0, w, rows.data() + first);
    });
  }
}

void DiagonalAdi::apply(int b, const Field& r, Field& x) const {
  start(b, r, x);
  const auto& lay = residual_.grid().block(b).layout();
  for (int d = 0; d < 3; ++d) {
    const auto& rows = rows_[static_cast<std::size_t>(b)][static_cast<std::size_t>(d)];
    for_each_line(lay, d, [&](LineWork& w, std::ptrdiff_t c0, std::size_t first) {
      solve_line(b, d, c0, rows.data() + first, w.w, x);
    });
  }
}

void DiagonalAdi::solve(int b, const FlowField& q, const Field& dt, double time_coefficient, double ur_floor,
                        const Field& r, Field& x) {
  for (auto& d : rows_[static_cast<std::size_t>(b)]) std::vector<Row>().swap(d);  // they no longer match
  prepare_cells(b, q, dt, time_coefficient, ur_floor);
  start(b, r, x);
  const auto& lay = residual_.grid().block(b).layout();
  for (int d = 0; d < 3; ++d)
    for_each_line(lay, d, [&](LineWork& w, std::ptrdiff_t c0, std::size_t) {
      factor_line(b, d, c0, w, w.rows.data());
      solve_line(b, d, c0, w.rows.data(), w.w, x);
    });
}

bool DiagonalAdi::factored() const {
  return std::all_of(rows_.begin(), rows_.end(), [](const auto& r) { return !r[0].empty(); });
}

// Blocks keep their slots (factor() of different blocks may run concurrently).
void DiagonalAdi::release() {
  for (auto& r : rows_)
    for (auto& d : r) std::vector<Row>().swap(d);
  for (auto& c : cells_) std::vector<CellTerm>().swap(c);
}

}  // namespace fsi::fluid
