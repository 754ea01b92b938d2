// olsa::ScanReconstruction: cut, optimize and stitch closed objects (a synthetic sphere, the PCL
// "chef" model) into one mesh, and the PCL class conventions shared with LinearSplineApproximation.
#include <olsa/olsa.h>  // the convenience header must compile on its own
#include <olsa/evaluation/mesh_evaluation.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#ifndef OLSA_TEST_DATA_DIR
#error "OLSA_TEST_DATA_DIR must name test/data"
#endif

namespace {

using olsa::LinearSplineApproximation;
using olsa::ScanReconstruction;
using olsa::surface::Split;
using olsa::surface::testing::heightFieldPoints;
using olsa::surface::testing::meshPoints;
using olsa::surface::testing::orientationProblems;
using olsa::surface::testing::toCloud;
using olsa::segmentation::HalfSpace;

std::vector<Eigen::Vector3d> loadData(const std::string& name) {
  std::vector<Eigen::Vector3d> points;
  std::string error;
  EXPECT_TRUE(olsa::io::loadPoints(std::string(OLSA_TEST_DATA_DIR) + "/" + name, points, nullptr, &error)) << error;
  return points;
}

const std::vector<Eigen::Vector3d>& spherePoints() {
  static const std::vector<Eigen::Vector3d> points = loadData("sphere_3000.xyz");
  return points;
}

const std::vector<Eigen::Vector3d>& chefPoints() {
  static const std::vector<Eigen::Vector3d> points = loadData("chef.pcd");
  return points;
}

double boundingBoxDiagonal(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

template <typename PointT>
void configure(ScanReconstruction<PointT>& scan, int vertices, std::int64_t iterations) {
  scan.setNumberOfVertices(vertices);
  scan.setIterations(iterations);
  scan.setSeed(5);
  scan.setNumberOfThreads(2);
}

std::vector<olsa::evaluation::Triangle> trianglesOf(const std::vector<pcl::Vertices>& polygons) {
  std::vector<olsa::evaluation::Triangle> out;
  for (const auto& p : polygons) {
    if (p.vertices.size() != 3) continue;  // counted by MeshProperties::non_triangles
    out.push_back({static_cast<std::int32_t>(p.vertices[0]), static_cast<std::int32_t>(p.vertices[1]),
                   static_cast<std::int32_t>(p.vertices[2])});
  }
  return out;
}

/// What a closed, consistently oriented triangle mesh must satisfy, counted independently of the
/// pipeline's own stitching statistics.
struct MeshProperties {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::size_t non_triangles = 0;            ///< polygons that are not triangles, or with a bad index
  std::size_t repeated_vertex_triangles = 0;
  std::size_t unreferenced_vertices = 0;
  std::size_t edges = 0;                    ///< undirected
  std::size_t boundary_edges = 0;           ///< in one triangle
  std::size_t non_manifold_edges = 0;       ///< in more than two
  std::size_t repeated_directed_edges = 0;  ///< a directed edge in two triangles: inconsistent orientation
  std::size_t components = 0;               ///< connected through triangles, over referenced vertices
  double signed_volume = 0.0;
  long euler() const {
    return static_cast<long>(vertices) - static_cast<long>(edges) + static_cast<long>(triangles);
  }
};

MeshProperties meshProperties(const std::vector<Eigen::Vector3d>& v, const std::vector<pcl::Vertices>& polygons) {
  MeshProperties m;
  m.vertices = v.size();
  std::vector<std::size_t> parent(v.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto find = [&parent](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<bool> referenced(v.size(), false);
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : v) centre += p;
  if (!v.empty()) centre /= static_cast<double>(v.size());
  for (const auto& poly : polygons) {
    if (poly.vertices.size() != 3) {
      ++m.non_triangles;
      continue;
    }
    const std::size_t a = poly.vertices[0], b = poly.vertices[1], c = poly.vertices[2];
    if (a >= v.size() || b >= v.size() || c >= v.size()) {
      ++m.non_triangles;
      continue;
    }
    ++m.triangles;
    if (a == b || b == c || c == a) ++m.repeated_vertex_triangles;
    for (const std::size_t x : {a, b, c}) referenced[x] = true;
    parent[find(a)] = find(b);
    parent[find(b)] = find(c);
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
    m.signed_volume += (v[a] - centre).dot((v[b] - centre).cross(v[c] - centre)) / 6.0;
  }
  std::map<std::pair<std::size_t, std::size_t>, int> undirected;
  for (const auto& [edge, count] : directed) {
    if (count > 1) ++m.repeated_directed_edges;
    undirected[{std::min(edge.first, edge.second), std::max(edge.first, edge.second)}] += count;
  }
  m.edges = undirected.size();
  for (const auto& [edge, count] : undirected) {
    if (count == 1) ++m.boundary_edges;
    if (count > 2) ++m.non_manifold_edges;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!referenced[i]) {
      ++m.unreferenced_vertices;
    } else if (find(i) == i) {
      ++m.components;
    }
  }
  return m;
}

/// RMS of the exact 3D distances from the points to the mesh.
double cloudToMeshRms(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<pcl::Vertices>& polygons) {
  const olsa::evaluation::PointToMeshDistance distance(vertices, trianglesOf(polygons), points.front());
  double sum = 0.0;
  for (const auto& p : points) sum += distance.squaredDistance(p);
  return std::sqrt(sum / static_cast<double>(points.size()));
}

/// A closed, consistently outward-oriented mesh of sphere topology with exactly `vertices`
/// vertices, close to the cloud.
template <typename PointT>
void expectClosedOutwardMesh(const ScanReconstruction<PointT>& scan, const pcl::PolygonMesh& mesh,
                             const std::vector<Eigen::Vector3d>& cloud, std::size_t vertices) {
  ASSERT_TRUE(scan.getLastError().empty()) << scan.getLastError();
  const auto& world = scan.getWorldVertices();
  EXPECT_EQ(mesh.cloud.width * mesh.cloud.height, vertices);
  ASSERT_EQ(world.size(), vertices);
  const MeshProperties m = meshProperties(world, mesh.polygons);
  EXPECT_EQ(m.non_triangles, 0u);
  EXPECT_EQ(m.repeated_vertex_triangles, 0u);
  EXPECT_EQ(m.unreferenced_vertices, 0u);
  EXPECT_EQ(m.components, 1u);
  EXPECT_EQ(m.boundary_edges, 0u);
  EXPECT_EQ(m.non_manifold_edges, 0u);
  EXPECT_EQ(m.repeated_directed_edges, 0u);  // every directed edge once: consistent orientation
  EXPECT_EQ(m.euler(), 2);                   // a closed surface of genus 0
  EXPECT_GT(m.signed_volume, 0.0);           // outward
  // The pipeline's own counts agree.
  const auto& result = scan.getResult();
  EXPECT_EQ(result.finest().stitch.boundary_edges, 0u);
  EXPECT_EQ(result.finest().stitch.non_manifold_edges, 0u);
  EXPECT_EQ(result.finest().stitch.orientation_conflicts, 0u);
  EXPECT_EQ(result.finest().stitch.components, 1u);
  EXPECT_EQ(result.finest().triangles.size(), mesh.polygons.size());
  std::size_t shell_vertices = 0;
  for (const auto& s : result.finest().shells) shell_vertices += static_cast<std::size_t>(s.vertices);
  EXPECT_EQ(shell_vertices, vertices);
  // The float32 cloud equals the double vertices up to float rounding.
  const auto points = meshPoints(mesh);
  ASSERT_EQ(points.size(), vertices);
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_LT((points[i] - world[i]).norm(), 1e-5) << i;
  // Close to the data: 3D RMS distance below 0.3 % of the bounding-box diagonal.
  const double diagonal = boundingBoxDiagonal(cloud);
  const double rms = cloudToMeshRms(cloud, world, mesh.polygons);
  EXPECT_LT(rms, 0.003 * diagonal) << "RMS " << rms << ", diagonal " << diagonal;
}

/// Runs reconstruct and returns what it printed on stderr.
template <typename PointT>
std::string reconstructCapturingErrors(ScanReconstruction<PointT>& scan, pcl::PolygonMesh& mesh) {
  ::testing::internal::CaptureStderr();
  scan.reconstruct(mesh);
  return ::testing::internal::GetCapturedStderr();
}

void expectEmpty(const pcl::PolygonMesh& mesh) {
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_TRUE(mesh.cloud.data.empty());
  EXPECT_EQ(mesh.cloud.width * mesh.cloud.height, 0u);
}

void expectSameMesh(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b) {
  EXPECT_EQ(a.cloud.data, b.cloud.data);
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t i = 0; i < a.polygons.size(); ++i) ASSERT_EQ(a.polygons[i].vertices, b.polygons[i].vertices) << i;
}

/// Bit for bit.
void expectSameVertices(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
}

/// The cut of the sphere through its centre: two hemispheres, each a height field.
std::vector<HalfSpace> equatorCut() { return {HalfSpace::fromPointNormal(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ())}; }

TEST(ScanReconstruction, AutomaticCutsGiveAClosedOutwardSphere) {
  const auto& points = spherePoints();
  ASSERT_EQ(points.size(), 3000u);
  ScanReconstruction<pcl::PointNormal> scan;
  configure(scan, 2000, 200000);
  scan.setAutomaticCuts(true);
  EXPECT_EQ(scan.getSplit(), Split::HalfSpaces);
  scan.setInputCloud(toCloud<pcl::PointNormal>(points));
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  expectClosedOutwardMesh(scan, mesh, points, 2000);
  const auto& result = scan.getResult();
  // One shell per cut, plus the remainder unless the cuts took every point.
  EXPECT_GE(result.cuts.size(), 1u);
  EXPECT_GE(result.finest().shells.size(), 2u);
  EXPECT_LE(result.finest().shells.size(), result.cuts.size() + 1);
  EXPECT_GT(result.finest().stitch.strip_triangles, 0u);
  std::size_t shell_points = 0;
  for (const auto& s : result.finest().shells) shell_points += s.points;
  EXPECT_EQ(shell_points, points.size());
  // Area-weighted vertex normals of an outward sphere: unit, pointing away from the centre. Not
  // all of them: a cap a little larger than a hemisphere overhangs its plane at the rim, and its
  // shell folds there (measured at commit 9df0708: a cap of 1698 points, 358 of its triangles
  // facing the centre, 58 vertex normals pointing inward), so only the great majority is asserted.
  pcl::PointCloud<pcl::PointNormal> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  ASSERT_EQ(vertices.size(), 2000u);
  int inward = 0;
  for (const auto& p : vertices) {
    const Eigen::Vector3d normal(p.normal_x, p.normal_y, p.normal_z);
    EXPECT_NEAR(normal.norm(), 1.0, 1e-5);
    if (!(normal.dot(Eigen::Vector3d(p.x, p.y, p.z)) > 0.0)) ++inward;
  }
  EXPECT_LE(inward, 200);  // 10 %
}

TEST(ScanReconstruction, AutomaticCutsGiveAClosedOutwardChefScan) {
  // A real full-object scan (test/data/README.md). Measured at commit 9df0708 (2000 vertices,
  // 200,000 steps per sub-domain): 2 cuts, 3 shells, 0 boundary edges and 0 non-manifold edges
  // after stitching (the scan has no holes the stitching leaves open), so the model is asserted
  // closed like the sphere; RMS distance 0.0002, a fifth of the bound.
  const auto& points = chefPoints();
  ASSERT_EQ(points.size(), 5092u);
  ScanReconstruction<pcl::PointXYZ> scan;
  configure(scan, 2000, 200000);
  scan.setAutomaticCuts(true);
  scan.setInputCloud(toCloud<pcl::PointXYZ>(points));
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  expectClosedOutwardMesh(scan, mesh, points, 2000);
  EXPECT_GE(scan.getResult().finest().shells.size(), 2u);
}

TEST(ScanReconstruction, SurfacePatchesGiveAClosedSphereFacingOutwardEverywhere) {
  // Estimated normals (PointXYZ has none): six patches of a cube's faces, each a gentle height
  // field, trimmed to its data and stitched with the orientation of its normals.
  const auto& points = spherePoints();
  ScanReconstruction<pcl::PointXYZ> scan;
  configure(scan, 2000, 200000);
  scan.setSurfacePatches(true);
  EXPECT_EQ(scan.getSplit(), Split::Patches);
  EXPECT_TRUE(scan.getSurfacePatches());
  scan.setInputCloud(toCloud<pcl::PointXYZ>(points));
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  expectClosedOutwardMesh(scan, mesh, points, 2000);
  const auto& result = scan.getResult();
  EXPECT_TRUE(result.cuts.empty());
  EXPECT_GE(result.finest().shells.size(), 6u);
  std::size_t shell_points = 0;
  for (const auto& s : result.finest().shells) {
    shell_points += s.points;
    EXPECT_EQ(s.cut, -1);
  }
  EXPECT_EQ(shell_points, points.size());
  // Unlike a hemisphere cap (AutomaticCutsGiveAClosedOutwardSphere: up to 10 % of the vertex
  // normals inward), no shell has a steep rim: every triangle faces away from the centre.
  double area = 0.0, inward = 0.0;
  for (const auto& t : result.finest().triangles) {
    const Eigen::Vector3d& a = result.finest().vertices[t[0]];
    const Eigen::Vector3d n = (result.finest().vertices[t[1]] - a).cross(result.finest().vertices[t[2]] - a);
    area += n.norm();
    if (n.dot(a + result.finest().vertices[t[1]] + result.finest().vertices[t[2]]) <= 0.0) inward += n.norm();
  }
  EXPECT_LT(inward, 0.01 * area) << inward / area;
}

/// The model Split::Auto kept is byte for byte what its split gives alone.
template <typename PointT>
void expectSameAsItsSplitAlone(const olsa::surface::Reconstruction& result, const typename pcl::PointCloud<PointT>::Ptr& cloud,
                               int vertices, std::int64_t iterations) {
  ScanReconstruction<PointT> alone;
  configure(alone, vertices, iterations);
  if (result.split == Split::Patches) alone.setSurfacePatches(true);
  else alone.setAutomaticCuts(true);
  alone.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  alone.reconstruct(mesh);
  EXPECT_EQ(alone.getResult().finest().vertices, result.finest().vertices);
  EXPECT_EQ(alone.getResult().finest().triangles, result.finest().triangles);
}

TEST(ScanReconstruction, BestSplitKeepsCleanPatchesWithoutTryingTheCaps) {
  // Split::Auto on the sphere: the surface patches give one closed component, which nothing can
  // beat (and a tie keeps them), so the half-space cuts do not run.
  const auto& points = spherePoints();
  ScanReconstruction<pcl::PointXYZ> scan;
  configure(scan, 600, 20000);
  scan.setBestSplit(true);
  EXPECT_EQ(scan.getSplit(), Split::Auto);
  EXPECT_TRUE(scan.getBestSplit());
  scan.setInputCloud(toCloud<pcl::PointXYZ>(points));
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  expectClosedOutwardMesh(scan, mesh, points, 600);
  const auto& result = scan.getResult();
  ASSERT_EQ(result.trials.size(), 1u);
  EXPECT_EQ(result.trials[0].split, Split::Patches);
  EXPECT_TRUE(result.trials[0].kept);
  EXPECT_EQ(result.split, Split::Patches);
  EXPECT_EQ(result.trials[0].components, 1u);
  EXPECT_EQ(result.trials[0].boundary_edges, 0u);
  expectSameAsItsSplitAlone<pcl::PointXYZ>(result, toCloud<pcl::PointXYZ>(points), 600, 20000);
  scan.setBestSplit(false);
  EXPECT_EQ(scan.getSplit(), Split::None);
}

TEST(ScanReconstruction, BestSplitTriesTheCapsWhenThePatchesAreNotClean) {
  // Normals that point anywhere make patches that are not one closed component (or no patches
  // at all): the half-space cuts run too, and the kept model is the cleaner one, exactly as its
  // split gives it alone.
  const auto& points = spherePoints();
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud = toCloud<pcl::PointNormal>(points);
  std::mt19937 rng(5);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  for (auto& p : *cloud) {
    Eigen::Vector3f n(gauss(rng), gauss(rng), gauss(rng));
    n.normalize();
    p.normal_x = n.x();
    p.normal_y = n.y();
    p.normal_z = n.z();
  }
  ScanReconstruction<pcl::PointNormal> scan;
  configure(scan, 600, 20000);
  scan.setBestSplit(true);
  scan.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  const auto& result = scan.getResult();
  ASSERT_EQ(result.trials.size(), 2u);
  EXPECT_EQ(result.trials[0].split, Split::Patches);
  EXPECT_EQ(result.trials[1].split, Split::HalfSpaces);
  EXPECT_NE(result.trials[0].kept, result.trials[1].kept);
  const std::size_t kept = result.trials[0].kept ? 0 : 1;
  EXPECT_EQ(olsa::surface::keptSplit(result.trials), kept);
  EXPECT_EQ(result.split, result.trials[kept].split);
  EXPECT_EQ(result.trials[kept].components, result.finest().stitch.components);
  EXPECT_EQ(result.trials[kept].boundary_edges, result.finest().stitch.boundary_edges);
  EXPECT_EQ(result.finest().vertices.size(), 600u);
  expectSameAsItsSplitAlone<pcl::PointNormal>(result, cloud, 600, 20000);
}

TEST(ScanReconstruction, KeptSplitPrefersFewerComponentsThenFewerBoundaryEdgesThenPatches) {
  using olsa::surface::keptSplit;
  using olsa::surface::SplitTrial;
  auto trial = [](Split mode, std::size_t components, std::size_t boundary, bool failed = false) {
    SplitTrial t;
    t.split = mode;
    t.components = components;
    t.boundary_edges = boundary;
    t.failed = failed;
    return t;
  };
  EXPECT_EQ(keptSplit({trial(Split::Patches, 5, 3), trial(Split::HalfSpaces, 2, 0)}), 1u);
  EXPECT_EQ(keptSplit({trial(Split::Patches, 1, 30), trial(Split::HalfSpaces, 2, 0)}), 0u);
  EXPECT_EQ(keptSplit({trial(Split::Patches, 1, 4), trial(Split::HalfSpaces, 1, 3)}), 1u);
  EXPECT_EQ(keptSplit({trial(Split::Patches, 1, 3), trial(Split::HalfSpaces, 1, 3)}), 0u);
  EXPECT_EQ(keptSplit({trial(Split::HalfSpaces, 1, 3), trial(Split::Patches, 1, 3)}), 1u);
  EXPECT_EQ(keptSplit({trial(Split::Patches, 0, 0, true), trial(Split::HalfSpaces, 9, 9)}), 1u);
  EXPECT_EQ(keptSplit({trial(Split::Patches, 2, 0), trial(Split::HalfSpaces, 0, 0, true)}), 0u);
  EXPECT_EQ(keptSplit({trial(Split::Patches, 0, 0, true), trial(Split::HalfSpaces, 0, 0, true)}), 2u);
  // Specks do not count: three components of which one is a speck tie with two, and the patches
  // win the tie; two specks more are still a tie.
  SplitTrial specks = trial(Split::Patches, 3, 0);
  specks.small_components = 1;
  EXPECT_EQ(keptSplit({specks, trial(Split::HalfSpaces, 2, 0)}), 0u);
  specks.components = 4;
  specks.small_components = 2;
  EXPECT_EQ(keptSplit({trial(Split::HalfSpaces, 2, 0), specks}), 1u);
  specks.small_components = 1;
  EXPECT_EQ(keptSplit({specks, trial(Split::HalfSpaces, 2, 0)}), 1u) << "three components that are not specks against two";
  EXPECT_EQ(keptSplit({}), 0u);
}

TEST(ScanReconstruction, BestSplitLeavesAHeightFieldOneField) {
  // A gentle terrain is one height field: the half-space cutting makes no cut, nothing else runs.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) points.emplace_back(i * 0.1, j * 0.1, 0.2 * std::sin(0.3 * i) * std::cos(0.2 * j));
  ScanReconstruction<pcl::PointXYZ> scan;
  configure(scan, 100, 5000);
  scan.setBestSplit(true);
  scan.setInputCloud(toCloud<pcl::PointXYZ>(points));
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  const auto& result = scan.getResult();
  ASSERT_EQ(result.trials.size(), 1u);
  EXPECT_TRUE(result.trials[0].kept);
  EXPECT_EQ(result.split, Split::HalfSpaces);
  EXPECT_TRUE(result.cuts.empty());
  EXPECT_EQ(result.finest().shells.size(), 1u);
  EXPECT_EQ(result.finest().vertices.size(), 100u);
  EXPECT_EQ(mesh.cloud.width * mesh.cloud.height, 100u);
}

TEST(ScanReconstruction, SurfacePatchesFollowTheInputNormals) {
  // pcl::PointNormal input: its normals decide which way the patches face. Inward normals give
  // shells that face the centre (the closed model is still turned outward as a whole).
  const auto& points = spherePoints();
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud = toCloud<pcl::PointNormal>(points);
  for (auto& p : *cloud) {
    const Eigen::Vector3f inward = -p.getVector3fMap().normalized();
    p.normal_x = inward.x();
    p.normal_y = inward.y();
    p.normal_z = inward.z();
  }
  ScanReconstruction<pcl::PointNormal> scan;
  configure(scan, 600, 50000);
  scan.setSurfacePatches(true);
  scan.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  ASSERT_TRUE(scan.getLastError().empty()) << scan.getLastError();
  const auto& world = scan.getWorldVertices();
  std::size_t first = 0;
  for (const auto& s : scan.getResult().finest().shells) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (std::size_t i = first; i < first + static_cast<std::size_t>(s.vertices); ++i) centre += world[i];
    EXPECT_LT(s.normal.dot(centre), 0.0);
    first += static_cast<std::size_t>(s.vertices);
  }
  // Without them (setUseInputNormals(false)) the estimated normals face outward.
  scan.setUseInputNormals(false);
  EXPECT_FALSE(scan.getUseInputNormals());
  scan.reconstruct(mesh);
  ASSERT_TRUE(scan.getLastError().empty()) << scan.getLastError();
  first = 0;
  for (const auto& s : scan.getResult().finest().shells) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (std::size_t i = first; i < first + static_cast<std::size_t>(s.vertices); ++i) centre += scan.getWorldVertices()[i];
    EXPECT_GT(s.normal.dot(centre), 0.0);
    first += static_cast<std::size_t>(s.vertices);
  }
  scan.setSurfacePatches(false);
  EXPECT_EQ(scan.getSplit(), Split::None);
}

