#pragma once
// A FLANN kd-tree over double-precision points (the index pcl::KdTreeFLANN builds, with its
// parameters, queried one point at a time without FLANN's per-call OpenMP region and buffers):
// the points are stored as float32 offsets from a pivot, p - pivot computed in double and then
// rounded, so that coordinates far from the origin (UTM-sized) keep their digits relative to each
// other. Queries are rounded the same way; the squared distances returned are the tree's float32
// ones (exactly converted to double): callers that need exact distances confirm the candidates in
// double.

#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace olsa::io {

class KdTree {
 public:
  /// `sorted`: k-nearest and radius results nearest first (pcl's setSortedResults).
  explicit KdTree(bool sorted = true);
  ~KdTree();
  KdTree(KdTree&&) noexcept;
  KdTree& operator=(KdTree&&) noexcept;

  /// Builds the tree over `points` (replacing any earlier ones), stored relative to `pivot`.
  void build(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& pivot = Eigen::Vector3d::Zero());

  std::size_t size() const { return data_.size() / 3; }
  bool empty() const { return data_.empty(); }
  const Eigen::Vector3d& pivot() const { return pivot_; }

  /// The k nearest points of q (at most size()): their indices and float32 squared distances.
  /// Returns how many were found.
  std::size_t nearest(const Eigen::Vector3d& q, std::size_t k, pcl::Indices& indices,
                      std::vector<double>& squared_distances) const;
  /// The nearest point of q, or -1 for an empty tree; `squared_distance` (if given) gets its
  /// float32 squared distance.
  std::int32_t nearest(const Eigen::Vector3d& q, double* squared_distance = nullptr) const;
  /// Every point within `radius` of q. Returns how many.
  std::size_t within(const Eigen::Vector3d& q, double radius, pcl::Indices& indices,
                     std::vector<double>& squared_distances) const;
  /// The point stored for index i, as the tree holds it (float32, pivot-relative).
  pcl::PointXYZ stored(std::size_t i) const { return {data_[3 * i], data_[3 * i + 1], data_[3 * i + 2]}; }

 private:
  struct Index;
  /// q - pivot, rounded to float32 (as the points are stored).
  std::array<float, 3> toTree(const Eigen::Vector3d& p) const;
  /// Runs the query into `result` and copies at most k of its neighbours out.
  template <typename ResultSet>
  std::size_t collect(ResultSet& result, const Eigen::Vector3d& q, std::size_t k, pcl::Indices& indices,
                      std::vector<double>& squared_distances) const;

  bool sorted_;
  std::vector<float> data_;  // x, y, z per point
  std::unique_ptr<Index> index_;
  Eigen::Vector3d pivot_ = Eigen::Vector3d::Zero();
};

}  // namespace olsa::io
