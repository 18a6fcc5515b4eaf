#include "structure/static_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "structure/loads.hpp"
#include "structure/shell_model.hpp"

namespace fsi::structure {

// ---------------------------------------------------------------- ShellStaticSystem

ShellStaticSystem::ShellStaticSystem(ShellModel& model, const LoadSet& loads) : model_(model), loads_(loads) {
  if (!model_.finalized()) model_.finalize();
}
int ShellStaticSystem::num_equations() const {
  return model_.num_equations();
}
void ShellStaticSystem::set_load_factor(double lambda) {
  model_.set_load_factor(lambda);
}
void ShellStaticSystem::evaluate(double lambda, VecX& r, VecX& q, bool tangent) {
  model_.assemble_internal(fint_, tangent);
  loads_.assemble(model_, lambda, q, tangent);
  r = fint_ - lambda * q;
}
const SparseMatrix& ShellStaticSystem::tangent() const {
  return model_.assembler().matrix();
}
void ShellStaticSystem::apply_increment(const VecX& du) {
  model_.apply_increment(du);
}
void ShellStaticSystem::commit() {
  model_.commit();
}
void ShellStaticSystem::revert() {
  model_.revert();
}
bool ShellStaticSystem::symmetric_at_rest() const {
  return !loads_.has_follower();
}

// ---------------------------------------------------------------- options

void validate_iteration_controls(const IterationControls& c) {
  if (c.steps < 1) throw InputError(fmt::format("solver.steps = {} must be >= 1", c.steps));
  if (c.max_iterations < 1)
    throw InputError(fmt::format("solver.max_iterations = {} must be >= 1", c.max_iterations));
  if (!(c.tol_residual > 0))
    throw InputError(fmt::format("solver.tol_residual = {:g} must be > 0", c.tol_residual));
  if (!(c.tol_energy > 0))
    throw InputError(fmt::format("solver.tol_energy = {:g} must be > 0", c.tol_energy));
  if (c.max_cuts < 0) throw InputError(fmt::format("solver.max_cuts = {} must be >= 0", c.max_cuts));
  if (!std::isfinite(c.final_load_factor) || c.final_load_factor == 0.0)
    throw InputError(
        fmt::format("final load factor = {:g} must be finite and non-zero", c.final_load_factor));
}

void validate(const NewtonOptions& o) {
  validate_iteration_controls(
      {o.steps, o.max_iterations, o.tol_residual, o.tol_energy, o.max_cuts, o.final_load_factor});
}

// ---------------------------------------------------------------- linear

StaticResult solve_linear(StaticSystem& system, const StepCallback& on_step) {
  SparseSolver solver(system.symmetric_at_rest() ? SparseSolver::Kind::cholesky : SparseSolver::Kind::lu,
                      "linear static stiffness");
  VecX r, q;
  system.set_load_factor(1.0);
  system.evaluate(1.0, r, q, true);
  if (!r.allFinite())
    throw NumericalError("linear static: the load or internal force is not finite (NaN/Inf)");
  const double ref = std::max(q.norm(), r.norm());
  StepRecord rec;
  rec.step = 1;
  rec.load_factor = 1.0;
  if (ref > 0) {
    solver.factorize(system.tangent());
    const VecX du = solver.solve(-r);
    const double e0 = std::abs(du.dot(r));
    system.apply_increment(du);
    system.evaluate(1.0, r, q, false);
    // a linear problem is solved by one step; the residual left shows how linear it was
    rec.iterations.push_back({r.norm() / ref, e0 > 0 ? 1.0 : 0.0});
  }
  system.commit();
  if (on_step) on_step(rec);
  StaticResult res;
  res.steps.push_back(rec);
  res.load_factor = 1.0;
  res.total_iterations = 1;
  return res;
}

// ---------------------------------------------------------------- Newton

namespace {

std::string history_text(const std::vector<IterationRecord>& h) {
  std::string s;
  for (const auto& it : h) s += fmt::format("{}{:.2e}", s.empty() ? "" : ", ", it.residual);
  return s.empty() ? "(none)" : s;
}

/// One Newton solve at load factor λ from the committed state; false on failure (with `why`).
bool newton_at(StaticSystem& system, SparseSolver& solver, double lambda, const NewtonOptions& o,
               StepRecord& rec, std::string& why) {
  system.set_load_factor(lambda);
  VecX r, q, du;
  double ref = 0, e0 = 0, erel = 1.0;
  rec.iterations.clear();
  for (int it = 0;; ++it) {
    const bool last = it == o.max_iterations;
    system.evaluate(lambda, r, q, !last);
    if (!r.allFinite()) {
      why = "the residual became NaN/Inf";
      return false;
    }
    const double rn = r.norm();
    if (it == 0) {
      ref = std::max(std::abs(lambda) * q.norm(), rn);
      if (ref == 0.0) {  // nothing loads the structure: the current state is exact
        rec.iterations.push_back({0.0, NAN});
        return true;
      }
    }
    const double rel = rn / ref;
    rec.iterations.push_back({rel, NAN});  // energy: filled when this residual's increment is known
    if (it > 0 && rel <= o.tol_residual && erel <= o.tol_energy) return true;
    if (rel > o.divergence_factor) {
      why = fmt::format("the residual grew to {:.2e} times its reference (diverging)", rel);
      return false;
    }
    if (last) {
      why = fmt::format("no convergence in {} iterations (tol_residual {:.1e}, tol_energy {:.1e})",
                        o.max_iterations, o.tol_residual, o.tol_energy);
      return false;
    }
    try {
      solver.factorize(system.tangent());
      du = solver.solve(-r);
    } catch (const NumericalError& e) {
      why = e.what();
      return false;
    }
    const double energy = std::abs(du.dot(r));
    if (it == 0) e0 = energy > 0 ? energy : 1.0;
    erel = energy / e0;
    rec.iterations.back().energy = erel;
    try {
      system.apply_increment(du);
    } catch (const NumericalError& e) {
      why = e.what();
      return false;
    }
    log::debug("  Newton λ = {:.6g} it {}: |r|/ref = {:.3e}, energy {:.3e}", lambda, it, rel, erel);
  }
}

}  // namespace

StaticResult solve_newton(StaticSystem& system, const NewtonOptions& o, const StepCallback& on_step) {
  validate(o);
  SparseSolver solver(SparseSolver::Kind::lu, "tangent stiffness");
  StaticResult res;
  const double target = o.final_load_factor;
  const double nominal = target / o.steps;
  double done = 0.0, dlam = nominal;
  int cuts = 0;
  Progress progress("static Newton", o.steps);
  while (std::abs(target - done) > 1e-12 * std::abs(target)) {
    double lambda = done + dlam;
    if ((target - lambda) / target < 1e-12) lambda = target;  // don't overshoot or leave a sliver
    StepRecord rec;
    std::string why;
    bool ok = false;
    try {
      ok = newton_at(system, solver, lambda, o, rec, why);
    } catch (const NumericalError& e) {
      why = e.what();
    }
    if (ok) {
      system.commit();
      rec.step = static_cast<int>(res.steps.size()) + 1;
      rec.load_factor = lambda;
      rec.cuts = cuts;
      res.total_iterations += static_cast<int>(rec.iterations.size()) - 1;
      done = lambda;
      res.load_factor = done;
      // a counter of converged steps and the load fraction: after a step cut
      // round(done / nominal) repeated step numbers
      progress.update_fraction(rec.step, done / target,
                               rec.iterations.empty() ? 0.0 : rec.iterations.back().residual,
                               fmt::format("λ = {:.4g}, {} iterations", done, rec.iterations.size() - 1));
      if (on_step) on_step(rec);
      res.steps.push_back(std::move(rec));
      cuts = 0;
      dlam = std::min(2.0 * dlam, nominal);  // grow back after a cut
      continue;
    }
    system.revert();
    if (cuts >= o.max_cuts)
      throw NumericalError(
          fmt::format("static Newton failed at load factor {:.6g} after {} step cut(s): {}. Last converged "
                      "load factor: {:.6g} "
                      "({:.1f}% of {:.6g}). Relative residuals of the last attempt: {}. Try: more load steps "
                      "([solver] steps), more iterations (max_iterations) or cuts (max_cuts); if the "
                      "structure has a limit "
                      "point or snaps through, the arc-length solver ([solver] type = \"arc_length\"); "
                      "otherwise check the "
                      "supports and the load magnitudes",
                      lambda, cuts, why, done, 100.0 * done / target, target, history_text(rec.iterations)));
    ++cuts;
    dlam *= 0.5;
    log::warn("static Newton: step to λ = {:.6g} failed ({}); cutting the step to Δλ = {:.4g} ({} of {})",
              lambda, why, dlam, cuts, o.max_cuts);
  }
  progress.finish(
      fmt::format("λ = {:.4g}, {} steps, {} iterations", done, res.steps.size(), res.total_iterations));
  return res;
}

}  // namespace fsi::structure