TEST(ScanReconstruction, GivenCutThroughTheCentreGivesAClosedOutwardSphere) {
  const auto& points = spherePoints();
  ScanReconstruction<pcl::PointXYZ> scan;
  configure(scan, 2000, 200000);
  scan.setCuts(equatorCut());
  EXPECT_EQ(scan.getSplit(), Split::Given);
  ASSERT_EQ(scan.getCuts().size(), 1u);
  scan.setInputCloud(toCloud<pcl::PointXYZ>(points));
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  expectClosedOutwardMesh(scan, mesh, points, 2000);
  const auto& result = scan.getResult();
  ASSERT_EQ(result.cuts.size(), 1u);
  EXPECT_EQ(result.cuts[0].normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(result.cuts[0].offset, 0.0);
  // The upper half projected along the cut's normal, the remainder (the lower half) along its
  // least-squares normal pointing away from the centre: -z. Half the points each, so half the
  // budget each (BudgetRule::Points).
  ASSERT_EQ(result.finest().shells.size(), 2u);
  EXPECT_EQ(result.finest().shells[0].cut, 0);
  EXPECT_EQ(result.finest().shells[1].cut, -1);
  EXPECT_GT(result.finest().shells[0].normal.z(), 0.999);
  EXPECT_LT(result.finest().shells[1].normal.z(), -0.999);
  EXPECT_EQ(result.finest().shells[0].points, 1500u);
  EXPECT_EQ(result.finest().shells[1].points, 1500u);
  EXPECT_EQ(result.finest().shells[0].vertices, 1000);
  EXPECT_EQ(result.finest().shells[1].vertices, 1000);
}

TEST(ScanReconstruction, AnOpenSheetCutInTwoFacesOneWayEverywhere) {
  // A terrain (one height field over z) cut by a tilted plane through its middle: both pieces are
  // open, and both must face up like the sheet. The remainder's rule for closed models (facing
  // away from the cloud's centre) turns it down here: the remainder lies below the centre.
  std::vector<Eigen::Vector3d> points;  // a level terrain with gentle relief, no overall slope
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      const double x = 0.2 * i + 0.05 * ((i * 7 + j * 3) % 5), y = 0.16 * j + 0.04 * ((i * 3 + j * 11) % 5);
      points.emplace_back(x, y, 0.3 * std::sin(1.3 * x) * std::cos(0.9 * y));
    }
  HalfSpace cut;
  cut.normal = Eigen::Vector3d(0.3, 0.0, 0.954).normalized();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  cut.offset = -cut.normal.dot(centre);
  olsa::surface::ReconstructOptions options;
  options.split = Split::Given;
  options.cuts = {cut};
  options.annealing.vertices = 300;
  options.annealing.iterations = 5000;
  options.threads = 2;
  const olsa::surface::Reconstruction r = olsa::surface::reconstruct(points, options);
  EXPECT_TRUE(r.open_sheet);
  ASSERT_EQ(r.finest().shells.size(), 2u);
  for (const auto& shell : r.finest().shells) EXPECT_GT(shell.normal.z(), 0.9);
  // The shells' area faces up: at least 95 % (measured 98.8 %: near-vertical skirt triangles of
  // the cap along the cut, projected along its tilted plane, face down; a turned shell puts
  // half the area there, measured 51 %).
  double up = 0.0, down = 0.0;
  for (std::size_t t = 0; t < r.finest().stitch.shell_triangles; ++t) {
    const auto& tr = r.finest().triangles[t];
    const Eigen::Vector3d n = (r.finest().vertices[tr[1]] - r.finest().vertices[tr[0]]).cross(r.finest().vertices[tr[2]] - r.finest().vertices[tr[0]]);
    (n.z() > 0.0 ? up : down) += 0.5 * n.norm();
  }
  EXPECT_GT(up, 19.0 * down) << "area facing up " << up << ", down " << down;
  EXPECT_GT(r.finest().stitch.boundary_edges, 0u);  // open, not glued into a bag
  EXPECT_EQ(r.finest().stitch.orientation_conflicts, 0u);
  EXPECT_EQ(r.finest().stitch.non_manifold_edges, 0u);
  // A closed model is no sheet: the sphere's remainder still faces away from the centre.
  olsa::surface::ReconstructOptions sphere = options;
  sphere.cuts = equatorCut();
  sphere.annealing.vertices = 400;
  EXPECT_FALSE(olsa::surface::reconstruct(spherePoints(), sphere).open_sheet);
}

