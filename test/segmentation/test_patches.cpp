// Surface patches and what they stand on: k nearest neighbours, oriented normals, trimming a
// shell's hull to its data.
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/normals.h>
#include <olsa/segmentation/patches.h>
#include <olsa/stitching/shell_trimming.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using olsa::geometry::Point2;

std::vector<Eigen::Vector3d> fibonacciSphere(int n, double radius = 1.0) {
  std::vector<Eigen::Vector3d> points;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - y * y), phi = golden * i;
    points.push_back(radius * Eigen::Vector3d(r * std::cos(phi), y, r * std::sin(phi)));
  }
  return points;
}

/// A torus around the z axis (tube radius r, centre circle radius R), sampled on a jittered grid.
std::vector<Eigen::Vector3d> torus(int nu, int nv, double R, double r, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * (i + jitter(rng)) / nu, v = 2 * M_PI * (j + jitter(rng)) / nv;
      points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  return points;
}

/// The outward normal of the torus at p: away from the nearest point of its centre circle.
Eigen::Vector3d torusNormal(const Eigen::Vector3d& p, double R) {
  const Eigen::Vector3d centre = R * Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
  return (p - centre).normalized();
}

/// Rows i = 0, stride, 2 stride, ... of nearestNeighbours(points, k) against brute force.
void expectNearestMatchBruteForce(const std::vector<Eigen::Vector3d>& points, int k, std::size_t stride) {
  const auto rows = olsa::segmentation::nearestNeighbours(points, k);
  ASSERT_EQ(rows.size(), points.size() * static_cast<std::size_t>(k));
  for (std::size_t i = 0; i < points.size(); i += stride) {
    std::vector<double> d;
    for (std::size_t j = 0; j < points.size(); ++j)
      if (j != i) d.push_back((points[j] - points[i]).squaredNorm());
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    for (int m = 0; m < k; ++m) {
      const std::int32_t j = rows[i * static_cast<std::size_t>(k) + static_cast<std::size_t>(m)];
      ASSERT_GE(j, 0);
      EXPECT_NE(static_cast<std::size_t>(j), i);
      EXPECT_DOUBLE_EQ((points[j] - points[i]).squaredNorm(), d[static_cast<std::size_t>(m)]) << i << " " << m;
    }
  }
}

std::vector<Eigen::Vector3d> randomSlab(int n, double thickness, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) points.push_back({u(rng), u(rng), thickness * u(rng)});
  return points;
}

TEST(NearestNeighbours, MatchBruteForce) { expectNearestMatchBruteForce(randomSlab(500, 0.1, 3), 8, 1); }

TEST(NearestNeighbours, LargeCloudsOnSeveralThreadsMatchBruteForce) {
  // 30,000 points are searched on several threads (from 20,000 on): sampled rows against brute force.
  expectNearestMatchBruteForce(randomSlab(30000, 0.05, 9), 6, 149);
}

TEST(NearestNeighbours, RowsDoNotDependOnTheThreadCount) {
  const auto points = randomSlab(30000, 0.05, 11);
  const auto one = olsa::segmentation::nearestNeighbours(points, 6, 1);
  EXPECT_EQ(olsa::segmentation::nearestNeighbours(points, 6, 3), one);
  EXPECT_EQ(olsa::segmentation::nearestNeighbours(points, 6, 0), one);
}

TEST(NearestNeighbours, FewerPointsThanKFillWithMinusOne) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const auto rows = olsa::segmentation::nearestNeighbours(points, 4);
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GE(rows[i * 4], 0);
    EXPECT_GE(rows[i * 4 + 1], 0);
    EXPECT_EQ(rows[i * 4 + 2], -1);
    EXPECT_EQ(rows[i * 4 + 3], -1);
  }
}

TEST(OrientNormals, SphereNormalsAllPointOutward) {
  const auto points = fibonacciSphere(2000);
  const auto rows = olsa::segmentation::nearestNeighbours(points, 12);
  auto normals = olsa::segmentation::estimateNormals(points, rows, 12);
  olsa::segmentation::orientNormals(points, normals, rows, 12);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_GT(normals[i].dot(points[i]), 0.9) << i;
}

