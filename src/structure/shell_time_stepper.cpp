#include "structure/shell_time_stepper.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace fsi::structure {

ShellTimeStepper::ShellTimeStepper(ShellModel& model, std::shared_ptr<const BaseMotion> motion,
                                   const ShellDynamicsOptions& dynamics, const HhtOptions& hht,
                                   const LoadSet* loads)
    : problem_(model, std::move(motion), dynamics, loads), hht_(problem_, hht) {}

void ShellTimeStepper::start(double t0) {
  const VecX q0 = problem_.reference_configuration();
  VecX v0 = VecX::Zero(problem_.num_unknowns());
  if (problem_.options().frame == MotionFrame::absolute)
    v0 = problem_.rigid_velocity(problem_.motion().velocity(t0), Vec3::Zero(), Vec3::Zero());
  hht_.initialize(t0, q0, v0, problem_.initial_acceleration(q0, v0, t0));
}

void ShellTimeStepper::restore(double time, const VecX& q, const VecX& v, const VecX& a) {
  const VecX ref = problem_.reference_configuration();
  if (q.size() != ref.size())
    throw InputError(fmt::format("shell time stepper: a stored configuration has {} entries, this model {}",
                                 q.size(), ref.size()));
  hht_.initialize(time, q, v, a);
}

void ShellTimeStepper::set_external_force(const std::vector<Vec3>& forces, const std::vector<Vec3>& moments) {
  problem_.set_external_force(forces, moments);
}

StepReport ShellTimeStepper::advance(double dt) {
  // A redo of the same step starts Newton from the previous trial (a few iterations
  // when the loads changed little between coupling sub-iterations).
  const Predictor p =
      (hht_.has_trial() && dt == last_dt_) ? Predictor::previous_trial : Predictor::constant_acceleration;
  const StepReport r = hht_.solve_step(dt, p);
  last_dt_ = dt;
  return r;
}

void ShellTimeStepper::commit() {
  hht_.commit();
}

void ShellTimeStepper::undo() {
  hht_.undo();
}

std::vector<Vec3> ShellTimeStepper::displacements() const {
  return problem_.absolute_displacements(current().q, current().time);
}

std::vector<Mat3> ShellTimeStepper::rotations() const {
  std::vector<Vec3> x;
  std::vector<Mat3> r;
  problem_.absolute_state(current().q, current().time, x, r);
  return r;
}

std::vector<Vec3> ShellTimeStepper::velocities() const {
  return problem_.absolute_velocities(current().q, current().v, current().time);
}

}  // namespace fsi::structure