TEST(ScanReconstruction, ErrorsGiveAnEmptyMeshAndAPclError) {
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  const auto sphere = toCloud<pcl::PointXYZ>(spherePoints());
  Cloud::Ptr two(new Cloud);
  two->push_back({0, 0, 0});
  two->push_back({1, 0, 0});
  Cloud::Ptr nan_mostly(new Cloud(*two));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 10; ++i) nan_mostly->push_back({nan, 0, 0});
  nan_mostly->is_dense = false;

  struct Case {
    std::string name;
    Cloud::Ptr cloud;
    Split cuts;
    int vertices;
    double cooling;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"no input", nullptr, Split::Given, 200, 0.95, "no input cloud"},
      {"empty cloud", Cloud::Ptr(new Cloud), Split::Given, 200, 0.95, ""},
      {"two points", two, Split::Given, 200, 0.95, "at least 3 usable points"},
      {"only two finite points", nan_mostly, Split::HalfSpaces, 200, 0.95, "at least 3 usable points"},
      {"budget below the hull corners", sphere, Split::Given, 6, 0.95, "below"},
      {"budget above the distinct sites", sphere, Split::Given, 3001, 0.95, "the largest budget possible is 3000"},
      {"the sphere without cuts is not a height field", sphere, Split::None, 200, 0.95, "not a height field"},
      {"bad cooling", sphere, Split::Given, 200, 2.0, "cooling"},
  };
  // A mesh left over from a success must be emptied.
  ScanReconstruction<pcl::PointXYZ> ok;
  configure(ok, 300, 2000);
  ok.setCuts(equatorCut());
  ok.setInputCloud(sphere);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    ScanReconstruction<pcl::PointXYZ> scan;
    configure(scan, c.vertices, 2000);
    if (c.cuts == Split::Given) scan.setCuts(equatorCut());
    if (c.cuts == Split::HalfSpaces) scan.setAutomaticCuts(true);
    scan.setCooling(c.cooling);
    if (c.cloud) scan.setInputCloud(c.cloud);
    pcl::PolygonMesh mesh;
    ok.reconstruct(mesh);
    ASSERT_FALSE(mesh.polygons.empty()) << ok.getLastError();

    const std::string printed = reconstructCapturingErrors(scan, mesh);
    expectEmpty(mesh);
    EXPECT_NE(printed.find("[olsa::ScanReconstruction::reconstruct] "), std::string::npos) << printed;
    EXPECT_NE(printed.find(c.expected), std::string::npos) << printed;
    EXPECT_FALSE(scan.getLastError().empty());
    EXPECT_EQ(scan.getLastError().rfind("olsa: ", 0), std::string::npos) << scan.getLastError();
    EXPECT_TRUE(scan.getWorldVertices().empty());
    EXPECT_TRUE(scan.getResult().levels.empty());

    // The points + polygons form too.
    pcl::PointCloud<pcl::PointXYZ> vertices;
    vertices.push_back({1, 2, 3});
    std::vector<pcl::Vertices> polygons(1);
    ::testing::internal::CaptureStderr();
    scan.reconstruct(vertices, polygons);
    const std::string printed2 = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(vertices.empty());
    EXPECT_TRUE(polygons.empty());
    EXPECT_NE(printed2.find("[olsa::ScanReconstruction::reconstruct] "), std::string::npos) << printed2;
  }
  // A failure after a success clears the results of the success.
  pcl::PolygonMesh mesh;
  ok.reconstruct(mesh);
  ASSERT_EQ(ok.getWorldVertices().size(), 300u);
  ok.setNumberOfVertices(6);
  ::testing::internal::CaptureStderr();
  ok.reconstruct(mesh);
  ::testing::internal::GetCapturedStderr();
  expectEmpty(mesh);
  EXPECT_TRUE(ok.getWorldVertices().empty());
  EXPECT_TRUE(ok.getResult().levels.empty());
  EXPECT_FALSE(ok.getLastError().empty());
}

