// olsa::evaluation's cloud scales and the two-sided figure: the median nearest-neighbour spacing of
// grids with a known spacing (also far from the origin), the kd-tree spacing against brute force,
// the bounding-box diagonal, and both directions of the distance on a grid against a plane mesh
// over it and the same mesh shifted along its normal.
#include <olsa/evaluation/cloud_scale.h>
#include <olsa/evaluation/mesh_evaluation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using olsa::evaluation::evaluateMesh;
using olsa::evaluation::medianSpacing;
using olsa::evaluation::nearestNeighbourDistances;
using olsa::evaluation::Triangle;
using Points = std::vector<Eigen::Vector3d>;

/// An n x m grid of points with spacing h at height z, offset by `origin`.
Points gridPoints(int n, int m, double h, double z = 0.0, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  Points p;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) p.push_back(origin + Eigen::Vector3d(i * h, j * h, z));
  return p;
}

/// The grid's own triangulation (two ccw triangles per cell) of an n x m grid.
std::vector<Triangle> gridTriangles(int n, int m) {
  std::vector<Triangle> t;
  for (int j = 0; j + 1 < m; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = i + n * j, b = a + 1, c = a + n + 1, d = a + n;
      t.push_back({a, b, c});
      t.push_back({a, c, d});
    }
  return t;
}

TEST(CloudScale, GridSpacingIsItsStep) {
  const Points p = gridPoints(40, 25, 0.25);
  EXPECT_EQ(medianSpacing(p), 0.25);
  for (const double d : nearestNeighbourDistances(p)) EXPECT_EQ(d, 0.25);
}

TEST(CloudScale, GridFarFromTheOriginKeepsItsSpacing) {
  // UTM-sized coordinates: the spacing is measured on the re-centred points, in double.
  const Points p = gridPoints(30, 30, 0.1, 312.5, Eigen::Vector3d(5.0e6, 4.5e6, 0.0));
  EXPECT_NEAR(medianSpacing(p), 0.1, 1e-9);
  EXPECT_EQ(medianSpacing(p), medianSpacing(p, true));
}

TEST(CloudScale, TreeEqualsBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Points p;
  for (int i = 0; i < 3000; ++i) p.emplace_back(u(rng), u(rng), 0.05 * u(rng));
  // Clusters and exact duplicates.
  for (int i = 0; i < 200; ++i) p.push_back(p[static_cast<std::size_t>(i)] + Eigen::Vector3d(1e-7 * u(rng), 0.0, 0.0));
  for (int i = 0; i < 20; ++i) p.push_back(p[static_cast<std::size_t>(2 * i)]);
  EXPECT_EQ(nearestNeighbourDistances(p), nearestNeighbourDistances(p, true));
  EXPECT_EQ(medianSpacing(p), medianSpacing(p, true));
}

