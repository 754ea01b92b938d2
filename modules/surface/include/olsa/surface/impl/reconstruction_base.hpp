#pragma once
// Implementation of olsa::ReconstructionBase (see the header). Included by the implementations of
// the reconstructions (instantiated with them), or by users with PCL_NO_PRECOMPILE.

#include <olsa/surface/reconstruction_base.h>
#include <olsa/surface/vertex_attributes.h>

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/point_traits.h>
#include <pcl/surface/impl/reconstruction.hpp>  // the base's virtual functions for every PointInT

#include <Eigen/Geometry>

#include <algorithm>
#include <exception>
#include <utility>

namespace olsa {

template <typename PointInT>
ReconstructionBase<PointInT>::ReconstructionBase() {
  // The optimizer finds its own neighbourhoods: no search tree needed.
  this->check_tree_ = false;
}

template <typename PointInT>
void ReconstructionBase<PointInT>::fail(const char* function, const std::string& message) {
  const std::string text = message.rfind("olsa: ", 0) == 0 ? message.substr(6) : message;
  last_error_ = text;
  PCL_ERROR("[olsa::%s::%s] %s\n", this->getClassName().c_str(), function, text.c_str());
}

template <typename PointInT>
bool ReconstructionBase<PointInT>::begin(pcl::PCLHeader& header) {
  skipped_points_ = 0;
  last_error_.clear();
  result_ = surface::Reconstruction{};
  // pcl::SurfaceReconstruction::reconstruct dereferences input_ before checking it.
  if (!input_) {
    fail("reconstruct", "no input cloud given (setInputCloud)");
    return false;
  }
  header = input_->header;
  if (!initCompute()) {
    fail("reconstruct", "invalid input cloud or indices");
    return false;
  }
  return true;
}

template <typename PointInT>
void ReconstructionBase<PointInT>::reconstruct(pcl::PolygonMesh& output) {
  output.cloud = pcl::PCLPointCloud2{};
  output.polygons.clear();
  if (!begin(output.header)) return;
  performReconstruction(output);
  deinitCompute();
}

template <typename PointInT>
void ReconstructionBase<PointInT>::reconstruct(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) {
  points.clear();
  polygons.clear();
  if (!begin(points.header)) return;
  performReconstruction(points, polygons);
  deinitCompute();
}

template <typename PointInT>
void ReconstructionBase<PointInT>::performReconstruction(pcl::PolygonMesh& output) {
  pcl::PointCloud<PointInT> points;
  std::vector<pcl::Vertices> polygons;
  output.polygons.clear();
  points.header = input_->header;
  if (!compute(points, polygons)) {
    output.cloud = pcl::PCLPointCloud2{};
    output.cloud.header = input_->header;
    return;
  }
  pcl::toPCLPointCloud2(points, output.cloud);
  output.polygons = std::move(polygons);
}

template <typename PointInT>
void ReconstructionBase<PointInT>::performReconstruction(pcl::PointCloud<PointInT>& points,
                                                         std::vector<pcl::Vertices>& polygons) {
  points.clear();
  polygons.clear();
  points.header = input_->header;
  if (!compute(points, polygons)) {
    points.clear();
    polygons.clear();
  }
}

template <typename PointInT>
const std::vector<Eigen::Vector3d>& ReconstructionBase<PointInT>::getWorldVertices() const {
  static const std::vector<Eigen::Vector3d> none;
  return result_.levels.empty() ? none : result_.finest().vertices;
}

template <typename PointInT>
bool ReconstructionBase<PointInT>::compute(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) {
  // The selected points in double precision; the pipeline drops (and counts) non-finite ones.
  std::size_t nonfinite = 0;
  const std::vector<Eigen::Vector3d> xyz = selectedPoints(nonfinite);
  skipped_points_ = nonfinite;
  surface::Reconstruction result;
  try {
    result = surface::reconstruct(xyz, pipelineOptions());
  } catch (const std::exception& e) {
    fail("reconstruct", e.what());
    return false;
  }
  // A vertex without area around it gets its shell's projection normal (the shells' vertices
  // come one shell after the other).
  const surface::Model& model = result.finest();
  std::vector<Eigen::Vector3d> finite_points;
  const io::Attributes point_attributes = selectedAttributes(finite_points);
  const io::Attributes attributes =
      surface::transferAttributes(finite_points, point_attributes, model.vertices, model.triangles, false);
  std::vector<std::size_t> shell_end;
  for (const auto& shell : model.shells)
    shell_end.push_back((shell_end.empty() ? 0 : shell_end.back()) + static_cast<std::size_t>(shell.vertices));
  fillMesh(model.vertices, model.triangles,
           [&](std::size_t i) {
             const auto it = std::upper_bound(shell_end.begin(), shell_end.end(), i);
             return it == shell_end.end() ? Eigen::Vector3d(Eigen::Vector3d::UnitZ())
                                          : model.shells[static_cast<std::size_t>(it - shell_end.begin())].normal;
           },
           attributes, points, polygons);
  skipped_points_ = result.skipped_points;
  result_ = std::move(result);
  return true;
}

template <typename PointInT>
std::vector<Eigen::Vector3d> ReconstructionBase<PointInT>::selectedPoints(std::size_t& nonfinite) const {
  std::vector<Eigen::Vector3d> xyz;
  xyz.reserve(indices_->size());
  nonfinite = 0;
  for (const auto index : *indices_) {
    const PointInT& p = (*input_)[static_cast<std::size_t>(index)];
    const Eigen::Vector3d q(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z));
    if (!q.allFinite()) ++nonfinite;
    xyz.push_back(q);
  }
  return xyz;
}

