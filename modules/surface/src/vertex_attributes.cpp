#include <olsa/surface/vertex_attributes.h>

#include <olsa/io/kd_tree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace olsa::surface {

std::vector<Eigen::Vector3d> vertexNormals(const std::vector<Eigen::Vector3d>& vertices,
                                           const std::vector<std::array<std::int32_t, 3>>& triangles) {
  std::vector<Eigen::Vector3d> normals(vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : triangles) {
    const Eigen::Vector3d& a = vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d twice_area = (b - a).cross(c - a);
    for (const auto v : t) normals[static_cast<std::size_t>(v)] += twice_area;
  }
  for (auto& n : normals) {
    const double length = n.norm();
    if (length > 0.0) n /= length;
  }
  return normals;
}

namespace {

// Per vertex, the mean of `values` over the points whose nearest vertex it is; `fallback(v)` for
// a vertex nearest to no point.
template <typename Value, typename Fallback>
std::vector<Value> voronoiMeans(const std::vector<std::int32_t>& nearest_vertex, const std::vector<Value>& values,
                                std::size_t vertex_count, Fallback fallback) {
  constexpr std::size_t channels = sizeof(Value) == 3 ? 3 : 1;
  std::vector<std::array<double, channels>> sums(vertex_count, std::array<double, channels>{});
  std::vector<std::size_t> counts(vertex_count, 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto v = static_cast<std::size_t>(nearest_vertex[i]);
    if constexpr (channels == 3) {
      for (std::size_t k = 0; k < 3; ++k) sums[v][k] += values[i][k];
    } else {
      sums[v][0] += static_cast<double>(values[i]);
    }
    ++counts[v];
  }
  std::vector<Value> means(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (counts[v] == 0) {
      means[v] = fallback(v);
      continue;
    }
    const double n = static_cast<double>(counts[v]);
    if constexpr (channels == 3) {
      for (std::size_t k = 0; k < 3; ++k)
        means[v][k] = static_cast<std::uint8_t>(std::clamp(std::round(sums[v][k] / n), 0.0, 255.0));
    } else {
      means[v] = static_cast<float>(sums[v][0] / n);
    }
  }
  return means;
}

}  // namespace

io::Attributes transferAttributes(const std::vector<Eigen::Vector3d>& points, const io::Attributes& point_attributes,
                                  const std::vector<Eigen::Vector3d>& vertices,
                                  const std::vector<std::array<std::int32_t, 3>>& triangles, bool normals) {
  io::Attributes out;
  if (normals) out.normals = vertexNormals(vertices, triangles);
  const bool colors = !points.empty() && point_attributes.colors.size() == points.size();
  const bool intensities = !points.empty() && point_attributes.intensities.size() == points.size();
  if (vertices.empty() || (!colors && !intensities)) return out;
  // 1. Every point's nearest vertex.
  io::KdTree vertex_tree;
  vertex_tree.build(vertices, vertices.front());
  std::vector<std::int32_t> nearest_vertex(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) nearest_vertex[i] = vertex_tree.nearest(points[i]);
  // 2. A vertex that is no point's nearest takes its nearest point's values.
  io::KdTree point_tree;
  auto nearestPoint = [&](std::size_t v) {
    if (point_tree.empty()) point_tree.build(points, points.front());
    return static_cast<std::size_t>(point_tree.nearest(vertices[v]));
  };
  if (colors)
    out.colors = voronoiMeans(nearest_vertex, point_attributes.colors, vertices.size(),
                              [&](std::size_t v) { return point_attributes.colors[nearestPoint(v)]; });
  if (intensities)
    out.intensities = voronoiMeans(nearest_vertex, point_attributes.intensities, vertices.size(),
                                   [&](std::size_t v) { return point_attributes.intensities[nearestPoint(v)]; });
  return out;
}

}  // namespace olsa::surface
