#include "fluid/reconstruction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace fsi::fluid {

void validate(const MusclOptions& o) {
  if (!std::isfinite(o.kappa) || o.kappa < -1.0 || o.kappa > 1.0)
    throw InputError(fmt::format("muscl: kappa = {} is not allowed; need -1 <= kappa <= 1", o.kappa));
  if (!std::isfinite(o.limiter_k) || o.limiter_k < 0.0)
    throw InputError(
        fmt::format("muscl: limiter_k = {} is not allowed; need a finite value >= 0", o.limiter_k));
  const Vec5& sc = o.limiter_scale;
  if (!sc.allFinite() || (sc.array() < 0.0).any())
    throw InputError(
        fmt::format("muscl: limiter_scale = ({}, {}, {}, {}, {}) is not allowed; need finite values >= 0",
                    sc[0], sc[1], sc[2], sc[3], sc[4]));
}

// Venkatakrishnan (1993, 1995): ε ∝ (K h)³, here per variable times σ².
Vec5 limiter_epsilon(const MusclOptions& o, double h) {
  const double kh = o.limiter_k * h;
  return (kh * kh * kh) * o.limiter_scale.cwiseAbs2();
}

// van Albada, van Leer & Roberts (1982); Anderson, Thomas & van Leer (1986);
// clipped at 0 (no new extrema beyond O(√ε)); continuous in (Δ₋, Δ₊) for ε > 0.
double van_albada_factor(double dm, double dp, double eps) {
  const double den = dp * dp + dm * dm + eps;
  if (!(den > 0.0)) return 0.0;  // Δ₊ = Δ₋ = 0 and ε = 0: no slope to limit
  return std::max(0.0, (2.0 * dp * dm + eps) / den);
}

// van Leer (1979) κ-scheme, limited form of Anderson, Thomas & van Leer (1986).
Vec5 muscl_extrapolate(const Vec5& q_up, const Vec5& q_c, const Vec5& q_down, const MusclOptions& o,
                       const Vec5& eps) {
  if (o.limiter == Limiter::first_order) return q_c;
  const Vec5 dm = q_c - q_up;
  const Vec5 dp = q_down - q_c;
  Vec5 q = q_c;
  for (int k = 0; k < 5; ++k) {
    const double s = o.limiter == Limiter::none ? 1.0 : van_albada_factor(dm[k], dp[k], eps[k]);
    q[k] += 0.25 * s * ((1.0 - o.kappa * s) * dm[k] + (1.0 + o.kappa * s) * dp[k]);
  }
  return q;
}

FaceStates muscl_face_states(const Vec5& q_im1, const Vec5& q_i, const Vec5& q_ip1, const Vec5& q_ip2,
                             const MusclOptions& o, double h) {
  const Vec5 eps = o.limiter == Limiter::van_albada ? limiter_epsilon(o, h) : Vec5::Zero();
  return {muscl_extrapolate(q_im1, q_i, q_ip1, o, eps), muscl_extrapolate(q_ip2, q_ip1, q_i, o, eps)};
}

}  // namespace fsi::fluid
