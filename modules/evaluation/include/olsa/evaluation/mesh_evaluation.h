#pragma once
// How good is a mesh for a point cloud? Distances both ways, the optimizer's own vertical error,
// and the validity of the triangulation.
//
//  * cloud -> mesh: for every point, the exact 3D distance to the closest point of the (closed)
//    triangles, geometry::closestPointOnTriangle in double precision. Candidate triangles come
//    from a FLANN kd-tree (pcl::KdTreeFLANN) over the centroids of triangle pieces: each triangle
//    is cut into m x m congruent sub-triangles (m = 1 for all but the larger ones) so that every
//    piece S lies in the ball of radius R_S <= h around its centroid c_S, h being about the median
//    triangle radius. If q* is the closest point of the closest triangle and lies in piece S, then
//    |p - c_S| <= d* + R_S. A query takes the nearest pieces for a first bound `best`, then every
//    piece within best + h (plus a margin covering the float32 tree), skipping pieces with
//    |p - c_S| - R_S > best; the minimum is therefore exactly the brute-force minimum over all
//    triangles, and a huge triangle costs a few more tree entries instead of widening every search.
//  * mesh -> cloud: the mesh vertices plus `samples` points drawn uniformly by area (a fixed-seed
//    generator), each with its exact distance to the nearest cloud point (kd-tree on the cloud,
//    nearest neighbour confirmed in double precision by a radius search around it).
//  * vertical residuals in the projection frame (the optimizer's error E): the plane is the given
//    one or the cloud's least-squares plane, with the same pivot, frame and conventions as
//    olsa_reconstruct (geometry::projectHeightField). A point is covered when its site lies in a
//    projected triangle (exact orient2d tests), or within a tolerance of one (1e-9 of the projected
//    mesh's extent plus Options::vertex_precision: float32 vertices move hull edges by rounding,
//    and the points on the hull must stay covered); where several projected
//    triangles cover a site (folds, overlaps), the residual of smallest magnitude counts.
//  * both directions in one figure: two_sided_rms = sqrt((cloud->mesh RMS^2 + mesh->cloud RMS^2) / 2),
//    and the cloud's scales they are quoted against: its bounding-box diagonal and its median
//    nearest-neighbour spacing (cloud_scale.h);
//  * orientation against the data (when the points carry oriented normals): at each area sample,
//    the sign of the triangle's normal against the nearest point's normal;
//  * validity: degenerate triangles (a repeated vertex, or three exactly collinear vertices:
//    exact orient2d on the three coordinate planes); the edge counts of mesh::edgeStatistics, the
//    ones the reconstruct report gives too (a triangle with a repeated vertex has no edges):
//    non-manifold edges (> 2 triangles), inconsistently oriented edges (used twice in one
//    direction), boundary edges (in one triangle), boundary loops (connected components of the
//    boundary edges); folded triangles (projected orientation against the majority; olsa meshes
//    are counter-clockwise seen from +n).
//
// Precision: all coordinates are re-centred on the first cloud point (the projection's pivot) in
// double precision before anything else, so UTM-sized coordinates keep their digits.

#include <olsa/evaluation/cloud_scale.h>
#include <olsa/geometry/projection.h>

#include <pcl/PolygonMesh.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace olsa::evaluation {

using Triangle = std::array<std::int32_t, 3>;

/// Exact point-to-mesh distance with a kd-tree over triangle pieces (see above). The mesh is
/// copied, re-centred on `pivot`; queries are const and thread-safe.
class PointToMeshDistance {
 public:
  /// Throws std::invalid_argument for no triangles, an index out of range or a non-finite vertex.
  PointToMeshDistance(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles,
                      const Eigen::Vector3d& pivot = Eigen::Vector3d::Zero());
  ~PointToMeshDistance();
  PointToMeshDistance(const PointToMeshDistance&) = delete;
  PointToMeshDistance& operator=(const PointToMeshDistance&) = delete;

