#include "fluid/block_tridiagonal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace fsi::fluid {

namespace {

// Gaussian elimination with partial pivoting of the 5x5 block `a`, applied at the
// same time to the 5x5 block `c` (if given) and the vector `r`: on return c = a^-1 c,
// r = a^-1 r. Fixed-size loops (the generic Eigen solve of a 5x5 block is several
// times slower). Throws NumericalError on a vanishing pivot.
void eliminate(Block5 a, Block5* c, Vec5& r, std::size_t i) {
  // A pivot 1e-14 times the block's largest entry means the block has lost all
  // significant digits: the solve would return garbage, so stop with the location.
  const double scale = a.cwiseAbs().maxCoeff();
  double smallest = scale;
  for (int k = 0; k < 5; ++k) {
    int piv = k;
    for (int m = k + 1; m < 5; ++m)
      if (std::abs(a(m, k)) > std::abs(a(piv, k))) piv = m;
    smallest = std::min(smallest, std::abs(a(piv, k)));
    if (!(std::abs(a(piv, k)) > 1e-14 * scale) || !std::isfinite(scale))
      throw NumericalError(
          fmt::format("block-tridiagonal solve: pivot block {} is singular or not finite "
                      "(smallest pivot {:.3e}, block scale {:.3e})",
                      i, smallest, scale));
    if (piv != k) {
      a.row(k).swap(a.row(piv));
      if (c) c->row(k).swap(c->row(piv));
      std::swap(r[k], r[piv]);
    }
    const double inv = 1.0 / a(k, k);
    for (int m = k + 1; m < 5; ++m) {
      const double f = a(m, k) * inv;
      if (f == 0.0) continue;
      for (int n = k + 1; n < 5; ++n) a(m, n) -= f * a(k, n);
      if (c)
        for (int n = 0; n < 5; ++n) (*c)(m, n) -= f * (*c)(k, n);
      r[m] -= f * r[k];
    }
  }
  for (int k = 4; k >= 0; --k) {
    const double inv = 1.0 / a(k, k);
    for (int n = k + 1; n < 5; ++n) {
      if (c)
        for (int col = 0; col < 5; ++col) (*c)(k, col) -= a(k, n) * (*c)(n, col);
      r[k] -= a(k, n) * r[n];
    }
    if (c)
      for (int col = 0; col < 5; ++col) (*c)(k, col) *= inv;
    r[k] *= inv;
  }
}

}  // namespace

// Block Thomas algorithm (Beam & Warming 1978; Pulliam & Chaussee 1981): forward
// elimination D_i = B_i - A_i C'_{i-1}, C'_i = D_i^-1 C_i, r'_i = D_i^-1 (r_i - A_i r'_{i-1});
// back substitution x_i = r'_i - C'_i x_{i+1}.
void solve_block_tridiagonal(std::span<const Block5> lower, std::span<Block5> diag, std::span<Block5> upper,
                             std::span<Vec5> rhs) {
  const std::size_t n = rhs.size();
  if (n == 0) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      diag[i].noalias() -= lower[i] * upper[i - 1];
      rhs[i].noalias() -= lower[i] * rhs[i - 1];
    }
    eliminate(diag[i], i + 1 < n ? &upper[i] : nullptr, rhs[i], i);
  }
  for (std::size_t i = n - 1; i-- > 0;) rhs[i].noalias() -= upper[i] * rhs[i + 1];
}

namespace {

// The same recurrences as solve_block_tridiagonal, with the pivot inverted explicitly
// (eliminate() applied to the identity: the same partial pivoting and singularity
// test) so that every later right-hand side costs matrix-vector products only. The
// recurrence carries C'_{i-1} in double whatever the storage: rounding to Scalar
// happens only on store (a float row is the double row rounded).
template <typename Scalar>
void factor_rows(std::span<const Block5> lower, std::span<const Block5> diag, std::span<const Block5> upper,
                 std::span<FactoredRowOf<Scalar>> rows) {
  const std::size_t n = rows.size();
  if (lower.size() != n || diag.size() != n || upper.size() != n)
    throw InputError(
        fmt::format("factor_block_tridiagonal: {} lower, {} diagonal, {} upper blocks for {} rows",
                    lower.size(), diag.size(), upper.size(), n));
  Vec5 unused = Vec5::Zero();
  Block5 inverse_pivot, reduced_upper = Block5::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    FactoredRowOf<Scalar>& row = rows[i];
    Block5 pivot = diag[i];
    if (i > 0) pivot.noalias() -= lower[i] * reduced_upper;
    inverse_pivot.setIdentity();
    eliminate(pivot, &inverse_pivot, unused, i);
    if (i + 1 < n)
      reduced_upper.noalias() = inverse_pivot * upper[i];
    else
      reduced_upper.setZero();
    row.lower = lower[i].template cast<Scalar>();
    row.inverse_pivot = inverse_pivot.template cast<Scalar>();
    row.reduced_upper = reduced_upper.template cast<Scalar>();
  }
}

template <typename Scalar>
void solve_rows(std::span<const FactoredRowOf<Scalar>> rows, std::span<Vec5> rhs) {
  const std::size_t n = rhs.size();
  if (n == 0) return;
  Vec5 t;
  for (std::size_t i = 0; i < n; ++i) {
    t = rhs[i];
    if (i > 0) t.noalias() -= rows[i].lower.template cast<double>() * rhs[i - 1];
    rhs[i].noalias() = rows[i].inverse_pivot.template cast<double>() * t;
  }
  for (std::size_t i = n - 1; i-- > 0;)
    rhs[i].noalias() -= rows[i].reduced_upper.template cast<double>() * rhs[i + 1];
}

}  // namespace

void factor_block_tridiagonal(std::span<const Block5> lower, std::span<const Block5> diag,
                              std::span<const Block5> upper, std::span<FactoredRow> rows) {
  factor_rows<double>(lower, diag, upper, rows);
}
void factor_block_tridiagonal(std::span<const Block5> lower, std::span<const Block5> diag,
                              std::span<const Block5> upper, std::span<FactoredRowSingle> rows) {
  factor_rows<float>(lower, diag, upper, rows);
}
void solve_factored_block_tridiagonal(std::span<const FactoredRow> rows, std::span<Vec5> rhs) {
  solve_rows<double>(rows, rhs);
}
void solve_factored_block_tridiagonal(std::span<const FactoredRowSingle> rows, std::span<Vec5> rhs) {
  solve_rows<float>(rows, rhs);
}

}  // namespace fsi::fluid
