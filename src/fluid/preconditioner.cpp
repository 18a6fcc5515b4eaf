#include "fluid/preconditioner.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace fsi::fluid {
namespace {

void check_ur(double ur, const char* where) {
  if (!std::isfinite(ur) || !(ur > 0.0))
    throw NumericalError(fmt::format("{}: reference velocity U_r = {} must be finite and > 0", where, ur));
}

// Two unit tangents completing n̂ to a right-handed orthonormal basis.
void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
  int k = 0;
  n.cwiseAbs().minCoeff(&k);
  t1 = n.cross(Vec3::Unit(k)).normalized();
  t2 = n.cross(t1);
}

}  // namespace

void validate(const PreconditionerOptions& o) {
  auto bad = [](const char* key, double v, const char* allowed) {
    throw InputError(fmt::format("preconditioner: {} = {} is not allowed; need {}", key, v, allowed));
  };
  if (!std::isfinite(o.pressure_coefficient) || o.pressure_coefficient < 0.0)
    bad("pressure_coefficient", o.pressure_coefficient, "a finite value >= 0");
  if (!std::isfinite(o.cutoff) || !(o.cutoff > 0.0) || o.cutoff > 1.0)
    bad("cutoff", o.cutoff, "0 < value <= 1");
  if (!std::isfinite(o.free_stream_fraction) || o.free_stream_fraction < 0.0)
    bad("free_stream_fraction", o.free_stream_fraction, "a finite value >= 0");
  if (!std::isfinite(o.free_stream_speed) || o.free_stream_speed < 0.0)
    bad("free_stream_speed", o.free_stream_speed, "a finite value >= 0");
}

// Weiss & Smith (1995) eqs. 18-20 with the free-stream floor of Turkel, Radespiel & Kroll (1997).
double reference_velocity(const Vec5& q, const IdealGas& gas, const PreconditionerOptions& o,
                          double cell_size, double pressure_jump) {
  check_primitive(q, "reference_velocity");
  const double c = sound_speed(q, gas);
  if (!o.enabled) return c;
  const double rho = density(q, gas);
  double ur = std::max({velocity(q).norm(), o.cutoff * c, o.free_stream_fraction * o.free_stream_speed});
  if (o.viscous_limit && cell_size > 0.0) ur = std::max(ur, gas.viscosity / (rho * cell_size));
  if (o.pressure_limit && pressure_jump > 0.0)
    ur = std::max(ur, o.pressure_coefficient * std::sqrt(pressure_jump / rho));
  return std::min(c, ur);
}

double pseudo_time_reference_velocity(double ur, double floor, const Vec5& q, const IdealGas& gas) {
  if (!(floor > 0.0)) return ur;
  return std::min(sound_speed(q, gas), std::max(ur, floor));
}

// seed eq. 1; Weiss & Smith (1995) eq. 17.
double theta(const Vec5& q, double ur, const IdealGas& gas) {
  const double rho_t_over_rho = -1.0 / q[kT];  // ρ_T/ρ for an ideal gas
  return 1.0 / (ur * ur) - rho_t_over_rho / gas.cp();
}

// seed eq. 1; Weiss & Smith (1995) eq. 16.
Mat5 preconditioning_matrix(const Vec5& q, double ur, const IdealGas& gas) {
  check_ur(ur, "preconditioning_matrix");
  Mat5 g = conservative_jacobian(q, gas);
  const double th = theta(q, ur, gas);
  const double h = total_enthalpy(q, gas);
  g(0, 0) = th;
  g.block<3, 1>(1, 0) = th * velocity(q);
  g(4, 0) = th * h - 1.0;
  return g;
}

// Derivation (fluid.md §1). Premultiplying by K (continuity row C; momentum
// rows M − u C; energy row E − H C − u·(M − u C)) turns Γ and A_n into
//   KΓ = [Θ 0 ρ_T; 0 ρI 0; −1 0 ρc_p],
//   KA = [Vρ_p ρn̂ᵀ Vρ_T; n̂ ρVI 0; −V 0 ρc_pV].
// The energy row gives (λ − V)(ρc_p δT − δp) = 0, momentum δu = n̂δp/(ρ(λ − V)),
// continuity then (λ − V)(λ − βU_r²V) = U_r² with β = ρ_p + ρ_T/(ρc_p) = 1/c².
AcousticSpeeds acoustic_speeds(const Vec5& q, const Vec3& n, double ur, const IdealGas& gas,
                               double face_speed) {
  check_ur(ur, "acoustic_speeds");
  const double c = sound_speed(q, gas);
  const double vn = velocity(q).dot(n) - face_speed;
  const double alpha = 0.5 * (1.0 - (ur * ur) / (c * c));
  return {vn * (1.0 - alpha), std::sqrt(alpha * alpha * vn * vn + ur * ur)};
}

double spectral_radius(const Vec5& q, const Vec3& n, double ur, const IdealGas& gas, double face_speed) {
  const AcousticSpeeds a = acoustic_speeds(q, n, ur, gas, face_speed);
  return std::abs(a.u_prime) + a.c_prime;
}

