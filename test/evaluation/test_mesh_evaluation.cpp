// olsa::evaluation: the kd-tree distance equals brute force, hand-built meshes with known answers,
// relations to a pcl_compute_hausdorff-style point-to-vertex figure, and the optimizer's own error.
#include <olsa/evaluation/mesh_evaluation.h>

#include <olsa/geometry/point_triangle_distance.h>
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/surface/scan_pipeline.h>

#include <gtest/gtest.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using olsa::evaluation::evaluateMesh;
using olsa::evaluation::Evaluation;
using olsa::evaluation::Options;
using olsa::evaluation::PointToMeshDistance;
using olsa::evaluation::Triangle;
using olsa::surface::PlaneChoice;
using Points = std::vector<Eigen::Vector3d>;

/// Brute force, independent of the library's loop: re-centred on `pivot` as the library does.
double bruteForceDistance(const Eigen::Vector3d& p, const Points& v, const std::vector<Triangle>& tris,
                          const Eigen::Vector3d& pivot) {
  const Eigen::Vector3d q = p - pivot;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : tris) {
    const Eigen::Vector3d a = v[t[0]] - pivot, b = v[t[1]] - pivot, c = v[t[2]] - pivot;
    best = std::min(best, olsa::geometry::pointTriangleSquaredDistance(q.data(), a.data(), b.data(), c.data()));
  }
  return std::sqrt(best);
}

/// |p - q|^2 of the re-centred points, evaluated as the library does.
double squaredDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& pivot) {
  const Eigen::Vector3d a = p - pivot, b = q - pivot;
  const double dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

/// pcl_compute_hausdorff's one-sided figure: max over a of the distance to the nearest point of b
/// (in double precision, by brute force, re-centred on `pivot`).
double pointSetHausdorff(const Points& a, const Points& b, const Eigen::Vector3d& pivot = Eigen::Vector3d::Zero()) {
  double h = 0.0;
  for (const auto& p : a) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& q : b) best = std::min(best, squaredDistance(p, q, pivot));
    h = std::max(h, std::sqrt(best));
  }
  return h;
}

/// The same as pcl_compute_hausdorff computes it: float clouds, pcl::search::KdTree.
double pclStyleHausdorff(const Points& a, const Points& b) {
  auto cloud_b = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& q : b) cloud_b->push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())));
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud_b);
  double h = 0.0;
  pcl::Indices idx(1);
  std::vector<float> sq(1);
  for (const auto& p : a) {
    tree.nearestKSearch(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), 1, idx, sq);
    h = std::max(h, std::sqrt(static_cast<double>(sq[0])));
  }
  return h;
}

Options givenPlane(double a, double b, double c, double d) {
  Options o;
  o.plane = PlaneChoice::fromPlane(Eigen::Vector4d(a, b, c, d));
  return o;
}

// The unit square [0,1]^2 at z = 0 as two counter-clockwise triangles.
const Points kSquare{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const std::vector<Triangle> kSquareTriangles{{0, 1, 2}, {0, 2, 3}};

/// An (n+1) x (n+1) grid over [0, n]^2 with heights z(i, j), two ccw triangles per cell, except
/// the cells listed in `holes` (cell index i + n * j).
void grid(int n, Points& v, std::vector<Triangle>& t, const std::vector<int>& holes = {},
          double (*z)(int, int) = [](int, int) { return 0.0; }) {
  v.clear();
  t.clear();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.emplace_back(i, j, z(i, j));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (std::find(holes.begin(), holes.end(), i + n * j) != holes.end()) continue;
      const int a = i + (n + 1) * j, b = a + 1, c = a + n + 2, d = a + n + 1;
      t.push_back({a, b, c});
      t.push_back({a, c, d});
    }
}

// --- Hand-built cases with known answers ------------------------------------------------------------

