#include "structure/base_motion.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <cmath>

#include "core/error.hpp"
#include "core/rotation.hpp"

namespace fsi::structure {
namespace {

void check_law(double amplitude, double omega, double phase, const Vec3& dir, const char* law,
               const char* dir_name) {
  if (!std::isfinite(amplitude))
    throw InputError(fmt::format("{} motion: amplitude = {} must be finite", law, amplitude));
  if (!(omega >= 0.0) || !std::isfinite(omega))
    throw InputError(
        fmt::format("{} motion: omega = {} must be a finite angular frequency >= 0 [rad/s]", law, omega));
  if (!std::isfinite(phase))
    throw InputError(fmt::format("{} motion: phase = {} must be finite", law, phase));
  if (!dir.allFinite() || dir.norm() == 0.0)
    throw InputError(fmt::format("{} motion: {} = ({}, {}, {}) must be a finite non-zero vector", law,
                                 dir_name, dir.x(), dir.y(), dir.z()));
}

}  // namespace

// seed eqs. 25-26
Vec6 BaseMotion::frame_acceleration(const Vec3& x, double t) const {
  const Vec3 th_dd = angular_acceleration(t);
  Vec6 am;
  am.head<3>() = th_dd.cross(x - pivot()) + acceleration(t);  // seed eq. 26a
  am.tail<3>() = th_dd;                                       // seed eq. 26b
  return am;
}

Vec3 BaseMotion::point_position(const Vec3& x, double t) const {
  return pivot() + rotation::exp_map(rotation(t)) * (x - pivot()) + displacement(t);
}

// Fixed axis: Ṙ = Spin(θ̇) R, so ẋ = θ̇ × r + u̇ with r = R (X − pivot).
Vec3 BaseMotion::point_velocity(const Vec3& x, double t) const {
  const Vec3 r = rotation::exp_map(rotation(t)) * (x - pivot());
  return angular_velocity(t).cross(r) + velocity(t);
}

// ẍ = θ̈ × r + θ̇ × (θ̇ × r) + ü.
Vec3 BaseMotion::point_acceleration(const Vec3& x, double t) const {
  const Vec3 r = rotation::exp_map(rotation(t)) * (x - pivot());
  const Vec3 w = angular_velocity(t);
  return angular_acceleration(t).cross(r) + w.cross(w.cross(r)) + acceleration(t);
}

PlungeMotion::PlungeMotion(double amplitude, double omega, double phase, const Vec3& direction,
                           double ramp_time)
    : z0_(amplitude), omega_(omega), phase_(phase), ramp_(ramp_time) {
  check_law(amplitude, omega, phase, direction, "plunge", "direction");
  if (!(ramp_time >= 0.0) || !std::isfinite(ramp_time))
    throw InputError(fmt::format("plunge motion: ramp time = {} must be finite and >= 0 [s]", ramp_time));
  n_ = direction.normalized();
}

namespace {
// The start ramp r(t) and its first two derivatives (PlungeMotion) for t < T_r (the
// callers take the plain law from T_r on): the quintic smoothstep of τ = t/T_r, 0 before 0.
struct Ramp {
  double r = 0.0, dr = 0.0, ddr = 0.0;
};
Ramp ramp_at(double t, double tr) {
  if (t <= 0.0) return {};
  const double s = t / tr;
  return {s * s * s * (10.0 + s * (-15.0 + 6.0 * s)), 30.0 * s * s * (1.0 - s) * (1.0 - s) / tr,
          60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (tr * tr)};
}
}  // namespace

// seed §4.1: root plunge z0 sin(ωt + φ) (seed eq. 26a with θ_p = 0), times the start
// ramp r(t) (an addition to the seed; r = 1 by default): u = r s, u' = r' s + r s',
// u'' = r'' s + 2 r' s' + r s''.
Vec3 PlungeMotion::displacement(double t) const {
  if (ramp_ <= 0.0 || t >= ramp_) return z0_ * std::sin(omega_ * t + phase_) * n_;
  return ramp_at(t, ramp_).r * z0_ * std::sin(omega_ * t + phase_) * n_;
}
Vec3 PlungeMotion::velocity(double t) const {
  if (ramp_ <= 0.0 || t >= ramp_) return z0_ * omega_ * std::cos(omega_ * t + phase_) * n_;
  const Ramp g = ramp_at(t, ramp_);
  const double s = std::sin(omega_ * t + phase_), c = std::cos(omega_ * t + phase_);
  return z0_ * (g.dr * s + g.r * omega_ * c) * n_;
}
Vec3 PlungeMotion::acceleration(double t) const {
  if (ramp_ <= 0.0 || t >= ramp_) return -z0_ * omega_ * omega_ * std::sin(omega_ * t + phase_) * n_;
  const Ramp g = ramp_at(t, ramp_);
  const double s = std::sin(omega_ * t + phase_), c = std::cos(omega_ * t + phase_);
  return z0_ * (g.ddr * s + 2.0 * g.dr * omega_ * c - g.r * omega_ * omega_ * s) * n_;
}

FlapMotion::FlapMotion(double amplitude, double omega, double phase, const Vec3& axis, const Vec3& pivot)
    : theta0_(amplitude), omega_(omega), phase_(phase), pivot_(pivot) {
  check_law(amplitude, omega, phase, axis, "flap", "axis");
  if (!pivot.allFinite()) throw InputError("flap motion: pivot must be finite");
  e_ = axis.normalized();
}

Vec3 FlapMotion::rotation(double t) const {
  return theta0_ * std::sin(omega_ * t + phase_) * e_;
}
Vec3 FlapMotion::angular_velocity(double t) const {
  return theta0_ * omega_ * std::cos(omega_ * t + phase_) * e_;
}
Vec3 FlapMotion::angular_acceleration(double t) const {
  return -theta0_ * omega_ * omega_ * std::sin(omega_ * t + phase_) * e_;
}

std::unique_ptr<BaseMotion> make_base_motion(const BaseMotionParameters& p, const std::string& where) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  try {
    if (p.type == "plunge") return std::make_unique<PlungeMotion>(p.amplitude, p.omega, p.phase, p.direction);
    if (p.type == "flap") return std::make_unique<FlapMotion>(p.amplitude, p.omega, p.phase, p.axis, p.pivot);
    if (p.type == "none") return std::make_unique<NoMotion>();
  } catch (const InputError& e) {
    throw InputError(prefix + e.what());
  }
  throw InputError(fmt::format(
      "{}base motion type = \"{}\" is unknown; allowed: \"plunge\", \"flap\", \"none\"", prefix, p.type));
}

}  // namespace fsi::structure
