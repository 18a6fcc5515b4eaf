#pragma once
// HHT-α time integration of nonlinear structural dynamics (seed §3.3, eqs. 22-23;
// Hilber, Hughes & Taylor 1977, Earthq. Eng. Struct. Dyn. 5:283-292) with a
// predictor-corrector Newton iteration (Crisfield 1997, vol. 2 §24; Le, Battini &
// Hjiaj 2014, CMAME 269:538, §5).
//
// The integrator knows nothing about shells. It drives a DynamicProblem, which
// supplies residual pieces and tangents at a trial state, and the (possibly
// multiplicative) configuration update. Unknowns per DOF: a configuration
// increment Δ (the Newton correction), a velocity v and an acceleration a.
// For a rotation DOF triple, Δ is the SPATIAL rotation increment (R ← exp(Δ) R),
// and v, a are the spatial angular velocity and acceleration; the Newmark
// formulas are applied to the spatial incremental rotation vector
// d = log(R_{n+1} R_nᵀ) of the step ("spatial form", Le et al. 2014 eqs. 88-90),
// so that δd = T_s⁻¹(d) δΔ. That chain factor is the T_s⁻¹ of seed eqs. 20-21:
// here it is supplied by DynamicProblem::difference (the Jacobian D), not folded
// into the mass matrix.
//
// Step protocol (committed vs trial, for the FSI coupling loop):
//   initialize(...)       committed state at t0
//   solve_step(h)         trial state at t + h, computed from the committed one;
//                         may be called again (new loads) — it always restarts
//                         from the committed state, so repeated calls are exact redos
//   commit() / undo()     accept the trial / drop it (committed is untouched)

#include <Eigen/SparseCore>
#include <optional>

#include "core/types.hpp"

namespace fsi::structure {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// What a DynamicProblem returns at a trial state (q, v, a, t). All vectors have
/// size n = DynamicProblem::num_unknowns(), all matrices n × n.
struct DynamicEvaluation {
  /// r = f_int(q) − f_ext(q, t): the static residual (internal minus external force).
  VecX static_residual;
  /// f_Km(q, v, a, t): the inertial force in the (possibly moving) frame, seed
  /// eq. 24 (f_k + M a_m with a_m the support acceleration; see cr_inertia.hpp for
  /// the sign). Zero for a quasi-static problem.
  VecX inertia_force;
  /// K = ∂r/∂Δ (tangent stiffness; may be unsymmetric, may include load stiffness).
  SparseMatrix stiffness;
  /// M = ∂f_Km/∂a at fixed q, v (seed eq. 20 without its T_s⁻¹ factor, see header).
  SparseMatrix mass;
  /// C_k = ∂f_Km/∂v at fixed q, a (gyroscopic matrix, seed eq. 21 without T_s⁻¹).
  /// Leave empty (0 × 0) when the inertia force does not depend on v.
  SparseMatrix gyroscopic;
  /// Optional ∂f_Km/∂Δ at fixed v, a (configuration dependence of the inertia,
  /// e.g. a rotating inertia tensor). Leave empty (0 × 0) to omit it, as the seed does.
  SparseMatrix inertia_stiffness;
};

class DynamicProblem {
 public:
  virtual ~DynamicProblem() = default;
  /// n: the number of unknowns (size of Δ, v, a and of every residual).
  virtual int num_unknowns() const = 0;
  /// q ⊕ Δ. The configuration vector's layout is the problem's own (e.g. 3
  /// translations + 9 rotation-matrix entries per node). Default: q + Δ.
  virtual VecX retract(const VecX& q, const VecX& delta) const;
  /// d = q_new ⊖ q_old (size n) and, when `jacobian` is not null, D = ∂d/∂Δ for
  /// q_new ← q_new ⊕ Δ at Δ = 0. Must satisfy difference(retract(q, d), q) = d.
  /// Default: q_new − q_old, D = I.
  virtual VecX difference(const VecX& q_new, const VecX& q_old, SparseMatrix* jacobian) const;
  /// Fills `out` at the trial state; tangents only when `tangents` is true
  /// (vectors always). May throw NumericalError (e.g. an inverted element).
  virtual void evaluate(const VecX& q, const VecX& v, const VecX& a, double t, bool tangents,
                        DynamicEvaluation& out) = 0;
  /// Solves A x = b (A the dynamic tangent). Default: Eigen::SparseLU; throws
  /// NumericalError when A is singular. Override to use another solver.
  virtual VecX solve(const SparseMatrix& a, const VecX& b);
  /// Called when a Newton solve of a step (or substep) begins, before its first
  /// solve(): a problem that keeps something across its solves (a factorisation)
  /// starts afresh here, so that every step depends only on its own inputs.
  virtual void start_newton_solve() {}
};

/// A state of the integrated system.
struct DynamicState {
  double time = 0.0;
  VecX q;  ///< configuration (problem layout)
  VecX v;  ///< velocity (spatial angular velocity for rotations)
  VecX a;  ///< acceleration
  /// r = f_int − f_ext at (q, time), kept for the −α r_n term of the next step.
  VecX static_residual;
  /// Rayleigh damping force C_R v at this state (zero without damping), for −α f_d,n.
  VecX damping_force;
  /// g = f_Km − M a: the acceleration-free part of the inertial force (gyroscopic,
  /// moving-frame), for the −α g_n term when HhtOptions::weight_inertia_remainder.
  VecX inertia_remainder;
};

struct HhtOptions {
  /// HHT parameter, α ∈ [−1/3, 0]; γ = (1 − 2α)/2, β = (1 − α)²/4 (seed eq. 22-23).
  double alpha = -0.05;
  /// Rayleigh damping force f_d = C_R(q) v with C_R = a0 M + a1 K (tangents at the
  /// same state), both ≥ 0; weighted like the other forces, (1 + α) f_d,n+1 − α f_d,n.
  /// Its tangent omits (∂K/∂Δ) v (second derivatives of f_int): Newton is then
  /// only nearly quadratic when a1 > 0. (Freezing C_R over a step instead costs an
  /// O(h) velocity error: first order — the test shows it.)
  double rayleigh_mass = 0.0;
  double rayleigh_stiffness = 0.0;
  /// Newton stops when |R| ≤ max(absolute_tolerance, relative_tolerance · F), with
  /// F = max(|f_Km|, |r|, |r_n|) at the iterate (a force scale of the step) ...
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-14;
  /// ... or when a Newton correction is below increment_tolerance · (|d|, h|v_n|, h²|a_n|)∞
  /// (then the residual is at its round-off floor, ~ε|M||d|/(βh²), which a purely
  /// relative residual test cannot see at small h). The state is updated and
  /// re-evaluated once more before it is accepted.
  double increment_tolerance = 1e-12;
  int max_iterations = 30;
  /// On Newton failure the step is redone in 2, 4, ... 2^max_step_cuts substeps.
  int max_step_cuts = 5;
  /// true (default): the acceleration-free part g = f_Km − M a of the inertial force
  /// (gyroscopic forces, the moving-frame load −M a_m) is weighted like the other
  /// forces, M a_{n+1} + (1 + α)(g + r + f_d)_{n+1} − α(g + r + f_d)_n = 0. This keeps
  /// HHT second-order accurate when the mass M is CONSTANT (a prescribed frame load:
  /// test_hht MovingFrameLoadKeepsSecondOrderWhenWeighted). When the inertia depends
  /// on the configuration (a rotating inertia tensor J(R), the CR shell's rotary
  /// inertia), M_{n+1} a_{n+1} against α-weighted forces is an O(α h) inconsistency:
  /// with α ≠ 0 the scheme is then only FIRST-order accurate with either setting
  /// (test_hht SecondOrderForTumblingRigidBody measures order 1 for α = −0.1;
  /// weighting lowers the error constant ~3×); α = 0 is second order.
  /// false: seed eq. 23 literally, f_Km at t_{n+1} unweighted — first order for α ≠ 0
  /// even with a constant mass and velocity-dependent inertia (a spinning body).
  bool weight_inertia_remainder = true;
};

struct StepReport {
  int substeps = 1;          ///< substeps finally used (2^cuts)
  int cuts = 0;              ///< number of halvings needed
  int iterations = 0;        ///< Newton iterations of the successful attempt
  double residual_norm = 0;  ///< final |R| of the last substep
};

enum class Predictor {
  constant_acceleration,  ///< d = h v_n + h²/2 a_n (then a_{n+1} = a_n)
  previous_trial          ///< start from the last trial (same h), e.g. a coupling redo
};

class HhtIntegrator {
 public:
  /// Throws InputError for α ∉ [−1/3, 0], negative Rayleigh coefficients, or
  /// non-positive tolerances / iteration counts.
  HhtIntegrator(DynamicProblem& problem, const HhtOptions& options = {});

