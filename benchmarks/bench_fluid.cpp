// Fluid solver kernels: residual evaluation, one AF-ADI update and one full
// pseudo-time iteration, time per cell (counter per_cell: printed with its unit, in
// seconds in the JSON), on a Cartesian box of n³ cells
// (64³ = 262 144 and 74³ = 405 224 cells), viscous (Re = 1e4), M = 0.1 with
// Weiss-Smith preconditioning, MUSCL/van Albada, far field on every face, a
// smooth perturbation of the free stream (so that no limiter branch is trivial).
// Arguments: {n, threads}; omp_set_num_threads(threads) is called in the benchmark.
// The *Blocks variants take {n, blocks, threads}: the same box as blocks³ blocks of
// (n/blocks)³ cells joined by interfaces (64³ as 4³ blocks of 16³ = 4096 cells, below
// parallel_worthwhile's 16,384: the threads share the blocks, for_each_block).
// Counter bytes_per_cell: heap bytes in use (glibc mallinfo2, mmapped blocks
// included) held by the grid, the solution, the residual and time-step fields and
// the residual/ADI objects, divided by the real cells.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <malloc.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include "fluid/adi.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/flow_conditions.hpp"
#include "fluid/grid_generators.hpp"
#include "fluid/local_time_step.hpp"
#include "fluid/residual.hpp"

using namespace fsi::fluid;
using fsi::Vec3;

namespace {

std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

// The box of `spec` (n³ cells) as m³ blocks of (n/m)³ cells joined by interfaces, far
// field outside (m must divide n).
std::unique_ptr<MultiblockGrid> split_box(const BoxSpec& spec, int m) {
  const auto x = box_nodes(spec);
  const int n = spec.ni, nb = n / m;
  auto g = std::make_unique<MultiblockGrid>();
  auto id = [m](int bi, int bj, int bk) { return bi + m * (bj + m * bk); };
  for (int bk = 0; bk < m; ++bk)
    for (int bj = 0; bj < m; ++bj)
      for (int bi = 0; bi < m; ++bi) {
        std::vector<Vec3> nodes;
        for (int k = 0; k <= nb; ++k)
          for (int j = 0; j <= nb; ++j)
            for (int i = 0; i <= nb; ++i)
              nodes.push_back(x[static_cast<std::size_t>(
                  (bi * nb + i) + (n + 1) * ((bj * nb + j) + (n + 1) * (bk * nb + k)))]);
        g->add_block(StructuredBlock(fmt::format("b{}", id(bi, bj, bk)), nb, nb, nb, nodes));
      }
  for (int bk = 0; bk < m; ++bk)
    for (int bj = 0; bj < m; ++bj)
      for (int bi = 0; bi < m; ++bi) {
        const std::array<int, 3> at{bi, bj, bk};
        for (int d = 0; d < 3; ++d) {
          std::array<int, 3> up = at;
          up[static_cast<std::size_t>(d)] += 1;
          if (up[static_cast<std::size_t>(d)] < m)
            g->connect(id(bi, bj, bk), make_face(d, true), {}, id(up[0], up[1], up[2]), make_face(d, false),
                       {}, "cut");
          if (at[static_cast<std::size_t>(d)] == 0)
            g->add_boundary(id(bi, bj, bk), make_face(d, false), "farfield");
          if (at[static_cast<std::size_t>(d)] == m - 1)
            g->add_boundary(id(bi, bj, bk), make_face(d, true), "farfield");
        }
      }
  g->finalize();
  return g;
}

struct Problem {
  std::unique_ptr<MultiblockGrid> grid;
  FreeStream fs;
  std::unique_ptr<BoundaryConditions> bcs;
  std::unique_ptr<Residual> residual;
  std::unique_ptr<AdiSolver> adi;
  FlowField q, r;
  std::vector<Field> dt;
  std::size_t bytes = 0;
  double cells = 0.0;

