// olsa::surface::reconstructHeightField: the PCL-free pipeline in double precision.
#include <olsa/surface/height_field_reconstruction.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace {

using olsa::surface::PlaneChoice;
using olsa::surface::reconstructHeightField;
using olsa::surface::testing::heightFieldPoints;

olsa::annealing::Options smallOptions() {
  olsa::annealing::Options o;
  o.vertices = 50;
  o.iterations = 2000;
  o.seed = 3;
  return o;
}

TEST(HeightFieldReconstruction, VerticesAreTheFramePointsInWorldCoordinates) {
  const auto points = heightFieldPoints();
  const auto r = reconstructHeightField(points, PlaneChoice::leastSquares(), smallOptions());
  ASSERT_EQ(r.vertices.size(), 50u);
  EXPECT_EQ(r.triangles.size(), r.result.triangles.size());
  EXPECT_EQ(r.statistics().points, points.size());
  for (std::size_t i = 0; i < r.vertices.size(); ++i) {
    const Eigen::Vector3d expected = r.frame.toWorld(r.result.sites[i].x, r.result.sites[i].y, r.result.heights[i]);
    EXPECT_LT((r.vertices[i] - expected).norm(), 1e-12);
    // On the plane n . x + d = h.
    EXPECT_NEAR(r.plane.head<3>().dot(r.vertices[i]) + r.plane[3], r.result.heights[i], 1e-12);
  }
  for (const auto& t : r.triangles) {
    const Eigen::Vector3d normal = (r.vertices[t[1]] - r.vertices[t[0]]).cross(r.vertices[t[2]] - r.vertices[t[0]]);
    EXPECT_GT(normal.dot(r.frame.n), 0.0);
  }
}

TEST(HeightFieldReconstruction, UtmOffsetGivesTheShiftedMesh) {
  // Coordinates around (5e6, 5e6, 300) and an un-offset copy; both exactly representable, so the
  // re-centred problems are identical and the meshes must be the same, shifted.
  const auto base = heightFieldPoints(600, 11);
  std::vector<Eigen::Vector3d> near, far;
  const Eigen::Vector3d offset(5e6, 5e6, 300.0);
  for (const auto& p : base) {
    // 1/128 m steps: exact at 5e6 in double (centimetres would be rounded differently).
    const Eigen::Vector3d q = (p * 128.0).array().round() / 128.0;
    near.push_back(q);
    far.push_back(q + offset);
  }
  const auto a = reconstructHeightField(near, PlaneChoice::leastSquares(), smallOptions());
  const auto b = reconstructHeightField(far, PlaneChoice::leastSquares(), smallOptions());
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_LT((b.vertices[i] - (a.vertices[i] + offset)).norm(), 1e-8) << i;
  }
  EXPECT_TRUE(olsa::surface::needsFloat64(b.vertices));
  EXPECT_FALSE(olsa::surface::needsFloat64(a.vertices));
}

TEST(HeightFieldReconstruction, GivenPlaneIsInWorldCoordinates) {
  auto points = heightFieldPoints();
  for (auto& p : points) p += Eigen::Vector3d(1000.0, -2000.0, 50.0);
  // z = 50 as a plane: the heights are z - 50.
  const auto r = reconstructHeightField(points, PlaneChoice::fromPlane({0, 0, 1, -50}), smallOptions());
  EXPECT_EQ(r.frame.n, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(r.plane[3], -50.0, 1e-9);
  for (std::size_t i = 0; i < r.vertices.size(); ++i) EXPECT_NEAR(r.vertices[i].z() - 50.0, r.result.heights[i], 1e-9);
}

TEST(HeightFieldReconstruction, SkipsAndCountsNonFinitePoints) {
  auto points = heightFieldPoints();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  points.insert(points.begin(), Eigen::Vector3d(nan, 0, 0));
  points.push_back(Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0));
  const auto problem = olsa::surface::projectHeightField(points, PlaneChoice::leastSquares());
  EXPECT_EQ(problem.skipped_points, 2u);
  EXPECT_EQ(problem.input_points, points.size());
  EXPECT_EQ(problem.domain.sites.size(), points.size() - 2);
  EXPECT_EQ(problem.pivot, points[1]);
  const auto r = olsa::surface::solveHeightField(problem, smallOptions());
  EXPECT_EQ(r.skipped_points, 2u);
  EXPECT_EQ(r.vertices.size(), 50u);
}

TEST(HeightFieldReconstruction, ErrorsStartWithOlsa) {
  auto expectThrow = [](const std::vector<Eigen::Vector3d>& points, const PlaneChoice& plane,
                        const olsa::annealing::Options& o, const std::string& what) {
    try {
      reconstructHeightField(points, plane, o);
      ADD_FAILURE() << "no exception, expected: " << what;
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("olsa:", 0), 0u) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  };
  const auto points = heightFieldPoints();
  expectThrow({}, PlaneChoice::leastSquares(), smallOptions(), "at least 3 usable points");
  expectThrow({{0, 0, 0}, {1, 0, 0}}, PlaneChoice::leastSquares(), smallOptions(), "at least 3 usable points");
  expectThrow(points, PlaneChoice::fromPlane({0, 0, 0, 1}), smallOptions(), "projection plane");
  expectThrow(points, PlaneChoice::fromNormal({0, 0, 0}), smallOptions(), "projection plane");
  auto o = smallOptions();
  o.vertices = 3;
  expectThrow(points, PlaneChoice::leastSquares(), o, "below the");
  o = smallOptions();
  o.move_vertex = 1.5;
  expectThrow(points, PlaneChoice::leastSquares(), o, "move_vertex");
}

}  // namespace
