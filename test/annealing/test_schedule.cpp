// The schedule's pieces: the start temperature from the start's statistics, the sampled hot
// phase and its weights, and the cold tail on all points.
#include <olsa/annealing/approximate.h>
#include "point_sample.h"
#include "spline_model.h"
#include "temperature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace olsa::annealing {
namespace {

SubDomain bumpyTerrain(int side, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.002);
  SubDomain d;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double s = static_cast<double>(i) / (side - 1), t = static_cast<double>(j) / (side - 1);
      d.sites.push_back({s, t});
      d.heights.push_back(0.3 * std::fabs(s - 0.5) + 0.1 * std::sin(6.0 * s) * std::cos(5.0 * t) + noise(rng));
    }
  return d;
}

double meanAcceptance(const std::vector<double>& rises, double t) {
  double sum = 0.0;
  for (const double d : rises) sum += std::exp(-d / t);
  return sum / static_cast<double>(rises.size());
}

TEST(StartTemperature, AcceptsTheSampledRisesAtTheRequestedMeanRate) {
  const std::vector<double> rises = {1e-6, 3e-5, 2e-4, 2e-4, 5e-3, 0.7};  // a heavy tail, as in the data
  for (const double p : {0.05, 0.3, 0.5, 0.9}) {
    const double t = temperatureForAcceptance(rises, p);
    EXPECT_NEAR(meanAcceptance(rises, t), p, 1e-9) << "acceptance " << p;
  }
  // The paper's rule for one rise: accepted with probability 1/2 at rise / ln 2.
  EXPECT_NEAR(temperatureForAcceptance({2.0}, 0.5), 2.0 / std::log(2.0), 1e-9);
}

TEST(HilbertSample, HasTheCountSortedDistinctAndSpreadEvenly) {
  const SubDomain d = bumpyTerrain(80, 1);  // 6,400 points
  const std::vector<std::uint32_t> sample = hilbertSample(d, 1600);
  ASSERT_EQ(sample.size(), 1600u);
  EXPECT_TRUE(std::is_sorted(sample.begin(), sample.end()));
  EXPECT_EQ(std::adjacent_find(sample.begin(), sample.end()), sample.end());
  EXPECT_EQ(sample, hilbertSample(d, 1600));
  // Every 0.25 x 0.25 cell of the unit square holds 100 +- 20 of the 1,600.
  std::vector<int> cells(16, 0);
  for (const std::uint32_t i : sample) {
    const int a = std::min(3, static_cast<int>(d.sites[i].x * 4.0)), b = std::min(3, static_cast<int>(d.sites[i].y * 4.0));
    ++cells[a * 4 + b];
  }
  for (int c = 0; c < 16; ++c) EXPECT_NEAR(cells[c], 100, 20) << "cell " << c;
  EXPECT_EQ(hilbertSample(d, 10000).size(), d.sites.size());
}

TEST(SplineModel, ASampleWeighsLikeThePointsItStandsFor) {
  const SubDomain d = bumpyTerrain(60, 2);
  Options o;
  o.vertices = 40;
  o.iterations = 0;
  o.domain = DomainMode::Hull;
  const Result r = approximate(d, o);
  SplineModel model(d, triangulation::Triangulation::build(r.sites), r.heights, r.heights);
  const double all = model.error();
  model.usePoints(hilbertSample(d, 900));
  EXPECT_DOUBLE_EQ(model.pointWeight(), 4.0);
  EXPECT_NEAR(model.error(), all, 0.15 * all);  // the same scale as all points
  EXPECT_NEAR(model.recomputeError(), model.error(), 1e-12 * all);
  std::string why;
  EXPECT_TRUE(model.buckets().matchesBruteForce(model.triangulation(), &why)) << why;
  model.usePoints({});
  EXPECT_DOUBLE_EQ(model.pointWeight(), 1.0);
  EXPECT_EQ(model.error(), all);  // back to all points: the very same E
}

TEST(Annealing, ASampledHotPhaseEndsWithTheErrorOfAllPoints) {
  const SubDomain d = bumpyTerrain(70, 3);  // 4,900 points, 98 per vertex
  Options o;
  o.vertices = 50;
  o.iterations = 20000;
  o.domain = DomainMode::Hull;
  o.sample_per_vertex = 16;
  o.debug_checks = true;
  const Result sampled = approximate(d, o);
  ASSERT_EQ(sampled.sites.size(), 50u);
  // The reported E is that of all points under the returned mesh (summed per triangle).
  double sum = 0.0;
  for (const double e : sampled.triangle_errors) sum += e;
  EXPECT_NEAR(sampled.stats.final_error, sum, 1e-9 * sum);
  std::size_t points = 0;
  for (const std::size_t n : sampled.triangle_points) points += n;
  EXPECT_EQ(points, d.sites.size());
  EXPECT_LE(sampled.stats.final_error, sampled.stats.initial_error);
  // And it is about as good as annealing on all points throughout.
  o.sample_per_vertex = 0;
  const Result full = approximate(d, o);
  EXPECT_LE(sampled.stats.final_error, 1.25 * full.stats.final_error);
}

TEST(Annealing, TheDataDomainTailKeepsExactlyTheBudget) {
  const SubDomain d = bumpyTerrain(50, 4);
  for (const double tail : {0.0, 0.1, 1.0}) {
    Options o;
    o.vertices = 60;
    o.iterations = 10000;
    o.domain = DomainMode::Data;
    o.tail_share = tail;
    const Result r = approximate(d, o);
    EXPECT_EQ(r.sites.size(), 60u) << "tail share " << tail;
    EXPECT_LE(r.stats.final_error, r.stats.initial_error) << "tail share " << tail;
  }
}

}  // namespace
}  // namespace olsa::annealing
