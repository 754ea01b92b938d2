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

}  // namespace
}  // namespace olsa::geometry
