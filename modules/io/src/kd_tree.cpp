#include <olsa/io/kd_tree.h>

#include <pcl/point_cloud.h>

#include <algorithm>

namespace olsa::io {

KdTree::KdTree(bool sorted) : tree_(sorted) {}

pcl::PointXYZ KdTree::toTree(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - pivot_;
  return {static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())};
}

void KdTree::build(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& pivot) {
  pivot_ = pivot;
  size_ = points.size();
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(toTree(p));
  if (!points.empty()) tree_.setInputCloud(cloud);
}

namespace {

std::size_t widen(const std::vector<float>& from, std::vector<double>& to) {
  to.assign(from.begin(), from.end());
  return to.size();
}

}  // namespace

std::size_t KdTree::nearest(const Eigen::Vector3d& q, std::size_t k, pcl::Indices& indices,
                            std::vector<double>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (size_ == 0 || k == 0) return 0;
  std::vector<float> sq;
  tree_.nearestKSearch(toTree(q), static_cast<int>(std::min(k, size_)), indices, sq);
  return widen(sq, squared_distances);
}

std::int32_t KdTree::nearest(const Eigen::Vector3d& q, double* squared_distance) const {
  if (size_ == 0) return -1;
  pcl::Indices found(1);
  std::vector<float> sq(1);
  if (tree_.nearestKSearch(toTree(q), 1, found, sq) < 1) return -1;
  if (squared_distance) *squared_distance = static_cast<double>(sq[0]);
  return static_cast<std::int32_t>(found[0]);
}

std::size_t KdTree::within(const Eigen::Vector3d& q, double radius, pcl::Indices& indices,
                           std::vector<double>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (size_ == 0) return 0;
  std::vector<float> sq;
  tree_.radiusSearch(toTree(q), radius, indices, sq);
  return widen(sq, squared_distances);
}

}  // namespace olsa::io
