#include <olsa/stitching/fill_flips.h>

#include <olsa/mesh/edge_table.h>

#include <Eigen/Geometry>

#include <algorithm>

namespace olsa::stitching {

namespace {

using Triangle = std::array<std::int32_t, 3>;

double area(const std::vector<Eigen::Vector3d>& v, const Triangle& t) {
  return 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
}

/// Area times the mean squared distance to the data of the centroid and the edge midpoints.
double distanceEnergy(const std::vector<Eigen::Vector3d>& v, const Triangle& t, const SquaredDistanceToData& squared) {
  const Eigen::Vector3d &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
  const double sum = squared((a + b + c) / 3.0) + squared(0.5 * (a + b)) + squared(0.5 * (b + c)) + squared(0.5 * (c + a));
  return area(v, t) * 0.25 * sum;
}

}  // namespace

std::size_t unfoldFill(const std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles, std::size_t first_fill,
                       const SquaredDistanceToData& squared_distance, int max_passes) {
  if (first_fill >= triangles.size() || !squared_distance) return 0;
  mesh::EdgeTriangles users = mesh::edgeTriangles(triangles);
  const auto replaceUser = [&](std::int32_t a, std::int32_t b, std::int32_t from, std::int32_t to) {
    std::vector<std::int32_t>& list = users[mesh::edgeKey(a, b)];
    std::replace(list.begin(), list.end(), from, to);
    std::sort(list.begin(), list.end());
  };
  // No new triangle with less area than this: 1e-12 of the fill's mean squared edge.
  double squared_edges = 0.0;
  for (std::size_t t = first_fill; t < triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) squared_edges += (vertices[triangles[t][(i + 1) % 3]] - vertices[triangles[t][i]]).squaredNorm();
  const double min_area = 1e-12 * squared_edges / static_cast<double>(3 * (triangles.size() - first_fill));
  const auto fill = [&](std::int32_t t) { return static_cast<std::size_t>(t) >= first_fill; };

  std::size_t flips = 0;
  for (int pass = 0; pass < max_passes; ++pass) {
    std::vector<std::uint64_t> keys;
    for (const auto& [key, list] : users)
      if (list.size() == 2 && fill(list[0]) && fill(list[1])) keys.push_back(key);
    std::sort(keys.begin(), keys.end());
    std::size_t made = 0;
    for (const std::uint64_t key : keys) {
      const auto it = users.find(key);
      if (it == users.end() || it->second.size() != 2 || !fill(it->second[0]) || !fill(it->second[1])) continue;
      const std::int32_t t1 = it->second[0], t2 = it->second[1];
      const Triangle& A = triangles[static_cast<std::size_t>(t1)];
      const Triangle& B = triangles[static_cast<std::size_t>(t2)];
      // t1 = (p, q, c) runs p -> q; t2 = (q, p, d) runs back.
      const auto lo = static_cast<std::int32_t>(key >> 32), hi = static_cast<std::int32_t>(key & 0xFFFFFFFFu);
      int k = 0;
      while (k < 3 && !((A[k] == lo && A[(k + 1) % 3] == hi) || (A[k] == hi && A[(k + 1) % 3] == lo))) ++k;
      if (k == 3) continue;
      const std::int32_t p = A[k], q = A[(k + 1) % 3], c = A[(k + 2) % 3];
      int m = 0;
      while (m < 3 && !(B[m] == q && B[(m + 1) % 3] == p)) ++m;
      if (m == 3) continue;  // the pair is not consistently oriented: left as it is
      const std::int32_t d = B[(m + 2) % 3];
      if (c == d || users.count(mesh::edgeKey(c, d)) != 0) continue;
      const Triangle n1{p, d, c}, n2{d, q, c};
      const double area_n1 = area(vertices, n1), area_n2 = area(vertices, n2);
      if (area_n1 <= min_area || area_n2 <= min_area) continue;
      const double before = distanceEnergy(vertices, A, squared_distance) + distanceEnergy(vertices, B, squared_distance);
      const double after = distanceEnergy(vertices, n1, squared_distance) + distanceEnergy(vertices, n2, squared_distance);
      if (!(after < 0.999 * before)) continue;
      // Flip: t1 becomes (p, d, c), t2 becomes (d, q, c).
      triangles[static_cast<std::size_t>(t1)] = n1;
      triangles[static_cast<std::size_t>(t2)] = n2;
      users.erase(key);
      users[mesh::edgeKey(c, d)] = {t1, t2};
      replaceUser(p, d, t2, t1);
      replaceUser(q, c, t1, t2);
      ++made;
    }
    flips += made;
    if (made == 0) break;
  }
  return flips;
}

}  // namespace olsa::stitching
