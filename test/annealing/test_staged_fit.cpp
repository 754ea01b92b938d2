// settleFit() fits a step's points without moving them (PointBuckets::stage): the least-squares
// height from the staged sums, E after accept, and the early rejection against a limit.
#include <olsa/annealing/approximate.h>
#include "spline_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace olsa::annealing {
namespace {

// A bumpy terrain on a jittered 40 x 40 grid, with UTM-like offsets so that cancellation in the
// staged sums would show.
SubDomain offsetTerrain(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  SubDomain d;
  const int side = 40;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double s = i + (i > 0 && i + 1 < side ? jitter(rng) : 0.0), t = j + (j > 0 && j + 1 < side ? jitter(rng) : 0.0);
      d.sites.push_back({500000.0 + s, 5000000.0 + t});
      d.heights.push_back(300.0 + 2.0 * std::sin(0.3 * s) * std::cos(0.2 * t) + noise(rng));
    }
  return d;
}

SplineModel startModel(const SubDomain& d, std::int32_t vertices) {
  Options o;
  o.vertices = vertices;
  o.iterations = 0;
  o.init = InitMode::Random;
  o.heights = HeightMode::Data;
  o.seed = 3;
  const Result r = approximate(d, o);
  return SplineModel(d, triangulation::Triangulation::build(r.sites), r.heights, r.heights);
}

// A slide of a random interior vertex a random share of the way to a random point of its star;
// false when the triangulation refused it (then the step is rejected).
bool randomSlide(SplineModel& model, std::mt19937_64& rng, std::int32_t& moved) {
  triangulation::Triangulation& tri = model.triangulation();
  std::uniform_int_distribution<std::int32_t> pick(0, tri.vertexSlots() - 1);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (int tries = 0; tries < 100; ++tries) {
    const std::int32_t v = pick(rng);
    if (!tri.vertexAlive(v) || tri.kind(v) != triangulation::VertexKind::Interior) continue;
    const std::int32_t t = tri.vertexEdge(v) / 3;
    const auto& pts = model.buckets().points(t);
    if (pts.empty()) continue;
    const auto& p = pts[static_cast<std::size_t>(rng() % pts.size())];
    const Point2 from = tri.site(v);
    const double f = u(rng);
    if (!tri.slideVertex(v, {from.x + f * (p.s - from.x), from.y + f * (p.t - from.y)})) return false;
    model.setHeight(v, p.value, p.value);
    moved = v;
    return true;
  }
  return false;
}

TEST(StagedFit, TheMovedVertexGetsItsLeastSquaresHeightAndEStaysExact) {
  const SubDomain d = offsetTerrain(1);
  SplineModel model = startModel(d, 80);
  std::mt19937_64 rng(2);
  int accepted = 0;
  for (int step = 0; step < 300; ++step) {
    model.beginStep();
    std::int32_t v = kNone;
    if (!randomSlide(model, rng, v)) {
      model.reject();
      continue;
    }
    model.settle(v, HeightMode::LeastSquares);
    model.accept();
    ++accepted;
    // The same least squares computed directly from the moved buckets.
    const double direct = model.optimalHeight(v);
    EXPECT_NEAR(model.height(v), direct, 1e-9 * std::fabs(direct)) << "step " << step;
  }
  EXPECT_GT(accepted, 200);
  const double recomputed = model.recomputeError();
  EXPECT_NEAR(model.error(), recomputed, 1e-9 * recomputed);
  std::string why;
  EXPECT_TRUE(model.buckets().matchesBruteForce(model.triangulation(), &why)) << why;
}

TEST(StagedFit, AStepRejectedEarlyWouldHaveBeenRejectedWithAllItsPoints) {
  const SubDomain d = offsetTerrain(4);
  SplineModel model = startModel(d, 60);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> share(0.0, 1.0);
  int early = 0, full = 0;
  for (int step = 0; step < 400; ++step) {
    // The same slide twice: with all points, then against a limit.
    const std::mt19937_64 replay = rng;
    model.beginStep();
    std::int32_t v = kNone;
    const bool slid = randomSlide(model, rng, v);
    const double bound = slid ? model.settleFit(v, HeightMode::LeastSquares) : 0.0;
    model.reject();
    if (!slid) continue;
    const double limit = (share(rng) - 0.5) * 4.0 * std::fabs(bound);
    std::mt19937_64 again = replay;
    model.beginStep();
    ASSERT_TRUE(randomSlide(model, again, v));
    const double limited = model.settleFit(v, HeightMode::LeastSquares, limit);
    model.reject();
    if (limited == std::numeric_limits<double>::infinity()) {
      ++early;
      EXPECT_GT(bound, limit) << "step " << step;
    } else {
      ++full;
      EXPECT_EQ(limited, bound) << "step " << step;
    }
  }
  EXPECT_GT(early, 10);
  EXPECT_GT(full, 10);
  // Every step was rejected: E and the buckets are those of the start.
  const double recomputed = model.recomputeError();
  EXPECT_NEAR(model.error(), recomputed, 1e-12 * recomputed);
  std::string why;
  EXPECT_TRUE(model.buckets().matchesBruteForce(model.triangulation(), &why)) << why;
}

}  // namespace
}  // namespace olsa::annealing