TEST(ScanReconstruction, SkipsNonFinitePoints) {
  const auto& points = spherePoints();
  auto clean = toCloud<pcl::PointXYZ>(points);
  auto dirty = toCloud<pcl::PointXYZ>(points);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // A NaN first (the pivot must be a finite point), and NaN / Inf in the middle.
  dirty->insert(dirty->begin(), pcl::PointXYZ(nan, nan, nan));
  dirty->insert(dirty->begin() + 100, pcl::PointXYZ(0.5f, nan, 0.5f));
  dirty->insert(dirty->begin() + 1500, pcl::PointXYZ(inf, 0.5f, 0.5f));
  dirty->push_back(pcl::PointXYZ(0.5f, 0.5f, -inf));
  dirty->is_dense = false;

  ScanReconstruction<pcl::PointXYZ> a, b;
  for (auto* scan : {&a, &b}) {
    configure(*scan, 300, 20000);
    scan->setAutomaticCuts(true);
  }
  a.setInputCloud(clean);
  b.setInputCloud(dirty);
  pcl::PolygonMesh mesh_a, mesh_b;
  a.reconstruct(mesh_a);
  b.reconstruct(mesh_b);
  ASSERT_EQ(a.getWorldVertices().size(), 300u) << a.getLastError();
  ASSERT_EQ(b.getWorldVertices().size(), 300u) << b.getLastError();
  EXPECT_EQ(a.getSkippedPoints(), 0u);
  EXPECT_EQ(b.getSkippedPoints(), 4u);
  EXPECT_EQ(b.getResult().skipped_points, 4u);
  std::size_t shell_points = 0;
  for (const auto& s : b.getResult().finest().shells) shell_points += s.points;
  EXPECT_EQ(shell_points, points.size());
  for (const auto& v : b.getWorldVertices()) EXPECT_TRUE(v.allFinite());
  // The non-finite points are simply not there: the same cuts and the same mesh as without them.
  ASSERT_EQ(a.getResult().cuts.size(), b.getResult().cuts.size());
  for (std::size_t i = 0; i < a.getResult().cuts.size(); ++i) {
    EXPECT_EQ(a.getResult().cuts[i].normal, b.getResult().cuts[i].normal);
    EXPECT_EQ(a.getResult().cuts[i].offset, b.getResult().cuts[i].offset);
  }
  expectSameMesh(mesh_a, mesh_b);
}

