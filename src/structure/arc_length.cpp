#include "structure/arc_length.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"

namespace fsi::structure {

void validate(const ArcLengthOptions& o) {
  validate_iteration_controls(
      {o.max_steps, o.max_iterations, o.tol_residual, o.tol_energy, o.max_cuts, o.final_load_factor});
  if (!(o.initial_increment > 0) || !std::isfinite(o.initial_increment))
    throw InputError(fmt::format("solver.arc_initial_increment = {:g} must be > 0", o.initial_increment));
  if (o.desired_iterations < 1)
    throw InputError(fmt::format("solver.arc_desired_iterations = {} must be >= 1", o.desired_iterations));
  if (!(o.max_growth >= 1.0))
    throw InputError(fmt::format("solver.arc_max_growth = {:g} must be >= 1", o.max_growth));
}

namespace {

struct StepOutcome {
  bool ok = false;
  std::string why;
  double lambda = 0;
  VecX du;  // accumulated increment of the step
};

// One arc-length step of length dl from the committed state (λ0). seed: none (the seed
// solves dynamics only); Crisfield 1981 eqs. 8-16 (cylindrical constraint, ψ = 0).
StepOutcome arc_step(StaticSystem& system, SparseSolver& solver, double lambda0, double dl,
                     const VecX& du_prev, double sign_first, const ArcLengthOptions& o, StepRecord& rec) {
  StepOutcome out;
  VecX r, q;
  rec.iterations.clear();
  system.set_load_factor(lambda0);
  system.evaluate(lambda0, r, q, true);
  if (!r.allFinite() || !q.allFinite()) {
    out.why = "residual or load is NaN/Inf";
    return out;
  }
  solver.factorize(system.tangent());
  VecX dut = solver.solve(q);
  const double nt = dut.norm();
  if (!(nt > 0)) {
    out.why = "the reference load q is zero on the free DOFs";
    return out;
  }
  // predictor sign: follow the previous increment (Feng et al. 1996 / Crisfield's work criterion)
  const double sign = du_prev.size() ? (dut.dot(du_prev) >= 0 ? 1.0 : -1.0) : sign_first;
  double dlam = sign * dl / nt;
  VecX du = dlam * dut;
  double lambda = lambda0 + dlam;
  const double e0 = std::max(std::abs(du.dot(dlam * q)), 1e-300);
  system.apply_increment(du);
  system.set_load_factor(lambda);
  double erel = 1.0;
  for (int it = 0;; ++it) {
    const bool last = it == o.max_iterations;
    system.evaluate(lambda, r, q, !last);
    if (!r.allFinite()) {
      out.why = "the residual became NaN/Inf";
      return out;
    }
    const double ref = std::max(std::abs(lambda), 1.0) * q.norm();
    const double rel = r.norm() / std::max(ref, 1e-300);
    rec.iterations.push_back({rel, NAN});
    if (it > 0 && rel <= o.tol_residual && erel <= o.tol_energy) {
      out.ok = true;
      out.lambda = lambda;
      out.du = du;
      return out;
    }
    if (it == 0 && rel <= o.tol_residual * 1e-3) {  // exactly linear path: the predictor is the solution
      out.ok = true;
      out.lambda = lambda;
      out.du = du;
      return out;
    }
    if (rel > 1e8) {
      out.why = fmt::format("the residual grew to {:.2e} times the load (diverging)", rel);
      return out;
    }
    if (last) {
      out.why = fmt::format("no convergence in {} iterations", o.max_iterations);
      return out;
    }
    solver.factorize(system.tangent());
    const VecX dur = solver.solve(-r);
    dut = solver.solve(q);
    // |Δu + δu_r + δλ δu_t|² = Δl²  →  a δλ² + b δλ + c = 0
    const VecX w = du + dur;
    const double a = dut.squaredNorm();
    const double b = 2.0 * dut.dot(w);
    const double c = w.squaredNorm() - dl * dl;
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0 || a == 0) {
      out.why = "complex roots of the arc-length constraint";
      return out;
    }
    const double sq = std::sqrt(disc);
    // numerically stable roots
    const double t = -0.5 * (b + (b >= 0 ? sq : -sq));
    const double l1 = t / a;
    const double l2 = t != 0 ? c / t : -l1;
    // angle criterion: the root whose new increment has the larger projection on the old one
    const double c1 = du.dot(w + l1 * dut);
    const double c2 = du.dot(w + l2 * dut);
    const double dl_it = c1 >= c2 ? l1 : l2;
    const VecX delta = dur + dl_it * dut;
    erel = std::abs(delta.dot(r)) / e0;
    rec.iterations.back().energy = erel;
    system.apply_increment(delta);
    du += delta;
    lambda += dl_it;
    system.set_load_factor(lambda);
    log::debug("  arc-length it {}: |r|/ref = {:.3e}, λ = {:.6g}", it, rel, lambda);
  }
}

}  // namespace

