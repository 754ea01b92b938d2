#pragma once
// Principal component analysis of a 3D scatter with one deterministic sign rule, shared by the
// least-squares plane, the frames of automatic cutting and surface patches, and point normals.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace olsa::geometry {

/// v or -v, whichever has a positive largest-magnitude component (the first one on ties).
Eigen::Vector3d withCanonicalSign(const Eigen::Vector3d& v);

/// The eigen decomposition of a symmetric 3x3 scatter (or covariance) matrix.
struct PrincipalAxes {
  Eigen::Vector3d spreads = Eigen::Vector3d::Zero();  ///< eigenvalues, increasing
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); ///< column k: unit eigenvector of spreads[k], canonical sign
  bool valid = false;                                 ///< the solver converged
  /// Direction of least spread: a plane's normal.
  Eigen::Vector3d normal() const { return axes.col(0); }
};
PrincipalAxes principalAxes(const Eigen::Matrix3d& scatter);

/// The principal frame of points[indices] about their plain mean: columns e1, e2, e3 by decreasing
/// spread, each with the canonical sign.
Eigen::Matrix3d principalFrame(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices);

/// The largest distance of a point from the principal line of `points` (through their mean along
/// the axis of largest spread) relative to their extent along that line; 0 for points on one
/// line, and for fewer than 2 distinct points.
double lineWidthRatio(const std::vector<Eigen::Vector3d>& points);

/// The width ratio at or below which points are taken to span a line, not a surface: float32
/// coordinates of points on a line lie about 1e-7 of their magnitude off it (half a float32 unit),
/// so this holds lines stored in float32 with coordinates up to about 40 times their length.
inline constexpr double kLineWidthRatio = 1e-5;

/// Whether `points` span a line only, up to rounding: lineWidthRatio at most kLineWidthRatio.
inline bool spanLineOnly(const std::vector<Eigen::Vector3d>& points) { return lineWidthRatio(points) <= kLineWidthRatio; }

}  // namespace olsa::geometry
