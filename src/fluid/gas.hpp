#pragma once
// Ideal-gas state algebra of the preconditioned Navier-Stokes equations.
//
// Seed: Cho, Lee, Shin & Lee (2019), Aeronaut. J., eqs. 1-2: conservative
// W = (ρ, ρu, ρv, ρw, ρE), primitive Q = (p, u, v, w, T), inviscid flux F.
// The primitive-variable Jacobian ∂W/∂Q follows Weiss & Smith (1995), AIAA J.
// 33(11):2050-2057, eq. 5 (shared/reference/fluid.md §1).
//
// Conventions: a face is given by its area vector S = |S| n̂ (not unit) and,
// on a moving grid, by its normal grid speed w_f = ẋ_f · n̂. The convective
// volume flux through the face is U = u·S − w_f|S|; the pressure work p u·S
// uses the absolute velocity.

#include <Eigen/Core>
#include <cmath>

#include "core/types.hpp"

namespace fsi::fluid {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

/// Indices into Q = (p, u, v, w, T) and W = (ρ, ρu, ρv, ρw, ρE).
inline constexpr int kP = 0, kU = 1, kV = 2, kW = 3, kT = 4;

/// Calorically perfect gas with constant viscosity and Prandtl number, in the
/// non-dimensional units of flow_conditions.hpp.
struct IdealGas {
  double gamma = 1.4;         ///< ratio of specific heats, > 1
  double gas_constant = 1.0;  ///< R in p = ρ R T
  double viscosity = 0.0;     ///< μ (constant; 0 for inviscid flow)
  double prandtl = 0.72;      ///< Pr = μ c_p / k
  double cp() const { return gamma * gas_constant / (gamma - 1.0); }
  double cv() const { return gas_constant / (gamma - 1.0); }
  /// k = μ c_p / Pr.
  double conductivity() const { return viscosity * cp() / prandtl; }
};

/// The NumericalError of check_primitive (out of line: the check itself is inline).
[[noreturn]] void throw_invalid_primitive(const Vec5& q, const char* where);

// The state algebra below is inline: the residual calls it several times per face from
// other translation units (roe, preconditioner, viscous), where an out-of-line call
// cost ~5 % of a residual evaluation in perf (issue 9).

/// Throws NumericalError unless all entries are finite and p > 0, T > 0.
/// `where` names the caller in the message.
inline void check_primitive(const Vec5& q, const char* where) {
  if (!q.allFinite() || !(q[kP] > 0.0) || !(q[kT] > 0.0)) [[unlikely]]
    throw_invalid_primitive(q, where);
}

inline Vec3 velocity(const Vec5& q) {
  return q.segment<3>(kU);
}
/// ρ = p/(RT)
inline double density(const Vec5& q, const IdealGas& gas) {
  return q[kP] / (gas.gas_constant * q[kT]);
}
/// c = √(γRT)
inline double sound_speed(const Vec5& q, const IdealGas& gas) {
  return std::sqrt(gas.gamma * gas.gas_constant * q[kT]);
}
/// H = c_p T + |u|²/2
inline double total_enthalpy(const Vec5& q, const IdealGas& gas) {
  return gas.cp() * q[kT] + 0.5 * velocity(q).squaredNorm();
}
double mach_number(const Vec5& q, const IdealGas& gas);  ///< |u|/c

/// W(Q), seed eq. 2: W = (ρ, ρu, ρv, ρw, ρE), ρE = p/(γ − 1) + ρ|u|²/2. Throws
/// NumericalError for non-positive p, T or NaN.
inline Vec5 conservative_from_primitive(const Vec5& q, const IdealGas& gas) {
  check_primitive(q, "conservative_from_primitive");
  const double rho = density(q, gas);
  Vec5 w;
  w[0] = rho;
  w.segment<3>(1) = rho * velocity(q);
  w[4] = rho * (gas.cv() * q[kT] + 0.5 * velocity(q).squaredNorm());
  return w;
}
/// Q(W), inverse of the above. Throws NumericalError if ρ ≤ 0, p ≤ 0 or NaN.
Vec5 primitive_from_conservative(const Vec5& w, const IdealGas& gas);

/// ∂W/∂Q (Weiss & Smith 1995 eq. 5; fluid.md §1) with ρ_p = 1/(RT), ρ_T = −ρ/T.
Mat5 conservative_jacobian(const Vec5& q, const IdealGas& gas);

/// Inviscid flux through a face, seed eq. 2: F·S − w_f|S| W =
/// (ρU, ρuU + pS, ρHU + p w_f|S|), U = u·S − w_f|S|.
Vec5 inviscid_flux(const Vec5& q, const Vec3& s, const IdealGas& gas, double face_speed = 0.0);

/// ∂(inviscid_flux)/∂Q, analytic (same arguments).
Mat5 inviscid_flux_jacobian(const Vec5& q, const Vec3& s, const IdealGas& gas, double face_speed = 0.0);

}  // namespace fsi::fluid
