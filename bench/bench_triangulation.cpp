// Triangulation benchmarks: Delaunay build, and the annealer's operations (with re-bucketing of
// the points they touch) on a 400-vertex triangulation carrying 40,000 points.
#include "location_hints.h"
#include "point_buckets.h"
#include <olsa/triangulation/triangulation.h>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using olsa::triangulation::BucketPoint;
using olsa::triangulation::kNone;
using olsa::triangulation::Point2;
using olsa::triangulation::PointBuckets;
using olsa::triangulation::Triangulation;
using olsa::triangulation::VertexKind;

std::vector<Point2> randomSites(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(0.0, 1.0);
  std::vector<Point2> s(n);
  for (auto& p : s) p = {d(rng), d(rng)};
  return s;
}

void BM_DelaunayBuildRandom(benchmark::State& state) {
  const auto sites = randomSites(static_cast<std::size_t>(state.range(0)), 1);
  for (auto _ : state) {
    Triangulation tri = Triangulation::build(sites);
    benchmark::DoNotOptimize(tri.triangleCount());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_DelaunayBuildRandom)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_DelaunayBuildGrid(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  std::vector<Point2> sites;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) sites.push_back({512000.0 + 0.25 * i, 5403000.0 + 0.25 * j});
  for (auto _ : state) {
    Triangulation tri = Triangulation::build(sites);
    benchmark::DoNotOptimize(tri.triangleCount());
  }
  state.SetItemsProcessed(state.iterations() * side * side);
}
BENCHMARK(BM_DelaunayBuildGrid)->Arg(316)->Arg(1000)->Unit(benchmark::kMillisecond);

// 400 vertices (4 corners + 396 random) and 40,000 random points: ~50 points per triangle.
struct Scene {
  Triangulation tri;
  PointBuckets buckets;
  std::mt19937_64 rng{42};
  std::uniform_real_distribution<double> unit{0.0, 1.0};

  explicit Scene(std::size_t vertices = 400, std::size_t points = 40000) {
    std::vector<Point2> v = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const auto more = randomSites(vertices - 4, 7);
    v.insert(v.end(), more.begin(), more.end());
    tri = Triangulation::build(v);
    const auto pts = randomSites(points, 8);
    std::vector<BucketPoint> data;
    for (std::size_t i = 0; i < pts.size(); ++i) data.push_back({pts[i].x, pts[i].y, 0.0});
    buckets.assign(tri, data);
  }
  std::int32_t interiorVertex() {
    std::uniform_int_distribution<std::int32_t> d(0, tri.vertexSlots() - 1);
    for (;;) {
      const std::int32_t v = d(rng);
      if (tri.vertexAlive(v) && tri.kind(v) == VertexKind::Interior) return v;
    }
  }
  Point2 randomSite() { return {unit(rng), unit(rng)}; }
};

void BM_GlobalMoveWithRebucketing(benchmark::State& state) {
  Scene scene(400, static_cast<std::size_t>(state.range(1)));
  // As the annealer does: the walk to the target starts from a grid hint.
  olsa::triangulation::LocationHints hints(scene.tri, scene.tri.vertexCount());
  const bool reject = state.range(0) != 0;
  std::int64_t points_moved = 0;
  for (auto _ : state) {
    scene.tri.beginStep();
    const std::int32_t v = scene.interiorVertex();
    const Point2 target = scene.randomSite();
    if (scene.tri.moveVertex(v, target, hints.hint(target))) hints.remember(target, scene.tri.vertexEdge(v) / 3);
    for (const std::int32_t t : scene.tri.touchedTriangles()) points_moved += static_cast<std::int64_t>(scene.buckets.points(t).size());
    scene.buckets.update(scene.tri);
    if (reject) {
      scene.tri.rollbackStep();
      scene.buckets.rollback();
    } else {
      scene.tri.commitStep();
      scene.buckets.commit();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["points_per_step"] = static_cast<double>(points_moved) / static_cast<double>(state.iterations());
}
// 40,000 points: ~590 points re-bucketed per move; 7,000 points: ~100, the reference.
BENCHMARK(BM_GlobalMoveWithRebucketing)->ArgNames({"rollback", "points"})->ArgsProduct({{0, 1}, {40000, 7000}});

void BM_LocalSlideWithRebucketing(benchmark::State& state) {
  Scene scene;
  std::vector<std::int32_t> edges;
  for (auto _ : state) {
    const std::int32_t v = scene.interiorVertex();
    // A random point of a random triangle of v's star (the paper's local move).
    scene.tri.outgoingEdges(v, edges);
    const std::int32_t e = edges[scene.rng() % edges.size()];
    const Point2 a = scene.tri.site(v), b = scene.tri.site(scene.tri.destination(e));
    const Point2 c = scene.tri.site(scene.tri.origin(Triangulation::prev(e)));
    double r1 = scene.unit(scene.rng), r2 = scene.unit(scene.rng);
    if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
    const Point2 target{a.x + r1 * (b.x - a.x) + r2 * (c.x - a.x), a.y + r1 * (b.y - a.y) + r2 * (c.y - a.y)};
    scene.tri.beginStep();
    scene.tri.slideVertex(v, target);
    scene.buckets.update(scene.tri);
    scene.tri.rollbackStep();
    scene.buckets.rollback();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LocalSlideWithRebucketing);

void BM_FlipWithRebucketing(benchmark::State& state) {
  Scene scene;
  std::uniform_int_distribution<std::int32_t> pick(0, 3 * scene.tri.triangleSlots() - 1);
  for (auto _ : state) {
    std::int32_t e;
    do e = pick(scene.rng);
    while (scene.tri.twin(e) == kNone);
    scene.tri.beginStep();
    scene.tri.flipEdge(e);
    scene.buckets.update(scene.tri);
    scene.tri.rollbackStep();
    scene.buckets.rollback();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FlipWithRebucketing);

}  // namespace