TEST(MeshEvaluation, UnitSquareAtKnownHeights) {
  // 20 points strictly inside, at heights 0.25, 0.5, ..., 5 (exact in binary), alternating signs.
  Points points;
  for (int i = 1; i <= 20; ++i) {
    const double x = 0.03125 + 0.046875 * (i - 1), y = 0.9375 - 0.03125 * (i - 1);
    points.emplace_back(x, y, (i % 2 ? 1.0 : -1.0) * 0.25 * i);
  }
  Options o = givenPlane(0, 0, 1, 0);
  o.keep_distances = true;
  const Evaluation ev = evaluateMesh(points, kSquare, kSquareTriangles, o);
  double sum = 0, sum2 = 0;
  for (int i = 1; i <= 20; ++i) sum += 0.25 * i, sum2 += 0.0625 * i * i;
  ASSERT_EQ(ev.distances.size(), 20u);
  for (int i = 1; i <= 20; ++i) EXPECT_EQ(ev.distances[static_cast<std::size_t>(i - 1)], 0.25 * i);
  EXPECT_EQ(ev.cloud_to_mesh.max, 5.0);
  EXPECT_EQ(ev.cloud_to_mesh.p95, 4.75);  // nearest rank: the 19th of 20
  EXPECT_DOUBLE_EQ(ev.cloud_to_mesh.mean, sum / 20);
  EXPECT_DOUBLE_EQ(ev.cloud_to_mesh.rms, std::sqrt(sum2 / 20));
  // The mesh lies in the plane z = 0: vertical residuals are the heights.
  EXPECT_TRUE(ev.vertical_available);
  EXPECT_EQ(ev.covered_points, 20u);
  EXPECT_EQ(ev.uncovered_points, 0u);
  // (the frame origin is a projected centroid: heights in the frame carry its rounding)
  EXPECT_NEAR(ev.sse_vertical, sum2, 1e-12 * sum2);
  EXPECT_NEAR(ev.rms_vertical, std::sqrt(sum2 / 20), 1e-12);
  EXPECT_NEAR(ev.max_vertical, 5.0, 1e-12);
  // Validity: a clean disc.
  EXPECT_EQ(ev.validity.degenerate_triangles, 0u);
  EXPECT_EQ(ev.validity.non_manifold_edges, 0u);
  EXPECT_EQ(ev.validity.inconsistent_edges, 0u);
  EXPECT_EQ(ev.validity.boundary_edges, 4u);
  EXPECT_EQ(ev.validity.boundary_loops, 1u);
  EXPECT_EQ(ev.validity.folded_triangles, 0u);
  EXPECT_EQ(ev.validity.ccw_triangles, 2u);
  EXPECT_EQ(ev.validity.edges, 5u);
  // Mesh -> cloud: the default sample count, the hausdorff the larger maximum.
  EXPECT_EQ(ev.samples, olsa::evaluation::defaultSamples(20));
  EXPECT_EQ(ev.hausdorff, std::max(ev.cloud_to_mesh.max, ev.mesh_to_cloud.max));
  EXPECT_GE(ev.mesh_to_cloud.max, ev.mesh_to_cloud.p95);
  EXPECT_GE(ev.mesh_to_cloud.rms, ev.mesh_to_cloud.mean);
}

TEST(MeshEvaluation, PointsOutsideTheProjectionAreNotCovered) {
  const Points points{{0.5, 0.5, 1.0}, {2.0, 0.5, 0.0}, {-1.0, -1.0, 0.5}, {0.25, 0.5, -0.5}};
  Options o = givenPlane(0, 0, 1, 0);
  o.keep_distances = true;
  const Evaluation ev = evaluateMesh(points, kSquare, kSquareTriangles, o);
  EXPECT_EQ(ev.covered_points, 2u);
  EXPECT_EQ(ev.uncovered_points, 2u);
  EXPECT_EQ(ev.distances[1], 1.0);           // to the edge x = 1
  EXPECT_EQ(ev.distances[2], 1.5);           // to the corner (0, 0, 0): sqrt(1 + 1 + 0.25)
  EXPECT_NEAR(ev.sse_vertical, 1.0 + 0.25, 1e-12);  // only the covered two
  EXPECT_NEAR(ev.max_vertical, 1.0, 1e-12);
  // The opposite plane normal: the same residual magnitudes, the triangles now all clockwise.
  const Evaluation flipped = evaluateMesh(points, kSquare, kSquareTriangles, givenPlane(0, 0, -1, 0));
  EXPECT_NEAR(flipped.sse_vertical, 1.25, 1e-12);
  EXPECT_EQ(flipped.validity.cw_triangles, 2u);
  EXPECT_EQ(flipped.validity.folded_triangles, 0u);  // the majority decides
}

