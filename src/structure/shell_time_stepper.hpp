#pragma once
// One shell time step at a time, for a driver loop (the shell_dynamic case, and
// the FSI coupling's sub-iterations): the nonlinear shell (ShellDynamics) under a
// prescribed support motion, integrated by HHT-α (HhtIntegrator), with external
// nodal loads that the driver may change before every attempt of a step.
//
// Protocol (the committed/trial split of hht.hpp):
//   start(t0)                   at rest relative to the support, dynamic equilibrium
//   restore(state)              committed state from a checkpoint instead
//   set_external_force(f, m)    nodal loads in absolute axes, applied at t_{n+1}
//   advance(dt)                 trial state at t_n + dt from the committed one;
//                               calling it again (new loads) redoes the step from
//                               the committed state, warm-started from the last trial
//   commit() / undo()           accept the trial / drop it
// Results (displacements, rotations, velocities: absolute axes, every node) are those
// of the trial while there is one, else of the committed state.
//
// The external load enters the HHT residual at t_{n+1} with weight (1 + α), and the
// load of the committed state at t_n (the one in force when it was committed) with
// −α: set the new load before advance(), and keep it in force until commit().

#include <memory>
#include <vector>

#include "core/types.hpp"
#include "structure/base_motion.hpp"
#include "structure/hht.hpp"
#include "structure/shell_dynamics.hpp"

namespace fsi::structure {

class ShellModel;
class LoadSet;

class ShellTimeStepper {
 public:
  /// `model` (finalized) and `loads` (may be null) must outlive the stepper; `motion`
  /// may be null (no motion). Throws InputError for invalid options (hht.hpp,
  /// shell_dynamics.hpp).
  ShellTimeStepper(ShellModel& model, std::shared_ptr<const BaseMotion> motion,
                   const ShellDynamicsOptions& dynamics, const HhtOptions& hht,
                   const LoadSet* loads = nullptr);

  /// Committed state at t0: undeformed, at rest relative to the support (in the
  /// absolute frame moving with it), acceleration from dynamic equilibrium.
  void start(double t0 = 0.0);
  /// Committed state from a stored one (q, v, a and time; the residual pieces are
  /// recomputed at that state). Throws InputError for sizes that do not fit.
  void restore(double time, const VecX& q, const VecX& v, const VecX& a);

  /// External nodal loads in absolute axes (one force per node; moments optional).
  void set_external_force(const std::vector<Vec3>& forces, const std::vector<Vec3>& moments = {});

  /// Rayleigh coefficients of the states computed from now on (HhtIntegrator::
  /// set_rayleigh_damping): a damping that varies in time is set before each step
  /// (and before restore(), whose state's damping force it enters).
  void set_rayleigh_damping(double mass, double stiffness) { hht_.set_rayleigh_damping(mass, stiffness); }

  /// Trial state at committed time + dt. Throws NumericalError when Newton fails
  /// (after the step cuts of HhtOptions); the committed state is then unchanged.
  StepReport advance(double dt);
  void commit();
  void undo();

  bool has_trial() const { return hht_.has_trial(); }
  const DynamicState& committed() const { return hht_.committed(); }
  /// The trial while there is one, else the committed state.
  const DynamicState& current() const { return hht_.has_trial() ? hht_.trial() : hht_.committed(); }
  double time() const { return current().time; }

  /// Absolute displacements x − X of every node (current()).
  std::vector<Vec3> displacements() const;
  /// Absolute rotation matrices of every node (current()).
  std::vector<Mat3> rotations() const;
  /// Absolute velocities of every node (current()).
  std::vector<Vec3> velocities() const;

  ShellDynamics& problem() { return problem_; }
  const ShellDynamics& problem() const { return problem_; }
  const HhtIntegrator& integrator() const { return hht_; }

 private:
  ShellDynamics problem_;
  HhtIntegrator hht_;
  double last_dt_ = 0.0;
};

}  // namespace fsi::structure
