#pragma once
// Weiss-Smith low-Mach preconditioning in primitive variables Q = (p, u, v, w, T).
//
// Seed eq. 1: Γ ∂Q/∂τ + ∂W/∂t + ∇·(F − F_v) = 0. Γ is ∂W/∂Q (gas.hpp) with the
// whole first column's ρ_p replaced by Θ = 1/U_r² − ρ_T/(ρ c_p) (Weiss & Smith
// 1995, AIAA J. 33(11):2050-2057, eqs. 16-17; fluid.md §1). With U_r = c,
// Θ = ρ_p for an ideal gas and Γ = ∂W/∂Q: no preconditioning.
//
// Eigen-system of Γ⁻¹A_n, A_n = ∂(F·n̂ − w_f W)/∂Q, for a unit normal n̂ and
// V = u·n̂ − w_f (derived by transforming to non-conservative form; the
// derivation is in preconditioner.cpp):
//   λ = V (three times: temperature/entropy wave and two shear waves),
//   λ± = u' ± c',  u' = V(1 − α),  c' = √(α²V² + U_r²),  α = (1 − U_r²/c²)/2.
// Right eigenvectors (columns): r_T = e_T, r_t = (0, t, 0) for the two unit
// tangents t ⊥ n̂, r± = (ρ d±, n̂, d±/c_p) with d± = −αV ± c'. Left
// eigenvectors (rows): l_T = (−1/(ρc_p), 0, 1), l_t = (0, tᵀ, 0),
// l± = (±1/(2ρc'), (c' ± αV)/(2c') n̂ᵀ, 0).

#include "core/types.hpp"
#include "fluid/gas.hpp"

