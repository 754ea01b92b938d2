#include <olsa/io/kd_tree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace olsa::io {
namespace {

std::vector<Eigen::Vector3d> randomPoints(std::size_t n, const Eigen::Vector3d& offset, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> p(n);
  for (auto& x : p) x = offset + Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

/// Index of the nearest point by a loop in double precision.
std::int32_t bruteNearest(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& q) {
  std::int32_t best = -1;
  double best_d = INFINITY;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (const double d = (points[i] - q).squaredNorm(); d < best_d) {
      best_d = d;
      best = static_cast<std::int32_t>(i);
    }
  return best;
}

TEST(KdTree, AnEmptyTreeFindsNothing) {
  KdTree tree;
  tree.build({});
  EXPECT_TRUE(tree.empty());
  EXPECT_EQ(tree.nearest(Eigen::Vector3d::Zero()), -1);
  pcl::Indices found;
  std::vector<double> sq;
  EXPECT_EQ(tree.nearest(Eigen::Vector3d::Zero(), 3, found, sq), 0u);
  EXPECT_EQ(tree.within(Eigen::Vector3d::Zero(), 1.0, found, sq), 0u);
}

TEST(KdTree, NearestMatchesBruteForceFarFromTheOriginWithAPivot) {
  // UTM-sized coordinates: relative to the pivot the float32 tree still separates the points.
  const Eigen::Vector3d offset(500000.0, 5000000.0, 300.0);
  const auto points = randomPoints(2000, offset, 3);
  KdTree tree;
  tree.build(points, points.front());
  EXPECT_EQ(tree.size(), points.size());
  const auto queries = randomPoints(200, offset, 4);
  for (const auto& q : queries) {
    double sq = -1.0;
    const std::int32_t found = tree.nearest(q, &sq);
    const std::int32_t expected = bruteNearest(points, q);
    ASSERT_GE(found, 0);
    // Equal, or a tie within float32 rounding of the squared distance.
    const double df = (points[static_cast<std::size_t>(found)] - q).squaredNorm();
    const double de = (points[static_cast<std::size_t>(expected)] - q).squaredNorm();
    EXPECT_NEAR(df, de, 1e-6 * de + 1e-12);
    EXPECT_NEAR(sq, df, 1e-5 * df + 1e-9);
  }
}

TEST(KdTree, SortedKNearestComeNearestFirstAndRadiusFindsEveryPointInside) {
  const auto points = randomPoints(500, Eigen::Vector3d::Zero(), 5);
  KdTree tree(true);
  tree.build(points);
  const Eigen::Vector3d q(0.1, -0.2, 0.3);
  pcl::Indices found;
  std::vector<double> sq;
  ASSERT_EQ(tree.nearest(q, 10, found, sq), 10u);
  EXPECT_TRUE(std::is_sorted(sq.begin(), sq.end()));
  EXPECT_EQ(found[0], bruteNearest(points, q));
  // k larger than the tree: every point.
  EXPECT_EQ(tree.nearest(q, 10000, found, sq), points.size());
  const double r = 0.4;
  tree.within(q, r, found, sq);
  std::size_t inside = 0;
  for (const auto& p : points) inside += (p - q).norm() < r * (1.0 - 1e-6) ? 1 : 0;
  EXPECT_GE(found.size(), inside);
  for (const auto i : found) EXPECT_LE((points[static_cast<std::size_t>(i)] - q).norm(), r * (1.0 + 1e-6));
}

TEST(KdTree, StoresFloatOffsetsFromThePivot) {
  const std::vector<Eigen::Vector3d> points{{1000.25, 2000.5, 3.0}, {1001.0, 2000.0, 4.0}};
  KdTree tree;
  tree.build(points, points[0]);
  EXPECT_EQ(tree.pivot(), points[0]);
  EXPECT_EQ(tree.stored(0).x, 0.0f);
  EXPECT_EQ(tree.stored(1).x, 0.75f);
  EXPECT_EQ(tree.stored(1).y, -0.5f);
  EXPECT_EQ(tree.stored(1).z, 1.0f);
}

}  // namespace
}  // namespace olsa::io
