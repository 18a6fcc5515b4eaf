#pragma once
// Acceleration of the interface fixed point of an implicitly coupled time step
// (seed §2.2, Algorithm 1: sub-iterations until fluid and structure agree).
//
// Per time step the coupled solvers define x̃ = S(F(x)) for the interface
// vector x (displacements, possibly with forces); the residual is r = x̃ − x.
// A coupled driver calls
//
//   acc.begin_step();
//   for (k = 0; ; ++k) {
//     x̃ = S(F(x));
//     x_next = acc.accelerate(x, x̃);
//     if (acc.converged()) break;  // accept x̃ (the last solver output)
//     x = x_next;
//   }
//   acc.end_step();
//
// Convergence (preCICE's absolute-or-relative measures, Uekermann 2016, thesis
// TU München): ‖r‖ ≤ atol or ‖r‖ ≤ rtol ‖x̃‖ (2-norms); a zero tolerance
// disables that measure.

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace fsi::coupling {

/// What an accelerator carries from one time step to the next, as named real arrays
/// (opaque to the driver; for checkpoint/restart of a coupled run).
struct AcceleratorState {
  std::vector<std::pair<std::string, std::vector<double>>> arrays;
  /// The array named `name`; InputError naming it when absent or not of `size` (≥ 0).
  const std::vector<double>& get(const std::string& name, long size = -1) const;
};

struct ConvergenceMeasure {
  double absolute = 0.0;  // atol on ‖r‖ (0: not used)
  double relative = 0.0;  // rtol on ‖r‖/‖x̃‖ (0: not used)
  /// InputError unless both are finite, ≥ 0, and at least one is > 0.
  void validate() const;
  bool satisfied(double residual_norm, double output_norm) const;
};

class Accelerator {
 public:
  explicit Accelerator(const ConvergenceMeasure& measure);
  virtual ~Accelerator() = default;
  Accelerator(const Accelerator&) = delete;
  Accelerator& operator=(const Accelerator&) = delete;

  /// Starts the sub-iterations of a new time step.
  void begin_step();
  /// One sub-iteration: the next input from the input x and the solvers' output x̃.
  VecX accelerate(const VecX& x, const VecX& x_tilde);
  /// Ends the time step (after convergence, or when the driver gives up).
  void end_step();

  /// The convergence measure on the residual of the last accelerate() call.
  bool converged() const { return converged_; }
  /// Sub-iterations (accelerate() calls) in the current step.
  int iterations() const { return iterations_; }
  double residual_norm() const { return residual_norm_; }
  double relative_residual() const { return relative_residual_; }
  const ConvergenceMeasure& measure() const { return measure_; }

  /// The state carried between time steps (call between steps, not inside one).
  virtual AcceleratorState save() const { return {}; }
  /// Restores a saved state (InputError for one of another method or size).
  virtual void restore(const AcceleratorState&) {}

 protected:
  virtual void on_begin_step() {}
  virtual void on_end_step() {}
  /// The method's update; `k` is the sub-iteration index within the step (0 first).
  virtual VecX update(const VecX& x, const VecX& x_tilde, const VecX& r, int k) = 0;

 private:
  ConvergenceMeasure measure_;
  bool in_step_ = false, converged_ = false;
  int iterations_ = 0;
  double residual_norm_ = 0.0, relative_residual_ = 0.0;
};

/// x_{k+1} = x_k + ω r_k.
class ConstantRelaxation final : public Accelerator {
 public:
  ConstantRelaxation(double omega, const ConvergenceMeasure& measure);
  double omega() const { return omega_; }

 private:
  VecX update(const VecX& x, const VecX& x_tilde, const VecX& r, int k) override;
  double omega_;
};

/// Aitken's dynamic relaxation (Küttler & Wall 2008, Comput. Mech. 43:61):
/// ω_k = −ω_{k−1} r_{k−1}ᵀ(r_k − r_{k−1}) / ‖r_k − r_{k−1}‖², and
/// x_{k+1} = x_k + ω_k r_k. The first factor of a step is the last factor of
/// the previous step reset to sign(ω)·min(ω_max, |ω|); ω_max in the first step.
class AitkenRelaxation final : public Accelerator {
 public:
  AitkenRelaxation(double omega_max, const ConvergenceMeasure& measure);
  /// The factor used in the last accelerate() call.
  double omega() const { return omega_; }
  AcceleratorState save() const override;
  void restore(const AcceleratorState& s) override;

 private:
  void on_begin_step() override;
  VecX update(const VecX& x, const VecX& x_tilde, const VecX& r, int k) override;
  double omega_max_, omega_;
  bool started_ = false;
  VecX previous_r_;
};

/// Builds an accelerator by name: "constant", "aitken" or "iqn_ils" (defaults
/// of the IQN-ILS options); InputError naming the value otherwise.
std::unique_ptr<Accelerator> make_accelerator(std::string_view name, double omega,
                                              const ConvergenceMeasure& measure);

}  // namespace fsi::coupling
