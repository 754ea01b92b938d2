// olsa::LinearSplineApproximation on synthetic height-field clouds.
#include <olsa/olsa.h>  // the convenience header must compile on its own

#include "test_util.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>

namespace {

using olsa::LinearSplineApproximation;
using olsa::surface::testing::gridPoints;
using olsa::surface::testing::heightFieldPoints;
using olsa::surface::testing::meshPoints;
using olsa::surface::testing::orientationProblems;
using olsa::surface::testing::toCloud;

template <typename PointT>
void configure(LinearSplineApproximation<PointT>& lsa, int vertices = 60, std::int64_t iterations = 3000) {
  lsa.setNumberOfVertices(vertices);
  lsa.setIterations(iterations);
  lsa.setSeed(5);
}

struct Bbox {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

/// Runs reconstruct and returns what it printed on stderr.
template <typename PointT>
std::string reconstructCapturingErrors(LinearSplineApproximation<PointT>& lsa, pcl::PolygonMesh& mesh) {
  ::testing::internal::CaptureStderr();
  lsa.reconstruct(mesh);
  return ::testing::internal::GetCapturedStderr();
}

void expectEmpty(const pcl::PolygonMesh& mesh) {
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_TRUE(mesh.cloud.data.empty());
  EXPECT_EQ(mesh.cloud.width * mesh.cloud.height, 0u);
}

TEST(LinearSplineApproximation, ExactVertexCountAndConsistentOrientation) {
  const auto cloud = toCloud<pcl::PointXYZ>(heightFieldPoints());
  LinearSplineApproximation<pcl::PointXYZ> lsa;
  configure(lsa);
  EXPECT_EQ(lsa.getNumberOfVertices(), 60);
  EXPECT_EQ(lsa.getIterations(), 3000);
  lsa.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  lsa.reconstruct(mesh);
  ASSERT_TRUE(lsa.getLastError().empty()) << lsa.getLastError();
  EXPECT_EQ(mesh.cloud.width * mesh.cloud.height, 60u);
  ASSERT_EQ(lsa.getWorldVertices().size(), 60u);
  EXPECT_FALSE(mesh.polygons.empty());
  // The least-squares plane of a gently sloped height field: n = +z (positive largest component).
  const Eigen::Vector3d n = lsa.getProjectionFrame().n;
  EXPECT_GT(n.z(), 0.99);
  EXPECT_EQ(orientationProblems(lsa.getWorldVertices(), mesh.polygons, n), 0);
  // A triangulated disc: V - E + F = 1 <=> F = 2V - 2 - boundary vertices; at least V - 2 faces.
  EXPECT_GE(mesh.polygons.size(), 58u);
  // The float32 cloud equals the double vertices up to float rounding.
  const auto points = meshPoints(mesh);
  ASSERT_EQ(points.size(), 60u);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT((points[i] - lsa.getWorldVertices()[i]).norm(), 1e-5);
}

TEST(LinearSplineApproximation, TheDefaultDomainLeavesAHoleAndAConcaveOutlineOpenWithEveryVertexUsed) {
  // A gently sloped grid with a square hole of 12 x 12 spacings in the middle and a notch of
  // 12 x 12 spacings cut out of one corner (a concave outline).
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i)
      if ((i < 14 || i >= 26 || j < 14 || j >= 26) && !(i >= 28 && j >= 28))
        points.emplace_back(0.01 * i, 0.01 * j, 0.002 * i + 0.001 * j);
  const auto cloud = toCloud<pcl::PointXYZ>(points);
  LinearSplineApproximation<pcl::PointXYZ> lsa;
  configure(lsa, 60, 20000);
  EXPECT_EQ(lsa.getDomain(), olsa::annealing::DomainMode::Automatic);  // the data domain for one field
  lsa.setDomain(olsa::annealing::DomainMode::Hull);
  EXPECT_EQ(lsa.getDomain(), olsa::annealing::DomainMode::Hull);
  lsa.setInputCloud(cloud);
  for (const auto mode : {olsa::annealing::DomainMode::Automatic, olsa::annealing::DomainMode::Data}) {
    lsa.setDomain(mode);
    EXPECT_EQ(lsa.getDomain(), mode);
    pcl::PolygonMesh mesh;
    lsa.reconstruct(mesh);
    ASSERT_TRUE(lsa.getLastError().empty()) << lsa.getLastError();
    EXPECT_FALSE(lsa.getStatistics().hull_fallback);
    EXPECT_EQ(mesh.cloud.width * mesh.cloud.height, 60u);
    std::set<std::uint32_t> used;
    const auto vertices = lsa.getWorldVertices();
    for (const auto& polygon : mesh.polygons) {
      used.insert(polygon.vertices.begin(), polygon.vertices.end());
      // No triangle's centroid lies 3 spacings or more inside the hole, or 4 inside the notch (the
      // support reaches about 3 spacings past the data).
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto v : polygon.vertices) c += vertices[v] / 3.0;
      EXPECT_FALSE(c.x() > 0.17 && c.x() < 0.22 && c.y() > 0.17 && c.y() < 0.22) << c.transpose();
      EXPECT_FALSE(c.x() > 0.31 && c.y() > 0.31) << c.transpose();
    }
    EXPECT_EQ(used.size(), 60u);
  }
  // The paper's hull spans both.
  lsa.setDomain(olsa::annealing::DomainMode::Hull);
  pcl::PolygonMesh hull;
  lsa.reconstruct(hull);
  bool over_notch = false;
  for (const auto& polygon : hull.polygons) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto v : polygon.vertices) c += lsa.getWorldVertices()[v] / 3.0;
    over_notch = over_notch || (c.x() > 0.28 && c.y() > 0.28);
  }
  EXPECT_TRUE(over_notch);
}

