#include <olsa/topology/normals.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace olsa::topology {

std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points, int k) {
  const std::size_t n = points.size();
  std::vector<Eigen::Vector3d> normals(n, Eigen::Vector3d::Zero());
  if (n < 3) return normals;
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Cells of about k points on a surface: the cloud's area ~ extent^2-ish, so size the cells
  // from the two largest extents.
  Eigen::Vector3d ext = hi - lo;
  std::sort(ext.data(), ext.data() + 3);
  const double area = std::max(ext[1] * ext[2], 1e-300);
  const double cell = std::max(std::sqrt(area * static_cast<double>(k) / static_cast<double>(n)), 1e-300);
  auto cellOf = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor((p.x() - lo.x()) / cell)), static_cast<int>(std::floor((p.y() - lo.y()) / cell)),
                           static_cast<int>(std::floor((p.z() - lo.z()) / cell)));
  };
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x()) & 0x1FFFFF) << 42) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y()) & 0x1FFFFF) << 21) |
           (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z()) & 0x1FFFFF));
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < n; ++i) grid[key(cellOf(points[i]))].push_back(i);

  std::vector<std::pair<double, std::size_t>> candidates;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3i c = cellOf(points[i]);
    // Grow the searched cube until it holds k neighbours within its inner radius.
    for (int r = 1; r < 64; ++r) {
      candidates.clear();
      for (int a = -r; a <= r; ++a)
        for (int b = -r; b <= r; ++b)
          for (int d = -r; d <= r; ++d) {
            const auto it = grid.find(key(c + Eigen::Vector3i(a, b, d)));
            if (it == grid.end()) continue;
            for (const std::size_t j : it->second) candidates.push_back({(points[j] - points[i]).squaredNorm(), j});
          }
      const std::size_t want = std::min<std::size_t>(static_cast<std::size_t>(k) + 1, n);
      if (candidates.size() < want) continue;
      std::nth_element(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(want - 1), candidates.end());
      const double radius = static_cast<double>(r) * cell;
      if (candidates[want - 1].first > radius * radius && r < 63) continue;
      candidates.resize(want);
      break;
    }
    if (candidates.size() < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& [d, j] : candidates) mean += points[j];
    mean /= static_cast<double>(candidates.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& [d, j] : candidates) {
      const Eigen::Vector3d q = points[j] - mean;
      cov += q * q.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    if (eig.info() != Eigen::Success || !(eig.eigenvalues()[1] > 0.0)) continue;
    Eigen::Vector3d nrm = eig.eigenvectors().col(0);
    int big = 0;
    for (int j = 1; j < 3; ++j)
      if (std::abs(nrm[j]) > std::abs(nrm[big])) big = j;
    if (nrm[big] < 0) nrm = -nrm;
    normals[i] = nrm;
  }
  return normals;
}

}  // namespace olsa::topology
