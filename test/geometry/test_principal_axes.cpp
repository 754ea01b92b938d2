#include <olsa/geometry/principal_axes.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace olsa::geometry {
namespace {

TEST(CanonicalSign, LargestMagnitudeComponentBecomesPositiveFirstOnTies) {
  EXPECT_EQ(withCanonicalSign({0.1, -0.9, 0.3}), Eigen::Vector3d(-0.1, 0.9, -0.3));
  EXPECT_EQ(withCanonicalSign({0.1, 0.9, -0.3}), Eigen::Vector3d(0.1, 0.9, -0.3));
  EXPECT_EQ(withCanonicalSign({-0.5, 0.5, 0.0}), Eigen::Vector3d(0.5, -0.5, 0.0));  // tie: the first
}

TEST(PrincipalAxes, SpreadsIncreaseAndAxesAreOrthonormalWithCanonicalSigns) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = rotation * Eigen::Vector3d(5.0 * g(rng), 2.0 * g(rng), 0.5 * g(rng));
    scatter += p * p.transpose();
  }
  const PrincipalAxes pca = principalAxes(scatter);
  ASSERT_TRUE(pca.valid);
  EXPECT_LT(pca.spreads[0], pca.spreads[1]);
  EXPECT_LT(pca.spreads[1], pca.spreads[2]);
  EXPECT_NEAR((pca.axes.transpose() * pca.axes - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(withCanonicalSign(pca.axes.col(k)), pca.axes.col(k));
  // The least spread is along the rotated z axis: the normal.
  EXPECT_GT(std::abs(pca.normal().dot(rotation.col(2))), 0.999);
}

TEST(PrincipalFrame, ColumnsGoFromLargestToSmallestSpreadForTheSelectedPointsOnly) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 50; ++i) points.emplace_back(0.1 * i, 0.01 * (i % 7), 0.001 * (i % 3));  // along x
  for (int i = 0; i < 50; ++i) points.emplace_back(0.0, 0.0, 10.0 * i);  // not selected: along z
  std::vector<std::size_t> first(50);
  std::iota(first.begin(), first.end(), std::size_t{0});
  const Eigen::Matrix3d frame = principalFrame(points, first);
  EXPECT_GT(frame.col(0).x(), 0.999);
  EXPECT_GT(std::abs(frame.col(1).y()), 0.99);
  EXPECT_GT(std::abs(frame.col(2).z()), 0.99);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(withCanonicalSign(frame.col(k)), frame.col(k));
}

/// Points on the line o + t d, t = 0, 0.037, ..., each coordinate rounded to float32 if asked.
std::vector<Eigen::Vector3d> linePoints(const Eigen::Vector3d& o, bool float32) {
  const Eigen::Vector3d d(0.3, 0.5, 0.81);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p = o + (0.037 * i) * d;
    points.push_back(float32 ? Eigen::Vector3d(p.cast<float>().cast<double>()) : p);
  }
  return points;
}

TEST(LineWidth, ALineRoundedToFloat32SpansALineOnly) {
  for (const bool float32 : {false, true}) {
    // Near the origin and at coordinates 47 times the line's length (7.4).
    for (const Eigen::Vector3d& o : {Eigen::Vector3d(1.1, 2.3, -0.7), Eigen::Vector3d(120.0, -340.0, 55.0)}) {
      const std::vector<Eigen::Vector3d> points = linePoints(o, float32);
      EXPECT_TRUE(spanLineOnly(points)) << lineWidthRatio(points);
      EXPECT_GT(lineWidthRatio(points), 0.0) << "rounding leaves the points off the line";
    }
  }
  EXPECT_TRUE(spanLineOnly({{1, 2, 3}, {2, 4, 6}, {3, 6, 9}})) << "exactly collinear";
  EXPECT_EQ(lineWidthRatio({{1, 2, 3}, {1, 2, 3}}), 0.0) << "one place";
}

TEST(LineWidth, ANarrowStripIsASurface) {
  std::vector<Eigen::Vector3d> points = linePoints({1.1, 2.3, -0.7}, false);
  // One point 1e-4 of the length off the line: width ratio 1e-4, a (thin) surface.
  points[100] += 7.4e-4 * Eigen::Vector3d(0.5, -0.3, 0.0).normalized();
  EXPECT_NEAR(lineWidthRatio(points), 1e-4, 2e-6);
  EXPECT_FALSE(spanLineOnly(points));
  std::vector<Eigen::Vector3d> square;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) square.emplace_back(i, j, 0.0);
  EXPECT_FALSE(spanLineOnly(square));
  EXPECT_GT(lineWidthRatio(square), 0.4);
}

}  // namespace
}  // namespace olsa::geometry