  /// Sets the committed state. Without `a0` the initial acceleration solves
  /// f_Km(q0, v0, a0, t0) + r(q0, t0) + C_R v0 = 0 (dynamic equilibrium at t0).
  void initialize(double t0, const VecX& q0, const VecX& v0, const std::optional<VecX>& a0 = std::nullopt);

  /// Computes the trial state at committed.time + h. Throws InputError for h ≤ 0
  /// or before initialize(); NumericalError when Newton fails after all cuts
  /// (the committed state and any previous trial are then left unchanged).
  StepReport solve_step(double h, Predictor predictor = Predictor::constant_acceleration);
  /// Trial → committed. Throws std::logic_error when there is no trial.
  void commit();
  /// Drops the trial; the committed state is untouched.
  void undo();

  bool has_trial() const { return has_trial_; }
  const DynamicState& committed() const { return committed_; }
  /// The last trial state (valid while has_trial()).
  const DynamicState& trial() const { return trial_; }

  /// Sets the Rayleigh coefficients a0, a1 of C_R = a0 M + a1 K for the states
  /// computed from now on (a damping that varies in time, e.g. startup_damping.hpp,
  /// set before each step to its value at the step's end). The committed state's
  /// f_d,n keeps the coefficients it was computed with, so that the −α f_d,n term of
  /// the next step is the force at t_n: C_R(t) v(t) at every time level. Throws
  /// InputError for a negative or non-finite coefficient (the integrator unchanged).
  void set_rayleigh_damping(double mass, double stiffness);

  double alpha() const { return options_.alpha; }
  double gamma() const { return gamma_; }
  double beta() const { return beta_; }
  const HhtOptions& options() const { return options_; }

 private:
  // One HHT step of size h from `from`; returns false when Newton fails.
  bool advance(const DynamicState& from, double h, const VecX* q_guess, DynamicState& to, int& iterations,
               double& residual);

  DynamicProblem& problem_;
  HhtOptions options_;
  double gamma_, beta_;
  bool initialized_ = false;
  bool has_trial_ = false;
  double trial_h_ = 0.0;
  DynamicState committed_, trial_;
  DynamicEvaluation eval_;
  SparseMatrix tangent_;  // dynamic tangent, kept: refilled in place when the pattern is fixed
};

}  // namespace fsi::structure
