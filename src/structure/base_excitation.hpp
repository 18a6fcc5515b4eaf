#pragma once
// Natural frequency and damping of a base-excited cantilever from its measured tip
// transmissibility, with one mode: the wet first-bending frequency of a plunging wing
// from one periodic coupled run (Heathcote, Wang & Gursul 2008 discuss their wings'
// response by the same single-mode picture).
//
// Model: the root moves as z_r = Z e^{iωt}; relative to it the tip moves by the first
// mode, q̈ + 2ζω_n q̇ + ω_n² q = −Γ z̈_r, w_tip = q (mode normalised to 1 at the tip,
// Γ = ∫ m φ / ∫ m φ² its participation factor), so the transmissibility is
//   H = z_tip/z_r = 1 + Γ r² / (1 − r² + 2iζr),   r = ω/ω_n
// (Clough & Penzien, Dynamics of Structures, 2nd ed. 1993, §3-6, base excitation, with
// the modal participation of §12). With the fluid, ω_n and ζ are the wet values at the
// forcing frequency: the added mass and the hydrodynamic damping are frequency
// dependent, so the estimate belongs to that ω.
//
// Inversion (exact for the model): G = (H − 1)/Γ satisfies G(1 − r² + 2iζr) = r²; with
// m = |G|²/Re G the real and imaginary parts give r² = m/(1 + m) and
// ζ = −Im G (1 − r²)/(2 r Re G).
//
// Uniform cantilever (Euler-Bernoulli, first mode, β₁L = 1.8751): Γ = 1.566.

#include <complex>

namespace fsi::structure {

/// Γ of the first bending mode of a uniform Euler-Bernoulli cantilever, tip-normalised.
inline constexpr double kUniformCantileverParticipation = 1.566;

struct ModalEstimate {
  bool valid = false;          ///< false: no r > 0, ζ ≥ 0 reproduces H (e.g. H = 1, or beyond the model)
  double frequency_ratio = 0;  ///< r = ω/ω_n
  double damping_ratio = 0;    ///< ζ
};

/// r and ζ from H = (tip amplitude / root amplitude) e^{−i lag} and the participation
/// factor Γ > 0 (InputError otherwise, or for a non-finite H).
ModalEstimate modal_estimate_from_transmissibility(std::complex<double> transmissibility,
                                                   double participation);

/// H of the model for given r, ζ, Γ (the forward map; for tests and plots).
std::complex<double> base_excitation_transmissibility(double frequency_ratio, double damping_ratio,
                                                      double participation);

}  // namespace fsi::structure
