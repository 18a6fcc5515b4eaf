// RBF volume-grid deformation (coupling/mesh_deformation): time of one
// deformation against the number of volume nodes and of greedy centres.
// The timed call reuses the selected centres (as in the coupled time loop):
// one surface error check O(N_surface · N_centres) and the volume update
// O(N_volume · N_centres). Counter "s_per_node_centre" = time / (N_volume · N_centres).
#include <benchmark/benchmark.h>

#include <random>

#include "core/log.hpp"
#include "coupling/mesh_deformation.hpp"

namespace {
using namespace fsi;
using namespace fsi::coupling;

void BM_MeshDeformation(benchmark::State& state) {
  const auto n_volume = static_cast<int>(state.range(0));
  const auto n_centres = static_cast<int>(state.range(1));
  log::set_level(log::Level::error);  // the capped selection warns on every call
  // Surface: a 100 × 40 point plate (chord 0.1, span 0.3); volume: random
  // nodes in a box around it.
  std::vector<Vec3> surface, d;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 100; ++i) {
      const Vec3 x(0.1 * i / 99.0, 0.3 * j / 39.0, 0.0);
      surface.push_back(x);
      const double eta = x.y() / 0.3;
      d.emplace_back(0.0, 0.0, 0.05 * eta * eta + 0.02 * eta * (x.x() - 0.05));
    }
  std::mt19937 g(1);
  std::uniform_real_distribution<double> ux(-0.3, 0.4), uy(0.0, 0.6), uz(-0.3, 0.3);
  std::vector<Vec3> volume(static_cast<std::size_t>(n_volume));
  for (Vec3& x : volume) x = Vec3(ux(g), uy(g), uz(g));
  MeshDeformationOptions o;
  o.radius = 0.1;
  o.relative_tolerance = 1e-12;  // unreachable: the selection stops at max_centres
  o.max_centres = n_centres;
  MeshDeformation def(surface, volume, o);
  def.deform(d);  // greedy selection (not timed)
  for (auto _ : state) benchmark::DoNotOptimize(def.deform(d));
  state.counters["centres"] = def.last_report().centres;
  // Seconds per (volume node × centre), printed with an SI prefix (n = 1e-9 s).
  state.counters["s_per_node_centre"] =
      benchmark::Counter(static_cast<double>(n_volume) * def.last_report().centres,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MeshDeformation)
    ->ArgsProduct({{10000, 100000}, {50, 200, 500}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