TEST(MeshEvaluation, NonManifoldEdge) {
  // Three triangles on the edge 0-1.
  const Points v{{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  const std::vector<Triangle> t{{0, 1, 2}, {1, 0, 3}, {1, 0, 4}};
  const Points points{{0.5, 0.25, 0.5}, {0.4, -0.5, 0.1}, {0.5, 0.1, 0.5}};
  const Evaluation ev = evaluateMesh(points, v, t, givenPlane(0, 0, 1, 0));
  EXPECT_EQ(ev.validity.non_manifold_edges, 1u);
  EXPECT_EQ(ev.validity.inconsistent_edges, 1u);  // 1 -> 0 in two triangles
  EXPECT_EQ(ev.validity.boundary_edges, 6u);
  EXPECT_EQ(ev.validity.boundary_loops, 1u);      // all boundary edges touch at vertices 0 and 1
  EXPECT_EQ(ev.validity.vertical_triangles, 1u);  // the one standing up projects onto a segment
  EXPECT_EQ(ev.validity.degenerate_triangles, 0u);
}

TEST(MeshEvaluation, FlippedTriangleIsInconsistentAndFolded) {
  // A fan of 4 triangles around the centre of the unit square; one of them reversed.
  const Points v{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.25}};
  std::vector<Triangle> t{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  const Points points{{0.5, 0.25, 0.0}, {0.75, 0.5, 0.0}, {0.5, 0.75, 0.0}, {0.25, 0.5, 0.0}};
  const Evaluation good = evaluateMesh(points, v, t, givenPlane(0, 0, 1, 0));
  EXPECT_EQ(good.validity.inconsistent_edges, 0u);
  EXPECT_EQ(good.validity.folded_triangles, 0u);
  t[2] = {2, 4, 3};
  const Evaluation ev = evaluateMesh(points, v, t, givenPlane(0, 0, 1, 0));
  EXPECT_EQ(ev.validity.inconsistent_edges, 2u);  // 2-4 and 4-3, each now used twice in one direction
  EXPECT_EQ(ev.validity.folded_triangles, 1u);
  EXPECT_EQ(ev.validity.cw_triangles, 1u);
  EXPECT_EQ(ev.validity.non_manifold_edges, 0u);
  EXPECT_EQ(ev.validity.boundary_edges, 4u);
  // Coverage and residuals do not depend on the orientation.
  EXPECT_EQ(ev.covered_points, 4u);
  EXPECT_DOUBLE_EQ(ev.sse_vertical, good.sse_vertical);
}

TEST(MeshEvaluation, HoleGivesTwoBoundaryLoops) {
  Points v;
  std::vector<Triangle> t;
  grid(3, v, t, {4});  // 3 x 3 cells without the centre one
  const Points points{{1.5, 1.5, 0.0}, {0.5, 0.5, 0.5}, {2.5, 1.5, -0.25}};
  Options o = givenPlane(0, 0, 1, 0);
  o.keep_distances = true;
  const Evaluation ev = evaluateMesh(points, v, t, o);
  EXPECT_EQ(ev.triangles, 16u);
  EXPECT_EQ(ev.validity.boundary_loops, 2u);
  EXPECT_EQ(ev.validity.boundary_edges, 16u);
  EXPECT_EQ(ev.validity.non_manifold_edges, 0u);
  EXPECT_EQ(ev.validity.inconsistent_edges, 0u);
  EXPECT_EQ(ev.uncovered_points, 1u);  // the one over the hole
  EXPECT_EQ(ev.covered_points, 2u);
  EXPECT_EQ(ev.distances[0], 0.5);     // to the hole's rim
  EXPECT_NEAR(ev.sse_vertical, 0.25 + 0.0625, 1e-12);
}

TEST(MeshEvaluation, DegenerateTriangles) {
  Points v = kSquare;
  v.emplace_back(0.5, 0.0, 0.0);  // 4: on the edge 0-1
  v.emplace_back(1.0, 0.0, 0.0);  // 5: the same position as vertex 1
  std::vector<Triangle> t = kSquareTriangles;
  t.push_back({0, 0, 2});  // repeated vertex
  t.push_back({0, 4, 1});  // collinear
  t.push_back({1, 5, 2});  // two vertices at the same position
  const Points points{{0.25, 0.75, 0.5}, {0.5, 0.75, 0.25}, {0.25, 0.5, -0.25}};
  const Evaluation ev = evaluateMesh(points, v, t, givenPlane(0, 0, 1, 0));
  EXPECT_EQ(ev.validity.degenerate_triangles, 3u);
  EXPECT_EQ(ev.validity.repeated_vertex_triangles, 1u);
  EXPECT_EQ(ev.cloud_to_mesh.max, 0.5);
  EXPECT_EQ(ev.covered_points, 3u);
  // With one point: the distances, but no frame for the vertical statistics (even with a plane).
  const Evaluation one = evaluateMesh({points[0]}, v, t, givenPlane(0, 0, 1, 0));
  EXPECT_FALSE(one.vertical_available);
  EXPECT_EQ(one.cloud_to_mesh.max, 0.5);
}

TEST(MeshEvaluation, Errors) {
  EXPECT_THROW(evaluateMesh({}, kSquare, kSquareTriangles), std::invalid_argument);
  EXPECT_THROW(evaluateMesh({{0, 0, 0}}, kSquare, {}), std::invalid_argument);
  EXPECT_THROW(evaluateMesh({{0, 0, 0}}, kSquare, {{0, 1, 4}}), std::invalid_argument);
  EXPECT_THROW(evaluateMesh({{0, 0, 0}}, kSquare, {{0, -1, 2}}), std::invalid_argument);
  EXPECT_THROW(evaluateMesh({{0, 0, std::nan("")}}, kSquare, kSquareTriangles), std::invalid_argument);
  Points bad = kSquare;
  bad[2].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(evaluateMesh({{0, 0, 0}}, bad, kSquareTriangles), std::invalid_argument);
  EXPECT_THROW(evaluateMesh({{0, 0, 0}}, kSquare, kSquareTriangles, givenPlane(0, 0, 0, 1)), std::invalid_argument);
  Options o;
  o.samples = -2;
  EXPECT_THROW(evaluateMesh({{0, 0, 0}}, kSquare, kSquareTriangles, o), std::invalid_argument);
  // Fewer than 3 points: distances, but no frame for the vertical statistics.
  const Evaluation ev = evaluateMesh({{0.5, 0.5, 2.0}}, kSquare, kSquareTriangles);
  EXPECT_EQ(ev.cloud_to_mesh.max, 2.0);
  EXPECT_FALSE(ev.vertical_available);
  EXPECT_EQ(ev.uncovered_points, 1u);
}

TEST(MeshEvaluation, PolygonMeshInput) {
  const pcl::PolygonMesh mesh = olsa::io::makeMesh(kSquare, kSquareTriangles);
  const Evaluation ev = evaluateMesh({{0.5, 0.25, 0.5}, {0.2, 0.3, 0.1}, {0.9, 0.7, 0.2}}, mesh);
  EXPECT_EQ(ev.triangles, 2u);
  EXPECT_EQ(ev.cloud_to_mesh.max, 0.5);
  pcl::PolygonMesh quad = mesh;
  quad.polygons.resize(1);
  quad.polygons[0].vertices = {0, 1, 2, 3};
  EXPECT_THROW(evaluateMesh({{0, 0, 0}}, quad), std::invalid_argument);
}

// --- The kd-tree search equals brute force ---------------------------------------------------------

TEST(PointToMeshDistance, RandomTriangleSoupEqualsBruteForce) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double offset : {0.0, 5e6}) {
    const Eigen::Vector3d shift(offset, -0.5 * offset, 0.1 * offset);
    Points v;
    std::vector<Triangle> t;
    for (int i = 0; i < 400; ++i) {
      // Mostly small triangles, some slivers, a few huge ones.
      const double size = i % 97 == 0 ? 3.0 : (i % 5 == 0 ? 0.2 : 0.03);
      const Eigen::Vector3d c(u(rng), u(rng), u(rng));
      const auto base = static_cast<std::int32_t>(v.size());
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d q = c + size * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        if (i % 13 == 0 && k == 2) q = 0.5 * (v[base] + v[base + 1]) + Eigen::Vector3d(0, 0, 1e-10);
        v.push_back(q + shift);
      }
      t.push_back({base, base + 1, base + 2});
    }
    const PointToMeshDistance index(v, t, shift);
    EXPECT_GT(index.indexSamples(), t.size());  // the huge triangles are cut into pieces
    for (int i = 0; i < 4000; ++i) {
      const double spread = i % 10 == 0 ? 6.0 : 1.4;
      const Eigen::Vector3d p =
          shift + Eigen::Vector3d::Constant(0.5) + spread * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      std::int32_t which = -1;
      const double fast = index.squaredDistance(p, &which);
      ASSERT_EQ(fast, index.squaredDistanceBruteForce(p)) << "point " << i << " offset " << offset;
      ASSERT_EQ(std::sqrt(fast), bruteForceDistance(p, v, t, shift));
      ASSERT_GE(which, 0);
    }
  }
}