namespace fsi::fluid {

/// Choice of the reference velocity U_r of the spatial operator (Roe dissipation):
/// U_r = min(c, max(|u|, K∞|u∞|, ν/Δx, ε_p √(|Δp|/ρ), ε c)). It never depends on the
/// physical time step, so the discrete spatial operator is the same for every Δt; the
/// unsteady floor acts on the pseudo-time term only (pseudo_time_reference_velocity).
struct PreconditionerOptions {
  bool enabled = true;                ///< false: U_r = c (no preconditioning)
  bool viscous_limit = true;          ///< include ν/Δx (Weiss & Smith 1995 eq. 20)
  bool pressure_limit = true;         ///< include ε_p √(|Δp|/ρ) (Weiss & Smith 1995 eq. 19)
  double pressure_coefficient = 1.0;  ///< ε_p
  double cutoff = 1.0e-5;             ///< ε: U_r ≥ ε c (stagnation points)
  /// Free-stream floor U_r ≥ K∞ |u∞| (Turkel, Radespiel & Kroll 1997, Comput.
  /// Fluids 26:613-634: β² ≥ k₂M∞²; Darmofal & Schmid 1996, J. Comput. Phys.
  /// 127:346-362, on the ill-conditioned eigenvectors of a local preconditioner
  /// where U_r ≪ |u∞|). Without it U_r = |u| → 0 across a boundary layer (only
  /// ν/Δx bounds it near the wall), and the pseudo-time iteration of a laminar
  /// flat plate at Re_x ≈ 1e5 with second-order streamwise reconstruction has a
  /// slowly growing mode in the layer (validation/fluid/blasius_convergence.md).
  /// The floor keeps the low-Mach scaling (U_r ∝ |u∞| ≪ c); 0 disables it.
  double free_stream_fraction = 0.5;
  double free_stream_speed = 1.0;  ///< |u∞| in solver units (1 in the scaling of flow_conditions.hpp)
};

/// Throws InputError for negative coefficients, cutoff outside (0, 1] or
/// non-finite values.
void validate(const PreconditionerOptions& options);

/// U_r of a cell state. `cell_size` Δx (≤ 0 skips the viscous limit),
/// `pressure_jump` |Δp| the largest pressure difference to a neighbour.
double reference_velocity(const Vec5& q, const IdealGas& gas, const PreconditionerOptions& options,
                          double cell_size = 0.0, double pressure_jump = 0.0);

/// U_r of the pseudo-time term Γ_τ of dual time stepping: min(c, max(U_r, floor)),
/// floor = L/(πΔt) (the unsteady reference velocity of Venkateswaran & Merkle 1995,
/// AIAA 95-0078, and Venkateswaran & Merkle 1999, VKI LS 1999-03: the physical-time term
/// a₂V/Δt ∂W/∂Q of the dual-time Jacobian otherwise swamps a preconditioner built for
/// U_r ≈ |u| and leaves the inner iteration acoustically stiff at cΔt/Δx ≫ 1). Only Γ in
/// V Γ_τ ∂Q/∂τ uses it; the Roe dissipation keeps the Δt-independent U_r, so the converged
/// step is unchanged (Potsdam, Sankaran & Pandya 2007, AIAA 2007-4473, separate the
/// dissipation and time-marching preconditioners the same way). floor ≤ 0: U_r itself.
double pseudo_time_reference_velocity(double ur, double floor, const Vec5& q, const IdealGas& gas);

/// Θ = 1/U_r² − ρ_T/(ρ c_p) (seed eq. 1; Weiss & Smith 1995 eq. 17).
double theta(const Vec5& q, double ur, const IdealGas& gas);

/// Γ (seed eq. 1; Weiss & Smith 1995 eq. 16).
Mat5 preconditioning_matrix(const Vec5& q, double ur, const IdealGas& gas);
/// Γ v without forming Γ (∂W/∂Q with its first column replaced by Θ(1, u, H)).
Vec5 apply_preconditioning_matrix(const Vec5& q, double ur, const IdealGas& gas, const Vec5& v);

/// u' and c' of the acoustic eigenvalues u' ± c' for V = u·n̂ − w_f.
struct AcousticSpeeds {
  double u_prime = 0.0;
  double c_prime = 0.0;
};
AcousticSpeeds acoustic_speeds(const Vec5& q, const Vec3& unit_normal, double ur, const IdealGas& gas,
                               double face_speed = 0.0);

/// |u'| + c', the spectral radius of Γ⁻¹A_n (for local pseudo-time steps).
double spectral_radius(const Vec5& q, const Vec3& unit_normal, double ur, const IdealGas& gas,
                       double face_speed = 0.0);

/// Eigen-system of Γ⁻¹A_n: Γ⁻¹A_n = right · diag(eigenvalues) · left,
/// left = right⁻¹. Order: (V, V, V, u' + c', u' − c'), columns of `right`
/// (r_T, r_t1, r_t2, r+, r−).
struct PreconditionedEigensystem {
  Vec5 eigenvalues;
  Mat5 right;
  Mat5 left;
};
PreconditionedEigensystem preconditioned_eigensystem(const Vec5& q, const Vec3& unit_normal, double ur,
                                                     const IdealGas& gas, double face_speed = 0.0);

/// Harten's (1983) entropy fix: |λ| if |λ| ≥ δ, else (λ² + δ²)/(2δ).
double harten_abs(double lambda, double delta);

/// Γ |Γ⁻¹A_n| for a unit normal, with Harten's fix on u' ± c' using
/// δ = entropy_fraction · (|u'| + c') (0 disables the fix). Built from the
/// spectral projectors: |Γ⁻¹A| = |V| I + Σ± (|λ±| − |V|) r± l±.
Mat5 preconditioned_dissipation_matrix(const Vec5& q, const Vec3& unit_normal, double ur, const IdealGas& gas,
                                       double entropy_fraction = 0.0, double face_speed = 0.0);
/// The same operator applied to a primitive jump δQ in its rank-reduced form,
/// Γ(|V| δQ + Σ± (|λ±| − |V|) r± (l±·δQ)), without forming a 5×5 matrix: what the Roe
/// flux needs per face (about a fifth of the matrix's arithmetic).
Vec5 preconditioned_dissipation(const Vec5& q, const Vec3& unit_normal, double ur, const IdealGas& gas,
                                double entropy_fraction, double face_speed, const Vec5& jump);

}  // namespace fsi::fluid