TEST(LinearSplineApproximation, StatisticsDescribeTheRun) {
  const auto points = heightFieldPoints();
  LinearSplineApproximation<pcl::PointXYZ> lsa;
  configure(lsa);
  lsa.setInputCloud(toCloud<pcl::PointXYZ>(points));
  int progress_calls = 0;
  lsa.setProgressCallback([&](const olsa::annealing::Progress&) { ++progress_calls; });
  pcl::PolygonMesh mesh;
  lsa.reconstruct(mesh);
  const auto& s = lsa.getStatistics();
  EXPECT_EQ(s.points, points.size());
  EXPECT_EQ(s.vertices, 60u);
  EXPECT_EQ(s.triangles, mesh.polygons.size());
  EXPECT_LE(s.final_error, s.initial_error);
  EXPECT_GT(s.initial_error, 0.0);
  EXPECT_LE(s.iterations, 3000);
  EXPECT_GT(s.iterations, 0);
  EXPECT_GT(s.accepted, 0);
  EXPECT_GE(s.seconds, s.anneal_seconds);
  EXPECT_GE(s.level_errors.size(), 2u);
  EXPECT_NEAR(s.final_rms, std::sqrt(s.final_error / static_cast<double>(points.size())), 1e-12);
  EXPECT_EQ(static_cast<std::size_t>(progress_calls), s.level_errors.size() - 1);
  EXPECT_EQ(lsa.getSkippedPoints(), 0u);
}