TEST(PointToMeshDistance, ReconstructedBunnyEqualsBruteForce) {
  Points scan;
  std::string error;
  ASSERT_TRUE(olsa::io::loadPoints(std::string(OLSA_SHARE_DIR) + "/bun045.ply", scan, nullptr, &error)) << error;
  Points sub;
  for (std::size_t i = 0; i < scan.size(); i += 10) sub.push_back(scan[i]);
  olsa::annealing::Options ao;
  ao.vertices = 120;
  ao.iterations = 4000;
  olsa::surface::ReconstructOptions one_field;
  one_field.annealing = ao;
  const auto reconstruction = olsa::surface::reconstruct(sub, one_field);
  const auto& r = reconstruction.finest();
  ASSERT_EQ(r.vertices.size(), 120u);

  Options o;
  o.keep_distances = true;
  o.samples = 2000;
  o.plane = PlaneChoice::fromPlane(r.shells[0].plane);  // the full scan's own least-squares plane differs
  const Evaluation ev = evaluateMesh(scan, r.vertices, r.triangles, o);
  ASSERT_EQ(ev.distances.size(), scan.size());
  EXPECT_TRUE(ev.pivot == scan.front());
  double max = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double d = bruteForceDistance(scan[i], r.vertices, r.triangles, ev.pivot);
    ASSERT_EQ(ev.distances[i], d) << "point " << i;
    max = std::max(max, d);
  }
  EXPECT_EQ(ev.cloud_to_mesh.max, max);
  // The mesh is a valid height field over the plane it was optimized for.
  EXPECT_EQ(ev.validity.degenerate_triangles, 0u);
  EXPECT_EQ(ev.validity.non_manifold_edges, 0u);
  EXPECT_EQ(ev.validity.inconsistent_edges, 0u);
  EXPECT_EQ(ev.validity.boundary_loops, 1u);
  EXPECT_EQ(ev.validity.folded_triangles, 0u);
  EXPECT_EQ(ev.validity.cw_triangles, 0u);
  EXPECT_EQ(ev.validity.unreferenced_vertices, 0u);
  // A triangulated disc: V - E + F = 1.
  EXPECT_EQ(static_cast<long>(ev.vertices) - static_cast<long>(ev.validity.edges) + static_cast<long>(ev.triangles), 1);
  EXPECT_LE(ev.cloud_to_mesh.max, ev.hausdorff);
  // The 3D distance never exceeds the vertical residual of the same point.
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!std::isnan(ev.vertical_residuals[i])) {
      ASSERT_LE(ev.distances[i], std::fabs(ev.vertical_residuals[i]) * (1 + 1e-9) + 1e-15);
    }
  }
  // Every figure (both searches, the vertical residuals, the mesh -> cloud samples) equals the
  // brute-force reference bit for bit.
  Points some;
  for (std::size_t i = 0; i < scan.size(); i += 5) some.push_back(scan[i]);
  o.brute_force = false;
  const Evaluation fast = evaluateMesh(some, r.vertices, r.triangles, o);
  o.brute_force = true;
  const Evaluation slow = evaluateMesh(some, r.vertices, r.triangles, o);
  EXPECT_EQ(fast.distances, slow.distances);
  ASSERT_EQ(fast.vertical_residuals.size(), slow.vertical_residuals.size());
  for (std::size_t i = 0; i < some.size(); ++i) {
    const double a = fast.vertical_residuals[i], b = slow.vertical_residuals[i];
    ASSERT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << "point " << i << ": " << a << " vs " << b;
  }
  EXPECT_EQ(fast.covered_points, slow.covered_points);
  EXPECT_EQ(fast.sse_vertical, slow.sse_vertical);
  EXPECT_EQ(fast.mesh_to_cloud.rms, slow.mesh_to_cloud.rms);
  EXPECT_EQ(fast.mesh_to_cloud.max, slow.mesh_to_cloud.max);
  EXPECT_EQ(fast.hausdorff, slow.hausdorff);
}

