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

}  // namespace olsa::geometry
