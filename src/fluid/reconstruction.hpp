#pragma once
// MUSCL reconstruction of primitive variables at a face (seed §2.1: "MUSCL
// extrapolation (van Leer 1979) ... Van Albada's limiter").
//
// κ-scheme (van Leer 1979, J. Comput. Phys. 32:101-136) with van Albada's
// limiter (van Albada, van Leer & Roberts 1982, Astron. Astrophys.
// 108:76-84) in the form of Anderson, Thomas & van Leer (1986, AIAA J.
// 24:1453) used by CFL3D (fluid.md §2), per component:
//   q_L = q_i     + (s/4)[(1 − κs)Δ₋ + (1 + κs)Δ₊],  Δ₋ = q_i − q_{i−1},   Δ₊ = q_{i+1} − q_i,
//   q_R = q_{i+1} − (s/4)[(1 − κs)Δ₊' + (1 + κs)Δ₋'], Δ₋' = q_{i+1} − q_i, Δ₊' = q_{i+2} − q_{i+1},
//   s = max(0, (2Δ₊Δ₋ + ε)/(Δ₊² + Δ₋² + ε)).
// s is clipped at 0 so that where the slopes have opposite
// signs (a local extremum) or one vanishes (the flat side of a step) the
// scheme adds no new extrema beyond O(√ε): the bare formula gives s < 0
// there, which pushes q_L beyond q_i when |Δ₋| ≪ |Δ₊|.
// Unlimited: s = 1. First order: s = 0.
//
// ε (the smooth form; Venkatakrishnan 1993, AIAA Paper 93-0880, and 1995,
// J. Comput. Phys. 118:120-130): ε = (K h)³ σ² per variable, h the distance
// of the two cell centres across the face and σ the variable's scale of
// variation (MusclOptions::limiter_scale). With ε ∝ h³ the limiter is
// inactive (s → 1) wherever the slopes are below (K h)^{3/2} σ: in smooth
// flat regions and at smooth extrema, where Δ = O(h²), so second order is
// kept, while at a jump (Δ = O(1)) it acts as the classical limiter. The
// clipped form is continuous in (Δ₋, Δ₊) for ε > 0; with ε = 0 (or a hard
// switch s = 0 whenever Δ₊Δ₋ ≤ 0, as before) s flips between 0 and 1 on
// differences at the iteration-error level in flat regions, which stalls
// the steady residual at that level.

#include <array>

#include "fluid/gas.hpp"

namespace fsi::fluid {

enum class Limiter { van_albada, none, first_order };

struct MusclOptions {
  double kappa = 1.0 / 3.0;  ///< κ ∈ [−1, 1] (−1 upwind, 0 Fromm, 1/3 third-order, 1/2 QUICK-like)
  Limiter limiter = Limiter::van_albada;
  /// Venkatakrishnan's K in ε = (K h)³ σ² (> 0 large: less limiting in smooth
  /// regions; 0: ε = 0, the classical limiter).
  double limiter_k = 1.0;
  /// σ per variable (p, u, v, w, T): the scale of its variations. Defaults for
  /// the scaling of flow_conditions.hpp: p by ρ∞|u∞|² = 1 (not p∞ = 1/(γM²):
  /// at low Mach, pressure varies by O(ρu²) around a much larger mean),
  /// velocity by |u∞| = 1, T by T∞ = 1.
  Vec5 limiter_scale = Vec5::Ones();
};

/// Throws InputError for κ outside [−1, 1], negative or non-finite K or σ.
void validate(const MusclOptions& options);

/// ε = (K h)³ σ² per variable for a face whose adjacent cell centres are h apart.
Vec5 limiter_epsilon(const MusclOptions& options, double h);

/// van Albada's s = max(0, (2Δ₊Δ₋ + ε)/(Δ₊² + Δ₋² + ε)) for one component (0 for Δ₊ = Δ₋ = ε = 0).
double van_albada_factor(double delta_minus, double delta_plus, double epsilon);

struct FaceStates {
  Vec5 left;   ///< q_L, extrapolated from cell i
  Vec5 right;  ///< q_R, extrapolated from cell i+1
};

/// States at the face i+½ from cells i−1, i, i+1, i+2; h the distance of the
/// centres of cells i and i+1 (for ε; h = 0 gives ε = 0).
FaceStates muscl_face_states(const Vec5& q_im1, const Vec5& q_i, const Vec5& q_ip1, const Vec5& q_ip2,
                             const MusclOptions& options = {}, double h = 0.0);

/// One-sided extrapolation of cell i towards the face i+½ (the q_L formula) with
/// the limiter's ε per variable; pass (q_{i+2}, q_{i+1}, q_i) to get q_R.
Vec5 muscl_extrapolate(const Vec5& q_upwind, const Vec5& q_cell, const Vec5& q_downwind,
                       const MusclOptions& options = {}, const Vec5& epsilon = Vec5::Zero());

}  // namespace fsi::fluid