TEST(ScanReconstruction, HonoursSetIndices) {
  // The sphere, preceded and followed by a second, far-away sphere: with indices selecting the
  // first sphere only, the result is the first sphere's own mesh.
  const auto& points = spherePoints();
  std::vector<Eigen::Vector3d> both;
  for (std::size_t i = 0; i < 500; ++i) both.push_back(points[i] * 0.5 + Eigen::Vector3d(10, 0, 0));
  for (const auto& p : points) both.push_back(p);
  for (std::size_t i = 500; i < points.size(); ++i) both.push_back(points[i] * 0.5 + Eigen::Vector3d(10, 0, 0));
  pcl::IndicesPtr first(new pcl::Indices(points.size()));
  std::iota(first->begin(), first->end(), 500);

  ScanReconstruction<pcl::PointXYZ> alone, part;
  for (auto* scan : {&alone, &part}) {
    configure(*scan, 300, 20000);
    scan->setAutomaticCuts(true);
  }
  alone.setInputCloud(toCloud<pcl::PointXYZ>(points));
  part.setInputCloud(toCloud<pcl::PointXYZ>(both));
  part.setIndices(first);
  pcl::PolygonMesh mesh_alone, mesh_part;
  alone.reconstruct(mesh_alone);
  part.reconstruct(mesh_part);
  ASSERT_EQ(alone.getWorldVertices().size(), 300u) << alone.getLastError();
  ASSERT_EQ(part.getWorldVertices().size(), 300u) << part.getLastError();
  std::size_t shell_points = 0;
  for (const auto& s : part.getResult().finest().shells) shell_points += s.points;
  EXPECT_EQ(shell_points, points.size());
  for (const auto& v : part.getWorldVertices()) EXPECT_LT(v.norm(), 1.1);  // the selected sphere only
  expectSameVertices(alone.getWorldVertices(), part.getWorldVertices());
  expectSameMesh(mesh_alone, mesh_part);
}

