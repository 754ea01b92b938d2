// surface::reconstruct without a split: one height field, the PCL-free pipeline in double precision.
// Each mode (one vertex count, a hierarchy, an error bound) gives exactly what the optimizer gives
// on the projected problem.
#include <olsa/annealing/approximate.h>
#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/surface/float32_rounding.h>
#include <olsa/surface/scan_pipeline.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace {

using olsa::surface::PlaneChoice;
using olsa::surface::Reconstruction;
using olsa::surface::ReconstructOptions;
using olsa::surface::testing::heightFieldPoints;

olsa::annealing::Options smallOptions() {
  olsa::annealing::Options o;
  o.vertices = 50;
  o.iterations = 2000;
  o.seed = 3;
  return o;
}

Reconstruction oneField(const std::vector<Eigen::Vector3d>& points, const PlaneChoice& plane,
                        const olsa::annealing::Options& annealing, bool force = false) {
  ReconstructOptions o;
  o.annealing = annealing;
  o.plane = plane;
  o.force = force;
  return olsa::surface::reconstruct(points, o);
}

/// The mesh of an optimizer result on the projected problem: what one field must give.
void expectSameMesh(const olsa::surface::Model& model, const olsa::surface::HeightFieldProblem& problem,
                    const olsa::annealing::Result& result) {
  const olsa::surface::HeightFieldResult expected = olsa::surface::toHeightFieldResult(problem, result);
  ASSERT_EQ(model.vertices.size(), expected.vertices.size());
  for (std::size_t i = 0; i < model.vertices.size(); ++i) EXPECT_EQ(model.vertices[i], expected.vertices[i]) << i;
  EXPECT_EQ(model.triangles, expected.triangles);
  ASSERT_EQ(model.shells.size(), 1u);
  EXPECT_EQ(model.shells[0].stats.final_error, result.stats.final_error);
  EXPECT_EQ(model.shells[0].plane, expected.plane);
}

TEST(OneField, IsTheOptimizerOnTheProjectedProblem) {
  const auto points = heightFieldPoints();
  for (const PlaneChoice& plane : {PlaneChoice::leastSquares(), PlaneChoice::fromPlane({0.1, 0.2, 1.0, -3.0}),
                                   PlaneChoice::fromViewDirection({0.0, -0.1, -1.0})}) {
    const auto problem = olsa::surface::projectHeightField(points, plane);
    const Reconstruction r = oneField(points, plane, smallOptions());
    ASSERT_EQ(r.levels.size(), 1u);
    EXPECT_EQ(r.split, olsa::surface::Split::None);
    expectSameMesh(r.finest(), problem, olsa::annealing::approximate(problem.domain, smallOptions()));
    ASSERT_TRUE(r.field.has_value());
    EXPECT_EQ(r.field->points.sites, problem.domain.sites);
    EXPECT_EQ(r.field->result.triangles.size(), r.finest().triangles.size());
    EXPECT_EQ(r.requested_iterations, 2000);
    EXPECT_FALSE(r.iterations_automatic);
  }
}

TEST(OneField, HierarchyIsTheOptimizersHierarchy) {
  const auto points = heightFieldPoints(1600, 3);
  const auto problem = olsa::surface::projectHeightField(points, PlaneChoice::leastSquares());
  ReconstructOptions o;
  o.annealing = smallOptions();
  o.levels = {30, 60, 120};
  const Reconstruction r = olsa::surface::reconstruct(points, o);
  const auto expected = olsa::annealing::approximateLevels(problem.domain, smallOptions(), o.levels);
  ASSERT_EQ(r.levels.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) expectSameMesh(r.levels[k], problem, expected[k]);
}

TEST(OneField, ErrorBoundIsTheOptimizersErrorBound) {
  const auto points = heightFieldPoints(1600, 4);
  const auto problem = olsa::surface::projectHeightField(points, PlaneChoice::leastSquares());
  ReconstructOptions o;
  o.annealing = smallOptions();
  o.annealing.iterations = std::nullopt;
  o.annealing.min_iterations = 3000;
  o.max_error = 0.02;
  const Reconstruction r = olsa::surface::reconstruct(points, o);
  ASSERT_EQ(r.levels.size(), 1u);
  expectSameMesh(r.finest(), problem,
                 olsa::annealing::approximateToError(problem.domain, o.annealing, 0.02, olsa::annealing::ErrorNorm::Rms));
  EXPECT_LE(r.finest().shells[0].stats.final_rms, 0.02);
  EXPECT_TRUE(r.iterations_automatic);
  EXPECT_EQ(r.requested_iterations, r.finest().shells[0].stats.requested_iterations);
  EXPECT_EQ(r.requested_iterations,
            olsa::annealing::defaultIterations(static_cast<std::int32_t>(r.finest().vertices.size()), 3000));
}

TEST(OneField, VerticesAreTheFramePointsInWorldCoordinates) {
  const auto points = heightFieldPoints();
  const Reconstruction r = oneField(points, PlaneChoice::leastSquares(), smallOptions());
  const auto& m = r.finest();
  const auto& field = r.field->result;
  const auto& frame = m.shells[0].frame;
  const auto& plane = m.shells[0].plane;
  ASSERT_EQ(m.vertices.size(), 50u);
  EXPECT_EQ(m.shells[0].stats.points, points.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d expected = frame.toWorld(field.sites[i].x, field.sites[i].y, field.heights[i]);
    EXPECT_LT((m.vertices[i] - expected).norm(), 1e-12);
    EXPECT_NEAR(plane.head<3>().dot(m.vertices[i]) + plane[3], field.heights[i], 1e-12);  // on n . x + d = h
  }
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d normal = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    EXPECT_GT(normal.dot(frame.n), 0.0);
  }
}

