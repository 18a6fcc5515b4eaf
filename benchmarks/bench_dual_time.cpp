// Dual time stepping: one physical step with a fixed count of 10 inner AF-ADI
// iterations on a deforming n³ box (64³ = 262 144 cells), and the grid-motion /
// metric refresh of a step alone (swept volumes, GCL face fluxes, metrics, gradient
// weights, face speeds, wall velocities: DualTimeSolver::set_trial_grid). Viscous
// (Re = 1e4), M = 0.1, Weiss-Smith preconditioning, far field on every face, the
// smooth deformation x = X + A sin(2πt) sin(πX) sin(πY) sin(πZ)(1, 0.7, 0.5).
// Arguments {n, threads}. Counters: per_cell_inner (a step's time / (cells · 10)),
// per_cell (per step) — time counters, printed with their unit (e.g. 2.75us) and in
// seconds in the JSON — bytes_per_cell (heap held by grid, solver and fields after
// construction), bytes_per_cell_after_steps (also what the steps allocated on first use).
// BM_NewtonKrylovStep: the same step with the newton_krylov inner solver, 2 Newton
// steps of 5 GMRES products each (one product = a residual evaluation and an ADI
// sweep, so 10 products cost about what 10 ADI iterations do, plus the Newton
// overhead); ns_per_cell_inner is per GMRES product there. BM_NewtonKrylovStepSingleFactors:
// the same with the preconditioner's factors stored in single precision
// (inner.preconditioner_single_precision).
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/log.hpp"
#include "fluid/dual_time.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

constexpr int kInner = 10;

std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

struct Problem {
  std::unique_ptr<MultiblockGrid> grid;
  FreeStream fs;
  std::unique_ptr<BoundaryConditions> bcs;
  std::unique_ptr<Residual> residual;
  std::unique_ptr<DualTimeSolver> solver;
  NodeMap motion;
  double cells = 0.0;
  std::size_t bytes = 0;  ///< heap held after construction
  std::size_t heap0 = 0;  ///< heap in use before construction

  Problem(int n, InnerSolver inner, bool single_factors) {
    heap0 = heap_in_use();
    FlowConditions fc;
    fc.mach = 0.1;
    fc.reynolds = 1.0e4;
    fs = make_free_stream(fc);
    BoxSpec b;
    b.ni = b.nj = b.nk = n;
    b.distortion = 0.05;
    grid = std::make_unique<MultiblockGrid>(cartesian_box(b));
    bcs = std::make_unique<BoundaryConditions>(*grid, fs);
    SpatialOptions so;
    so.set_preconditioning(true);
    residual = std::make_unique<Residual>(*grid, fs.gas, so);
    DualTimeOptions o;
    o.dt = 0.01;
    o.max_inner = kInner;
    o.relative_tolerance = 1e-300;  // never met: exactly kInner iterations per step
    o.absolute_tolerance = 0.0;
    o.rounding_floor = 0.0;  // the uniform state is at round-off at once: keep iterating
    o.cfl = 5.0;
    o.cfl_start = 5.0;
    if (inner == InnerSolver::newton_krylov) {
      o.inner_solver = inner;
      o.max_inner = 2;
      o.krylov.restart = o.krylov.max_iterations = kInner / 2;
      o.krylov.tolerance = 1e-300;  // never met: exactly kInner / 2 products per Newton step
      o.krylov.single_precision_factors = single_factors;
    }
    FlowField q(*grid, fs.primitive);
    solver = std::make_unique<DualTimeSolver>(*grid, *residual, *bcs, q, o);
    motion = [](const Vec3& x, double t) -> Vec3 {
      const double pi = std::numbers::pi;
      const double s =
          0.02 * std::sin(2 * pi * t) * std::sin(pi * x.x()) * std::sin(pi * x.y()) * std::sin(pi * x.z());
      return x + s * Vec3(1.0, 0.7, 0.5);
    };
    cells = static_cast<double>(grid->cell_count());
    bytes = heap_in_use() - heap0;
  }
};

Problem& problem(int n, InnerSolver inner = InnerSolver::adi, bool single_factors = false) {
  struct Key {
    int n;
    InnerSolver inner;
    bool single_factors;
  };
  static std::vector<std::pair<Key, std::unique_ptr<Problem>>> cache;
  for (auto& [key, p] : cache)
    if (key.n == n && key.inner == inner && key.single_factors == single_factors) return *p;
  cache.emplace_back(Key{n, inner, single_factors}, std::make_unique<Problem>(n, inner, single_factors));
  return *cache.back().second;
}

void counters(benchmark::State& state, const Problem& p, double inner) {
  state.counters["per_cell"] = benchmark::Counter(
      p.cells, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["per_cell_inner"] = benchmark::Counter(
      p.cells * inner, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["cells"] = p.cells;
  state.counters["bytes_per_cell"] = static_cast<double>(p.bytes) / p.cells;
  state.counters["threads"] = static_cast<double>(state.range(1));
}

// What the solver holds after its steps: storage allocated on first use (the
// Newton-Krylov preconditioner's factors, ~2 kB per cell, and GMRES work vectors).
// Problems built later are not counted: the step benchmarks run before BM_GridMotionRefresh.
void held_after_steps(benchmark::State& state, const Problem& p) {
  state.counters["bytes_per_cell_after_steps"] = static_cast<double>(heap_in_use() - p.heap0) / p.cells;
}

// One physical step: grid to t_{n+1}, 10 inner iterations, commit.
void BM_DualTimeStep(benchmark::State& state) {
  Problem& p = problem(static_cast<int>(state.range(0)));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  fsi::log::set_level(fsi::log::Level::error);  // the per-step lines and "not converged" warnings
  for (auto _ : state) {
    p.solver->advance(&p.motion);
    benchmark::ClobberMemory();
  }
  counters(state, p, kInner);
  held_after_steps(state, p);
}

// The same step by Newton-Krylov: 2 Newton steps × 5 GMRES products.
void newton_krylov_step(benchmark::State& state, bool single_factors) {
  Problem& p = problem(static_cast<int>(state.range(0)), InnerSolver::newton_krylov, single_factors);
  omp_set_num_threads(static_cast<int>(state.range(1)));
  fsi::log::set_level(fsi::log::Level::error);
  for (auto _ : state) {
    p.solver->advance(&p.motion);
    benchmark::ClobberMemory();
  }
  counters(state, p, kInner);
  held_after_steps(state, p);
}
void BM_NewtonKrylovStep(benchmark::State& state) {
  newton_krylov_step(state, false);
}
void BM_NewtonKrylovStepSingleFactors(benchmark::State& state) {
  newton_krylov_step(state, true);
}

// The grid-motion / GCL / metric refresh of one step alone (same step redone).
void BM_GridMotionRefresh(benchmark::State& state) {
  Problem& p = problem(static_cast<int>(state.range(0)));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    p.solver->set_trial_grid(p.motion);
    benchmark::ClobberMemory();
  }
  counters(state, p, 1.0);
}

void sizes(benchmark::internal::Benchmark* b) {
  // 64³ = 262,144 cells and 74³ = 405,224 (the issue's ~400k, the seed grid's size class)
  for (int n : {64, 74})
    for (int t : {1, 2}) b->Args({n, t});
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
}

}  // namespace

BENCHMARK(BM_DualTimeStep)->Apply(sizes);
BENCHMARK(BM_NewtonKrylovStep)->Apply(sizes);
BENCHMARK(BM_NewtonKrylovStepSingleFactors)->Apply(sizes);
BENCHMARK(BM_GridMotionRefresh)->Apply(sizes);