PreconditionedEigensystem preconditioned_eigensystem(const Vec5& q, const Vec3& n, double ur,
                                                     const IdealGas& gas, double face_speed) {
  check_primitive(q, "preconditioned_eigensystem");
  const AcousticSpeeds a = acoustic_speeds(q, n, ur, gas, face_speed);
  const double rho = density(q, gas);
  const double cp = gas.cp();
  const double c = sound_speed(q, gas);
  const double vn = velocity(q).dot(n) - face_speed;
  const double alpha = 0.5 * (1.0 - (ur * ur) / (c * c));
  const double cpr = a.c_prime;
  const double dp = -alpha * vn + cpr, dm = -alpha * vn - cpr;
  Vec3 t1, t2;
  tangents(n, t1, t2);

  PreconditionedEigensystem e;
  e.eigenvalues << vn, vn, vn, a.u_prime + cpr, a.u_prime - cpr;
  e.right.setZero();
  e.right(kT, 0) = 1.0;
  e.right.block<3, 1>(kU, 1) = t1;
  e.right.block<3, 1>(kU, 2) = t2;
  e.right(kP, 3) = rho * dp;
  e.right.block<3, 1>(kU, 3) = n;
  e.right(kT, 3) = dp / cp;
  e.right(kP, 4) = rho * dm;
  e.right.block<3, 1>(kU, 4) = n;
  e.right(kT, 4) = dm / cp;

  e.left.setZero();
  e.left(0, kP) = -1.0 / (rho * cp);
  e.left(0, kT) = 1.0;
  e.left.block<1, 3>(1, kU) = t1.transpose();
  e.left.block<1, 3>(2, kU) = t2.transpose();
  e.left(3, kP) = 1.0 / (2.0 * rho * cpr);
  e.left.block<1, 3>(3, kU) = (-dm / (2.0 * cpr)) * n.transpose();
  e.left(4, kP) = -1.0 / (2.0 * rho * cpr);
  e.left.block<1, 3>(4, kU) = (dp / (2.0 * cpr)) * n.transpose();
  return e;
}

Vec5 apply_preconditioning_matrix(const Vec5& q, double ur, const IdealGas& gas, const Vec5& v) {
  check_ur(ur, "apply_preconditioning_matrix");
  const double rho = density(q, gas);
  const double rho_t = -rho / q[kT];  // ideal gas
  const Vec3 u = velocity(q);
  const double s = theta(q, ur, gas) * v[kP] + rho_t * v[kT];
  const Vec3 du = v.segment<3>(kU);
  Vec5 out;
  out << s, s * u + rho * du, total_enthalpy(q, gas) * s - v[kP] + rho * (gas.cp() * v[kT] + u.dot(du));
  return out;
}

// Harten (1983), J. Comput. Phys. 49:357-393, eq. 3.22.
double harten_abs(double lambda, double delta) {
  const double a = std::abs(lambda);
  if (!(delta > 0.0) || a >= delta) return a;
  return 0.5 * (lambda * lambda + delta * delta) / delta;
}

namespace {

// |Γ⁻¹A| = |V| I + w₊ r₊ l₊ᵀ + w₋ r₋ l₋ᵀ (Weiss & Smith 1995 eq. 24; the acoustic
// projectors of preconditioned_eigensystem, w± = |λ±| − |V| with Harten's fix).
struct AbsoluteJacobian {
  double av, wp, wm;
  Vec5 rp, rm, lp, lm;
};

AbsoluteJacobian absolute_jacobian(const Vec5& q, const Vec3& n, double ur, const IdealGas& gas,
                                   double entropy_fraction, double face_speed) {
  const AcousticSpeeds a = acoustic_speeds(q, n, ur, gas, face_speed);
  const double rho = density(q, gas);
  const double cp = gas.cp();
  const double c = sound_speed(q, gas);
  const double vn = velocity(q).dot(n) - face_speed;
  const double alpha = 0.5 * (1.0 - (ur * ur) / (c * c));
  const double cpr = a.c_prime;
  const double delta = entropy_fraction * (std::abs(a.u_prime) + cpr);
  AbsoluteJacobian j;
  j.av = std::abs(vn);
  j.wp = harten_abs(a.u_prime + cpr, delta) - j.av;
  j.wm = harten_abs(a.u_prime - cpr, delta) - j.av;
  const double dp = -alpha * vn + cpr, dm = -alpha * vn - cpr;
  j.rp << rho * dp, n, dp / cp;
  j.rm << rho * dm, n, dm / cp;
  j.lp << 1.0 / (2.0 * rho * cpr), (-dm / (2.0 * cpr)) * n, 0.0;
  j.lm << -1.0 / (2.0 * rho * cpr), (dp / (2.0 * cpr)) * n, 0.0;
  return j;
}

}  // namespace

// Dissipation matrix of the preconditioned Roe flux (Weiss & Smith 1995 eq. 24).
Mat5 preconditioned_dissipation_matrix(const Vec5& q, const Vec3& n, double ur, const IdealGas& gas,
                                       double entropy_fraction, double face_speed) {
  check_primitive(q, "preconditioned_dissipation_matrix");
  const AbsoluteJacobian j = absolute_jacobian(q, n, ur, gas, entropy_fraction, face_speed);
  const Mat5 abs_a =
      j.av * Mat5::Identity() + j.wp * j.rp * j.lp.transpose() + j.wm * j.rm * j.lm.transpose();
  return preconditioning_matrix(q, ur, gas) * abs_a;
}

Vec5 preconditioned_dissipation(const Vec5& q, const Vec3& n, double ur, const IdealGas& gas,
                                double entropy_fraction, double face_speed, const Vec5& jump) {
  check_primitive(q, "preconditioned_dissipation");
  const AbsoluteJacobian j = absolute_jacobian(q, n, ur, gas, entropy_fraction, face_speed);
  const Vec5 v = j.av * jump + (j.wp * j.lp.dot(jump)) * j.rp + (j.wm * j.lm.dot(jump)) * j.rm;
  return apply_preconditioning_matrix(q, ur, gas, v);
}

}  // namespace fsi::fluid