TEST(OneField, UtmOffsetGivesTheShiftedMesh) {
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
  const Reconstruction ra = oneField(near, PlaneChoice::leastSquares(), smallOptions());
  const Reconstruction rb = oneField(far, PlaneChoice::leastSquares(), smallOptions());
  const auto& a = ra.finest();
  const auto& b = rb.finest();
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(a.triangles, b.triangles);
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_LT((b.vertices[i] - (a.vertices[i] + offset)).norm(), 1e-8) << i;
  EXPECT_TRUE(olsa::surface::needsFloat64(rb, b));
  EXPECT_FALSE(olsa::surface::needsFloat64(ra, a));
}

TEST(OneField, GivenPlaneIsInWorldCoordinates) {
  auto points = heightFieldPoints();
  for (auto& p : points) p += Eigen::Vector3d(1000.0, -2000.0, 50.0);
  // z = 50 as a plane: the heights are z - 50.
  const Reconstruction r = oneField(points, PlaneChoice::fromPlane({0, 0, 1, -50}), smallOptions());
  const auto& shell = r.finest().shells[0];
  EXPECT_EQ(shell.frame.n, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(shell.plane[3], -50.0, 1e-9);
  for (std::size_t i = 0; i < r.finest().vertices.size(); ++i)
    EXPECT_NEAR(r.finest().vertices[i].z() - 50.0, r.field->result.heights[i], 1e-9);
}

TEST(OneField, SkipsAndCountsNonFinitePoints) {
  auto points = heightFieldPoints();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  points.insert(points.begin(), Eigen::Vector3d(nan, 0, 0));
  points.push_back(Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0));
  const auto problem = olsa::surface::projectHeightField(points, PlaneChoice::leastSquares());
  EXPECT_EQ(problem.skipped_points, 2u);
  EXPECT_EQ(problem.input_points, points.size());
  EXPECT_EQ(problem.domain.sites.size(), points.size() - 2);
  EXPECT_EQ(problem.pivot, points[1]);
  const Reconstruction r = oneField(points, PlaneChoice::leastSquares(), smallOptions());
  EXPECT_EQ(r.skipped_points, 2u);
  EXPECT_EQ(r.finest().vertices.size(), 50u);
}

// On a regular grid the triangle count changes during the annealing: the statistics count the
// triangles of the mesh returned.
TEST(OneField, TriangleCountOnAGridIsTheMeshs) {
  std::vector<Eigen::Vector3d> grid;
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 50; ++i) grid.push_back({static_cast<double>(i), static_cast<double>(j), 0.02 * i * j - 0.3 * j});
  olsa::annealing::Options a;
  a.vertices = 60;
  a.iterations = 100000;
  const Reconstruction r = oneField(grid, PlaneChoice::fromPlane({0, 0, 1, 0}), a);
  EXPECT_EQ(r.finest().shells[0].stats.triangles, r.finest().triangles.size());
  EXPECT_EQ(r.finest().shells[0].triangles, r.finest().triangles.size());
}

TEST(OneField, ErrorsStartWithOlsa) {
  auto expectThrow = [](const std::vector<Eigen::Vector3d>& points, const PlaneChoice& plane,
                        const olsa::annealing::Options& o, const std::string& what) {
    try {
      oneField(points, plane, o);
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

TEST(OneField, BudgetAboveTheDistinctPointsNamesTheLargestPossible) {
  // 397 points, 3 of them copies: 394 distinct sites.
  std::vector<Eigen::Vector3d> points = olsa::surface::testing::gridPoints(20, 20);
  points.resize(397);
  for (int k = 0; k < 3; ++k) points[static_cast<std::size_t>(390 + k)] = points[static_cast<std::size_t>(k)];
  auto o = smallOptions();
  o.vertices = 400;
  try {
    oneField(points, PlaneChoice::fromPlane({0, 0, 1, 0}), o);
    ADD_FAILURE() << "a budget of 400 on 394 distinct points was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the 394 distinct points in the projection plane: the largest budget "
                                         "possible is 394"), std::string::npos) << e.what();
  }
  o.vertices = 394;
  o.domain = olsa::annealing::DomainMode::Hull;
  EXPECT_EQ(oneField(points, PlaneChoice::fromPlane({0, 0, 1, 0}), o).finest().vertices.size(), 394u) << "the largest is possible";
  // Split into sub-domains: their distinct sites together.
  ReconstructOptions split;
  split.annealing = smallOptions();
  split.annealing.vertices = 100000;
  split.split = olsa::surface::Split::HalfSpaces;
  try {
    olsa::surface::reconstruct(points, split);
    ADD_FAILURE() << "a budget of 100000 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the largest budget possible is"), std::string::npos) << e.what();
  }
}

TEST(OneField, ALineRoundedToFloat32IsNoSurface) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 200; ++i)
    points.push_back((Eigen::Vector3d(1.1, 2.3, -0.7) + 0.037 * i * Eigen::Vector3d(0.3, 0.5, 0.81)).cast<float>().cast<double>());
  for (const auto split : {olsa::surface::Split::None, olsa::surface::Split::HalfSpaces, olsa::surface::Split::Patches}) {
    ReconstructOptions o;
    o.annealing = smallOptions();
    o.split = split;
    try {
      olsa::surface::reconstruct(points, o);
      ADD_FAILURE() << "a line was reconstructed (split " << olsa::surface::toString(split) << ")";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("they span a line, not a surface"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