TEST(OrientNormals, TorusNormalsAllPointOutwardThroughTheHole) {
  // Not star-shaped: the inner side of the ring faces the centroid; only propagation gets it right.
  const double R = 1.0;
  const auto points = torus(120, 40, R, 0.35, 7);
  const auto rows = olsa::segmentation::nearestNeighbours(points, 12);
  auto normals = olsa::segmentation::estimateNormals(points, rows, 12);
  olsa::segmentation::orientNormals(points, normals, rows, 12);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < points.size(); ++i) wrong += normals[i].dot(torusNormal(points[i], R)) > 0.5 ? 0 : 1;
  EXPECT_EQ(wrong, 0u);
}

void expectPartition(const olsa::segmentation::PatchResult& result, std::size_t points) {
  std::vector<int> seen(points, 0);
  for (const auto& patch : result.patches) {
    EXPECT_TRUE(patch.has_plane);
    EXPECT_NEAR(patch.normal.norm(), 1.0, 1e-12);
    for (const std::size_t i : patch.indices) ++seen[i];
  }
  for (std::size_t i = 0; i < points; ++i) EXPECT_EQ(seen[i], 1) << "point " << i;
}

TEST(Patches, SphereGivesSixOutwardHeightFieldPatches) {
  const auto points = fibonacciSphere(3000);
  const auto result = olsa::segmentation::choosePatches(points);
  EXPECT_TRUE(result.complete) << result.message;
  EXPECT_EQ(result.patches.size(), 6u);
  expectPartition(result, points.size());
  for (std::size_t p = 0; p < result.patches.size(); ++p) {
    const auto& patch = result.patches[p];
    // Every point faces the patch's direction (within the 55 degrees of a cube's face, and a
    // little more at the smoothed borders), and the patch is a height field along it.
    for (const std::size_t i : patch.indices) EXPECT_GT(patch.normal.dot(points[i].normalized()), 0.45) << p;
    EXPECT_LE(result.folded_share[p], 0.02);
    EXPECT_TRUE(olsa::segmentation::isHeightFieldAlong(points, patch.indices, patch.normal, {}));
  }
}

TEST(Patches, TorusPatchesAreHeightFieldsFacingOutward) {
  const double R = 1.0;
  const auto points = torus(160, 50, R, 0.35, 11);
  const auto result = olsa::segmentation::choosePatches(points);
  EXPECT_TRUE(result.complete) << result.message;
  expectPartition(result, points.size());
  EXPECT_GE(result.patches.size(), 6u);
  for (const auto& patch : result.patches) {
    std::size_t facing = 0;
    for (const std::size_t i : patch.indices) facing += patch.normal.dot(torusNormal(points[i], R)) > 0.0 ? 1 : 0;
    EXPECT_GE(facing, patch.indices.size() * 99 / 100);
  }
}

TEST(Patches, GivenNormalsDecideTheSide) {
  // Inward normals (a cavity seen from inside): every patch faces the centre.
  const auto points = fibonacciSphere(2000);
  std::vector<Eigen::Vector3d> inward;
  for (const auto& p : points) inward.push_back(-p.normalized());
  const auto result = olsa::segmentation::choosePatches(points, inward);
  EXPECT_TRUE(result.complete) << result.message;
  expectPartition(result, points.size());
  for (const auto& patch : result.patches)
    for (const std::size_t i : patch.indices) EXPECT_LT(patch.normal.dot(points[i]), 0.0);
}

TEST(Patches, SameInputSamePatches) {
  const auto points = torus(100, 40, 1.0, 0.4, 5);
  const auto a = olsa::segmentation::choosePatches(points), b = olsa::segmentation::choosePatches(points);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (std::size_t p = 0; p < a.patches.size(); ++p) {
    EXPECT_EQ(a.patches[p].indices, b.patches[p].indices);
    EXPECT_EQ(a.patches[p].normal, b.patches[p].normal);
  }
}

TEST(Patches, TooFewPointsIsNotComplete) {
  const auto result = olsa::segmentation::choosePatches({{0, 0, 0}, {1, 0, 0}});
  EXPECT_FALSE(result.complete);
  EXPECT_FALSE(result.message.empty());
}

