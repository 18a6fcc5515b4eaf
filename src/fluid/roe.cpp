#include "fluid/roe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "fluid/preconditioner.hpp"

namespace fsi::fluid {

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
//
// One pass over the face (the residual's innermost call, once per face and product): the
// same algebra as the composition
//   q̂ = face_average, U_r = face_reference_velocity, ΔQ̃ = (∂W/∂Q)⁻¹(q̂) ΔW,
//   d = preconditioned_dissipation(q̂, n̂, U_r, ΔQ̃), F = ½(F_L + F_R) − ½|S| d,
// with each density, enthalpy, sound speed and reciprocal formed once instead of in every
// helper (the composition took 7 square roots and ~20 divisions per face, this 5 and 8) and
// without re-checking states already checked. test_roe compares it with the composition of
// the public helpers (the matrix forms of ΔQ̃ and Γ|Γ⁻¹A|) to rounding.
Vec5 roe_flux(const Vec5& ql, const Vec5& qr, const Vec3& s, double ur, const IdealGas& gas,
              const RoeOptions& o, double face_speed) {
  const double area = s.norm();
  if (!(area > 0.0) || !s.allFinite())
    throw NumericalError(
        fmt::format("roe_flux: face area vector ({}, {}, {}) is degenerate", s[0], s[1], s[2]));
  check_primitive(ql, "face_average (left)");
  check_primitive(qr, "face_average (right)");
  const double r_gas = gas.gas_constant, cp = gas.cp(), cv = gas.cv(), inv_cp = 1.0 / cp;
  // the two sides: ρ, u, |u|², H
  const double rho_l = ql[kP] / (r_gas * ql[kT]), rho_r = qr[kP] / (r_gas * qr[kT]);
  const Vec3 u_l = velocity(ql), u_r = velocity(qr);
  const double k_l = 0.5 * u_l.squaredNorm(), k_r = 0.5 * u_r.squaredNorm();
  const double h_l = cp * ql[kT] + k_l, h_r = cp * qr[kT] + k_r;
  // face state q̂ (face_average): ρ̂, û, T̂, Ĥ
  double rho, t;
  Vec3 u;
  if (o.average == FaceAverage::arithmetic) {
    const Vec5 qf = 0.5 * (ql + qr);
    t = qf[kT];
    rho = qf[kP] / (r_gas * t);
    u = velocity(qf);
  } else {
    const double sl = std::sqrt(rho_l), sr = std::sqrt(rho_r);
    const double inv = 1.0 / (sl + sr);
    const double wl = sl * inv, wr = sr * inv;
    u = wl * u_l + wr * u_r;
    t = (wl * h_l + wr * h_r - 0.5 * u.squaredNorm()) * inv_cp;
    rho = sl * sr;
    if (!std::isfinite(t) || !(t > 0.0) || !(rho > 0.0)) [[unlikely]] {
      Vec5 qf;
      qf << rho * r_gas * t, u, t;
      check_primitive(qf, "face_average (Roe state)");
    }
  }
  const double h = cp * t + 0.5 * u.squaredNorm();
  const double c = std::sqrt(gas.gamma * r_gas * t);
  double urf = c;  // face_reference_velocity
  if (o.precondition) {
    if (!std::isfinite(ur) || !(ur > 0.0))
      throw NumericalError(
          fmt::format("roe_flux: face reference velocity U_r = {} must be finite and > 0", ur));
    urf = std::min(ur, c);
  }
  // ΔQ̃ = (∂W/∂Q)⁻¹ ΔW in closed form, ΔW = W_R − W_L: with K as in preconditioner.cpp,
  // K ΔW = (Δρ, Δ(ρu) − ûΔρ, Δ(ρE) − ĤΔρ − û·(Δ(ρu) − ûΔρ)) and
  // K ∂W/∂Q = [ρ_p 0 ρ_T; 0 ρI 0; −1 0 ρc_p].
  const double inv_rho = 1.0 / rho;
  const double rho_p = 1.0 / (r_gas * t), rho_t = -rho * r_gas * rho_p;  // ρ_T = −ρ/T
  const double dw0 = rho_r - rho_l;
  const Vec3 dwm = rho_r * u_r - rho_l * u_l;
  const double dw4 = rho_r * (cv * qr[kT] + k_r) - rho_l * (cv * ql[kT] + k_l);
  const Vec3 km = dwm - u * dw0;
  const double ke = dw4 - h * dw0 - u.dot(km);
  const double inv_det = 1.0 / (rho_p * rho * cp + rho_t);
  const double jp = (dw0 * rho * cp - rho_t * ke) * inv_det;
  const Vec3 ju = km * inv_rho;
  const double jt = (rho_p * ke + dw0) * inv_det;
  // |Γ⁻¹A| ΔQ̃ (absolute_jacobian): |V| ΔQ̃ + w₊ r₊ (l₊·ΔQ̃) + w₋ r₋ (l₋·ΔQ̃)
  const Vec3 n = s / area;
  const double vn = u.dot(n) - face_speed;
  const double alpha = 0.5 * (1.0 - (urf * urf) / (c * c));
  const double u_prime = vn * (1.0 - alpha);
  const double c_prime = std::sqrt(alpha * alpha * vn * vn + urf * urf);
  const double delta = o.entropy_fraction * (std::abs(u_prime) + c_prime);
  const double av = std::abs(vn);
  const double wp = harten_abs(u_prime + c_prime, delta) - av;
  const double wm = harten_abs(u_prime - c_prime, delta) - av;
  const double dp = -alpha * vn + c_prime, dm = -alpha * vn - c_prime;
  const double half_inv_c = 0.5 / c_prime;
  const double nju = n.dot(ju);
  const double lp = jp * inv_rho * half_inv_c - dm * half_inv_c * nju;   // l₊·ΔQ̃
  const double lm = -jp * inv_rho * half_inv_c + dp * half_inv_c * nju;  // l₋·ΔQ̃
  const double ap = wp * lp, am = wm * lm;
  const double vp = av * jp + rho * (ap * dp + am * dm);
  const Vec3 vu = av * ju + (ap + am) * n;
  const double vt = av * jt + (ap * dp + am * dm) * inv_cp;
  // Γ v (apply_preconditioning_matrix), θ = 1/U_r² − ρ_T/(ρ c_p)
  const double theta = 1.0 / (urf * urf) + r_gas * rho_p * inv_cp;
  const double sc = theta * vp + rho_t * vt;
  Vec5 d;
  d[0] = sc;
  d.segment<3>(1) = sc * u + rho * vu;
  d[4] = h * sc - vp + rho * (cp * vt + u.dot(vu));
  // ½(F_L + F_R) (inviscid_flux, relative to the face)
  const double grid_flux = face_speed * area;
  const double un_l = u_l.dot(s) - grid_flux, un_r = u_r.dot(s) - grid_flux;
  Vec5 f;
  f[0] = 0.5 * (rho_l * un_l + rho_r * un_r);
  f.segment<3>(1) = 0.5 * ((rho_l * un_l) * u_l + (rho_r * un_r) * u_r + (ql[kP] + qr[kP]) * s);
  f[4] = 0.5 * (rho_l * h_l * un_l + rho_r * h_r * un_r + (ql[kP] + qr[kP]) * grid_flux);
  f -= (0.5 * area) * d;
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
