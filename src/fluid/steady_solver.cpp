#include "fluid/steady_solver.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/progress.hpp"
#include "fluid/adi.hpp"
#include "fluid/explicit_rk.hpp"
#include "fluid/local_time_step.hpp"

namespace fsi::fluid {

void validate(const SteadyOptions& o) {
  auto bad = [](const std::string& what) { throw InputError("steady solver: " + what); };
  if (!(o.cfl > 0.0) || !std::isfinite(o.cfl)) bad(fmt::format("cfl = {}: must be > 0", o.cfl));
  if (!(o.cfl_start > 0.0) || !std::isfinite(o.cfl_start))
    bad(fmt::format("cfl_start = {}: must be > 0", o.cfl_start));
  if (o.cfl_ramp < 0) bad(fmt::format("cfl_ramp = {}: must be >= 0", o.cfl_ramp));
  if (o.max_iterations < 1) bad(fmt::format("max_iterations = {}: must be >= 1", o.max_iterations));
  if (!(o.residual_drop > 0.0 && o.residual_drop < 1.0))
    bad(fmt::format("residual_drop = {}: must be in (0, 1)", o.residual_drop));
  if (o.scheme == PseudoTimeScheme::rk && (o.rk_stages < 1 || o.rk_stages > 6))
    bad(fmt::format("rk_stages = {}: allowed 1..6", o.rk_stages));
}

SteadyResult solve_steady(const BoundaryConditions& bcs, Residual& residual, FlowField& q,
                          const SteadyOptions& o) {
  validate(o);
  const auto& grid = residual.grid();
  SteadyResult res;
  FlowField r = q;
  FlowField last_good;
  std::vector<Field> dt;
  AdiSolver adi(residual, bcs);
  adi.set_form(o.adi_form);
  ExplicitRk rk(residual, bcs, o.rk_stages);
  Progress progress(o.label, o.max_iterations);
  double r0 = 0.0;
  int good_iteration = 0;

  auto fail = [&](const CellLocation& loc, int it, const std::string& what) {
    q = last_good;
    bcs.apply(grid, q);
    if (o.on_failure) o.on_failure(q, loc, good_iteration);
    throw NumericalError(
        fmt::format("{}: diverged at pseudo-time iteration {}: {} in {}; the state of "
                    "iteration {} was kept (last good state)",
                    o.label, it, what, loc.text(), good_iteration));
  };

  const char* kFastest = "; every state admissible, reported at the largest local Mach number";
  if (auto bad = q.find_inadmissible(grid))
    throw InputError("initial flow state not admissible in " + bad->text());
  last_good = q;
  for (int it = 0;; ++it) {
    bcs.apply(grid, q);
    try {
      residual.evaluate(q, r);
    } catch (const NumericalError& e) {
      const auto bad = q.find_inadmissible(grid);
      fail(bad.value_or(q.fastest_cell(grid)), it,
           std::string("residual evaluation failed (") + e.what() + ")" + (bad ? "" : kFastest));
    }
    if (auto bad = r.find_non_finite(grid)) fail(*bad, it, "non-finite residual");
    const ResidualNorms n = residual_norms(grid, r);
    res.history.push_back(n.l2);
    const double rc = n.l2[0];
    if (it == 0) r0 = rc;
    res.drop = r0 > 0.0 ? rc / r0 : 0.0;
    res.iterations = it;
    last_good = q;
    good_iteration = it;
    if (rc <= o.absolute_tolerance || res.drop <= o.residual_drop) {
      res.converged = true;
      break;
    }
    if (it >= o.max_iterations) break;
    const double cfl = ramped_cfl(it, o.cfl_start, o.cfl, o.cfl_ramp);
    try {
      local_time_steps(residual, q, cfl, dt);
      if (o.scheme == PseudoTimeScheme::adi)
        adi.step(q, r, dt);
      else
        rk.step(q, r, dt);
    } catch (const NumericalError& e) {
      const auto bad = q.find_inadmissible(grid);
      fail(bad.value_or(q.fastest_cell(grid)), it + 1,
           std::string("update failed (") + e.what() + ")" + (bad ? "" : kFastest));
    }
    if (auto bad = q.find_inadmissible(grid)) fail(*bad, it + 1, "non-finite or non-positive p/T");
    progress.update(it + 1, res.drop);
  }
  progress.finish(fmt::format("{} iterations, residual drop {:.3e}{}", res.iterations, res.drop,
                              res.converged ? "" : " (not converged)"));
  res.seconds = progress.elapsed_seconds();
  bcs.apply(grid, q);
  return res;
}

}  // namespace fsi::fluid