TEST(ScanReconstruction, SameSeedSameMeshForEveryThreadCount) {
  const auto cloud = toCloud<pcl::PointXYZ>(spherePoints());
  auto run = [&](std::uint64_t seed, unsigned threads, std::vector<Eigen::Vector3d>& world) {
    ScanReconstruction<pcl::PointXYZ> scan;
    configure(scan, 300, 20000);
    scan.setSeed(seed);
    scan.setNumberOfThreads(threads);
    scan.setAutomaticCuts(true);
    scan.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    scan.reconstruct(mesh);
    EXPECT_TRUE(scan.getLastError().empty()) << scan.getLastError();
    EXPECT_GE(scan.getResult().finest().shells.size(), 2u);
    world = scan.getWorldVertices();
    return mesh;
  };
  std::vector<Eigen::Vector3d> w1, w2, w2_again, w_other;
  const auto m1 = run(11, 1, w1), m2 = run(11, 2, w2), m2_again = run(11, 2, w2_again), other = run(12, 2, w_other);
  ASSERT_EQ(w1.size(), 300u);
  ASSERT_FALSE(m1.polygons.empty());
  expectSameVertices(w1, w2);
  expectSameVertices(w2, w2_again);
  expectSameMesh(m1, m2);
  expectSameMesh(m2, m2_again);
  ASSERT_EQ(w_other.size(), 300u);
  EXPECT_NE(m1.cloud.data, other.cloud.data);  // another seed, another optimum
}