StaticResult solve_arc_length(StaticSystem& system, const ArcLengthOptions& o, const StepCallback& on_step) {
  validate(o);
  SparseSolver solver(SparseSolver::Kind::lu, "tangent stiffness (arc length)");
  StaticResult res;
  const double target = o.final_load_factor;
  const double sign_first = target > 0 ? 1.0 : -1.0;
  double lambda = 0.0;
  double dl = -1.0;  // set from the first predictor
  VecX du_prev;
  int cuts = 0;
  Progress progress("arc length", o.max_steps);
  while (static_cast<int>(res.steps.size()) < o.max_steps && sign_first * (lambda - target) < 0) {
    if (dl < 0) {  // Δl from the first tangent: Δλ₀ |K⁻¹ q|
      VecX r, q;
      system.set_load_factor(lambda);
      system.evaluate(lambda, r, q, true);
      solver.factorize(system.tangent());
      dl = o.initial_increment * std::abs(target) * solver.solve(q).norm();
    }
    StepRecord rec;
    StepOutcome s;
    try {
      s = arc_step(system, solver, lambda, dl, du_prev, sign_first, o, rec);
    } catch (const NumericalError& e) {
      s.ok = false;
      s.why = e.what();
    }
    if (s.ok) {
      system.commit();
      lambda = s.lambda;
      du_prev = s.du;
      rec.step = static_cast<int>(res.steps.size()) + 1;
      rec.load_factor = lambda;
      rec.cuts = cuts;
      const int iters = static_cast<int>(rec.iterations.size()) - 1;
      res.total_iterations += iters;
      res.load_factor = lambda;
      progress.update(rec.step, rec.iterations.back().residual,
                      fmt::format("λ = {:.5g}, Δl = {:.3g}", lambda, dl));
      if (on_step) on_step(rec);
      res.steps.push_back(std::move(rec));
      cuts = 0;
      dl *= std::min(o.max_growth, std::sqrt(static_cast<double>(o.desired_iterations) / std::max(iters, 1)));
      continue;
    }
    system.revert();
    if (cuts >= o.max_cuts) {
      std::string hist;
      for (const auto& it : rec.iterations)
        hist += fmt::format("{}{:.2e}", hist.empty() ? "" : ", ", it.residual);
      throw NumericalError(
          fmt::format("arc-length step {} failed after {} cut(s) (arc length down to {:.3g}): {}. Load "
                      "factor reached: {:.6g}. "
                      "Relative residuals of the last attempt: {}. Try a smaller arc_initial_increment, more "
                      "max_iterations, "
                      "or check the supports and loads",
                      res.steps.size() + 1, cuts, dl, s.why, lambda, hist.empty() ? "(none)" : hist));
    }
    ++cuts;
    dl *= 0.5;
    log::warn("arc length: step {} failed ({}); arc length cut to {:.3g} ({} of {})", res.steps.size() + 1,
              s.why, dl, cuts, o.max_cuts);
  }
  if (sign_first * (lambda - target) < 0)
    log::warn(
        "arc length: stopped after {} steps at λ = {:.6g} before the final load factor {:.6g}; raise "
        "[solver] steps or arc_initial_increment to go further",
        res.steps.size(), lambda, target);
  progress.finish(
      fmt::format("λ = {:.5g}, {} steps, {} iterations", lambda, res.steps.size(), res.total_iterations));
  return res;
}

}  // namespace fsi::structure