TEST(LinearSplineApproximation, VerticesStayInsideTheInputBoundingBox) {
  const auto points = heightFieldPoints();
  Bbox box;
  for (const auto& p : points) box.add(p);
  for (const auto heights : {olsa::annealing::HeightMode::Data, olsa::annealing::HeightMode::LeastSquares}) {
    LinearSplineApproximation<pcl::PointXYZ> lsa;
    configure(lsa);
    lsa.setHeightMode(heights);
    lsa.setProjectionPlane(0.0, 0.0, 1.0, 0.0);  // vertices sit on the data sites (x, y)
    lsa.setInputCloud(toCloud<pcl::PointXYZ>(points));
    pcl::PolygonMesh mesh;
    lsa.reconstruct(mesh);
    ASSERT_EQ(lsa.getWorldVertices().size(), 60u) << lsa.getLastError();
    EXPECT_EQ(lsa.getProjectionFrame().n, Eigen::Vector3d::UnitZ());
    // Data heights: the vertices are data points. Least squares: x, y still are; z may overshoot
    // the data range a little.
    const double z_slack = heights == olsa::annealing::HeightMode::Data ? 1e-6 : 0.25 * (box.hi.z() - box.lo.z());
    for (const auto& v : lsa.getWorldVertices()) {
      EXPECT_GE(v.x(), box.lo.x() - 1e-6);
      EXPECT_LE(v.x(), box.hi.x() + 1e-6);
      EXPECT_GE(v.y(), box.lo.y() - 1e-6);
      EXPECT_LE(v.y(), box.hi.y() + 1e-6);
      EXPECT_GE(v.z(), box.lo.z() - z_slack);
      EXPECT_LE(v.z(), box.hi.z() + z_slack);
    }
  }
}

TEST(LinearSplineApproximation, HonoursSetIndices) {
  const auto points = heightFieldPoints();
  const auto cloud = toCloud<pcl::PointXYZ>(points);
  pcl::IndicesPtr left(new pcl::Indices);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].x() < 5.0) left->push_back(static_cast<int>(i));
  ASSERT_GT(left->size(), 300u);

  LinearSplineApproximation<pcl::PointXYZ> full, part;
  configure(full, 40);
  configure(part, 40);
  full.setInputCloud(cloud);
  part.setInputCloud(cloud);
  part.setIndices(left);
  pcl::PolygonMesh mesh_full, mesh_part;
  full.reconstruct(mesh_full);
  part.reconstruct(mesh_part);
  ASSERT_EQ(full.getWorldVertices().size(), 40u);
  ASSERT_EQ(part.getWorldVertices().size(), 40u) << part.getLastError();
  EXPECT_EQ(part.getStatistics().points, left->size());
  double max_x_full = 0.0;
  for (const auto& v : full.getWorldVertices()) max_x_full = std::max(max_x_full, v.x());
  EXPECT_GT(max_x_full, 9.0);
  for (const auto& v : part.getWorldVertices()) EXPECT_LT(v.x(), 5.0 + 1e-3);  // the subset's extent only
  EXPECT_NE(mesh_full.cloud.data, mesh_part.cloud.data);
  EXPECT_EQ(orientationProblems(part.getWorldVertices(), mesh_part.polygons, part.getProjectionFrame().n), 0);
}

TEST(LinearSplineApproximation, SkipsNonFinitePoints) {
  const auto points = heightFieldPoints();
  auto clean = toCloud<pcl::PointXYZ>(points);
  auto dirty = toCloud<pcl::PointXYZ>(points);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // A NaN first (the pivot must be a finite point), and NaN / Inf in the middle.
  dirty->insert(dirty->begin(), pcl::PointXYZ(nan, nan, nan));
  dirty->insert(dirty->begin() + 100, pcl::PointXYZ(1.0f, nan, 2.0f));
  dirty->insert(dirty->begin() + 500, pcl::PointXYZ(inf, 1.0f, 2.0f));
  dirty->push_back(pcl::PointXYZ(1.0f, 1.0f, -inf));
  dirty->is_dense = false;

  LinearSplineApproximation<pcl::PointXYZ> a, b;
  configure(a);
  configure(b);
  a.setInputCloud(clean);
  b.setInputCloud(dirty);
  pcl::PolygonMesh mesh_a, mesh_b;
  a.reconstruct(mesh_a);
  b.reconstruct(mesh_b);
  ASSERT_EQ(b.getWorldVertices().size(), 60u) << b.getLastError();
  EXPECT_EQ(b.getSkippedPoints(), 4u);
  EXPECT_EQ(b.getStatistics().points, points.size());
  for (const auto& v : b.getWorldVertices()) EXPECT_TRUE(v.allFinite());
  // The non-finite points are simply not there: the same mesh as without them.
  EXPECT_EQ(mesh_a.cloud.data, mesh_b.cloud.data);
  ASSERT_EQ(mesh_a.polygons.size(), mesh_b.polygons.size());
  for (std::size_t i = 0; i < mesh_a.polygons.size(); ++i)
    EXPECT_EQ(mesh_a.polygons[i].vertices, mesh_b.polygons[i].vertices);
}