  explicit Problem(int n, int blocks = 1, AdiForm form = AdiForm::block) {
    const std::size_t heap0 = heap_in_use();
    FlowConditions fc;
    fc.mach = 0.1;
    fc.reynolds = 1.0e4;
    fs = make_free_stream(fc);
    BoxSpec b;
    b.ni = b.nj = b.nk = n;
    b.distortion = 0.05;  // curvilinear cells: metrics are not trivially uniform
    grid = blocks == 1 ? std::make_unique<MultiblockGrid>(cartesian_box(b)) : split_box(b, blocks);
    bcs = std::make_unique<BoundaryConditions>(*grid, fs);
    SpatialOptions so;
    so.set_preconditioning(true);
    residual = std::make_unique<Residual>(*grid, fs.gas, so);
    adi = std::make_unique<AdiSolver>(*residual, *bcs);
    adi->set_form(form);
    q = FlowField(*grid, fs.primitive);
    q.set_from_function(*grid, [&](const Vec3& x) {
      Vec5 v = fs.primitive;
      v[kP] *= 1.0 + 1e-3 * std::sin(2.0 * x.x()) * std::cos(3.0 * x.y());
      v[kU] += 0.1 * std::sin(3.0 * x.y()) * std::cos(2.0 * x.z());
      v[kV] += 0.05 * std::cos(2.0 * x.x() + x.z());
      v[kT] *= 1.0 + 1e-3 * std::cos(x.x() + 2.0 * x.y());
      return v;
    });
    r = q;
    bcs->apply(*grid, q);
    residual->evaluate(q, r);
    local_time_steps(*residual, q, 5.0, dt);
    {  // one update, so that the ADI storage allocated on first use is counted
      FlowField qc = q;
      adi->step(qc, r, dt);
    }
    cells = static_cast<double>(grid->cell_count());
    bytes = heap_in_use() - heap0;
  }
};

// One problem per size, block count and ADI form, built once (64³ takes seconds to set
// up); only the latest is kept, so that the heap of one does not count in the next.
Problem& problem(int n, int blocks = 1, AdiForm form = AdiForm::block) {
  static std::tuple<int, int, AdiForm> key{0, 0, AdiForm::block};
  static std::unique_ptr<Problem> p;
  if (!p || key != std::tuple{n, blocks, form}) {
    p.reset();
    p = std::make_unique<Problem>(n, blocks, form);
    key = {n, blocks, form};
  }
  return *p;
}

void set_counters(benchmark::State& state, const Problem& p, int threads_arg = 1) {
  state.counters["per_cell"] = benchmark::Counter(
      p.cells, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["cells"] = p.cells;
  state.counters["bytes_per_cell"] = static_cast<double>(p.bytes) / p.cells;
  state.counters["threads"] = static_cast<double>(state.range(threads_arg));
}

// The timed loops, shared by the one-block and the multi-block benchmarks.
void time_residual(benchmark::State& state, Problem& p, int threads_arg) {
  omp_set_num_threads(static_cast<int>(state.range(threads_arg)));
  for (auto _ : state) {
    p.residual->evaluate(p.q, p.r);
    benchmark::ClobberMemory();
  }
  set_counters(state, p, threads_arg);
}

// The ADI update alone (D, three block-tridiagonal sweeps, Q += ΔQ); q is restored
// outside the timed region so that every iteration starts from the same state.
void time_adi_step(benchmark::State& state, Problem& p, int threads_arg) {
  omp_set_num_threads(static_cast<int>(state.range(threads_arg)));
  const FlowField q0 = p.q;
  for (auto _ : state) {
    p.adi->step(p.q, p.r, p.dt);
    benchmark::ClobberMemory();
    state.PauseTiming();
    p.q = q0;
    state.ResumeTiming();
  }
  set_counters(state, p, threads_arg);
}

void BM_Residual(benchmark::State& state) {
  time_residual(state, problem(static_cast<int>(state.range(0))), 1);
}

void BM_AdiStep(benchmark::State& state) {
  time_adi_step(state, problem(static_cast<int>(state.range(0))), 1);
}

// The same with the diagonalised factors (diagonal_adi.hpp).
void BM_AdiStepDiagonal(benchmark::State& state) {
  time_adi_step(state, problem(static_cast<int>(state.range(0)), 1, AdiForm::diagonal), 1);
}

// A full pseudo-time iteration as solve_steady does it: boundary conditions,
// residual, local time steps, ADI update.
void time_pseudo_time_iteration(benchmark::State& state, Problem& p) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const FlowField q0 = p.q;
  for (auto _ : state) {
    p.bcs->apply(*p.grid, p.q);
    p.residual->evaluate(p.q, p.r);
    local_time_steps(*p.residual, p.q, 5.0, p.dt);
    p.adi->step(p.q, p.r, p.dt);
    benchmark::ClobberMemory();
  }
  p.q = q0;
  set_counters(state, p);
}

void BM_PseudoTimeIteration(benchmark::State& state) {
  time_pseudo_time_iteration(state, problem(static_cast<int>(state.range(0))));
}

void BM_PseudoTimeIterationDiagonal(benchmark::State& state) {
  time_pseudo_time_iteration(state, problem(static_cast<int>(state.range(0)), 1, AdiForm::diagonal));
}

// The multi-block box: residual and ADI update (as BM_Residual, BM_AdiStep).
void BM_ResidualBlocks(benchmark::State& state) {
  time_residual(state, problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), 2);
}

void BM_AdiStepBlocks(benchmark::State& state) {
  time_adi_step(state, problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), 2);
}

void block_sizes(benchmark::internal::Benchmark* b) {
  for (int t : {1, 2}) b->Args({64, 4, t});  // 64 blocks of 4096 cells
  b->ArgNames({"n", "blocks", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {64, 74})  // 262 144 and 405 224 cells
    for (int t : {1, 2}) b->Args({n, t});
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
}

}  // namespace

BENCHMARK(BM_Residual)->Apply(sizes);
BENCHMARK(BM_AdiStep)->Apply(sizes);
BENCHMARK(BM_PseudoTimeIteration)->Apply(sizes);
BENCHMARK(BM_AdiStepDiagonal)->Apply(sizes);
BENCHMARK(BM_PseudoTimeIterationDiagonal)->Apply(sizes);
BENCHMARK(BM_ResidualBlocks)->Apply(block_sizes);
BENCHMARK(BM_AdiStepBlocks)->Apply(block_sizes);
