#pragma once
// Block-tridiagonal solver (5x5 blocks) along one grid line: the block Thomas
// algorithm used by each factor of the approximate-factorisation ADI scheme
// (seed §2.1; Beam & Warming 1978, Pulliam & Chaussee 1981).

#include <Eigen/Core>

#include <span>

namespace fsi::fluid {

using Block5 = Eigen::Matrix<double, 5, 5>;
using Vec5 = Eigen::Matrix<double, 5, 1>;

/// Solves lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i], i = 0..n-1
/// (lower[0] and upper[n-1] are ignored). On return rhs holds x; diag and upper are
/// overwritten (workspace). All spans have the same length n >= 1. Each pivot block is
/// factorised with partial pivoting; a (numerically) singular pivot throws
/// NumericalError naming the line position, e.g. "block-tridiagonal pivot 7 singular".
void solve_block_tridiagonal(std::span<const Block5> lower, std::span<Block5> diag, std::span<Block5> upper,
                             std::span<Vec5> rhs);

/// One row of a factored line (the block Thomas algorithm split into a factorisation
/// and a substitution, for many right-hand sides with the same matrix): the lower
/// block A_i, the inverse pivot P_i⁻¹ = (B_i − A_i C'_{i−1})⁻¹ and C'_i = P_i⁻¹ C_i,
/// stored in `Scalar` (double: 600 bytes per row; float: 300).
template <typename Scalar>
struct FactoredRowOf {
  using Block = Eigen::Matrix<Scalar, 5, 5>;
  Block lower;
  Block inverse_pivot;
  Block reduced_upper;
};
using FactoredRow = FactoredRowOf<double>;
/// Single-precision storage of the same factors (mixed precision: the recurrences run in
/// double and only the stored blocks are rounded, so a float row is exactly the double
/// row rounded to float; the substitution computes in double). For a preconditioner:
/// the rounded factors are a fixed linear map within a relative O(κ ε_float) of the
/// double one, which changes a Krylov method's iterates, not what it converges to.
using FactoredRowSingle = FactoredRowOf<float>;

/// Factors the system of solve_block_tridiagonal (same conventions, same pivot checks
/// and NumericalError) into rows (length n). Inputs are not changed.
void factor_block_tridiagonal(std::span<const Block5> lower, std::span<const Block5> diag,
                              std::span<const Block5> upper, std::span<FactoredRow> rows);
void factor_block_tridiagonal(std::span<const Block5> lower, std::span<const Block5> diag,
                              std::span<const Block5> upper, std::span<FactoredRowSingle> rows);

/// x of the factored system (forward y_i = P_i⁻¹(r_i − A_i y_{i−1}), back
/// x_i = y_i − C'_i x_{i+1}); rhs holds x on return. Three 5×5 matrix-vector products
/// per row in double arithmetic (float rows are widened), no division: it cannot fail.
void solve_factored_block_tridiagonal(std::span<const FactoredRow> rows, std::span<Vec5> rhs);
void solve_factored_block_tridiagonal(std::span<const FactoredRowSingle> rows, std::span<Vec5> rhs);

}  // namespace fsi::fluid