TEST(LinearSplineApproximation, ErrorsGiveAnEmptyMeshAndAPclError) {
  const auto good = toCloud<pcl::PointXYZ>(heightFieldPoints());
  struct Case {
    std::string name;
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
    int vertices;
    double cooling;
    std::string expected;
  };
  pcl::PointCloud<pcl::PointXYZ>::Ptr two(new pcl::PointCloud<pcl::PointXYZ>);
  two->push_back({0, 0, 0});
  two->push_back({1, 0, 0});
  pcl::PointCloud<pcl::PointXYZ>::Ptr nan_mostly(new pcl::PointCloud<pcl::PointXYZ>(*two));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 10; ++i) nan_mostly->push_back({nan, 0, 0});
  nan_mostly->is_dense = false;
  pcl::PointCloud<pcl::PointXYZ>::Ptr collinear(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 20; ++i) collinear->push_back({static_cast<float>(i), static_cast<float>(2 * i), 1.0f});
  pcl::PointCloud<pcl::PointXYZ>::Ptr same(new pcl::PointCloud<pcl::PointXYZ>);
  for (int i = 0; i < 20; ++i) same->push_back({1, 2, 3});
  pcl::PointCloud<pcl::PointXYZ>::Ptr five(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : {pcl::PointXYZ(0, 0, 0), pcl::PointXYZ(1, 0, 0), pcl::PointXYZ(1, 1, 0), pcl::PointXYZ(0, 1, 0),
                        pcl::PointXYZ(0.5f, 0.5f, 0.1f)})
    five->push_back(p);

  const std::vector<Case> cases = {
      {"no input", nullptr, 60, 0.95, "no input cloud"},
      {"empty cloud", pcl::PointCloud<pcl::PointXYZ>::Ptr(new pcl::PointCloud<pcl::PointXYZ>), 60, 0.95, ""},
      {"two points", two, 60, 0.95, "at least 3 usable points"},
      {"only two finite points", nan_mostly, 60, 0.95, "at least 3 usable points"},
      {"collinear", collinear, 10, 0.95, "collinear"},
      {"one distinct site", same, 10, 0.95, "fewer than 3 distinct sites"},
      {"budget above the distinct sites", five, 10, 0.95, "exceeds the 5 distinct points in the projection plane: the largest budget possible is 5"},
      {"budget below the hull", good, 3, 0.95, "below the"},
      {"bad cooling", good, 60, 2.0, "cooling"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    LinearSplineApproximation<pcl::PointXYZ> lsa;
    configure(lsa, c.vertices);
    lsa.setCooling(c.cooling);
    if (c.cloud) lsa.setInputCloud(c.cloud);
    // A mesh left over from a success must be emptied.
    LinearSplineApproximation<pcl::PointXYZ> ok;
    configure(ok, 20, 200);
    ok.setInputCloud(good);
    pcl::PolygonMesh mesh;
    ok.reconstruct(mesh);
    ASSERT_FALSE(mesh.polygons.empty());

    const std::string printed = reconstructCapturingErrors(lsa, mesh);
    expectEmpty(mesh);
    EXPECT_NE(printed.find("[olsa::LinearSplineApproximation::"), std::string::npos) << printed;
    EXPECT_NE(printed.find(c.expected), std::string::npos) << printed;
    EXPECT_FALSE(lsa.getLastError().empty());
    EXPECT_TRUE(lsa.getWorldVertices().empty());

    // The points + polygons form too.
    pcl::PointCloud<pcl::PointXYZ> vertices;
    vertices.push_back({1, 2, 3});
    std::vector<pcl::Vertices> polygons(1);
    ::testing::internal::CaptureStderr();
    lsa.reconstruct(vertices, polygons);
    const std::string printed2 = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(vertices.empty());
    EXPECT_TRUE(polygons.empty());
    EXPECT_NE(printed2.find("[olsa::LinearSplineApproximation::"), std::string::npos) << printed2;
  }
}

