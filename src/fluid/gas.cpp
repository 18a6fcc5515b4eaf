#include "fluid/gas.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace fsi::fluid {

void throw_invalid_primitive(const Vec5& q, const char* where) {
  throw NumericalError(
      fmt::format("{}: invalid primitive state (p, u, v, w, T) = ({}, {}, {}, {}, {}); "
                  "need finite values with p > 0 and T > 0",
                  where, q[0], q[1], q[2], q[3], q[4]));
}

double mach_number(const Vec5& q, const IdealGas& gas) {
  return velocity(q).norm() / sound_speed(q, gas);
}

Vec5 primitive_from_conservative(const Vec5& w, const IdealGas& gas) {
  if (!w.allFinite() || !(w[0] > 0.0)) {
    throw NumericalError(
        fmt::format("primitive_from_conservative: invalid conservative state (ρ = {}, ρE = {}); "
                    "need finite values with ρ > 0",
                    w[0], w[4]));
  }
  const double rho = w[0];
  const Vec3 u = w.segment<3>(1) / rho;
  const double p = (gas.gamma - 1.0) * (w[4] - 0.5 * rho * u.squaredNorm());
  Vec5 q;
  q[kP] = p;
  q.segment<3>(kU) = u;
  q[kT] = p / (rho * gas.gas_constant);
  check_primitive(q, "primitive_from_conservative");
  return q;
}

// Weiss & Smith (1995) eq. 5; fluid.md §1.
Mat5 conservative_jacobian(const Vec5& q, const IdealGas& gas) {
  const double rho = density(q, gas);
  const double rho_p = 1.0 / (gas.gas_constant * q[kT]);
  const double rho_t = -rho / q[kT];
  const double h = total_enthalpy(q, gas);
  const Vec3 u = velocity(q);
  Mat5 m = Mat5::Zero();
  m(0, 0) = rho_p;
  m(0, 4) = rho_t;
  for (int i = 0; i < 3; ++i) {
    m(1 + i, 0) = rho_p * u[i];
    m(1 + i, 1 + i) = rho;
    m(1 + i, 4) = rho_t * u[i];
    m(4, 1 + i) = rho * u[i];
  }
  m(4, 0) = rho_p * h - 1.0;
  m(4, 4) = rho_t * h + rho * gas.cp();
  return m;
}

// seed eq. 2 with the grid-speed term of the moving-grid integral form
// (fluid.md §4): F·S − w_f|S| W.
Vec5 inviscid_flux(const Vec5& q, const Vec3& s, const IdealGas& gas, double face_speed) {
  const double rho = density(q, gas);
  const Vec3 u = velocity(q);
  const double area = s.norm();
  const double grid_flux = face_speed * area;
  const double un = u.dot(s) - grid_flux;
  Vec5 f;
  f[0] = rho * un;
  f.segment<3>(1) = rho * un * u + q[kP] * s;
  f[4] = rho * total_enthalpy(q, gas) * un + q[kP] * grid_flux;
  return f;
}

Mat5 inviscid_flux_jacobian(const Vec5& q, const Vec3& s, const IdealGas& gas, double face_speed) {
  const double rho = density(q, gas);
  const double rho_p = 1.0 / (gas.gas_constant * q[kT]);
  const double rho_t = -rho / q[kT];
  const Vec3 u = velocity(q);
  const double h = total_enthalpy(q, gas);
  const double grid_flux = face_speed * s.norm();
  const double un = u.dot(s) - grid_flux;
  Mat5 a = Mat5::Zero();
  // ∂/∂p
  a(0, 0) = rho_p * un;
  a.block<3, 1>(1, 0) = rho_p * un * u + s;
  a(4, 0) = rho_p * h * un + grid_flux;
  // ∂/∂u_j
  a.block<1, 3>(0, 1) = rho * s.transpose();
  a.block<3, 3>(1, 1) = rho * (un * Mat3::Identity() + u * s.transpose());
  a.block<1, 3>(4, 1) = rho * (un * u + h * s).transpose();
  // ∂/∂T
  a(0, 4) = rho_t * un;
  a.block<3, 1>(1, 4) = rho_t * un * u;
  a(4, 4) = (rho_t * h + rho * gas.cp()) * un;
  return a;
}

}  // namespace fsi::fluid
