// Annealing steps per second at a fixed density of points per triangle: 40k points / 400
// vertices against 400k / 4,000 (steps/s must not fall as N grows).
//
// A fair comparison needs the same local problem at both sizes: the terrain is periodic with
// period 1 and the domain grows with N (side sqrt(N / 40,000)), so every triangle sees the same
// relief and noise, and both runs take the same 500 steps per vertex (the same schedule). On one
// unit square the 4,000-vertex run would approximate a smoother problem (error near the noise)
// and accept 24 % of its steps against 67 %, a different mix of work per step.
#include <olsa/annealing/approximate.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace {

using olsa::annealing::Options;
using olsa::annealing::SubDomain;

SubDomain periodicTerrain(std::size_t n, std::uint64_t seed, double side) {
  const double tau = 2.0 * 3.14159265358979323846;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, side);
  std::normal_distribution<double> noise(0.0, 0.002);
  SubDomain d;
  d.sites.reserve(n);
  d.heights.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng);
    const double s = x - std::floor(x), t = y - std::floor(y);  // position in the unit tile
    d.sites.push_back({x, y});
    d.heights.push_back(0.3 * std::fabs(s - 0.5) +
                        0.2 * std::exp(-40.0 * ((s - 0.3) * (s - 0.3) + (t - 0.7) * (t - 0.7))) * std::sin(0.5 * tau * s) *
                            std::sin(0.5 * tau * t) +
                        0.05 * std::sin(tau * s) * std::cos(2.0 * tau * t) + noise(rng));
  }
  return d;
}

void BM_AnnealingSteps(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const SubDomain d = periodicTerrain(n, 3, std::sqrt(static_cast<double>(n) / 40000.0));
  Options o;
  o.vertices = static_cast<std::int32_t>(state.range(1));
  o.iterations = 500 * static_cast<std::int64_t>(o.vertices);
  double steps = 0.0, seconds = 0.0, accepted = 0.0;
  for (auto _ : state) {
    const auto r = olsa::annealing::approximate(d, o);
    steps += static_cast<double>(r.stats.iterations);
    accepted += static_cast<double>(r.stats.accepted);
    seconds += r.stats.anneal_seconds;
    state.SetIterationTime(r.stats.anneal_seconds);
  }
  state.counters["steps_per_second"] = steps / seconds;
  state.counters["accepted_share"] = accepted / steps;
}
// Denser data under the same triangles: 1,000 vertices on one 5 x 5 domain of the periodic
// terrain, 40k against 400k points, the same 500 steps per vertex. A step's cost should not grow
// with the points per triangle; `all_points_error` is E of the same run with no sampled hot phase
// (Options::sample_per_vertex = 0), to compare the final errors.
void BM_AnnealingDensity(benchmark::State& state) {
  const SubDomain d = periodicTerrain(static_cast<std::size_t>(state.range(0)), 3, 5.0);
  Options o;
  o.vertices = 1000;
  o.iterations = 500 * static_cast<std::int64_t>(o.vertices);
  double steps = 0.0, seconds = 0.0, error = 0.0;
  for (auto _ : state) {
    const auto r = olsa::annealing::approximate(d, o);
    steps += static_cast<double>(r.stats.iterations);
    seconds += r.stats.anneal_seconds;
    error = r.stats.final_error;
    state.SetIterationTime(r.stats.anneal_seconds);
  }
  state.counters["steps_per_second"] = steps / seconds;
  state.counters["final_error"] = error;
  Options all = o;
  all.sample_per_vertex = 0;
  state.counters["all_points_error"] = olsa::annealing::approximate(d, all).stats.final_error;
}
BENCHMARK(BM_AnnealingDensity)->Arg(40000)->Arg(400000)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK(BM_AnnealingSteps)->Args({40000, 400})->Args({400000, 4000})->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
