#pragma once
// Prescribed rigid-body motion of the wing support (seed §3.3, eqs. 24-26):
// the structure is solved in a frame attached to the support, and the support's
// acceleration a_m enters as the moving-frame inertial load (seed eq. 24; the
// physically right sign is f_Km = f_k + M a_m, see cr_inertia.hpp).
//
// Laws (t in s, ω in rad/s, φ in rad):
//   "plunge": u_p(t) = z0 sin(ωt + φ) n        (n: unit direction), θ_p = 0
//   "flap":   θ_p(t) = θ0 sin(ωt + φ) e        (e: unit root axis through `pivot`), u_p = 0
//   "none":   no motion.
// The absolute position of a material point X is x(X, t) = pivot + R(θ_p)(X − pivot) + u_p.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/types.hpp"

namespace fsi::structure {

using Vec6 = Eigen::Matrix<double, 6, 1>;

class BaseMotion {
 public:
  virtual ~BaseMotion() = default;
  virtual std::string type() const = 0;
  /// Support translation u_p and its first two time derivatives.
  virtual Vec3 displacement(double t) const = 0;
  virtual Vec3 velocity(double t) const = 0;
  virtual Vec3 acceleration(double t) const = 0;
  /// Support rotation vector θ_p and its derivatives (a fixed axis, so θ̇_p is
  /// also the angular velocity and θ̈_p the angular acceleration).
  virtual Vec3 rotation(double t) const = 0;
  virtual Vec3 angular_velocity(double t) const = 0;
  virtual Vec3 angular_acceleration(double t) const = 0;
  /// The point the rotation is about (the root axis); zero for plunge and none.
  virtual Vec3 pivot() const { return Vec3::Zero(); }

  /// a_m of a node at X (seed eqs. 25-26):
  ///   a_m,u = Spin(θ̈_p) X_p + ü_p,  a_m,θ = θ̈_p,  with X_p = X − pivot.
  /// Deviation note: this is the seed's form, linear in the support rotation: it
  /// omits the centripetal term θ̇_p × (θ̇_p × X_p) and uses the undeformed X_p.
  /// It is exact for plunge; for flapping see point_acceleration() for the exact one.
  Vec6 frame_acceleration(const Vec3& x, double t) const;

  /// Exact rigid motion of the material point X: position, velocity and
  /// acceleration of pivot + R(θ_p(t))(X − pivot) + u_p(t).
  Vec3 point_position(const Vec3& x, double t) const;
  Vec3 point_velocity(const Vec3& x, double t) const;
  Vec3 point_acceleration(const Vec3& x, double t) const;
};

class NoMotion final : public BaseMotion {
 public:
  std::string type() const override { return "none"; }
  Vec3 displacement(double) const override { return Vec3::Zero(); }
  Vec3 velocity(double) const override { return Vec3::Zero(); }
  Vec3 acceleration(double) const override { return Vec3::Zero(); }
  Vec3 rotation(double) const override { return Vec3::Zero(); }
  Vec3 angular_velocity(double) const override { return Vec3::Zero(); }
  Vec3 angular_acceleration(double) const override { return Vec3::Zero(); }
};

/// u_p = r(t) z0 sin(ωt + φ) n, with the start ramp r = 1 (default) or, for a ramp time
/// T_r > 0, the quintic smoothstep r = 10τ³ − 15τ⁴ + 6τ⁵ of τ = t/T_r on [0, T_r] (0 before,
/// 1 after): r, r' and r'' are continuous, so the support's velocity and acceleration
/// are too, and a run from rest starts without the jump of the support's acceleration
/// that excites the structure's free modes (their start-up transient decays over
/// ln(100)/(2πζf₁) s, many periods for a lightly damped mode).
class PlungeMotion final : public BaseMotion {
 public:
  /// Throws InputError for a non-finite z0, ω < 0, a non-finite φ, a zero direction or a
  /// ramp time that is negative or not finite.
  PlungeMotion(double amplitude, double omega, double phase, const Vec3& direction, double ramp_time = 0.0);
  std::string type() const override { return "plunge"; }
  Vec3 displacement(double t) const override;
  Vec3 velocity(double t) const override;
  Vec3 acceleration(double t) const override;
  Vec3 rotation(double) const override { return Vec3::Zero(); }
  Vec3 angular_velocity(double) const override { return Vec3::Zero(); }
  Vec3 angular_acceleration(double) const override { return Vec3::Zero(); }
  double ramp_time() const { return ramp_; }

 private:
  double z0_, omega_, phase_, ramp_;
  Vec3 n_;
};

/// θ_p = θ0 sin(ωt + φ) e about the axis e through `pivot`.
class FlapMotion final : public BaseMotion {
 public:
  /// Throws InputError for a non-finite θ0, ω < 0, a non-finite φ or a zero axis.
  FlapMotion(double amplitude, double omega, double phase, const Vec3& axis, const Vec3& pivot);
  std::string type() const override { return "flap"; }
  Vec3 displacement(double) const override { return Vec3::Zero(); }
  Vec3 velocity(double) const override { return Vec3::Zero(); }
  Vec3 acceleration(double) const override { return Vec3::Zero(); }
  Vec3 rotation(double t) const override;
  Vec3 angular_velocity(double t) const override;
  Vec3 angular_acceleration(double t) const override;
  Vec3 pivot() const override { return pivot_; }

 private:
  double theta0_, omega_, phase_;
  Vec3 e_, pivot_;
};

/// Parameters of make_base_motion (what a case file's [structure.base_motion] holds).
struct BaseMotionParameters {
  std::string type = "none";       ///< "plunge", "flap" or "none"
  double amplitude = 0.0;          ///< z0 [m] (plunge) or θ0 [rad] (flap)
  double omega = 0.0;              ///< angular frequency ω = 2π f [rad/s]
  double phase = 0.0;              ///< φ [rad]
  Vec3 direction = Vec3::UnitZ();  ///< plunge direction n
  Vec3 axis = Vec3::UnitX();       ///< flapping axis e
  Vec3 pivot = Vec3::Zero();       ///< a point of the flapping axis
};

/// Builds the law named by p.type; throws InputError naming the allowed types
/// for an unknown one (`where` prefixes the message, e.g. "case.toml [structure.base_motion]").
std::unique_ptr<BaseMotion> make_base_motion(const BaseMotionParameters& p, const std::string& where = "");

}  // namespace fsi::structure
