// GMRES's own work per Arnoldi step (fluid/gmres.hpp): one cycle of GMRES(20) with a
// diagonal operator and the identity preconditioner, so the products cost one pass over a
// vector and the time is the orthogonalisation (Gram-Schmidt passes over the basis), the
// Givens updates and the final x = x₀ + V y. Sizes: the unknowns of the coarse wing grid
// (49,280 cells × 5) and of the seed's grid (389,400 × 5). Arguments {unknowns, threads}.
// Counter ns_per_unknown_step: a cycle's time / (unknowns · 20), printed with its unit.
// BM_EigenHouseholderGmres: the same cycle by Eigen's unsupported GMRES (Householder
// Arnoldi, Walker 1988, serial), which gmres.cpp replaced: the reference for the gain.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <unsupported/Eigen/IterativeSolvers>

#include "fluid/gmres.hpp"

using namespace fsi::fluid;

namespace {

constexpr int kSteps = 20;

KrylovVector diagonal(Eigen::Index n) {
  return KrylovVector::LinSpaced(n, 1.0, 100.0);
}

void set_counters(benchmark::State& state, Eigen::Index n) {
  state.counters["ns_per_unknown_step"] =
      benchmark::Counter(static_cast<double>(n) * kSteps,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["threads"] = static_cast<double>(state.range(1));
}

void BM_Gmres(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const KrylovVector d = diagonal(n), b = KrylovVector::Ones(n);
  KrylovOptions o;
  o.restart = o.max_iterations = kSteps;
  o.tolerance = 1e-15;  // never met: every cycle takes its 20 steps
  o.right_preconditioned = true;
  const LinearAction apply = [&](const KrylovVector& v, KrylovVector& y) { y = d.cwiseProduct(v); };
  const LinearAction identity = [](const KrylovVector& v, KrylovVector& y) { y = v; };
  KrylovVector x(n);
  for (auto _ : state) {
    x.setZero();
    const KrylovReport r = solve_gmres(n, apply, identity, b, x, o);
    benchmark::DoNotOptimize(r.relative_error);
    state.counters["second_passes"] = r.second_passes;
  }
  set_counters(state, n);
}

struct DiagonalOperator {
  const KrylovVector* d;
  Eigen::Index rows() const { return d->size(); }
  KrylovVector operator*(const KrylovVector& x) const { return d->cwiseProduct(x); }
};
struct IdentityPreconditioner {
  KrylovVector solve(const KrylovVector& x) const { return x; }
};

void BM_EigenHouseholderGmres(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const KrylovVector d = diagonal(n), b = KrylovVector::Ones(n);
  const DiagonalOperator op{&d};
  KrylovVector x(n);
  for (auto _ : state) {
    x.setZero();
    Eigen::Index iters = kSteps;
    double err = 1e-15;
    Eigen::internal::gmres(op, b, x, IdentityPreconditioner{}, iters, Eigen::Index{kSteps}, err);
    benchmark::DoNotOptimize(err);
  }
  set_counters(state, n);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (const long n : {246400L, 1947000L})
    for (const long t : {1L, 2L}) b->Args({n, t});
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Gmres)->Apply(sizes);
BENCHMARK(BM_EigenHouseholderGmres)->Apply(sizes);
