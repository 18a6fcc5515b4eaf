// One HHT-α step of the Heathcote plate (13 × 36 × 2 = 936 CR OPT-DKT triangles
// with consistent CR inertia, plunging support, kG = 1.82) and its scaling with 4×
// and 16× the elements: per step (predictor + Newton to convergence, the default
// shell_dynamic tolerances) and its parts per Newton iteration (evaluation with
// tangents, and the dynamic-tangent solve: factorised, or by GMRES with the factors
// of a nearby tangent). Counters: Newton iterations per step,
// CPU time per Newton iteration and per element per Newton iteration (per_iteration,
// per_element_iteration: printed with their unit, e.g. 16.4ms, in seconds in the
// JSON), minor page faults per step.
// Run with OMP_NUM_THREADS=1 for the single-thread figures of the README.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "core/heap_tuning.hpp"
#include "io/surface_mesher.hpp"
#include "structure/base_motion.hpp"
#include "structure/boundary_conditions.hpp"
#include "structure/hht.hpp"
#include "structure/shell_dynamics.hpp"
#include "structure/shell_model.hpp"

using namespace fsi;
using namespace fsi::structure;

namespace {

struct Setup {
  std::unique_ptr<ShellModel> model;
  std::unique_ptr<ShellDynamics> problem;
  std::unique_ptr<HhtIntegrator> hht;
  double dt = 0;
};

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// refine = 1, 2, 4: 936, 3744, 14976 triangles.
Setup make(int refine, int steps_per_period = 40, bool reuse = true) {
  keep_freed_memory();  // as fsi's main() does
  io::PlateParams p;
  p.lx = 0.1;
  p.ly = 0.3;
  p.nx = 13 * refine;
  p.ny = 36 * refine;
  Setup s;
  s.model = std::make_unique<ShellModel>(io::make_plate(p),
                                         std::make_shared<IsotropicSection>(69e9, 0.33, 0.001, 9900.0));
  BoundaryCondition bc;
  bc.group = "ymin";
  bc.type = BcType::clamped;
  apply(bc, *s.model);
  s.model->finalize();
  const double f = 1.82 * 0.3 / (std::numbers::pi * 0.1);  // kG = 1.82, highly flexible plate
  auto motion = std::make_shared<PlungeMotion>(0.0175, 2 * std::numbers::pi * f, 0.0, Vec3::UnitZ());
  ShellDynamicsOptions so;
  so.reuse_factorization = reuse;
  s.problem = std::make_unique<ShellDynamics>(*s.model, motion, so);
  HhtOptions o;
  // The shell_dynamic default: 10 ε E t h √N (dynamic_case.cpp), h the longest edge.
  const double h = std::hypot(p.lx / p.nx, p.ly / p.ny);
  o.absolute_tolerance = 10 * std::numeric_limits<double>::epsilon() * 69e9 * 0.001 * h *
                         std::sqrt(static_cast<double>(s.problem->num_unknowns()));
  s.hht = std::make_unique<HhtIntegrator>(*s.problem, o);
  const VecX q0 = s.problem->reference_configuration();
  const VecX v0 = VecX::Zero(s.problem->num_unknowns());
  s.hht->initialize(0.0, q0, v0, s.problem->initial_acceleration(q0, v0, 0.0));
  s.dt = 1.0 / (steps_per_period * f);
  // Advance a few steps so that the benchmarked step starts from a moving state.
  for (int k = 0; k < 5; ++k) {
    s.hht->solve_step(s.dt);
    s.hht->commit();
  }
  return s;
}

// The two parts of a Newton iteration, separately.
void BM_Evaluate(benchmark::State& state) {
  Setup s = make(static_cast<int>(state.range(0)));
  const DynamicState& c = s.hht->committed();
  DynamicEvaluation ev;
  for (auto _ : state) s.problem->evaluate(c.q, c.v, c.a, c.time + s.dt, true, ev);
  state.counters["triangles"] = s.model->num_elements();
  state.counters["per_element"] =
      benchmark::Counter(static_cast<double>(s.model->num_elements()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// A dynamic-tangent-like matrix M/(βh²) + K at the two ends of one step's Newton
// iteration: the predictor (q_n ⊕ (h v_n + ½h² a_n), v_n + h a_n, a_n), where the
// first iteration factorises, and the converged state, the farthest a later
// iteration's tangent gets from it.
struct Tangents {
  SparseMatrix now, next;
  VecX rhs;
};
Tangents tangents(Setup& s) {
  const DynamicState c = s.hht->committed();
  const double h = s.dt, be = s.hht->beta();
  DynamicEvaluation ev;
  Tangents t;
  const VecX qp = s.problem->retract(c.q, h * c.v + 0.5 * h * h * c.a);
  s.problem->evaluate(qp, c.v + h * c.a, c.a, c.time + h, true, ev);
  t.now = SparseMatrix((1.0 / (be * h * h)) * ev.mass) + ev.stiffness;
  t.rhs = ev.static_residual;
  s.hht->solve_step(h);
  const DynamicState& e = s.hht->trial();
  s.problem->evaluate(e.q, e.v, e.a, e.time, true, ev);
  t.next = SparseMatrix((1.0 / (be * h * h)) * ev.mass) + ev.stiffness;
  s.hht->undo();
  return t;
}

// Direct: UMFPACK numeric factorisation + substitution (every Newton iteration of
// reuse_factorization = false, the first one of each step otherwise).
void BM_TangentSolve(benchmark::State& state) {
  Setup s = make(static_cast<int>(state.range(0)));
  const Tangents t = tangents(s);
  SparseSolver lu(SparseSolver::Kind::lu, "tangent");
  for (auto _ : state) {
    lu.factorize(t.now);
    benchmark::DoNotOptimize(lu.solve(t.rhs));
  }
  state.counters["dofs"] = s.problem->num_unknowns();
}

// GMRES on the converged state's tangent with the factors of the predictor's (the
// later Newton iterations of reuse_factorization = true).
void BM_TangentSolveReusing(benchmark::State& state) {
  Setup s = make(static_cast<int>(state.range(0)));
  const Tangents t = tangents(s);
  SparseSolver lu(SparseSolver::Kind::lu, "tangent");
  const FactorReuse reuse;
  lu.solve_reusing(t.now, t.rhs, reuse);  // factorises t.now
  const long k0 = lu.num_krylov_iterations(), f0 = lu.num_factorizations();
  long solves = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lu.solve_reusing(t.next, t.rhs, reuse));
    ++solves;
  }
  state.counters["dofs"] = s.problem->num_unknowns();
  state.counters["gmres_products"] = solves ? double(lu.num_krylov_iterations() - k0) / solves : 0.0;
  state.counters["factorizations"] = solves ? double(lu.num_factorizations() - f0) / solves : 0.0;
}

void hht_step(benchmark::State& state, int refine, int steps_per_period, bool reuse = true) {
  Setup s = make(refine, steps_per_period, reuse);
  long iterations = 0, steps = 0;
  const long faults0 = minor_faults();
  const long f0 = s.problem->tangent_solver().num_factorizations(),
             k0 = s.problem->tangent_solver().num_krylov_iterations();
  for (auto _ : state) {
    const StepReport r = s.hht->solve_step(s.dt);
    s.hht->undo();  // every repetition redoes the same step
    iterations += r.iterations;
    ++steps;
  }
  const double per_step = steps ? double(iterations) / steps : 0.0;
  state.counters["triangles"] = s.model->num_elements();
  state.counters["newton_iterations"] = per_step;
  state.counters["page_faults_per_step"] = steps ? double(minor_faults() - faults0) / steps : 0.0;
  state.counters["factorizations_per_step"] =
      steps ? double(s.problem->tangent_solver().num_factorizations() - f0) / steps : 0.0;
  state.counters["gmres_products_per_step"] =
      steps ? double(s.problem->tangent_solver().num_krylov_iterations() - k0) / steps : 0.0;
  // Per Newton iteration (one evaluation with tangents + one solve; a step also
  // does one more evaluation, counted in): CPU time per step / iterations.
  state.counters["per_iteration"] = benchmark::Counter(
      per_step, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["per_element_iteration"] =
      benchmark::Counter(per_step * s.model->num_elements(),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Arg: refinement; 40 steps per period (the coupled cases' default: 3 Newton iterations).
void BM_HhtStep(benchmark::State& state) {
  hht_step(state, static_cast<int>(state.range(0)), 40);
}
// Arg: steps per period, 20 or 10 (5 Newton iterations each at the default tolerance:
// the tangent moves more within a step); the 936-triangle plate.
void BM_HhtStepLarge(benchmark::State& state) {
  hht_step(state, 1, static_cast<int>(state.range(0)));
}
// The same steps (Arg: steps per period) with a factorisation at every Newton
// iteration ([time] linear_solver = "direct"): what the reuse saves.
void BM_HhtStepDirect(benchmark::State& state) {
  hht_step(state, 1, static_cast<int>(state.range(0)), false);
}

}  // namespace

BENCHMARK(BM_Evaluate)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TangentSolve)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TangentSolveReusing)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HhtStep)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HhtStepLarge)->Arg(20)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HhtStepDirect)->Arg(40)->Arg(20)->Arg(10)->Unit(benchmark::kMillisecond);