template <typename PointInT>
io::Attributes ReconstructionBase<PointInT>::selectedAttributes(std::vector<Eigen::Vector3d>& finite_points) const {
  io::Attributes attributes;
  finite_points.clear();
  if constexpr (!pcl::traits::has_color_v<PointInT> && !pcl::traits::has_intensity_v<PointInT>) return attributes;
  for (const auto index : *indices_) {
    const PointInT& p = (*input_)[static_cast<std::size_t>(index)];
    const Eigen::Vector3d q(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z));
    if (!q.allFinite()) continue;
    finite_points.push_back(q);
    if constexpr (pcl::traits::has_color_v<PointInT>) attributes.colors.push_back({p.r, p.g, p.b});
    if constexpr (pcl::traits::has_intensity_v<PointInT>) attributes.intensities.push_back(p.intensity);
  }
  return attributes;
}

template <typename PointInT>
void ReconstructionBase<PointInT>::fillMesh(const std::vector<Eigen::Vector3d>& vertices,
                                            const std::vector<std::array<std::int32_t, 3>>& triangles,
                                            const std::function<Eigen::Vector3d(std::size_t)>& fallback_normal,
                                            const io::Attributes& attributes, pcl::PointCloud<PointInT>& points,
                                            std::vector<pcl::Vertices>& polygons) {
  const std::size_t n = vertices.size();
  points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    PointInT& p = points[i];
    p.x = static_cast<float>(vertices[i].x());
    p.y = static_cast<float>(vertices[i].y());
    p.z = static_cast<float>(vertices[i].z());
    if constexpr (pcl::traits::has_color_v<PointInT>) {
      if (attributes.colors.size() == n) {
        p.r = attributes.colors[i][0];
        p.g = attributes.colors[i][1];
        p.b = attributes.colors[i][2];
        p.a = 255;
      }
    }
    if constexpr (pcl::traits::has_intensity_v<PointInT>) {
      if (attributes.intensities.size() == n) p.intensity = attributes.intensities[i];
    }
  }
  points.width = static_cast<std::uint32_t>(n);
  points.height = 1;
  points.is_dense = true;

  if constexpr (pcl::traits::has_normal_v<PointInT>) {
    // Area-weighted vertex normals (the triangles are oriented, so they agree with its side).
    const std::vector<Eigen::Vector3d> normals = surface::vertexNormals(vertices, triangles);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d unit = normals[i].squaredNorm() > 0.0 ? normals[i] : fallback_normal(i);
      points[i].normal_x = static_cast<float>(unit.x());
      points[i].normal_y = static_cast<float>(unit.y());
      points[i].normal_z = static_cast<float>(unit.z());
    }
  }

  polygons.resize(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    polygons[t].vertices = {static_cast<pcl::index_t>(triangles[t][0]), static_cast<pcl::index_t>(triangles[t][1]),
                            static_cast<pcl::index_t>(triangles[t][2])};
  }
}

}  // namespace olsa
