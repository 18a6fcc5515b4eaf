#pragma once
// The non-dimensional fluid as a participant in SI units, for coupling it with the
// dimensional shell (seed §2.1: "non-dimensional governing equations under a
// free-stream condition"; §4.1: the Heathcote wing in water, U = 0.3 m/s).
//
// Units of the fluid solver (flow_conditions.hpp): density ρ∞, speed |u∞|, and one grid
// length unit L (metres per grid unit; 1 when the grid is built in metres). Hence
//   time      t = t̂ L/U          pressure  p = p̂ ρU²
//   force     F = F̂ ρU²L²        moment    M = M̂ ρU²L³        power  P = P̂ ρU³L²
//   length    x = x̂ L            rotation  θ = θ̂
// and Re = U L_ref/ν is the solver's Reynolds number with L_ref the chord. The Mach
// number is the solver's free parameter: water's own (U/c_water ≈ 2e-4) is not
// resolved; a preconditioned M∞ of a few hundredths gives loads independent of it
// (validation/heathcote/plunge_section.md).
//
// DimensionalFluid wraps a participant whose interface is (û, θ̂) → (F̂, M̂) per node
// (FluidParticipant) into one whose interface is (u [m], θ [rad]) → (F [N], M [N m]).

#include "core/types.hpp"
#include "coupling/coupled_step.hpp"

namespace fsi::coupling {

struct FluidUnits {
  double density = 1.0;  ///< ρ∞ [kg/m³]
  double speed = 1.0;    ///< |u∞| [m/s]
  double length = 1.0;   ///< metres per grid unit
  /// InputError naming the field unless all are finite and > 0.
  void validate() const;
  double time() const { return length / speed; }                 ///< s per time unit
  double pressure() const { return density * speed * speed; }    ///< Pa per unit
  double force() const { return pressure() * length * length; }  ///< N per unit
  double moment() const { return force() * length; }             ///< N m per unit
  double power() const { return force() * speed; }               ///< W per unit
};

class DimensionalFluid final : public CouplingParticipant {
 public:
  /// `nondimensional` must outlive the adapter. InputError for invalid units.
  DimensionalFluid(CouplingParticipant& nondimensional, const FluidUnits& units);

  /// (u, θ) [m, rad] per node → (F, M) [N, N m] per node.
  VecX solve(const VecX& displacement) override;
  void commit() override { fluid_.commit(); }
  const FluidUnits& units() const { return units_; }

  /// The conversions alone (6 entries per node).
  VecX displacement_to_grid(const VecX& si) const;
  VecX loads_to_si(const VecX& nondimensional) const;

 private:
  CouplingParticipant& fluid_;
  FluidUnits units_;
};

}  // namespace fsi::coupling
