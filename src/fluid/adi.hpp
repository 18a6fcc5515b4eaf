#pragma once
// Approximate-factorisation ADI in pseudo-time (seed §2.1: "dual-time stepping
// method in conjunction with the approximate factorisation-alternate direction
// implicit method"; Beam & Warming 1978, Pulliam & Chaussee 1981; preconditioned
// pseudo-time term after Weiss & Smith 1995). The implicit operator
//   [ VΓ/Δτ + δ_i A + δ_j A + δ_k A ] ΔQ = −R
// (first-order Roe flux Jacobians, roe.hpp, plus a thin-layer viscous diagonal
// |S|²/V̄ diag(0, 4μ/3, 4μ/3, 4μ/3, k)) is factored as
//   (D + L_i) D⁻¹ (D + L_j) D⁻¹ (D + L_k) ΔQ = −R,  D = VΓ/Δτ,
// i.e. three sweeps of block-tridiagonal (5×5) solves along grid lines:
//   (D + L_i) X₁ = −R,  (D + L_j) X₂ = D X₁,  (D + L_k) ΔQ = D X₂.
// Boundary faces: the ghost state's dependence on the interior,
// ∂Q_g/∂Q_i (BoundaryConditions::ghost_jacobian), is folded into the diagonal;
// across interfaces the neighbour's update is lagged (explicit).
// AdiForm::diagonal replaces the block factors by the diagonalised ones of diagonal_adi.hpp
// (Pulliam & Chaussee 1981 with the Weiss-Smith eigenvectors): scalar tridiagonal
// systems in characteristic variables, boundaries explicit.

#include <vector>

#include "fluid/block_tridiagonal.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/diagonal_adi.hpp"
#include "fluid/residual.hpp"
#include "fluid/roe.hpp"

namespace fsi::fluid {

class AdiSolver {
 public:
  AdiSolver(const Residual& residual, const BoundaryConditions& bcs);

  /// ΔQ from the residual r = R(q) and the local steps dt (local_time_steps), added
  /// to q's real cells. Cell updates that would make p or T non-positive are scaled
  /// back (a pseudo-time safeguard; no effect on the converged state).
  /// Dual time (dual_time.hpp): r = R*(q) and `time_coefficient` a₂/Δt > 0 adds the
  /// physical-time term a₂ V/Δt ∂W/∂Q to D (and so to every factor); on a moving
  /// grid the flux Jacobians use the face speeds of the residual. `ur_floor` > 0: Γ of
  /// D uses the pseudo-time U_r = min(c, max(U_r, ur_floor)) (preconditioner.hpp); the
  /// flux Jacobians keep the residual's U_r.
  void step(FlowField& q, const FlowField& r, const std::vector<Field>& dt, double time_coefficient = 0.0,
            double ur_floor = 0.0);

  /// Factors the operator of step() at q once (the linear map r ↦ ΔQ, without the
  /// positivity safeguard) (D and the block Thomas factors of
  /// every line, fluid/block_tridiagonal.hpp) for many apply_factored() calls: the
  /// Newton-Krylov preconditioner is the same map for every GMRES product of a Newton
  /// step, and rebuilding its flux Jacobians and pivots per product was about half of
  /// the inner solve's time. Holds 3 × 75 + 25 doubles per cell (≈ 2 kB) while alive,
  /// or 3 × 75 floats + 25 doubles (≈ 1.1 kB) with FactorPrecision::single.
  /// The face Jacobians use the residual's U_r and face speeds as they are now.
  void factor(const FlowField& q, const std::vector<Field>& dt, double time_coefficient, double ur_floor);
  /// ΔQ of that map for the residual r, into dq (all cells overwritten; ghosts hold no meaning).
  /// Matrix-vector products only; InputError if factor() was not called.
  void apply_factored(const FlowField& r, FlowField& dq);
  /// Frees the factors of factor().
  void release_factors();

  /// Storage of factor()'s line factors: double (default) or float (mixed precision:
  /// computed in double, stored rounded, applied in double; FactoredRowSingle). Takes
  /// effect at the next factor().
  enum class FactorPrecision { double_precision, single_precision };
  void set_factor_precision(FactorPrecision p) { precision_ = p; }
  FactorPrecision factor_precision() const { return precision_; }

  /// The factors: 5 × 5 block-tridiagonal (default) or diagonalised (diagonal_adi.hpp:
  /// a fifth of the block form's time per update, 0.4 kB per cell of stored factors, the
  /// same converged states, more iterations; README "Diagonalised AF-ADI"). Takes effect at the next step()
  /// or factor().
  void set_form(AdiForm f) { form_ = f; }
  AdiForm form() const { return form_; }

 private:
  // Per-thread storage of one grid line.
  struct LineWork {
    std::vector<Block5> lower, diag, upper, d;
    std::vector<Vec5> rhs;
    std::vector<RoeJacobians> jac;
    explicit LineWork(int n);
  };
  // What D = VΓ/Δτ (+ a₂V/Δt ∂W/∂Q) is formed from.
  struct DiagonalInput {
    const std::vector<Field>* dt;
    double time_coefficient, ur_floor;
    bool stored = false;  // factor(): D is in d_ already (build_diagonal)
  };
  Mat5 diagonal_block(int b, std::ptrdiff_t c, const FlowField& q, const DiagonalInput& in) const;
  // D of every real cell of block b into d_[b] (factor() only).
  void build_diagonal(int b, const FlowField& q, const DiagonalInput& in);
  // The blocks of line (b1, b2) along direction d of block b (boundary ghost Jacobians
  // folded into the end pivots) and the line's D (w.d); returns the line's first cell.
  std::ptrdiff_t assemble_line(int b, int d, int b1, int b2, const FlowField& q, const DiagonalInput& in,
                               LineWork& w) const;
  // body(LineWork&, b1, b2) for every line of direction d, OpenMP-parallel over lines
  // (one LineWork per thread), exceptions carried out of the parallel region.
  template <class Body>
  void for_each_line(const BlockLayout& lay, int d, Body&& body) const;
  // ΔQ into x_.
  void sweep(const FlowField& q, const FlowField& r, const std::vector<Field>& dt, double time_coefficient,
             double ur_floor);

  const Residual& residual_;
  const BoundaryConditions& bcs_;
  // patch index covering each boundary cell face: [block][face] → t0 + n0 * t1 (−1: none)
  std::vector<std::array<std::vector<int>, 6>> patch_of_;
  std::vector<Field> x_;  // sweep results (5 per cell)
  std::vector<std::vector<double>>
      d_;  // factor(): D per cell (25 doubles, column-major); step() recomputes it
  // factor(): [block][direction] rows of all lines, line (b1, b2) at (b2 n_t1 + b1) n_d
  // (factors_single_ instead with FactorPrecision::single; the other one is empty)
  std::vector<std::array<std::vector<FactoredRow>, 3>> factors_;
  std::vector<std::array<std::vector<FactoredRowSingle>, 3>> factors_single_;
  FactorPrecision precision_ = FactorPrecision::double_precision;
  AdiForm form_ = AdiForm::block;
  DiagonalAdi diagonal_;
};

}  // namespace fsi::fluid
