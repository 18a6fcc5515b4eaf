#pragma once
// Radial basis function interpolation between unmatched point sets, with the
// linear polynomial part (Beckert & Wendland 2001, Aerosp. Sci. Technol. 5:125;
// de Boer, van der Schoot & Bijl 2007, Comput. Struct. 85:784):
//
//   [Φ  P] [α]   [d]        Φ_ij = φ(|x_i − x_j| / R),  P = [1  e_1·(x − x̄) …]
//   [Pᵀ 0] [β] = [0],       s(y) = Σ_j α_j φ(|y − x_j| / R) + β_0 + Σ_k β_k e_k·(y − x̄)
//
// Evaluating s at the target points gives the consistent map u_t = H u_s
// (seed §2.2: "a radial basis function is used for interpolation between the
// unmatched meshes"); its transpose is the conservative map f_s = Hᵀ f_t. With
// the polynomial, H reproduces constants (rows of H sum to one: total force is
// conserved by Hᵀ) and linear fields (total moment is conserved).
//
// Dead axes: the polynomial uses the principal axes e_k of the centred source
// points; an axis along which the points do not extend (a flat plate, a line)
// is dropped, as preCICE does, instead of leaving P rank deficient. A field
// linear along a dead axis is constant on the source points and stays so.
//
// Solvers: the compactly supported Wendland C2 kernel is positive definite in
// R³ (Wendland 1995, Adv. Comput. Math. 4:389), so Φ is factored as a sparse
// LDLᵀ and the polynomial enters through the Schur complement Pᵀ Φ⁻¹ P; the
// global kernels (thin-plate spline: only conditionally positive definite;
// Gaussian) use a dense LU of the whole saddle-point matrix.

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace fsi::coupling {

enum class RbfKernel {
  wendland_c2,        // (1 − ξ)⁴ (4ξ + 1) for ξ < 1, else 0 (compact support R)
  thin_plate_spline,  // ξ² ln ξ (global; R only scales)
  gaussian            // exp(−ξ²) (global; R is the shape width)
};

/// Parses "wendland_c2|thin_plate_spline|gaussian"; InputError naming the value otherwise.
RbfKernel parse_rbf_kernel(std::string_view name);
const char* rbf_kernel_name(RbfKernel kernel);
/// φ(ξ), ξ = r/R ≥ 0.
double rbf_value(RbfKernel kernel, double xi);

struct RbfOptions {
  RbfKernel kernel = RbfKernel::wendland_c2;
  double radius = 1.0;     // support radius (Wendland) or scale (TPS, Gaussian), > 0
  bool polynomial = true;  // add the linear polynomial part (constants, linear fields exact)
};

/// Throws InputError for an empty set or a non-finite coordinate (naming `what`
/// and the point), and for two points closer than `relative_tolerance` times the
/// diameter of the set (naming both points).
void check_point_set(std::span<const Vec3> points, std::string_view what, double relative_tolerance = 1e-10);

/// Principal directions of the centred points that the set spans: a singular
/// value of the centred coordinates above `relative_tolerance` times the largest
/// (3 for a volume, 2 for a flat plate, 1 for a line, 0 for a single point).
/// Exposed for tests.
std::vector<Vec3> active_axes(std::span<const Vec3> points, double relative_tolerance = 1e-8);

/// The interpolation from `sources` to `targets` (coordinates copied). Values
/// are matrices with one row per point and one column per field component.
class RbfInterpolation {
 public:
  RbfInterpolation(std::span<const Vec3> sources, std::span<const Vec3> targets, const RbfOptions& options);
  ~RbfInterpolation();
  RbfInterpolation(RbfInterpolation&&) noexcept;
  RbfInterpolation& operator=(RbfInterpolation&&) noexcept;

  int source_count() const { return static_cast<int>(sources_.size()); }
  int target_count() const { return static_cast<int>(targets_.size()); }
  /// Number of linear polynomial terms kept (1 + active axes; 0 without polynomial).
  int polynomial_terms() const { return static_cast<int>(basis_.cols()); }

  /// Consistent map: values at the targets, H · source_values.
  MatX apply(const MatX& source_values) const;
  /// Conservative map: Hᵀ · target_values (forces at targets → forces at sources).
  MatX apply_transpose(const MatX& target_values) const;
  /// The explicit n_targets × n_sources matrix H (dense: for small sets and tests).
  MatX matrix() const;

 private:
  // Solves the saddle-point system [Φ P; Pᵀ 0][a; b] = [g; h] (columnwise).
  void solve(const MatX& g, const MatX& h, MatX& a, MatX& b) const;
  MatX polynomial_at(std::span<const Vec3> points) const;

  RbfOptions options_;
  std::vector<Vec3> sources_, targets_;
  Vec3 centre_ = Vec3::Zero();
  MatX basis_;  // 3 × (active axes): the principal directions kept
  // Wendland C2: sparse Φ (LDLᵀ), Φ⁻¹P and the Schur complement factor.
  Eigen::SparseMatrix<double> eval_sparse_;  // n_t × n_s kernel values
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> phi_ldlt_;
  MatX phi_inv_p_;
  Eigen::LDLT<MatX> schur_;
  // Global kernels: dense LU of the full saddle-point matrix.
  MatX eval_dense_;  // n_t × n_s kernel values
  std::unique_ptr<Eigen::PartialPivLU<MatX>> saddle_lu_;
  MatX p_targets_;  // n_t × m polynomial values at the targets
};

}  // namespace fsi::coupling