TEST(CloudScale, LowerMedianAndSmallClouds) {
  // Nearest-neighbour distances 1, 1, 2, 4, 5: the 3rd smallest.
  const Points line{{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {7, 0, 0}, {12, 0, 0}};
  EXPECT_EQ(medianSpacing(line), 2.0);
  EXPECT_EQ(medianSpacing(line, true), 2.0);
  // Four points: 1, 1, 2, 4: the lower of the two middle ones.
  EXPECT_EQ(medianSpacing(Points(line.begin(), line.begin() + 4)), 1.0);
  EXPECT_EQ(medianSpacing(Points{{1, 2, 3}, {1, 2, 5}}), 2.0);
  EXPECT_EQ(medianSpacing(Points{{1, 2, 3}}), 0.0);
  EXPECT_EQ(medianSpacing(Points{}), 0.0);
  EXPECT_EQ(medianSpacing(Points{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {4, 5, 6}}), 0.0);
}

TEST(CloudScale, DiagonalTwoSidedAndPercent) {
  EXPECT_EQ(olsa::evaluation::boundingBoxDiagonal(Points{{1, 1, 1}, {4, 5, 13}, {2, 3, 4}}), 13.0);
  EXPECT_EQ(olsa::evaluation::boundingBoxDiagonal(Points{{7, 7, 7}}), 0.0);
  EXPECT_EQ(olsa::evaluation::twoSidedRms(3.0, 4.0), std::sqrt(12.5));
  EXPECT_EQ(olsa::evaluation::twoSidedRms(0.0, 2.0), std::sqrt(2.0));
  EXPECT_EQ(olsa::evaluation::percentOfDiagonal(0.5, 4.0), 12.5);
  EXPECT_TRUE(std::isnan(olsa::evaluation::percentOfDiagonal(0.5, 0.0)));
}

TEST(CloudScale, PlaneMeshOverAGrid) {
  // The mesh lies on the points' plane: cloud -> mesh 0; a uniform sample of a cell is at
  // RMS h / sqrt(6) from the nearest corner (E[dx^2 + dy^2] = 2 h^2 / 12).
  const int n = 41;
  const double h = 0.25;
  const Points p = gridPoints(n, n, h);
  const double side = (n - 1) * h;
  const Points square{{0, 0, 0}, {side, 0, 0}, {side, side, 0}, {0, side, 0}};
  olsa::evaluation::Options o;
  o.samples = 50000;
  const auto ev = evaluateMesh(p, square, {{0, 1, 2}, {0, 2, 3}}, o);
  EXPECT_EQ(ev.cloud_to_mesh.rms, 0.0);
  EXPECT_NEAR(ev.mesh_to_cloud.rms, h / std::sqrt(6.0), 0.01 * h / std::sqrt(6.0));
  EXPECT_LE(ev.mesh_to_cloud.max, h / std::sqrt(2.0) + 1e-12);
  EXPECT_GT(ev.mesh_to_cloud.max, 0.95 * h / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(ev.two_sided_rms, ev.mesh_to_cloud.rms / std::sqrt(2.0));
  EXPECT_EQ(ev.median_spacing, h);
  EXPECT_DOUBLE_EQ(ev.diagonal, side * std::sqrt(2.0));
}

TEST(CloudScale, ShiftedMeshIsAtTheShiftBothWays) {
  // The grid's own triangulation lifted by d: every point is d below the mesh and every vertex
  // d above a point; an area sample at planar distance r from the nearest point is at
  // sqrt(d^2 + r^2), RMS sqrt(d^2 + h^2 / 6).
  const int n = 30;
  const double h = 0.5, d = 0.125;
  const Points p = gridPoints(n, n, h);
  const Points lifted = gridPoints(n, n, h, d);
  const std::vector<Triangle> t = gridTriangles(n, n);
  olsa::evaluation::Options vertices_only;
  vertices_only.samples = 0;
  const auto ev = evaluateMesh(p, lifted, t, vertices_only);
  EXPECT_EQ(ev.cloud_to_mesh.rms, d);
  EXPECT_EQ(ev.cloud_to_mesh.max, d);
  EXPECT_EQ(ev.mesh_to_cloud.rms, d);
  EXPECT_EQ(ev.mesh_to_cloud.max, d);
  EXPECT_EQ(ev.two_sided_rms, d);
  EXPECT_EQ(ev.hausdorff, d);
  EXPECT_EQ(ev.median_spacing, h);

  olsa::evaluation::Options sampled;
  sampled.samples = 50000;
  const auto es = evaluateMesh(p, lifted, t, sampled);
  EXPECT_EQ(es.cloud_to_mesh.rms, d);
  const double expected = std::sqrt(d * d + h * h / 6.0);
  EXPECT_NEAR(es.mesh_to_cloud.rms, expected, 0.01 * expected);
  EXPECT_GE(es.mesh_to_cloud.mean, d);
  EXPECT_NEAR(es.two_sided_rms, std::sqrt(0.5 * (d * d + expected * expected)), 0.01 * expected);
}

TEST(CloudScale, BruteForceEvaluationAgrees) {
  const Points p = gridPoints(20, 15, 0.3, 0.0, Eigen::Vector3d(10.0, -3.0, 2.0));
  const Points lifted = gridPoints(20, 15, 0.3, 0.05, Eigen::Vector3d(10.0, -3.0, 2.0));
  olsa::evaluation::Options fast, slow;
  fast.samples = slow.samples = 5000;
  slow.brute_force = true;
  const auto a = evaluateMesh(p, lifted, gridTriangles(20, 15), fast);
  const auto b = evaluateMesh(p, lifted, gridTriangles(20, 15), slow);
  EXPECT_EQ(a.median_spacing, b.median_spacing);
  EXPECT_EQ(a.two_sided_rms, b.two_sided_rms);
  EXPECT_EQ(a.diagonal, b.diagonal);
}

TEST(CloudScale, DistinctPointsKeepTheFirstOccurrenceOrderAndCountCopies) {
  const Points p = {{1, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0}};
  const olsa::evaluation::DistinctPoints d = olsa::evaluation::distinctPoints(p);
  ASSERT_EQ(d.points.size(), 3u);
  EXPECT_EQ(d.points[0], p[0]);
  EXPECT_EQ(d.points[1], p[1]);
  EXPECT_EQ(d.points[2], p[3]);
  EXPECT_EQ(d.first, (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(d.of, (std::vector<std::size_t>{0, 1, 0, 2, 1, 0}));
  EXPECT_EQ(d.count, (std::vector<std::size_t>{3, 2, 1}));
}

TEST(CloudScale, ManyCopiesOfFewPointsGiveTheBruteForceAnswers) {
  // 3 positions, each 400 times, and one single point: copies are at distance 0, the single one
  // at its nearest position; the mesh->cloud distances equal brute force.
  Points p;
  for (int k = 0; k < 400; ++k)
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) p.push_back(q);
  p.emplace_back(0.5, 0.5, 0.25);
  EXPECT_EQ(nearestNeighbourDistances(p), nearestNeighbourDistances(p, true));
  EXPECT_EQ(nearestNeighbourDistances(p).back(), 0.75);  // sqrt(0.25 + 0.25 + 0.0625) to each position
  EXPECT_EQ(medianSpacing(p), 0.0);
  const Points mesh = {{0, 0, 0.1}, {1, 0, 0.1}, {0, 1, 0.1}};
  olsa::evaluation::Options fast, slow;
  fast.samples = slow.samples = 2000;
  slow.brute_force = true;
  const auto a = evaluateMesh(p, mesh, {{0, 1, 2}}, fast);
  const auto b = evaluateMesh(p, mesh, {{0, 1, 2}}, slow);
  EXPECT_EQ(a.mesh_to_cloud.rms, b.mesh_to_cloud.rms);
  EXPECT_EQ(a.mesh_to_cloud.max, b.mesh_to_cloud.max);
  EXPECT_EQ(a.cloud_to_mesh.rms, b.cloud_to_mesh.rms);
}

}  // namespace