// --- The optimizer's own error -------------------------------------------------------------------

TEST(MeshEvaluation, VerticalStatisticsAreTheOptimizersError) {
  Points scan;
  ASSERT_TRUE(olsa::io::loadPoints(std::string(OLSA_SHARE_DIR) + "/bun045.ply", scan));
  Points sub;
  for (std::size_t i = 0; i < scan.size(); i += 8) sub.push_back(scan[i]);
  olsa::annealing::Options ao;
  ao.vertices = 80;
  ao.iterations = 3000;
  ao.domain = olsa::annealing::DomainMode::Hull;  // every point under the mesh, as the optimizer counts it
  olsa::surface::ReconstructOptions one_field;
  one_field.annealing = ao;
  one_field.plane = olsa::geometry::PlaneChoice::leastSquares();
  const auto reconstruction = olsa::surface::reconstruct(sub, one_field);
  const auto& r = reconstruction.finest();
  const auto& st = r.shells[0].stats;
  Options o;
  o.samples = 0;
  const Evaluation ev = evaluateMesh(sub, r.vertices, r.triangles, o);  // least-squares plane, as olsa_reconstruct
  EXPECT_EQ(ev.covered_points, sub.size());
  EXPECT_EQ(ev.uncovered_points, 0u);
  EXPECT_NEAR(ev.sse_vertical, st.final_error, 1e-9 * st.final_error);
  EXPECT_NEAR(ev.rms_vertical, st.final_rms, 1e-9 * st.final_rms);
  EXPECT_NEAR(ev.max_vertical, st.final_max, 1e-9 * st.final_max);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(ev.plane[k], r.shells[0].plane[k], 1e-12);
  // The given plane (the one the optimizer reports) measures the same vertical residuals.
  Options g = o;
  g.plane = PlaneChoice::fromPlane(r.shells[0].plane);
  const Evaluation eg = evaluateMesh(sub, r.vertices, r.triangles, g);
  EXPECT_EQ(eg.covered_points, sub.size());
  EXPECT_NEAR(eg.sse_vertical, st.final_error, 1e-9 * st.final_error);
  // The true 3D distance is at most the vertical one, point by point, hence in RMS and max.
  EXPECT_LE(ev.cloud_to_mesh.rms, ev.rms_vertical * (1 + 1e-12));
  EXPECT_LE(ev.cloud_to_mesh.max, ev.max_vertical * (1 + 1e-12));
  // The mesh written as float32 (as olsa_reconstruct does for the bunny): hull points stay covered.
  const pcl::PolygonMesh float32 = olsa::io::makeMesh(r.vertices, r.triangles, false);
  const Evaluation ef = evaluateMesh(sub, float32, o);
  EXPECT_EQ(ef.covered_points, sub.size());
  EXPECT_NEAR(ef.rms_vertical, st.final_rms, 1e-3 * st.final_rms);
}