TEST(LinearSplineApproximation, PointCloudAndPolygonsForm) {
  LinearSplineApproximation<pcl::PointXYZ> lsa;
  configure(lsa);
  lsa.setInputCloud(toCloud<pcl::PointXYZ>(heightFieldPoints()));
  pcl::PointCloud<pcl::PointXYZ> vertices;
  std::vector<pcl::Vertices> polygons;
  lsa.reconstruct(vertices, polygons);
  EXPECT_EQ(vertices.size(), 60u);
  EXPECT_EQ(orientationProblems(lsa.getWorldVertices(), polygons, lsa.getProjectionFrame().n), 0);
  pcl::PolygonMesh mesh;
  lsa.reconstruct(mesh);
  ASSERT_EQ(mesh.polygons.size(), polygons.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) EXPECT_EQ(mesh.polygons[i].vertices, polygons[i].vertices);
}

TEST(LinearSplineApproximation, OtherPointTypes) {
  const auto points = heightFieldPoints();
  {
    LinearSplineApproximation<pcl::PointXYZI> lsa;
    configure(lsa);
    lsa.setInputCloud(toCloud<pcl::PointXYZI>(points));
    pcl::PolygonMesh mesh;
    lsa.reconstruct(mesh);
    EXPECT_EQ(mesh.cloud.width * mesh.cloud.height, 60u);
    EXPECT_EQ(orientationProblems(lsa.getWorldVertices(), mesh.polygons, lsa.getProjectionFrame().n), 0);
  }
  {
    LinearSplineApproximation<pcl::PointNormal> lsa;
    configure(lsa);
    lsa.setInputCloud(toCloud<pcl::PointNormal>(points));
    pcl::PointCloud<pcl::PointNormal> vertices;
    std::vector<pcl::Vertices> polygons;
    lsa.reconstruct(vertices, polygons);
    ASSERT_EQ(vertices.size(), 60u);
    EXPECT_EQ(orientationProblems(lsa.getWorldVertices(), polygons, lsa.getProjectionFrame().n), 0);
    // Vertex normals: unit, on the side of +n.
    for (const auto& p : vertices) {
      const Eigen::Vector3d normal(p.normal_x, p.normal_y, p.normal_z);
      EXPECT_NEAR(normal.norm(), 1.0, 1e-5);
      EXPECT_GT(normal.dot(lsa.getProjectionFrame().n), 0.0);
    }
  }
}

