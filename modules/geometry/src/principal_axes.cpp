#include <olsa/geometry/principal_axes.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace olsa::geometry {

Eigen::Vector3d withCanonicalSign(const Eigen::Vector3d& v) {
  int big = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[big])) big = i;
  return v[big] < 0.0 ? Eigen::Vector3d(-v) : v;
}

PrincipalAxes principalAxes(const Eigen::Matrix3d& scatter) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  PrincipalAxes out;
  out.valid = eig.info() == Eigen::Success;
  out.spreads = eig.eigenvalues();
  for (int k = 0; k < 3; ++k) out.axes.col(k) = withCanonicalSign(eig.eigenvectors().col(k));
  return out;
}

Eigen::Matrix3d principalFrame(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const std::size_t i : indices) mean += points[i];
  if (!indices.empty()) mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const std::size_t i : indices) {
    const Eigen::Vector3d d = points[i] - mean;
    scatter += d * d.transpose();
  }
  const PrincipalAxes pca = principalAxes(scatter);
  Eigen::Matrix3d frame;
  for (int k = 0; k < 3; ++k) frame.col(k) = pca.axes.col(2 - k);  // largest spread first
  return frame;
}

double lineWidthRatio(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0.0;
  std::vector<std::size_t> all(points.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const Eigen::Vector3d axis = principalFrame(points, all).col(0);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double lo = 0.0, hi = 0.0, width = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - mean;
    const double along = d.dot(axis);
    lo = std::min(lo, along);
    hi = std::max(hi, along);
    width = std::max(width, (d - along * axis).norm());
  }
  return hi > lo ? width / (hi - lo) : 0.0;
}

}  // namespace olsa::geometry
