#include <olsa/io/kd_tree.h>

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>

#include <algorithm>

namespace olsa::io {

// pcl::KdTreeFLANN's index: a single kd-tree, leaves of at most 15 points, L2_Simple<float>.
struct KdTree::Index {
  flann::KDTreeSingleIndex<flann::L2_Simple<float>> tree;
  flann::SearchParams params;  // exact: unlimited checks, eps 0
  Index(float* data, std::size_t n, bool sorted)
      : tree(flann::Matrix<float>(data, n, 3), flann::KDTreeSingleIndexParams(15)), params(-1, 0.0f, sorted) {
    tree.buildIndex();
  }
};

KdTree::KdTree(bool sorted) : sorted_(sorted) {}
KdTree::~KdTree() = default;
KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;

std::array<float, 3> KdTree::toTree(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - pivot_;
  return {static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())};
}

void KdTree::build(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& pivot) {
  index_.reset();
  pivot_ = pivot;
  data_.resize(3 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto q = toTree(points[i]);
    std::copy(q.begin(), q.end(), data_.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  if (!points.empty()) index_ = std::make_unique<Index>(data_.data(), points.size(), sorted_);
}

std::size_t KdTree::nearest(const Eigen::Vector3d& q, std::size_t k, pcl::Indices& indices,
                            std::vector<double>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (empty() || k == 0) return 0;
  k = std::min(k, size());
  // The result set FLANN's own knnSearch takes: a heap above KNN_HEAP_THRESHOLD neighbours.
  if (k > KNN_HEAP_THRESHOLD) {
    flann::KNNResultSet2<float> result(k);
    return collect(result, q, k, indices, squared_distances);
  }
  flann::KNNSimpleResultSet<float> result(k);
  return collect(result, q, k, indices, squared_distances);
}

template <typename ResultSet>
std::size_t KdTree::collect(ResultSet& result, const Eigen::Vector3d& q, std::size_t k, pcl::Indices& indices,
                            std::vector<double>& squared_distances) const {
  const auto query = toTree(q);
  index_->tree.findNeighbors(result, query.data(), index_->params);
  const std::size_t n = std::min(result.size(), k);
  std::vector<std::size_t> found(n);
  std::vector<float> sq(n);
  if (n > 0) result.copy(found.data(), sq.data(), n, index_->params.sorted);
  indices.assign(found.begin(), found.end());
  squared_distances.assign(sq.begin(), sq.end());
  return n;
}

std::int32_t KdTree::nearest(const Eigen::Vector3d& q, double* squared_distance) const {
  if (empty()) return -1;
  const auto query = toTree(q);
  flann::KNNSimpleResultSet<float> result(1);
  index_->tree.findNeighbors(result, query.data(), index_->params);
  if (result.size() < 1) return -1;
  std::size_t found = 0;
  float sq = 0.0f;
  result.copy(&found, &sq, 1, true);
  if (squared_distance) *squared_distance = static_cast<double>(sq);
  return static_cast<std::int32_t>(found);
}

std::size_t KdTree::within(const Eigen::Vector3d& q, double radius, pcl::Indices& indices,
                           std::vector<double>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (empty()) return 0;
  flann::RadiusResultSet<float> result(static_cast<float>(radius * radius));
  return collect(result, q, size(), indices, squared_distances);
}

}  // namespace olsa::io
