#include "random_operations.h"

#include "point_buckets.h"

#include <gtest/gtest.h>

namespace olsa::test {
namespace {

using triangulation::BucketPoint;
using triangulation::PointBuckets;

std::vector<BucketPoint> toPoints(const std::vector<Point2>& sites) {
  std::vector<BucketPoint> pts;
  for (std::size_t i = 0; i < sites.size(); ++i)
    pts.push_back({sites[i].x, sites[i].y, 0.25 * static_cast<double>(i)});
  return pts;
}

void expectMatches(const PointBuckets& buckets, const Triangulation& tri) {
  std::string why;
  ASSERT_TRUE(buckets.matchesBruteForce(tri, &why)) << why;
}

TEST(PointBuckets, PointsOnEdgesAndVerticesBelongToExactlyOneTriangle) {
  // Data on a grid, vertices a subset of it: points sit on edges and at vertices everywhere.
  std::vector<Point2> data;
  for (int j = 0; j <= 12; ++j)
    for (int i = 0; i <= 12; ++i) data.push_back({0.5 * i, 0.5 * j});
  std::vector<Point2> vertices = {{0, 0}, {6, 0}, {6, 6}, {0, 6}, {3, 3}, {1.5, 4.5}, {3, 0}, {4.5, 1}};
  Triangulation tri = Triangulation::build(vertices);
  PointBuckets buckets;
  buckets.assign(tri, toPoints(data));
  expectMatches(buckets, tri);
}

TEST(PointBuckets, PointOutsideTheDomainIsRejected) {
  Triangulation tri = Triangulation::build({{0, 0}, {1, 0}, {0, 1}});
  PointBuckets buckets;
  EXPECT_THROW(buckets.assign(tri, toPoints({{0.2, 0.2}, {1, 1}})), std::invalid_argument);
}

// trim() between steps releases spare capacity only: every bucket keeps its points in order.
void expectTrimKeepsThePoints(const Triangulation& tri, PointBuckets& buckets) {
  std::vector<std::vector<BucketPoint>> before;
  for (std::int32_t t = 0; t < tri.triangleSlots(); ++t) before.push_back(buckets.points(t));
  buckets.trim();
  for (std::int32_t t = 0; t < tri.triangleSlots(); ++t) {
    const auto& now = buckets.points(t);
    ASSERT_EQ(now.size(), before[static_cast<std::size_t>(t)].size());
    for (std::size_t k = 0; k < now.size(); ++k) {
      const BucketPoint& a = now[k];
      const BucketPoint& b = before[static_cast<std::size_t>(t)][k];
      ASSERT_TRUE(a.s == b.s && a.t == b.t && a.value == b.value) << "slot " << t << " point " << k;
    }
    EXPECT_LE(now.capacity(), 2 * now.size() + 16) << "slot " << t;
  }
}

void runBucketedOperations(const SiteSampler& sampler, std::vector<Point2> data, std::uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  std::vector<Point2> vertices = {{sampler.offset_x + sampler.lo, sampler.offset_y + sampler.lo},
                                  {sampler.offset_x + sampler.hi, sampler.offset_y + sampler.lo},
                                  {sampler.offset_x + sampler.hi, sampler.offset_y + sampler.hi},
                                  {sampler.offset_x + sampler.lo, sampler.offset_y + sampler.hi}};
  for (int i = 0; i < 60; ++i) vertices.push_back(sampler(rng));
  Triangulation tri = Triangulation::build(vertices);
  PointBuckets buckets;
  buckets.assign(tri, toPoints(data));
  OperationCounts counts;
  for (int i = 0; i < steps; ++i) {
    tri.beginStep();
    const int ops = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < ops; ++k) {
      randomOperation(tri, rng, sampler, false, counts);
      if (rng() % 2) buckets.update(tri);  // several updates in one step must compose
    }
    buckets.update(tri);
    if (rng() % 2) {
      tri.rollbackStep();
      buckets.rollback();
    } else {
      tri.commitStep();
      buckets.commit();
    }
    if (i % 50 == 49) {
      std::string why;
      ASSERT_TRUE(tri.isValid(false, &why)) << why;
      ASSERT_TRUE(buckets.matchesBruteForce(tri, &why)) << "after step " << i << ": " << why;
      expectTrimKeepsThePoints(tri, buckets);
    }
  }
}

TEST(PointBuckets, RandomOperationsWithRollbackMatchBruteForceOnRandomPoints) {
  SiteSampler sampler{false, 0.0, 1.0};
  std::mt19937_64 rng(1);
  std::vector<Point2> data;
  for (int i = 0; i < 2000; ++i) data.push_back(sampler(rng));
  runBucketedOperations(sampler, data, 2, 1500);
}

TEST(PointBuckets, RandomOperationsWithRollbackMatchBruteForceOnGridPoints) {
  SiteSampler sampler{true, 0.0, 16.0};
  std::vector<Point2> data;
  for (int j = 0; j <= 32; ++j)
    for (int i = 0; i <= 32; ++i) data.push_back({0.5 * i, 0.5 * j});
  runBucketedOperations(sampler, data, 3, 1500);
}

TEST(PointBuckets, UpdateTouchesOnlyTheTrianglesOfTheOperation) {
  std::mt19937_64 rng(4);
  SiteSampler sampler{false, 0.0, 1.0};
  std::vector<Point2> vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 400; ++i) vertices.push_back(sampler(rng));
  Triangulation tri = Triangulation::build(vertices);
  std::vector<Point2> data;
  for (int i = 0; i < 40000; ++i) data.push_back(sampler(rng));
  PointBuckets buckets;
  buckets.assign(tri, toPoints(data));
  for (int i = 0; i < 200; ++i) {
    tri.beginStep();
    const std::int32_t v = randomAliveVertex(tri, rng, true);
    ASSERT_TRUE(tri.moveVertex(v, sampler(rng)));
    const std::size_t touched = tri.touchedTriangles().size();
    EXPECT_LT(touched, 40u);  // local: a few stars, never the whole triangulation
    buckets.update(tri);
    tri.commitStep();
    buckets.commit();
  }
  expectMatches(buckets, tri);
}

}  // namespace
}  // namespace olsa::test
