#pragma once
// The scales of a point cloud that distances are quoted against, and the two-sided RMS.
//
//  * bounding-box diagonal: of the points re-centred on the first one, in double precision;
//  * median spacing: every point's exact (double) distance to its nearest other point, the lower
//    median (the ceil(n/2)-th smallest). Candidates come from a FLANN kd-tree (io::KdTree, float32
//    offsets from the first point): the 3 nearest, then, unless the farthest of them is clearly
//    beyond the best exact distance, every point within that distance plus slack; the result is
//    therefore the brute-force one. An exact duplicate is at distance 0.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace olsa::evaluation {

/// The distinct positions of a cloud, in the order they first occur. Exact copies are common
/// (merged returns, repeated scans) and make a kd-tree degenerate: a query among k copies of one
/// position costs k, so every nearest-point search runs on the distinct positions.
struct DistinctPoints {
  std::vector<Eigen::Vector3d> points;  ///< each position once, in first-occurrence order
  std::vector<std::size_t> first;       ///< per distinct position, the index of its first occurrence
  std::vector<std::size_t> of;          ///< per input point, its distinct position
  std::vector<std::size_t> count;       ///< per distinct position, how many input points have it
};
DistinctPoints distinctPoints(const std::vector<Eigen::Vector3d>& points);

/// The length of the diagonal of the points' axis-aligned bounding box; 0 for no points.
double boundingBoxDiagonal(const std::vector<Eigen::Vector3d>& points);

/// Each point's distance to its nearest other point (exact, see above), in the points' order;
/// empty for fewer than 2 points. `brute_force`: a loop over every pair (reference for tests).
std::vector<double> nearestNeighbourDistances(const std::vector<Eigen::Vector3d>& points, bool brute_force = false);

/// The lower median of nearestNeighbourDistances; 0 for fewer than 2 points.
double medianSpacing(const std::vector<Eigen::Vector3d>& points, bool brute_force = false);

/// sqrt((cloud_to_mesh_rms^2 + mesh_to_cloud_rms^2) / 2): one figure for both directions.
double twoSidedRms(double cloud_to_mesh_rms, double mesh_to_cloud_rms);

/// 100 * distance / diagonal; NaN when the diagonal is 0 (a single point).
double percentOfDiagonal(double distance, double diagonal);

}  // namespace olsa::evaluation