// --- Relations to pcl_compute_hausdorff (point-to-vertex) ------------------------------------------

TEST(MeshEvaluation, AgreesWithPointToVertexHausdorff) {
  // A wavy grid mesh and a cloud of points around it.
  Points v;
  std::vector<Triangle> t;
  grid(12, v, t, {}, [](int i, int j) { return 0.3 * std::sin(0.7 * i) * std::cos(0.5 * j); });
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.5, 12.5), h(-0.4, 0.4);
  Points cloud;
  for (int i = 0; i < 3000; ++i) cloud.emplace_back(u(rng), u(rng), h(rng));
  Options o;
  o.samples = 0;  // mesh -> cloud at the vertices only: exactly pcl_compute_hausdorff's B -> A
  o.keep_distances = true;
  const Evaluation ev = evaluateMesh(cloud, v, t, o);
  const double cloud_to_vertices = pointSetHausdorff(cloud, v, ev.pivot);
  const double vertices_to_cloud = pointSetHausdorff(v, cloud, ev.pivot);
  // A vertex is a point of the mesh: point -> mesh <= point -> nearest vertex, for every point.
  EXPECT_LE(ev.cloud_to_mesh.max, cloud_to_vertices);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& q : v) nearest = std::min(nearest, squaredDistance(cloud[i], q, ev.pivot));
    ASSERT_LE(ev.distances[i], std::sqrt(nearest));
  }
  // With no area samples the mesh -> cloud maximum is the vertex -> cloud Hausdorff, exactly.
  EXPECT_EQ(ev.mesh_to_cloud.max, vertices_to_cloud);
  EXPECT_LE(ev.hausdorff, std::max(cloud_to_vertices, vertices_to_cloud));
  // ... and pcl_compute_hausdorff's float computation agrees to float precision.
  EXPECT_NEAR(pclStyleHausdorff(v, cloud), vertices_to_cloud, 1e-5);
  EXPECT_NEAR(pclStyleHausdorff(cloud, v), cloud_to_vertices, 1e-5);
  // Area samples can only add distances: the maximum grows (or stays).
  o.samples = 20000;
  const Evaluation sampled = evaluateMesh(cloud, v, t, o);
  EXPECT_GE(sampled.mesh_to_cloud.max, vertices_to_cloud);
  EXPECT_EQ(sampled.cloud_to_mesh.max, ev.cloud_to_mesh.max);
}

