// The mesh's vertex attributes: area-weighted normals, colours and intensities as means over each
// vertex's Voronoi cell of the points, and the PCL classes' coloured and intensity point types.
#include <olsa/surface/linear_spline_approximation.h>
#include <olsa/surface/vertex_attributes.h>

#include "test_util.h"

#include <gtest/gtest.h>

namespace olsa::surface {
namespace {

using testing::heightFieldPoints;
using testing::toCloud;

TEST(VertexAttributes, NormalsFollowTheTrianglesOrientationAndAreZeroWithoutArea) {
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {5, 5, 5}};
  const auto up = vertexNormals(v, {{0, 1, 2}, {0, 2, 3}});
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(up[static_cast<std::size_t>(i)].isApprox(Eigen::Vector3d::UnitZ())) << i;
  EXPECT_EQ(up[4], Eigen::Vector3d::Zero());
  const auto down = vertexNormals(v, {{0, 2, 1}, {0, 3, 2}});
  EXPECT_TRUE(down[0].isApprox(-Eigen::Vector3d::UnitZ()));
}

TEST(VertexAttributes, EachVertexGetsTheMeanOfThePointsNearestToIt) {
  const std::vector<Eigen::Vector3d> vertices = {{0, 0, 0}, {10, 0, 0}, {5, 10, 0}};
  const std::vector<Eigen::Vector3d> points = {{0.5, 0, 0}, {-0.5, 0.2, 0}, {9, 0, 0}, {11, 0, 0}, {10, 1, 0}};
  io::Attributes a;
  a.colors = {{10, 0, 255}, {21, 0, 0}, {0, 200, 0}, {0, 100, 0}, {0, 0, 3}};
  a.intensities = {1.0f, 2.0f, 10.0f, 20.0f, 30.0f};
  const io::Attributes out = transferAttributes(points, a, vertices, {{0, 1, 2}}, true);
  ASSERT_EQ(out.colors.size(), 3u);
  EXPECT_EQ(out.colors[0], (std::array<std::uint8_t, 3>{16, 0, 128}));  // (15.5, 0, 127.5) rounded
  EXPECT_EQ(out.colors[1], (std::array<std::uint8_t, 3>{0, 100, 1}));
  ASSERT_EQ(out.intensities.size(), 3u);
  EXPECT_FLOAT_EQ(out.intensities[0], 1.5f);
  EXPECT_FLOAT_EQ(out.intensities[1], 20.0f);
  // No point is nearest to vertex 2: it takes its nearest point's, (10, 1, 0).
  EXPECT_EQ(out.colors[2], (std::array<std::uint8_t, 3>{0, 0, 3}));
  EXPECT_FLOAT_EQ(out.intensities[2], 30.0f);
  ASSERT_EQ(out.normals.size(), 3u);
  EXPECT_TRUE(out.normals[0].isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(VertexAttributes, OnlyTheAttributesThePointsHaveAreGiven) {
  const std::vector<Eigen::Vector3d> vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  io::Attributes none;
  const io::Attributes out = transferAttributes({{0, 0, 0}}, none, vertices, {{0, 1, 2}}, false);
  EXPECT_TRUE(out.empty());
  io::Attributes mismatched;
  mismatched.colors = {{1, 2, 3}, {4, 5, 6}};  // two colours for one point
  EXPECT_TRUE(transferAttributes({{0, 0, 0}}, mismatched, vertices, {{0, 1, 2}}, false).colors.empty());
}

TEST(VertexAttributes, ColouredCloudsGiveColouredVerticesThroughThePclClass) {
  const std::vector<Eigen::Vector3d> xyz = heightFieldPoints();
  auto cloud = toCloud<pcl::PointXYZRGB>(xyz);
  for (auto& p : *cloud) {
    // Left of x = 5 red, right blue.
    p.r = p.x < 5.0f ? 200 : 0;
    p.g = 60;
    p.b = p.x < 5.0f ? 0 : 220;
  }
  LinearSplineApproximation<pcl::PointXYZRGB> lsa;
  lsa.setNumberOfVertices(60);
  lsa.setIterations(3000);
  lsa.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZRGB> vertices;
  std::vector<pcl::Vertices> polygons;
  lsa.reconstruct(vertices, polygons);
  ASSERT_TRUE(lsa.getLastError().empty()) << lsa.getLastError();
  ASSERT_EQ(vertices.size(), 60u);
  int left = 0, right = 0;
  for (const auto& v : vertices) {
    EXPECT_EQ(v.g, 60);  // a mean of equal values
    EXPECT_EQ(v.a, 255);
    if (v.x < 4.0f) {
      EXPECT_EQ(v.r, 200);
      EXPECT_EQ(v.b, 0);
      ++left;
    }
    if (v.x > 6.0f) {
      EXPECT_EQ(v.r, 0);
      EXPECT_EQ(v.b, 220);
      ++right;
    }
  }
  EXPECT_GT(left, 5);
  EXPECT_GT(right, 5);
}

TEST(VertexAttributes, IntensitiesReachTheVerticesThroughThePclClass) {
  auto cloud = toCloud<pcl::PointXYZI>(heightFieldPoints());
  for (auto& p : *cloud) p.intensity = 7.25f;
  LinearSplineApproximation<pcl::PointXYZI> lsa;
  lsa.setNumberOfVertices(40);
  lsa.setIterations(2000);
  lsa.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZI> vertices;
  std::vector<pcl::Vertices> polygons;
  lsa.reconstruct(vertices, polygons);
  ASSERT_EQ(vertices.size(), 40u);
  for (const auto& v : vertices) EXPECT_EQ(v.intensity, 7.25f);
}

}  // namespace
}  // namespace olsa::surface
