#pragma once
// Static equilibrium solvers: r(u, λ) = f_int(u) − λ q(u) = 0.
//
//   solve_linear       one Newton iteration from the current state at λ = 1
//                      (= K u = f for a linear problem)
//   solve_newton       load steps λ_k = k/N and Newton-Raphson per step;
//                      convergence when BOTH the relative residual
//                      |r|/max(|λ q|, |r_0|) ≤ tol_residual AND the energy
//                      ratio |δuᵀ r|/|δu_0ᵀ r_0| ≤ tol_energy; automatic step
//                      cut (halving, at most max_cuts in a row) on divergence,
//                      non-convergence or NaN; after the last cut a
//                      NumericalError that says the load level reached, the
//                      residual history and what to try
//   arc_length.hpp     Crisfield's cylindrical arc length (limit points)
//
// The solvers drive a StaticSystem (below), so they can be tested on small
// analytic problems; ShellStaticSystem adapts a ShellModel + LoadSet.

#include <functional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "structure/sparse_assembler.hpp"
#include "structure/sparse_solver.hpp"

namespace fsi::structure {

class ShellModel;
class LoadSet;

/// The nonlinear system the static solvers drive.
class StaticSystem {
 public:
  virtual ~StaticSystem() = default;
  /// Number of unknowns (free DOFs).
  virtual int num_equations() const = 0;
  /// Moves prescribed DOFs to load factor λ (called once at the start of a step).
  virtual void set_load_factor(double lambda) = 0;
  /// At the current state: r = f_int − λ q, the reference load q = −∂r/∂λ and,
  /// when `tangent`, K = ∂r/∂u in tangent() (fixed pattern, load stiffness included).
  virtual void evaluate(double lambda, VecX& r, VecX& q, bool tangent) = 0;
  virtual const SparseMatrix& tangent() const = 0;
  /// u ← u ⊕ δu.
  virtual void apply_increment(const VecX& du) = 0;
  /// Accept the current state / go back to the last accepted one.
  virtual void commit() = 0;
  virtual void revert() = 0;
  /// True when K is symmetric positive definite at u = 0 (enables CHOLMOD for the linear solve).
  virtual bool symmetric_at_rest() const { return false; }
};

/// ShellModel (internal force, tangent, DOF map, state) + LoadSet (external load).
class ShellStaticSystem final : public StaticSystem {
 public:
  ShellStaticSystem(ShellModel& model, const LoadSet& loads);
  int num_equations() const override;
  void set_load_factor(double lambda) override;
  void evaluate(double lambda, VecX& r, VecX& q, bool tangent) override;
  const SparseMatrix& tangent() const override;
  void apply_increment(const VecX& du) override;
  void commit() override;
  void revert() override;
  bool symmetric_at_rest() const override;
  ShellModel& model() { return model_; }

 private:
  ShellModel& model_;
  const LoadSet& loads_;
  VecX fint_;
};

struct NewtonOptions {
  int steps = 10;  ///< equal load steps to λ = final_load_factor
  double final_load_factor = 1.0;
  int max_iterations = 25;     ///< per step
  double tol_residual = 1e-8;  ///< relative residual norm
  double tol_energy = 1e-16;   ///< relative energy norm |δuᵀ r| / |δu₀ᵀ r₀|
  int max_cuts = 6;            ///< successive halvings of a failing step
  /// A residual above this multiple of the step's reference norm is divergence.
  double divergence_factor = 1e8;
};

/// Figures of one residual evaluation k of a step (k = 0: at the start of the step).
struct IterationRecord {
  double residual = 0;  ///< |r_k| / reference (relative)
  double energy = 0;  ///< |δu_kᵀ r_k| / |δu₀ᵀ r₀| of the increment solved from r_k (NaN for the last)
};

/// One converged load step.
struct StepRecord {
  int step = 0;                             ///< 1-based count of converged steps
  double load_factor = 0;                   ///< λ reached
  int cuts = 0;                             ///< halvings needed before this step converged
  std::vector<IterationRecord> iterations;  ///< one per evaluation: iterations.size() − 1 solves
};

struct StaticResult {
  std::vector<StepRecord> steps;
  double load_factor = 0;  ///< final λ
  int total_iterations = 0;
};

/// Called after every converged (and committed) step; output goes here.
using StepCallback = std::function<void(const StepRecord&)>;

/// Throws InputError for non-positive steps/iterations/tolerances, negative cuts.
/// The iteration controls shared by the Newton and arc-length drivers, checked
/// with one message per bad value naming its case key (solver.<key>).
struct IterationControls {
  int steps;
  int max_iterations;
  double tol_residual;
  double tol_energy;
  int max_cuts;
  double final_load_factor;
};
void validate_iteration_controls(const IterationControls& c);

void validate(const NewtonOptions& o);

/// Linear static solution at λ = 1 from the current state (one iteration,
/// CHOLMOD when the system says it is symmetric, else UMFPACK).
StaticResult solve_linear(StaticSystem& system, const StepCallback& on_step = {});

/// Load-controlled Newton-Raphson with step cutting (see file header).
StaticResult solve_newton(StaticSystem& system, const NewtonOptions& options,
                          const StepCallback& on_step = {});

}  // namespace fsi::structure