TEST(MeshEvaluation, OwnTriangulationAtItsVerticesIsDistanceZero) {
  // The cloud is the vertex set: both point-set Hausdorff figures are 0, and so is cloud -> mesh;
  // corner points beyond the mesh are at their nearest vertex's distance in both measures.
  Points v;
  std::vector<Triangle> t;
  grid(6, v, t, {}, [](int i, int j) { return 0.125 * ((i * j) % 3); });
  Options o;
  o.samples = 0;
  const Evaluation ev = evaluateMesh(v, v, t, o);
  EXPECT_EQ(ev.cloud_to_mesh.max, 0.0);
  EXPECT_EQ(ev.mesh_to_cloud.max, 0.0);
  EXPECT_EQ(ev.hausdorff, 0.0);
  EXPECT_EQ(pointSetHausdorff(v, v), 0.0);
  Points cloud = v;
  cloud.emplace_back(-1.0, -1.0, -0.5);  // beyond the corner (0, 0, 0): its Voronoi region
  cloud.emplace_back(8.0, 7.0, 0.0);     // beyond the corner (6, 6, 0)
  const Evaluation corner = evaluateMesh(cloud, v, t, o);
  EXPECT_EQ(corner.cloud_to_mesh.max, pointSetHausdorff(cloud, v));
  EXPECT_EQ(corner.cloud_to_mesh.max, std::sqrt(5.0));
  EXPECT_EQ(corner.mesh_to_cloud.max, 0.0);
  EXPECT_EQ(corner.hausdorff, std::max(pointSetHausdorff(cloud, v), pointSetHausdorff(v, cloud)));
}

TEST(MeshEvaluation, SamplingIsDeterministic) {
  Points v;
  std::vector<Triangle> t;
  grid(4, v, t);
  const Points cloud{{0.5, 0.5, 0.1}, {3.5, 2.5, -0.2}, {1.5, 3.5, 0.3}};
  Options o;
  o.samples = 5000;
  const Evaluation a = evaluateMesh(cloud, v, t, o);
  const Evaluation b = evaluateMesh(cloud, v, t, o);
  EXPECT_EQ(a.mesh_to_cloud.rms, b.mesh_to_cloud.rms);
  EXPECT_EQ(a.samples, 5000);
  o.seed = 2;
  const Evaluation c = evaluateMesh(cloud, v, t, o);
  EXPECT_NE(a.mesh_to_cloud.rms, c.mesh_to_cloud.rms);
  EXPECT_NEAR(a.mesh_to_cloud.rms, c.mesh_to_cloud.rms, 0.05 * a.mesh_to_cloud.rms);
}

TEST(MeshEvaluation, WithoutVerticalResidualsTheDistancesAreTheSame) {
  Points v;
  std::vector<Triangle> t;
  grid(4, v, t, {5}, [](int i, int j) { return 0.1 * i * j; });
  const Points cloud{{0.5, 0.5, 0.1}, {3.5, 2.5, -0.2}, {1.5, 3.5, 0.3}, {2.2, 1.1, 0.4}};
  Options o;
  o.samples = 3000;
  const Evaluation full = evaluateMesh(cloud, v, t, o);
  o.vertical = false;
  const Evaluation bare = evaluateMesh(cloud, v, t, o);
  EXPECT_TRUE(full.vertical_available);
  EXPECT_FALSE(bare.vertical_available);
  EXPECT_EQ(bare.covered_points, 0u);
  EXPECT_EQ(bare.uncovered_points, cloud.size());
  EXPECT_EQ(bare.cloud_to_mesh.rms, full.cloud_to_mesh.rms);
  EXPECT_EQ(bare.cloud_to_mesh.max, full.cloud_to_mesh.max);
  EXPECT_EQ(bare.mesh_to_cloud.rms, full.mesh_to_cloud.rms);
  EXPECT_EQ(bare.mesh_to_cloud.p95, full.mesh_to_cloud.p95);
  EXPECT_EQ(bare.hausdorff, full.hausdorff);
  EXPECT_EQ(bare.two_sided_rms, full.two_sided_rms);
  EXPECT_EQ(bare.median_spacing, full.median_spacing);
  EXPECT_EQ(bare.validity.boundary_edges, full.validity.boundary_edges);
}

}  // namespace

