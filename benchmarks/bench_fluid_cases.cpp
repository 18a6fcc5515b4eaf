// Whole steady fluid cases, the level a user feels: solve_steady to a residual drop of
// 1e-8 on the low-Mach bump (cases/fluid/bump_low_mach.toml: inviscid M 0.01, 48 × 16)
// and on the laminar flat plate of the Blasius validation (M 0.1, Re_L 1e5, its medium
// grid 40 × 32, validation/fluid/test_blasius.cpp), with the block and the diagonalised
// AF-ADI (argument form: 0 block, 1 diagonal), at the case's final CFL and (diagonal)
// at lower ones (argument cfl; 0: the case's). Counters: iterations to the drop, time per
// cell-iteration (per_cell_iteration), and `converged` (1 if the drop was reached within
// the budget). One solve per benchmark iteration, from the same initial state.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <exception>
#include <limits>

#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/residual.hpp"
#include "fluid/steady_solver.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

struct Case {
  MultiblockGrid grid;
  FreeStream fs;
  FlowField initial;
  SteadyOptions options;
};

void solve(benchmark::State& state, const Case& c, const SpatialOptions& so) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  BoundaryConditions bcs(c.grid, c.fs);
  Residual res(c.grid, c.fs.gas, so);
  SteadyOptions o = c.options;
  o.adi_form = state.range(0) == 0 ? AdiForm::block : AdiForm::diagonal;
  o.residual_drop = 1e-8;
  if (state.range(2) > 0) o.cfl = static_cast<double>(state.range(2));
  o.label = "case";
  SteadyResult r;
  for (auto _ : state) {
    FlowField q = c.initial;
    try {
      r = solve_steady(bcs, res, q, o);
    } catch (const std::exception& e) {  // a diverging form is a result, not a crash
      state.SkipWithError(e.what());
      return;
    }
    benchmark::DoNotOptimize(q);
  }
  const double cells = static_cast<double>(c.grid.cell_count());
  state.counters["iterations"] = r.iterations;
  state.counters["converged"] = r.converged ? 1.0 : 0.0;
  state.counters["per_cell_iteration"] = benchmark::Counter(
      cells * r.iterations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_BumpToConvergence(benchmark::State& state) {
  static const Case c = [] {
    FlowConditions fc;
    fc.mach = 0.01;
    fc.reynolds = std::numeric_limits<double>::infinity();
    Case k{bump_channel(BumpChannelSpec{}), make_free_stream(fc), {}, {}};
    k.initial = FlowField(k.grid, k.fs.primitive);
    k.options.cfl_start = 1.0;  // as the case file
    k.options.cfl = 20.0;
    k.options.cfl_ramp = 30;
    k.options.max_iterations = 3000;
    return k;
  }();
  SpatialOptions so;
  so.set_preconditioning(true);
  solve(state, c, so);
}

void BM_PlateToConvergence(benchmark::State& state) {
  static const Case c = [] {
    FlowConditions fc;
    fc.mach = 0.1;
    fc.reynolds = 1.0e5;
    FlatPlateSpec ps;  // the medium level of test_blasius.cpp
    ps.upstream = 0.25;
    ps.height = 0.4;
    ps.ni_upstream = 8;
    ps.ni_plate = 32;
    ps.nj = 32;
    ps.first_height = 2.0e-4;
    Case k{flat_plate(ps), make_free_stream(fc), {}, {}};
    // test_blasius's initial guess: the free stream with an exponential wall layer
    const double nu = k.fs.gas.viscosity / k.fs.density;
    k.initial = FlowField(k.grid, k.fs.primitive);
    k.initial.set_from_function(k.grid, [&](const Vec3& x) {
      Vec5 v = k.fs.primitive;
      if (x.x() > 0.0) v[kU] *= 1.0 - std::exp(-x.y() / std::sqrt(nu * x.x()));
      return v;
    });
    k.options.cfl_start = 1.0;
    k.options.cfl = 100.0;
    k.options.cfl_ramp = 100;
    k.options.max_iterations = 4000;
    return k;
  }();
  SpatialOptions so;
  so.set_preconditioning(true);
  solve(state, c, so);
}

void forms(benchmark::internal::Benchmark* b) {
  b->Args({0, 1, 0})->Args({1, 1, 0})->Args({1, 1, 10})->Args({1, 1, 40});
  b->ArgNames({"form", "threads", "cfl"})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
}

}  // namespace

BENCHMARK(BM_BumpToConvergence)->Apply(forms);
BENCHMARK(BM_PlateToConvergence)->Apply(forms);