TEST(ScanReconstruction, WithoutCutsFollowsLinearSplineApproximation) {
  // One height field, no cuts: one shell with LinearSplineApproximation's frame, vertex count and
  // orientation (counter-clockwise seen from +n, n the least-squares normal with a positive
  // largest component); it is the same optimization (seed + 0), so even the vertices agree.
  const auto cloud = toCloud<pcl::PointXYZ>(heightFieldPoints());
  ScanReconstruction<pcl::PointXYZ> scan;
  configure(scan, 60, 3000);
  EXPECT_EQ(scan.getSplit(), Split::None);
  scan.setInputCloud(cloud);
  LinearSplineApproximation<pcl::PointXYZ> lsa;
  lsa.setNumberOfVertices(60);
  lsa.setIterations(3000);
  lsa.setSeed(5);
  lsa.setInputCloud(cloud);
  pcl::PolygonMesh mesh_scan, mesh_lsa;
  scan.reconstruct(mesh_scan);
  lsa.reconstruct(mesh_lsa);
  ASSERT_EQ(scan.getWorldVertices().size(), 60u) << scan.getLastError();
  ASSERT_EQ(lsa.getWorldVertices().size(), 60u) << lsa.getLastError();
  const auto& result = scan.getResult();
  EXPECT_TRUE(result.cuts.empty());
  ASSERT_EQ(result.finest().shells.size(), 1u);
  EXPECT_EQ(result.finest().shells[0].cut, -1);
  EXPECT_EQ(result.finest().shells[0].points, cloud->size());
  EXPECT_EQ(result.finest().stitch.strip_triangles + result.finest().stitch.gap_triangles, 0u);
  EXPECT_GT(result.finest().stitch.boundary_edges, 0u);  // an open disc
  const Eigen::Vector3d n = lsa.getProjectionFrame().n;
  EXPECT_LT((result.finest().shells[0].normal - n).norm(), 1e-12);
  EXPECT_EQ(orientationProblems(scan.getWorldVertices(), mesh_scan.polygons, n), 0);
  EXPECT_EQ(result.finest().shells[0].stats.final_error, lsa.getStatistics().final_error);
  ASSERT_EQ(mesh_scan.polygons.size(), mesh_lsa.polygons.size());
  for (std::size_t i = 0; i < mesh_scan.polygons.size(); ++i)
    EXPECT_EQ(mesh_scan.polygons[i].vertices, mesh_lsa.polygons[i].vertices);
  for (std::size_t i = 0; i < 60; ++i)
    EXPECT_LT((scan.getWorldVertices()[i] - lsa.getWorldVertices()[i]).norm(), 1e-12) << i;
}

TEST(ScanReconstruction, PointCloudAndPolygonsFormAndOtherPointTypes) {
  const auto& points = spherePoints();
  ScanReconstruction<pcl::PointXYZI> scan;
  configure(scan, 200, 10000);
  scan.setCuts(equatorCut());
  scan.setInputCloud(toCloud<pcl::PointXYZI>(points));
  pcl::PointCloud<pcl::PointXYZI> vertices;
  std::vector<pcl::Vertices> polygons;
  scan.reconstruct(vertices, polygons);
  ASSERT_EQ(vertices.size(), 200u) << scan.getLastError();
  EXPECT_EQ(vertices.width, 200u);
  EXPECT_EQ(vertices.height, 1u);
  for (std::size_t i = 0; i < vertices.size(); ++i)
    EXPECT_LT((vertices[i].getVector3fMap().cast<double>() - scan.getWorldVertices()[i]).norm(), 1e-5);
  const MeshProperties m = meshProperties(scan.getWorldVertices(), polygons);
  EXPECT_EQ(m.repeated_directed_edges, 0u);
  EXPECT_EQ(m.non_manifold_edges, 0u);
  EXPECT_GT(m.signed_volume, 0.0);
  pcl::PolygonMesh mesh;
  scan.reconstruct(mesh);
  ASSERT_EQ(mesh.polygons.size(), polygons.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) EXPECT_EQ(mesh.polygons[i].vertices, polygons[i].vertices);
}

TEST(ScanReconstruction, SettersAndGetters) {
  ScanReconstruction<pcl::PointXYZ> scan;
  const olsa::surface::ReconstructOptions defaults;
  EXPECT_EQ(scan.getNumberOfVertices(), defaults.annealing.vertices);
  EXPECT_EQ(scan.getIterations(), defaults.annealing.iterations);
  EXPECT_EQ(scan.getSplit(), Split::None);
  EXPECT_FALSE(scan.getAutomaticCuts());
  EXPECT_EQ(scan.getBudgetRule(), olsa::annealing::BudgetRule::Points);
  EXPECT_EQ(scan.getNumberOfThreads(), 0u);
  EXPECT_FALSE(scan.getForce());
  EXPECT_EQ(scan.getStitchOptions().max_hole_edges, defaults.stitch.max_hole_edges);
  EXPECT_EQ(scan.getAutoCutOptions().max_cuts, defaults.auto_cuts.max_cuts);

  scan.setNumberOfVertices(1234);
  scan.setIterations(5678);
  scan.setSeed(99);
  scan.setMoveVertexProbability(0.3);
  scan.setLocalFactor(0.1);
  scan.setCooling(0.9);
  scan.setStepsPerTemperature(50);
  scan.setStartTemperatureFactor(0.5);
  scan.setTrialSteps(100);
  scan.setRefitEvery(1000);
  scan.setInitMode(olsa::annealing::InitMode::GreedyMax);
  scan.setHeightMode(olsa::annealing::HeightMode::Data);
  scan.setHeightPrior(0.25);
  EXPECT_EQ(scan.getNumberOfVertices(), 1234);
  EXPECT_EQ(scan.getIterations(), 5678);
  EXPECT_EQ(scan.getSeed(), 99u);
  EXPECT_EQ(scan.getMoveVertexProbability(), 0.3);
  EXPECT_EQ(scan.getLocalFactor(), 0.1);
  EXPECT_EQ(scan.getCooling(), 0.9);
  EXPECT_EQ(scan.getStepsPerTemperature(), 50);
  EXPECT_EQ(scan.getStartTemperatureFactor(), 0.5);
  EXPECT_EQ(scan.getTrialSteps(), 100);
  EXPECT_EQ(scan.getRefitEvery(), 1000);
  EXPECT_EQ(scan.getInitMode(), olsa::annealing::InitMode::GreedyMax);
  EXPECT_EQ(scan.getHeightMode(), olsa::annealing::HeightMode::Data);
  EXPECT_EQ(scan.getHeightPrior(), 0.25);
  EXPECT_EQ(scan.getOptions().vertices, 1234);
  EXPECT_EQ(scan.getReconstructOptions().annealing.cooling, 0.9);

  // Cut modes: given, automatic, and back.
  scan.setCuts(equatorCut());
  EXPECT_EQ(scan.getSplit(), Split::Given);
  scan.setAutomaticCuts(false);  // the cuts were not automatic: no change
  EXPECT_EQ(scan.getSplit(), Split::Given);
  scan.setAutomaticCuts(true);
  EXPECT_EQ(scan.getSplit(), Split::HalfSpaces);
  EXPECT_TRUE(scan.getAutomaticCuts());
  EXPECT_EQ(scan.getCuts().size(), 1u);  // kept for a later setReconstructOptions / getReconstructOptions
  scan.setAutomaticCuts(false);
  EXPECT_EQ(scan.getSplit(), Split::None);

  olsa::segmentation::AutoCutOptions auto_cuts;
  auto_cuts.max_cuts = 3;
  scan.setAutoCutOptions(auto_cuts);
  olsa::stitching::StitchOptions stitch;
  stitch.max_hole_edges = 7;
  scan.setStitchOptions(stitch);
  scan.setBudgetRule(olsa::annealing::BudgetRule::Area);
  scan.setNumberOfThreads(3);
  scan.setForce(true);
  EXPECT_EQ(scan.getAutoCutOptions().max_cuts, 3);
  EXPECT_EQ(scan.getStitchOptions().max_hole_edges, 7);
  EXPECT_EQ(scan.getBudgetRule(), olsa::annealing::BudgetRule::Area);
  EXPECT_EQ(scan.getNumberOfThreads(), 3u);
  EXPECT_TRUE(scan.getForce());

  olsa::surface::ReconstructOptions options;
  options.split = Split::HalfSpaces;
  options.annealing.vertices = 77;
  options.threads = 1;
  scan.setReconstructOptions(options);
  EXPECT_EQ(scan.getSplit(), Split::HalfSpaces);
  EXPECT_EQ(scan.getNumberOfVertices(), 77);
  EXPECT_EQ(scan.getNumberOfThreads(), 1u);
  EXPECT_FALSE(scan.getForce());
  olsa::annealing::Options annealing;
  annealing.vertices = 88;
  scan.setOptions(annealing);
  EXPECT_EQ(scan.getNumberOfVertices(), 88);
  EXPECT_EQ(scan.getSplit(), Split::HalfSpaces);  // the annealing parameters only
}

}  // namespace