namespace {

/// The unit octahedron, outward (counter-clockwise seen from outside), and points on its faces
/// with their outward normals.
struct Octahedron {
  Points vertices{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Triangle> triangles{{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  Points points, normals;
  Octahedron() {
    for (const auto& t : triangles) {
      const Eigen::Vector3d a = vertices[t[0]], b = vertices[t[1]], c = vertices[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      for (const auto& w : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(4, 1, 1), Eigen::Vector3d(1, 4, 1), Eigen::Vector3d(1, 1, 4)}) {
        points.push_back((w.x() * a + w.y() * b + w.z() * c) / w.sum());
        normals.push_back(n);
      }
    }
  }
};

}  // namespace

TEST(MeshEvaluation, NormalAgreementIsTheAreaShareFacingLikeThePointNormals) {
  Octahedron o;
  Options options;
  options.point_normals = &o.normals;
  const Evaluation outward = evaluateMesh(o.points, o.vertices, o.triangles, options);
  EXPECT_DOUBLE_EQ(outward.normal_agreement, 1.0);
  // Turned inside out as a whole: still consistent and closed, but facing against the data.
  std::vector<Triangle> inside = o.triangles;
  for (auto& t : inside) std::swap(t[1], t[2]);
  const Evaluation inverted = evaluateMesh(o.points, o.vertices, inside, options);
  EXPECT_EQ(inverted.validity.inconsistent_edges, 0u);
  EXPECT_EQ(inverted.validity.boundary_edges, 0u);
  EXPECT_DOUBLE_EQ(inverted.normal_agreement, 0.0);
  // Two of eight equal faces reversed: a quarter of the area, within the sampling's spread.
  std::vector<Triangle> two = o.triangles;
  std::swap(two[0][1], two[0][2]);
  std::swap(two[5][1], two[5][2]);
  options.samples = 20000;
  const Evaluation partly = evaluateMesh(o.points, o.vertices, two, options);
  EXPECT_NEAR(partly.normal_agreement, 0.75, 0.02);
  // Without normals (or with a mismatched count) there is no figure.
  EXPECT_EQ(evaluateMesh(o.points, o.vertices, o.triangles).normal_agreement, -1.0);
  Points short_normals(o.normals.begin(), o.normals.end() - 1);
  options.point_normals = &short_normals;
  EXPECT_EQ(evaluateMesh(o.points, o.vertices, o.triangles, options).normal_agreement, -1.0);
}

TEST(MeshEvaluation, StitchedSphereFacesOutwardLikeItsRadialNormals) {
  // The whole pipeline on a closed surface whose outward normals are known: automatic cuts,
  // optimized shells, stitching. Closed and consistent is not enough; the area must face out.
  Points points;
  std::string error;
  ASSERT_TRUE(olsa::io::loadPoints(std::string(OLSA_TEST_DATA_DIR) + "/sphere_3000.xyz", points, nullptr, &error)) << error;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  Points normals;
  for (const auto& p : points) normals.push_back((p - centre).normalized());
  olsa::surface::ReconstructOptions scan;
  scan.split = olsa::surface::Split::HalfSpaces;
  scan.annealing.vertices = 2000;
  scan.annealing.iterations = 20000;
  scan.threads = 2;
  const olsa::surface::Reconstruction r = olsa::surface::reconstruct(points, scan);
  ASSERT_EQ(r.finest().stitch.boundary_edges, 0u);
  Options options;
  options.point_normals = &normals;
  const Evaluation ev = evaluateMesh(points, r.finest().vertices, r.finest().triangles, options);
  EXPECT_EQ(ev.validity.inconsistent_edges, 0u);
  EXPECT_GT(ev.normal_agreement, 0.9);  // measured 0.96: the fill triangles along the seams are the rest
}
