#include "fluid/roe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "fluid/preconditioner.hpp"

namespace fsi::fluid {
namespace {

// ΔQ̃ = (∂W/∂Q)⁻¹ ΔW in closed form: with K as in preconditioner.cpp,
// K ΔW = (Δρ, Δ(ρu) − ûΔρ, Δ(ρE) − ĤΔρ − û·(Δ(ρu) − ûΔρ)) and
// K ∂W/∂Q = [ρ_p 0 ρ_T; 0 ρI 0; −1 0 ρc_p].
Vec5 primitive_jump(const Vec5& qf, const Vec5& dw, const IdealGas& gas) {
  const double rho = density(qf, gas);
  const double rho_p = 1.0 / (gas.gas_constant * qf[kT]);
  const double rho_t = -rho / qf[kT];
  const double cp = gas.cp();
  const Vec3 u = velocity(qf);
  const double h = total_enthalpy(qf, gas);
  const double kc = dw[0];
  const Vec3 km = dw.segment<3>(1) - u * dw[0];
  const double ke = dw[4] - h * dw[0] - u.dot(km);
  const double det = rho_p * rho * cp + rho_t;
  Vec5 dq;
  dq[kP] = (kc * rho * cp - rho_t * ke) / det;
  dq.segment<3>(kU) = km / rho;
  dq[kT] = (rho_p * ke + kc) / det;
  return dq;
}

}  // namespace

void validate(const RoeOptions& o) {
  if (!std::isfinite(o.entropy_fraction) || o.entropy_fraction < 0.0 || o.entropy_fraction > 1.0)
    throw InputError(
        fmt::format("roe: entropy_fraction = {} is not allowed; need 0 <= value <= 1", o.entropy_fraction));
}

// Roe (1981) eq. 3.12 average.
Vec5 face_average(const Vec5& ql, const Vec5& qr, const IdealGas& gas, FaceAverage average) {
  check_primitive(ql, "face_average (left)");
  check_primitive(qr, "face_average (right)");
  if (average == FaceAverage::arithmetic) return 0.5 * (ql + qr);
  const double rl = density(ql, gas), rr = density(qr, gas);
  const double sl = std::sqrt(rl), sr = std::sqrt(rr);
  const double wl = sl / (sl + sr), wr = sr / (sl + sr);
  const Vec3 u = wl * velocity(ql) + wr * velocity(qr);
  const double h = wl * total_enthalpy(ql, gas) + wr * total_enthalpy(qr, gas);
  const double t = (h - 0.5 * u.squaredNorm()) / gas.cp();
  Vec5 q;
  q << sl * sr * gas.gas_constant * t, u, t;
  check_primitive(q, "face_average (Roe state)");
  return q;
}

double face_reference_velocity(const Vec5& qf, double ur, const IdealGas& gas, const RoeOptions& o) {
  const double c = sound_speed(qf, gas);
  if (!o.precondition) return c;
  if (!std::isfinite(ur) || !(ur > 0.0))
    throw NumericalError(
        fmt::format("roe_flux: face reference velocity U_r = {} must be finite and > 0", ur));
  return std::min(ur, c);
}

// seed eq. 1-2 convective term; Roe (1981); Weiss & Smith (1995) eq. 24.
Vec5 roe_flux(const Vec5& ql, const Vec5& qr, const Vec3& s, double ur, const IdealGas& gas,
              const RoeOptions& o, double face_speed) {
  const double area = s.norm();
  if (!(area > 0.0) || !s.allFinite())
    throw NumericalError(
        fmt::format("roe_flux: face area vector ({}, {}, {}) is degenerate", s[0], s[1], s[2]));
  const Vec5 qf = face_average(ql, qr, gas, o.average);
  const Vec3 n = s / area;
  const double urf = face_reference_velocity(qf, ur, gas, o);
  const Vec5 dw = conservative_from_primitive(qr, gas) - conservative_from_primitive(ql, gas);
  const Vec5 d = preconditioned_dissipation(qf, n, urf, gas, o.entropy_fraction, face_speed,
                                            primitive_jump(qf, dw, gas));
  const Vec5 f = 0.5 * (inviscid_flux(ql, s, gas, face_speed) + inviscid_flux(qr, s, gas, face_speed)) -
                 (0.5 * area) * d;
  if (!f.allFinite()) throw NumericalError("roe_flux: non-finite flux");
  return f;
}

RoeJacobians roe_flux_jacobians(const Vec5& ql, const Vec5& qr, const Vec3& s, double ur, const IdealGas& gas,
                                const RoeOptions& o, double face_speed) {
  const double area = s.norm();
  if (!(area > 0.0) || !s.allFinite())
    throw NumericalError(
        fmt::format("roe_flux_jacobians: face area vector ({}, {}, {}) is degenerate", s[0], s[1], s[2]));
  const Vec5 qf = face_average(ql, qr, gas, o.average);
  const double urf = face_reference_velocity(qf, ur, gas, o);
  const Mat5 d =
      area * preconditioned_dissipation_matrix(qf, s / area, urf, gas, o.entropy_fraction, face_speed);
  RoeJacobians j;
  j.left = 0.5 * (inviscid_flux_jacobian(ql, s, gas, face_speed) + d);
  j.right = 0.5 * (inviscid_flux_jacobian(qr, s, gas, face_speed) - d);
  return j;
}

}  // namespace fsi::fluid
