#include <olsa/geometry/principal_axes.h>
#include <olsa/segmentation/normals.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <thread>
#include <tuple>
#include <unordered_map>

namespace olsa::segmentation {

std::vector<std::int32_t> nearestNeighbours(const std::vector<Eigen::Vector3d>& points, int k, unsigned threads) {
  const std::size_t n = points.size();
  const auto width = static_cast<std::size_t>(std::max(k, 0));
  std::vector<std::int32_t> rows(n * width, -1);
  if (n < 2 || width == 0) return rows;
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

  const std::size_t want = std::min(width, n - 1);
  // Each point's row depends on nothing but the points: contiguous ranges on several threads
  // give the same rows as one.
  auto search = [&](std::size_t begin, std::size_t end) {
    std::vector<std::pair<double, std::size_t>> candidates;
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3i c = cellOf(points[i]);
      // Grow the searched cube until it holds k neighbours within its inner radius.
      for (int r = 1; r < 64; ++r) {
        candidates.clear();
        for (int a = -r; a <= r; ++a)
          for (int b = -r; b <= r; ++b)
            for (int d = -r; d <= r; ++d) {
              const auto it = grid.find(key(c + Eigen::Vector3i(a, b, d)));
              if (it == grid.end()) continue;
              for (const std::size_t j : it->second)
                if (j != i) candidates.push_back({(points[j] - points[i]).squaredNorm(), j});
            }
        if (candidates.size() < want) continue;
        std::nth_element(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(want - 1), candidates.end());
        const double radius = static_cast<double>(r) * cell;
        if (candidates[want - 1].first > radius * radius && r < 63) continue;
        break;
      }
      const std::size_t take = std::min(want, candidates.size());
      std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(take), candidates.end());
      for (std::size_t m = 0; m < take; ++m) rows[i * width + m] = static_cast<std::int32_t>(candidates[m].second);
    }
  };
  const std::size_t workers =
      n < 20000 ? 1 : std::clamp<std::size_t>(threads > 0 ? threads : std::thread::hardware_concurrency(), 1, 64);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(search, n * t / workers, n * (t + 1) / workers);
  search(0, n / workers);
  for (auto& worker : pool) worker.join();
  return rows;
}

std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points, int k) {
  return estimateNormals(points, nearestNeighbours(points, k), k);
}

std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points,
                                             const std::vector<std::int32_t>& neighbours, int k) {
  const std::size_t n = points.size();
  const auto width = static_cast<std::size_t>(std::max(k, 0));
  std::vector<Eigen::Vector3d> normals(n, Eigen::Vector3d::Zero());
  if (n < 3 || neighbours.size() != n * width) return normals;
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < n; ++i) {
    // The point itself and its neighbours (as before: k + 1 points).
    near.assign(1, i);
    for (std::size_t m = 0; m < width; ++m)
      if (neighbours[i * width + m] >= 0) near.push_back(static_cast<std::size_t>(neighbours[i * width + m]));
    if (near.size() < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::size_t j : near) mean += points[j];
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const std::size_t j : near) {
      const Eigen::Vector3d q = points[j] - mean;
      cov += q * q.transpose();
    }
    const geometry::PrincipalAxes pca = geometry::principalAxes(cov);
    if (!pca.valid || !(pca.spreads[1] > 0.0)) continue;
    normals[i] = pca.normal();
  }
  return normals;
}

NeighbourGraph symmetricGraph(const std::vector<std::int32_t>& neighbours, std::size_t n, int k) {
  const auto width = static_cast<std::size_t>(std::max(k, 0));
  NeighbourGraph graph;
  graph.offsets.assign(n + 1, 0);
  if (neighbours.size() != n * width) return graph;
  std::vector<std::size_t>& degree = graph.offsets;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t m = 0; m < width; ++m)
      if (const std::int32_t j = neighbours[i * width + m]; j >= 0) {
        ++degree[i + 1];
        ++degree[static_cast<std::size_t>(j) + 1];
      }
  for (std::size_t i = 0; i < n; ++i) degree[i + 1] += degree[i];
  graph.adjacent.resize(degree[n]);
  std::vector<std::size_t> fill(degree.begin(), degree.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t m = 0; m < width; ++m)
      if (const std::int32_t j = neighbours[i * width + m]; j >= 0) {
        graph.adjacent[fill[i]++] = j;
        graph.adjacent[fill[static_cast<std::size_t>(j)]++] = static_cast<std::int32_t>(i);
      }
  return graph;
}

void orientNormals(const std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& normals,
                   const std::vector<std::int32_t>& neighbours, int k) {
  const std::size_t n = points.size();
  const auto width = static_cast<std::size_t>(std::max(k, 0));
  if (n == 0 || normals.size() != n || neighbours.size() != n * width) return;
  const NeighbourGraph graph = symmetricGraph(neighbours, n, k);
  const std::vector<std::size_t>& degree = graph.offsets;
  const std::vector<std::int32_t>& adjacent = graph.adjacent;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(n);
  // Seeds in order of distance from the centre, farthest first (ties by index).
  std::vector<std::size_t> seeds(n);
  for (std::size_t i = 0; i < n; ++i) seeds[i] = i;
  std::stable_sort(seeds.begin(), seeds.end(), [&](std::size_t a, std::size_t b) {
    return (points[a] - centre).squaredNorm() > (points[b] - centre).squaredNorm();
  });
  std::vector<char> done(n, 0);
  // Prim's algorithm on weights |n_i . n_j| (largest first): the sign crosses the most reliable
  // edges, so it goes round sharp edges and thin parts last.
  // An edge is queued only when it beats the best edge queued so far to its vertex (Prim with
  // lazy keys): a few entries per point, not one per edge (24M edges for 1M points).
  std::priority_queue<std::tuple<double, std::int32_t, std::int32_t>> heap;  // (|dot|, to, from)
  std::vector<double> queued(n, -1.0);
  for (const std::size_t seed : seeds) {
    if (done[seed] || normals[seed].squaredNorm() == 0.0) continue;
    if (normals[seed].dot(points[seed] - centre) < 0.0) normals[seed] = -normals[seed];
    done[seed] = 1;
    auto push = [&](std::size_t from) {
      for (std::size_t a = degree[from]; a < degree[from + 1]; ++a) {
        const auto to = static_cast<std::size_t>(adjacent[a]);
        if (done[to] || normals[to].squaredNorm() == 0.0) continue;
        const double weight = std::abs(normals[from].dot(normals[to]));
        if (!(weight > queued[to])) continue;
        queued[to] = weight;
        heap.push({weight, static_cast<std::int32_t>(to), static_cast<std::int32_t>(from)});
      }
    };
    push(seed);
    while (!heap.empty()) {
      const auto [weight, to, from] = heap.top();
      heap.pop();
      const auto t = static_cast<std::size_t>(to);
      if (done[t]) continue;
      if (normals[t].dot(normals[static_cast<std::size_t>(from)]) < 0.0) normals[t] = -normals[t];
      done[t] = 1;
      push(t);
    }
  }
}

}  // namespace olsa::segmentation