/// Points on a grid of spacing h over the L-shaped region [0,2]^2 minus (1,2]x(1,2].
std::vector<Point2> lShape(double h) {
  std::vector<Point2> points;
  for (double x = 0.0; x <= 2.0 + 1e-9; x += h)
    for (double y = 0.0; y <= 2.0 + 1e-9; y += h)
      if (!(x > 1.0 + 1e-9 && y > 1.0 + 1e-9)) points.push_back({x, y});
  return points;
}

TEST(DataCoverage, FullEmptyAndHalf) {
  const auto points = lShape(0.02);
  const double h = 0.02;
  EXPECT_NEAR(olsa::stitching::dataCoverage({0.1, 0.1}, {0.9, 0.1}, {0.1, 0.9}, points, h), 1.0, 1e-12);
  // Deep in the empty square (more than the footprint's margin of 3 cells from the data).
  EXPECT_NEAR(olsa::stitching::dataCoverage({1.3, 1.3}, {1.9, 1.3}, {1.3, 1.9}, points, h), 0.0, 1e-12);
  // Half over the data, half over the empty square (up to the footprint's margin).
  const double half = olsa::stitching::dataCoverage({0.5, 1.0}, {1.5, 1.0}, {1.0, 1.8}, points, h);
  EXPECT_GT(half, 0.5);
  EXPECT_LT(half, 0.75);
}

TEST(ShellTrimming, WebbingOverTheNotchGoesAndEveryVertexKeepsATriangle) {
  const auto points = lShape(0.02);
  const double spacing = olsa::stitching::medianSpacing(points);
  EXPECT_NEAR(spacing, 0.02, 1e-9);
  // The hull of the L, triangulated: four triangles cover the L, two span the empty square.
  const std::vector<Point2> vertices = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {2, 2}};
  const std::vector<std::array<std::int32_t, 3>> triangles = {
      {0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5},  // the L
      {2, 6, 3}, {3, 6, 4},                        // over the notch
  };
  const auto keep = olsa::stitching::keepSupportedTriangles(vertices, triangles, points, spacing);
  for (int t = 0; t < 4; ++t) EXPECT_TRUE(keep[static_cast<std::size_t>(t)]) << t;
  // Both notch triangles are webbing; vertex 6 (the hull corner over the notch) would be left
  // without a triangle, so the first of them comes back: the vertex count stays exact.
  EXPECT_TRUE(keep[4]);
  EXPECT_FALSE(keep[5]);
  // The older rule (no point inside) keeps both: each holds data points along its edges.
  olsa::stitching::TrimOptions empty_only;
  empty_only.min_coverage = 0.0;
  const auto old_keep = olsa::stitching::keepSupportedTriangles(vertices, triangles, points, spacing, empty_only);
  EXPECT_TRUE(old_keep[4]);
  EXPECT_TRUE(old_keep[5]);
}

TEST(ShellTrimming, EnclosedUncoveredTrianglesStay) {
  // A ring of data around an empty middle: the middle triangle is uncovered but not reached
  // from the outline, so no hole opens inside the shell.
  std::vector<Point2> points;
  for (double x = 0.0; x <= 3.0 + 1e-9; x += 0.02)
    for (double y = 0.0; y <= 3.0 + 1e-9; y += 0.02)
      if (!(x > 1.0 && x < 2.0 && y > 1.0 && y < 2.0)) points.push_back({x, y});
  const std::vector<Point2> vertices = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1.4, 1.4}, {1.6, 1.4}, {1.5, 1.6}};
  const std::vector<std::array<std::int32_t, 3>> triangles = {
      {0, 1, 5}, {0, 5, 4}, {1, 2, 5}, {2, 6, 5}, {2, 3, 6}, {3, 4, 6}, {3, 0, 4}, {4, 5, 6},
  };
  const auto keep = olsa::stitching::keepSupportedTriangles(vertices, triangles, points, olsa::stitching::medianSpacing(points));
  for (std::size_t t = 0; t < triangles.size(); ++t) EXPECT_TRUE(keep[t]) << t;
}

}  // namespace