// The whole-model hierarchy (surface::reconstruct (levels)): every level has exactly its vertex
// count, is closed, its error falls, and it contains the previous level's vertices: in every
// shell the coarse vertices come first, at the same sites (least squares refits their heights,
// so a coarse vertex may only have moved along its shell's projection normal).
TEST(ScanReconstructionLevels, LevelsAreNestedClosedAndTheErrorFalls) {
  olsa::surface::ReconstructOptions options;
  options.split = olsa::surface::Split::HalfSpaces;
  options.annealing.iterations = 20000;
  const std::vector<std::int32_t> levels = {300, 600, 1000};
  options.levels = levels;
  const auto hierarchy = olsa::surface::reconstruct(spherePoints(), options).levels;
  ASSERT_EQ(hierarchy.size(), levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const auto& level = hierarchy[k];
    EXPECT_EQ(level.vertices.size(), static_cast<std::size_t>(levels[k]));
    EXPECT_EQ(level.stitch.boundary_edges, 0u) << "level " << k;
    EXPECT_EQ(level.stitch.non_manifold_edges, 0u) << "level " << k;
    EXPECT_EQ(level.stitch.components, 1u) << "level " << k;
    if (k == 0) continue;
    const auto& coarse = hierarchy[k - 1];
    EXPECT_LT(level.finalError(), coarse.finalError()) << "level " << k;
    ASSERT_EQ(level.shells.size(), coarse.shells.size());
    std::size_t fine_base = 0, coarse_base = 0;
    for (std::size_t s = 0; s < level.shells.size(); ++s) {
      ASSERT_GE(level.shells[s].vertices, coarse.shells[s].vertices) << "shell " << s;
      const Eigen::Vector3d n = level.shells[s].normal;
      for (std::int32_t j = 0; j < coarse.shells[s].vertices; ++j) {
        const Eigen::Vector3d d = level.vertices[fine_base + static_cast<std::size_t>(j)] - coarse.vertices[coarse_base + static_cast<std::size_t>(j)];
        EXPECT_LT((d - d.dot(n) * n).norm(), 1e-9) << "level " << k << " shell " << s << " vertex " << j;
      }
      fine_base += static_cast<std::size_t>(level.shells[s].vertices);
      coarse_base += static_cast<std::size_t>(coarse.shells[s].vertices);
    }
  }
}

TEST(ScanReconstructionLevels, LevelsThatDoNotIncreaseAreRefused) {
  olsa::surface::ReconstructOptions options;
  options.split = olsa::surface::Split::HalfSpaces;
  options.levels = {600, 300};
  EXPECT_THROW(olsa::surface::reconstruct(spherePoints(), options), std::invalid_argument);
  options.levels = {2, 300};
  EXPECT_THROW(olsa::surface::reconstruct(spherePoints(), options), std::invalid_argument);
}

// Error-bounded mode for a whole model: every sub-domain meets the bound, so the model's vertical
// RMS does; the mesh is still one closed model.
TEST(ScanReconstructionToError, TheBoundHoldsForTheWholeModel) {
  olsa::surface::ReconstructOptions options;
  options.split = olsa::surface::Split::HalfSpaces;
  options.annealing.iterations = 20000;
  const double bound = 0.01;
  options.max_error = bound;
  const auto result = olsa::surface::reconstruct(spherePoints(), options);
  std::size_t points = 0;
  for (const auto& shell : result.finest().shells) {
    EXPECT_LE(shell.stats.final_rms, bound);
    points += shell.points;
  }
  EXPECT_LE(std::sqrt(result.finest().finalError() / static_cast<double>(points)), bound);
  EXPECT_LT(result.finest().vertices.size(), spherePoints().size());
  EXPECT_EQ(result.finest().stitch.boundary_edges, 0u);
  EXPECT_EQ(result.finest().stitch.non_manifold_edges, 0u);
}