TEST(LinearSplineApproximation, ProjectionPlaneChoices) {
  const auto cloud = toCloud<pcl::PointXYZ>(heightFieldPoints());
  // The sensor looks along +z (identity orientation): the plane normal, and the mesh, face -z.
  {
    LinearSplineApproximation<pcl::PointXYZ> lsa;
    configure(lsa);
    lsa.setUseSensorViewpoint(true);
    EXPECT_TRUE(lsa.getUseSensorViewpoint());
    lsa.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    lsa.reconstruct(mesh);
    ASSERT_EQ(lsa.getWorldVertices().size(), 60u) << lsa.getLastError();
    EXPECT_NEAR((lsa.getProjectionFrame().n - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
    EXPECT_EQ(orientationProblems(lsa.getWorldVertices(), mesh.polygons, Eigen::Vector3d(0, 0, -1)), 0);
  }
  // A sensor rotated 90 degrees about x looks along -y.
  {
    auto rotated = toCloud<pcl::PointXYZ>(heightFieldPoints());
    rotated->sensor_orientation_ = Eigen::Quaternionf(Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX()));
    // Tilt the data into the x-z plane so that it is a height field along y.
    for (auto& p : *rotated) std::swap(p.y, p.z);
    LinearSplineApproximation<pcl::PointXYZ> lsa;
    configure(lsa);
    lsa.setUseSensorViewpoint(true);
    lsa.setInputCloud(rotated);
    pcl::PolygonMesh mesh;
    lsa.reconstruct(mesh);
    ASSERT_EQ(lsa.getWorldVertices().size(), 60u) << lsa.getLastError();
    EXPECT_NEAR((lsa.getProjectionFrame().n - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-6);
    EXPECT_EQ(orientationProblems(lsa.getWorldVertices(), mesh.polygons, Eigen::Vector3d(0, 1, 0)), 0);
  }
  // A given plane keeps its normal's sign.
  {
    LinearSplineApproximation<pcl::PointXYZ> lsa;
    configure(lsa);
    lsa.setProjectionPlane(0.0, 0.0, -2.0, 1.0);
    lsa.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    lsa.reconstruct(mesh);
    ASSERT_EQ(lsa.getWorldVertices().size(), 60u) << lsa.getLastError();
    EXPECT_EQ(lsa.getProjectionFrame().n, Eigen::Vector3d(0, 0, -1));
    EXPECT_EQ(orientationProblems(lsa.getWorldVertices(), mesh.polygons, Eigen::Vector3d(0, 0, -1)), 0);
    lsa.setUseLeastSquaresPlane();
    lsa.reconstruct(mesh);
    EXPECT_GT(lsa.getProjectionFrame().n.z(), 0.99);
  }
}

TEST(LinearSplineApproximation, UtmOffsetKeepsPrecision) {
  // Integer x, y: exactly representable in float32 at 5e6, so both clouds hold the same points
  // up to the offset.
  const auto points = gridPoints(30, 30);
  std::vector<Eigen::Vector3d> shifted;
  const Eigen::Vector3d offset(5e6, 5e6, 0.0);
  for (const auto& p : points) shifted.push_back(p + offset);
  const auto near = toCloud<pcl::PointXYZ>(points);
  const auto far = toCloud<pcl::PointXYZ>(shifted);
  for (std::size_t i = 0; i < far->size(); ++i) ASSERT_EQ(static_cast<double>((*far)[i].x), shifted[i].x());

  LinearSplineApproximation<pcl::PointXYZ> a, b;
  configure(a);
  configure(b);
  a.setInputCloud(near);
  b.setInputCloud(far);
  pcl::PolygonMesh mesh_a, mesh_b;
  a.reconstruct(mesh_a);
  b.reconstruct(mesh_b);
  ASSERT_EQ(a.getWorldVertices().size(), 60u) << a.getLastError();
  ASSERT_EQ(b.getWorldVertices().size(), 60u) << b.getLastError();
  EXPECT_EQ(a.getStatistics().final_error, b.getStatistics().final_error);
  ASSERT_EQ(mesh_a.polygons.size(), mesh_b.polygons.size());
  for (std::size_t i = 0; i < mesh_a.polygons.size(); ++i) EXPECT_EQ(mesh_a.polygons[i].vertices, mesh_b.polygons[i].vertices);
  // Double vertices: the same up to the rounding of adding 5e6 (far below 1e-6 relative).
  for (std::size_t i = 0; i < 60; ++i) {
    const Eigen::Vector3d expected = a.getWorldVertices()[i] + offset;
    EXPECT_LT((b.getWorldVertices()[i] - expected).norm(), 1e-8) << i;
  }
  // The float32 mesh cloud: within 1e-6 relative (float32 rounding at 5e6).
  const auto va = meshPoints(mesh_a), vb = meshPoints(mesh_b);
  ASSERT_EQ(vb.size(), 60u);
  for (std::size_t i = 0; i < 60; ++i) {
    const Eigen::Vector3d expected = va[i] + offset;
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::fabs(vb[i][k] - expected[k]), 1e-6 * std::max(1.0, std::fabs(expected[k])));
  }
}

TEST(LinearSplineApproximation, SameSeedSameMesh) {
  const auto cloud = toCloud<pcl::PointXYZ>(heightFieldPoints());
  auto run = [&](std::uint64_t seed, olsa::annealing::InitMode init) {
    LinearSplineApproximation<pcl::PointXYZ> lsa;
    configure(lsa);
    lsa.setSeed(seed);
    lsa.setInitMode(init);
    lsa.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    lsa.reconstruct(mesh);
    return mesh;
  };
  for (const auto init : {olsa::annealing::InitMode::Greedy, olsa::annealing::InitMode::Random}) {
    const auto m1 = run(11, init), m2 = run(11, init), m3 = run(12, init);
    ASSERT_FALSE(m1.polygons.empty());
    EXPECT_EQ(m1.cloud.data, m2.cloud.data);
    ASSERT_EQ(m1.polygons.size(), m2.polygons.size());
    for (std::size_t i = 0; i < m1.polygons.size(); ++i) EXPECT_EQ(m1.polygons[i].vertices, m2.polygons[i].vertices);
    EXPECT_NE(m1.cloud.data, m3.cloud.data);  // another seed, another optimum
  }
}

TEST(LinearSplineApproximation, SettersAndGetters) {
  LinearSplineApproximation<pcl::PointXYZ> lsa;
  const olsa::annealing::Options defaults;
  EXPECT_EQ(lsa.getNumberOfVertices(), defaults.vertices);
  EXPECT_EQ(lsa.getIterations(), defaults.iterations);
  EXPECT_EQ(lsa.getCooling(), defaults.cooling);
  EXPECT_EQ(lsa.getPlaneSource(), LinearSplineApproximation<pcl::PointXYZ>::PlaneSource::Automatic);
  lsa.setUseLeastSquaresPlane();
  EXPECT_EQ(lsa.getPlaneSource(), LinearSplineApproximation<pcl::PointXYZ>::PlaneSource::LeastSquares);
  lsa.setUseSensorViewpoint(true);
  lsa.setUseSensorViewpoint(false);
  EXPECT_EQ(lsa.getPlaneSource(), LinearSplineApproximation<pcl::PointXYZ>::PlaneSource::Automatic);
  lsa.setMoveVertexProbability(0.3);
  lsa.setLocalFactor(0.1);
  lsa.setCooling(0.9);
  lsa.setStepsPerTemperature(50);
  lsa.setStartTemperatureFactor(0.5);
  lsa.setRefitEvery(1000);
  lsa.setTrialSteps(100);
  lsa.setInitMode(olsa::annealing::InitMode::GreedyMax);
  lsa.setHeightMode(olsa::annealing::HeightMode::Data);
  lsa.setSeed(99);
  EXPECT_EQ(lsa.getMoveVertexProbability(), 0.3);
  EXPECT_EQ(lsa.getLocalFactor(), 0.1);
  EXPECT_EQ(lsa.getCooling(), 0.9);
  EXPECT_EQ(lsa.getStepsPerTemperature(), 50);
  EXPECT_EQ(lsa.getStartTemperatureFactor(), 0.5);
  EXPECT_EQ(lsa.getRefitEvery(), 1000);
  EXPECT_EQ(lsa.getTrialSteps(), 100);
  EXPECT_EQ(lsa.getInitMode(), olsa::annealing::InitMode::GreedyMax);
  EXPECT_EQ(lsa.getHeightMode(), olsa::annealing::HeightMode::Data);
  EXPECT_EQ(lsa.getSeed(), 99u);
  EXPECT_EQ(lsa.getOptions().cooling, 0.9);
  lsa.setProjectionPlane(Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_EQ(lsa.getProjectionPlane(), Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_EQ(lsa.getPlaneSource(), LinearSplineApproximation<pcl::PointXYZ>::PlaneSource::Given);
  lsa.setUseSensorViewpoint(false);  // not the current source: no change
  EXPECT_EQ(lsa.getPlaneSource(), LinearSplineApproximation<pcl::PointXYZ>::PlaneSource::Given);
}

}  // namespace
