#include <olsa/evaluation/cloud_scale.h>

#include <olsa/io/kd_tree.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace olsa::evaluation {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative slack that covers the float32 kd-tree (2^-24 per coordinate) many times over.
constexpr double kTreeSlack = 1e-5;

double squaredDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = a - b;
  return d.squaredNorm();
}

/// The nearest other point of each point by a loop over every pair.
std::vector<double> bruteForceNeighbours(const std::vector<Eigen::Vector3d>& local) {
  std::vector<double> out(local.size(), kInf);
  for (std::size_t i = 0; i < local.size(); ++i)
    for (std::size_t j = i + 1; j < local.size(); ++j) {
      const double d = squaredDistance(local[i], local[j]);
      out[i] = std::min(out[i], d);
      out[j] = std::min(out[j], d);
    }
  for (double& d : out) d = std::sqrt(d);
  return out;
}

/// The nearest other point of each point through the kd-tree, confirmed in double.
std::vector<double> treeNeighbours(const std::vector<Eigen::Vector3d>& local) {
  io::KdTree tree(false);
  tree.build(local);
  double scale = 0.0;
  for (const auto& p : local) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  std::vector<double> out(local.size());
  pcl::Indices items;
  std::vector<double> sq;
  for (std::size_t i = 0; i < local.size(); ++i) {
    const Eigen::Vector3d& q = local[i];
    double best = kInf;
    auto consider = [&] {
      for (const auto j : items)
        if (static_cast<std::size_t>(j) != i) best = std::min(best, squaredDistance(q, local[static_cast<std::size_t>(j)]));
    };
    // The 3 nearest hold the point itself and its nearest other one unless rounding reorders
    // them; a farthest candidate clearly beyond the best leaves no closer point outside.
    tree.nearest(q, 3, items, sq);
    consider();
    const double margin = kTreeSlack * (q.cwiseAbs().maxCoeff() + scale) + 1e-300;
    const double bound = std::sqrt(best) * (1.0 + kTreeSlack) + margin;
    // An exact copy is the nearest possible (and a radius search among many copies is quadratic).
    if (best > 0.0 && items.size() < local.size() && !(std::sqrt(*std::max_element(sq.begin(), sq.end())) > bound)) {
      tree.within(q, bound, items, sq);
      consider();
    }
    out[i] = std::sqrt(best);
  }
  return out;
}

}  // namespace

DistinctPoints distinctPoints(const std::vector<Eigen::Vector3d>& points) {
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto less = [&](std::size_t a, std::size_t b) {
    const Eigen::Vector3d &p = points[a], &q = points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  // Each run of equal positions points at its first occurrence.
  std::vector<std::size_t> representative(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && points[order[k]] == points[order[k - 1]];
    representative[order[k]] = same ? representative[order[k - 1]] : order[k];
  }
  DistinctPoints out;
  out.of.resize(points.size());
  std::vector<std::size_t> id(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (representative[i] == i) {
      id[i] = out.points.size();
      out.points.push_back(points[i]);
      out.first.push_back(i);
      out.count.push_back(0);
    }
    out.of[i] = id[representative[i]];
    ++out.count[out.of[i]];
  }
  return out;
}

double boundingBoxDiagonal(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p - points.front());
    hi = hi.cwiseMax(p - points.front());
  }
  return (hi - lo).norm();
}

std::vector<double> nearestNeighbourDistances(const std::vector<Eigen::Vector3d>& points, bool brute_force) {
  if (points.size() < 2) return {};
  // Re-centred on the first point, as the kd-tree stores them.
  std::vector<Eigen::Vector3d> local;
  local.reserve(points.size());
  for (const auto& p : points) local.push_back(p - points.front());
  if (brute_force) return bruteForceNeighbours(local);
  // Among distinct positions only: a point with a copy is at distance 0.
  const DistinctPoints distinct = distinctPoints(local);
  if (distinct.points.size() < 2) return std::vector<double>(local.size(), 0.0);
  const std::vector<double> nearest = treeNeighbours(distinct.points);
  std::vector<double> out(local.size());
  for (std::size_t i = 0; i < local.size(); ++i) out[i] = distinct.count[distinct.of[i]] > 1 ? 0.0 : nearest[distinct.of[i]];
  return out;
}

double medianSpacing(const std::vector<Eigen::Vector3d>& points, bool brute_force) {
  std::vector<double> d = nearestNeighbourDistances(points, brute_force);
  if (d.empty()) return 0.0;
  const std::size_t rank = (d.size() + 1) / 2;  // ceil(n / 2), 1-based
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(rank - 1), d.end());
  return d[rank - 1];
}

double twoSidedRms(double cloud_to_mesh_rms, double mesh_to_cloud_rms) {
  return std::sqrt(0.5 * (cloud_to_mesh_rms * cloud_to_mesh_rms + mesh_to_cloud_rms * mesh_to_cloud_rms));
}

double percentOfDiagonal(double distance, double diagonal) {
  return diagonal > 0.0 ? 100.0 * distance / diagonal : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace olsa::evaluation