  /// Squared distance from the world point p (finite) to the mesh; `triangle` gets a closest one.
  double squaredDistance(const Eigen::Vector3d& p, std::int32_t* triangle = nullptr) const;
  /// The same by a loop over every triangle (reference for tests).
  double squaredDistanceBruteForce(const Eigen::Vector3d& p, std::int32_t* triangle = nullptr) const;
  /// Entries of the kd-tree (pieces of triangles, see above).
  std::size_t indexSamples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct Options {
  /// The projection frame; automatic: as olsa_reconstruct chooses it (segmentation::chooseProjectionPlane).
  geometry::PlaneChoice plane = geometry::PlaneChoice::automatic();
  std::int64_t samples = -1;      ///< area samples for mesh -> cloud; -1: defaultSamples(points)
  std::uint64_t seed = 1;         ///< seed of the area sampling
  bool keep_distances = false;    ///< fill Evaluation::distances and Evaluation::vertical_residuals
  /// false: no vertical residuals nor projected orientation (Evaluation::vertical_available false,
  /// the fold counts 0), for callers that want the 3D distances only.
  bool vertical = true;
  /// Reference mode for tests: loops over every triangle (and every cloud point) instead of the
  /// kd-trees. The results are identical; only the time differs.
  bool brute_force = false;
  /// Oriented normals of the points (one per point, zero = unknown), or null: the mesh's
  /// orientation is then checked against them (Evaluation::normal_agreement).
  const std::vector<Eigen::Vector3d>* point_normals = nullptr;
  /// Absolute uncertainty of the vertex coordinates (e.g. float32 rounding), added to the coverage
  /// tolerance (1e-9 of the projected mesh's extent). The PolygonMesh overload sets it for float32
  /// coordinates when it is 0: 2^-23 times the largest coordinate magnitude.
  double vertex_precision = 0.0;
};

/// Area samples used when Options::samples is -1: one per cloud point, at least 10000.
std::int64_t defaultSamples(std::size_t points);

struct DistanceStatistics {
  std::size_t count = 0;
  double rms = 0.0;
  double mean = 0.0;
  double max = 0.0;
  double p95 = 0.0;  ///< nearest rank: the ceil(0.95 count)-th smallest
};

struct Validity {
  std::size_t degenerate_triangles = 0;   ///< repeated vertex or zero area (exactly collinear)
  std::size_t repeated_vertex_triangles = 0;
  std::size_t edges = 0;                  ///< distinct undirected edges (triangles without a repeated vertex)
  std::size_t non_manifold_edges = 0;     ///< in more than 2 triangles
  std::size_t inconsistent_edges = 0;     ///< used twice or more in one direction
  std::size_t boundary_edges = 0;         ///< in exactly one triangle
  std::size_t boundary_loops = 0;         ///< connected components of the boundary edges
  std::size_t unreferenced_vertices = 0;  ///< in no triangle
  // Projected orientation (needs the projection frame).
  std::size_t ccw_triangles = 0;          ///< counter-clockwise seen from +n
  std::size_t cw_triangles = 0;
  std::size_t vertical_triangles = 0;     ///< projected onto a segment or a point (not repeated-vertex)
  std::size_t folded_triangles = 0;       ///< the minority orientation (cw on a tie)
};

struct Evaluation {
  std::size_t points = 0;
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::int64_t samples = 0;  ///< area samples actually drawn (mesh -> cloud also uses the vertices)

  DistanceStatistics cloud_to_mesh;  ///< over the points
  DistanceStatistics mesh_to_cloud;  ///< rms, mean, p95 over the area samples (the vertices if none); max also over the vertices
  double hausdorff = 0.0;            ///< max(cloud_to_mesh.max, mesh_to_cloud.max)
  double two_sided_rms = 0.0;        ///< twoSidedRms(cloud_to_mesh.rms, mesh_to_cloud.rms)
  double diagonal = 0.0;             ///< the cloud's bounding-box diagonal
  double median_spacing = 0.0;       ///< the cloud's median nearest-neighbour spacing (0: one point)
  /// With Options::point_normals: the share of the area samples whose triangle faces the same
  /// side as the normal of the nearest cloud point (its normal . triangle normal > 0), i.e. the
  /// share of the mesh's area oriented like the data; -1 without normals or samples. A closed
  /// model with shells turned inside out scores well below 1 however consistent its edges are.
  double normal_agreement = -1.0;

  bool vertical_available = false;  ///< false when the cloud cannot define a frame (< 3 points, ...)
  std::size_t covered_points = 0;
  std::size_t uncovered_points = 0;
  double sse_vertical = 0.0;  ///< sum of squared vertical residuals over the covered points
  double rms_vertical = 0.0;
  double max_vertical = 0.0;
  double mean_vertical = 0.0;  ///< mean |residual|
  geometry::ProjectionFrame frame;   ///< world frame (origin = pivot + local origin)
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  ///< a, b, c, d with unit normal n
  std::string plane_name;            ///< how it was chosen: "given", "least-squares", "automatic: z axis", ...
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();   ///< re-centring offset (the first cloud point)

  Validity validity;
  std::size_t index_samples = 0;  ///< kd-tree entries: triangle pieces (see PointToMeshDistance)

  std::vector<double> distances;           ///< per point cloud -> mesh distance, if Options::keep_distances
  std::vector<double> vertical_residuals;  ///< per point height - mesh height (NaN: not covered), same

  double index_seconds = 0.0;
  double cloud_to_mesh_seconds = 0.0;
  double mesh_to_cloud_seconds = 0.0;
  double spacing_seconds = 0.0;
  double vertical_seconds = 0.0;
  double validity_seconds = 0.0;
};

/// Statistics of a set of non-negative distances (rms, mean, max, nearest-rank p95).
DistanceStatistics distanceStatistics(std::vector<double> distances);

/// Topological checks (no frame): everything but the projected orientation counts.
Validity checkTopology(std::size_t vertex_count, const std::vector<Triangle>& triangles,
                       const std::vector<Eigen::Vector3d>& vertices);

/// Evaluates the mesh against the cloud. Throws std::invalid_argument (message starting "olsa:")
/// for an empty cloud, non-finite points, no triangles, an index out of range, a non-finite vertex,
/// or a given plane that is invalid.
Evaluation evaluateMesh(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& vertices,
                        const std::vector<Triangle>& triangles, const Options& options = {});

/// Same for a pcl::PolygonMesh (float32 or float64 x, y, z); every polygon must be a triangle.
Evaluation evaluateMesh(const std::vector<Eigen::Vector3d>& points, const pcl::PolygonMesh& mesh,
                        const Options& options = {});

}  // namespace olsa::evaluation
