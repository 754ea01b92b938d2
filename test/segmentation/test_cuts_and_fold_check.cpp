#include <olsa/segmentation/half_space_cuts.h>
#include <olsa/segmentation/height_field_check.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace olsa::segmentation {
namespace {

TEST(CutFile, ParsesPlanesAndPointNormalsWithCommentsAndCrlf) {
  const auto cuts = parseCuts("# two cuts\r\n0 0 2 -2\r\n\n1 2 3  0 1 0 # point + normal\n");
  ASSERT_EQ(cuts.size(), 2u);
  EXPECT_NEAR(cuts[0].normal.z(), 1.0, 1e-15);
  EXPECT_NEAR(cuts[0].offset, -1.0, 1e-15);
  EXPECT_TRUE(cuts[0].contains({0, 0, 1.5}));
  EXPECT_FALSE(cuts[0].contains({0, 0, 0.5}));
  EXPECT_NEAR(cuts[1].offset, -2.0, 1e-15);  // y >= 2
  EXPECT_TRUE(cuts[1].contains({0, 2.5, 0}));
}

TEST(CutFile, RejectsMalformedLinesNamingTheLine) {
  for (const char* bad : {"1 2 3\n", "0 0 0 1\n", "1 0 0 x\n", "1 0 0 nan\n", "0 0 1 0\n1 2\n", "1 0 0 1e999\n"}) {
    try {
      parseCuts(bad);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("cut file line"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(parseCuts("").empty());
}

TEST(Cuts, AreAppliedInOrderToWhatIsLeft) {
  std::vector<Eigen::Vector3d> points;
  for (int i = -5; i <= 5; ++i) points.push_back({double(i), 0.0, 0.0});
  // x >= 3, then x <= -3 (normal -x), the rest keeps its own plane.
  const auto parts = applyCuts(points, {HalfSpace::fromPlane(1, 0, 0, -3), HalfSpace::fromPlane(-1, 0, 0, -3),
                                        HalfSpace::fromPlane(1, 0, 0, -100)});
  ASSERT_EQ(parts.size(), 3u);  // the third cut selects nothing and is dropped
  EXPECT_EQ(parts[0].indices.size(), 3u);
  EXPECT_EQ(parts[0].cut, 0);
  EXPECT_TRUE(parts[0].has_plane);
  EXPECT_EQ(parts[1].indices.size(), 3u);
  EXPECT_EQ(parts[1].cut, 1);
  EXPECT_EQ(parts[2].indices.size(), 5u);
  EXPECT_FALSE(parts[2].has_plane);
  std::size_t total = 0;
  for (const auto& p : parts) total += p.indices.size();
  EXPECT_EQ(total, points.size());  // a partition
}

geometry::SubDomain sphereProjected(int n, std::uint64_t seed) {
  // A closed sphere projected on z = 0: two sheets over every site.
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  geometry::SubDomain d;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(g(rng), g(rng), g(rng));
    p.normalize();
    d.sites.push_back({p.x(), p.y()});
    d.heights.push_back(p.z());
  }
  return d;
}

geometry::SubDomain terrain(int side) {
  geometry::SubDomain d;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double s = double(i) / side, t = double(j) / side;
      d.sites.push_back({s, t});
      d.heights.push_back(0.2 * std::sin(6 * s) * std::cos(4 * t) + (s > 0.5 ? 0.05 : 0.0));  // with a small step
    }
  return d;
}

TEST(HeightFieldCheck, ATerrainPassesAndAClosedSphereFails) {
  const auto terrain_check = checkHeightField(terrain(100));
  EXPECT_TRUE(terrain_check.isHeightField(kMaxFoldedShare)) << terrain_check.foldedShare();
  EXPECT_EQ(terrain_check.folded_points, 0u);
  const auto sphere = checkHeightField(sphereProjected(20000, 1));
  EXPECT_FALSE(sphere.isHeightField(kMaxFoldedShare)) << sphere.foldedShare();
  EXPECT_GT(sphere.folded_points, 10000u);
  EXPECT_LT(sphere.min_s, -0.5);  // the folded region is reported where it is
  EXPECT_GT(sphere.max_s, 0.5);
}

TEST(HeightFieldCheck, AHalfSphereCutOffByAPlaneIsAHeightField) {
  // The upper half of the sphere alone (what a cut z >= 0 selects) projects without folds.
  auto d = sphereProjected(20000, 2);
  geometry::SubDomain upper;
  for (std::size_t i = 0; i < d.sites.size(); ++i)
    if (d.heights[i] >= 0.0) {
      upper.sites.push_back(d.sites[i]);
      upper.heights.push_back(d.heights[i]);
    }
  const auto check = checkHeightField(upper);
  EXPECT_TRUE(check.isHeightField(kMaxFoldedShare)) << check.foldedShare();
}

}  // namespace
}  // namespace olsa::segmentation
