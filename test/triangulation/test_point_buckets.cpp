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

// The sampler's square's corners and 60 sites drawn from it.
std::vector<Point2> startVertices(const SiteSampler& sampler, std::mt19937_64& rng) {
  std::vector<Point2> vertices = {{sampler.offset_x + sampler.lo, sampler.offset_y + sampler.lo},
                                  {sampler.offset_x + sampler.hi, sampler.offset_y + sampler.lo},
                                  {sampler.offset_x + sampler.hi, sampler.offset_y + sampler.hi},
                                  {sampler.offset_x + sampler.lo, sampler.offset_y + sampler.hi}};
  for (int i = 0; i < 60; ++i) vertices.push_back(sampler(rng));
  return vertices;
}

void runBucketedOperations(const SiteSampler& sampler, std::vector<Point2> data, std::uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  Triangulation tri = Triangulation::build(startVertices(sampler, rng));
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

// Two copies of one triangulation take the same random operations; one's buckets follow by
// update(), the other's by stage(), classifying only some sources before commit() or rollback().
// Both must hold the same points in the same order after every step.
void expectStagingMatchesUpdate(const SiteSampler& sampler, const std::vector<Point2>& data, std::uint64_t seed) {
  std::mt19937_64 build_rng(seed);
  const std::vector<Point2> vertices = startVertices(sampler, build_rng);
  Triangulation updated = Triangulation::build(vertices), staged = Triangulation::build(vertices);
  PointBuckets by_update, by_stage;
  by_update.assign(updated, toPoints(data));
  by_stage.assign(staged, toPoints(data));
  std::mt19937_64 ops_update(seed + 1), ops_stage(seed + 1), choice(seed + 2);
  OperationCounts counts;
  for (int i = 0; i < 600; ++i) {
    updated.beginStep();
    staged.beginStep();
    const int ops = 1 + static_cast<int>(choice() % 3);
    for (int k = 0; k < ops; ++k) {
      randomOperation(updated, ops_update, sampler, false, counts);
      randomOperation(staged, ops_stage, sampler, false, counts);
    }
    by_update.update(updated);
    by_stage.stage(staged);
    ASSERT_TRUE(by_stage.staged());
    ASSERT_TRUE(staged.touchedTriangles().empty());
    const std::size_t classified = choice() % (by_stage.stagedSources() + 1);
    for (std::size_t j = 0; j < classified; ++j) {
      const std::int32_t* owner = by_stage.classify(staged, j);
      const auto& points = by_stage.stagedPoints(j);
      for (std::size_t p = 0; p < points.size(); ++p) {
        ASSERT_GE(owner[p], 0);
        ASSERT_LT(owner[p], by_stage.stagedTriangles());
        ASSERT_TRUE(staged.ownsPoint(by_stage.stagedSlot(owner[p]), points[p].site())) << "step " << i;
      }
    }
    if (choice() % 2) {
      updated.rollbackStep();
      by_update.rollback();
      staged.rollbackStep();
      by_stage.rollback();
    } else {
      updated.commitStep();
      by_update.commit();
      staged.commitStep();
      by_stage.commit();
    }
    ASSERT_FALSE(by_stage.staged());
    ASSERT_EQ(updated.triangleSlots(), staged.triangleSlots());
    for (std::int32_t t = 0; t < staged.triangleSlots(); ++t) {
      const auto& a = by_update.points(t);
      const auto& b = by_stage.points(t);
      ASSERT_EQ(a.size(), b.size()) << "step " << i << " slot " << t;
      for (std::size_t k = 0; k < a.size(); ++k)
        ASSERT_TRUE(a[k].s == b[k].s && a[k].t == b[k].t && a[k].value == b[k].value) << "step " << i << " slot " << t;
    }
    if (i % 100 == 99) expectMatches(by_stage, staged);
  }
}

TEST(PointBuckets, StagedStepsGiveTheBucketsOfUpdateOnRandomPoints) {
  SiteSampler sampler{false, 0.0, 1.0};
  std::mt19937_64 rng(11);
  std::vector<Point2> data;
  for (int i = 0; i < 2000; ++i) data.push_back(sampler(rng));
  expectStagingMatchesUpdate(sampler, data, 12);
}

TEST(PointBuckets, StagedStepsGiveTheBucketsOfUpdateOnGridPoints) {
  SiteSampler sampler{true, 0.0, 16.0};
  std::vector<Point2> data;
  for (int j = 0; j <= 32; ++j)
    for (int i = 0; i <= 32; ++i) data.push_back({0.5 * i, 0.5 * j});
  expectStagingMatchesUpdate(sampler, data, 13);
}

}  // namespace
}  // namespace olsa::test
