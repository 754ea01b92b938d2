#pragma once
// Implementation of olsa::ScanReconstruction (see the header). Included by
// src/scan_reconstruction.cpp for the precompiled point types, or by users with
// PCL_NO_PRECOMPILE for others.

#include <olsa/surface/scan_pipeline.h>
#include <olsa/surface/scan_reconstruction.h>

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/point_traits.h>
#include <pcl/surface/impl/reconstruction.hpp>  // the base's virtual functions for every PointInT

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

namespace olsa {

template <typename PointInT>
ScanReconstruction<PointInT>::ScanReconstruction() {
  // The pipeline finds its own neighbourhoods: no search tree needed.
  this->check_tree_ = false;
}

template <typename PointInT>
void ScanReconstruction<PointInT>::resetResults() {
  result_ = Result{};
  skipped_points_ = 0;
  last_error_.clear();
}

template <typename PointInT>
void ScanReconstruction<PointInT>::fail(const char* function, const std::string& message) {
  // The pipeline's messages start with "olsa: "; the bracket already says so.
  const std::string text = message.rfind("olsa: ", 0) == 0 ? message.substr(6) : message;
  last_error_ = text;
  PCL_ERROR("[olsa::%s::%s] %s\n", getClassName().c_str(), function, text.c_str());
}

template <typename PointInT>
void ScanReconstruction<PointInT>::reconstruct(pcl::PolygonMesh& output) {
  output.cloud = pcl::PCLPointCloud2{};
  output.polygons.clear();
  resetResults();
  // pcl::SurfaceReconstruction::reconstruct dereferences input_ before checking it.
  if (!input_) {
    fail("reconstruct", "no input cloud given (setInputCloud)");
    return;
  }
  output.header = input_->header;
  if (!initCompute()) {
    fail("reconstruct", "invalid input cloud or indices");
    return;
  }
  performReconstruction(output);
  deinitCompute();
}

template <typename PointInT>
void ScanReconstruction<PointInT>::reconstruct(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) {
  points.clear();
  polygons.clear();
  resetResults();
  if (!input_) {
    fail("reconstruct", "no input cloud given (setInputCloud)");
    return;
  }
  points.header = input_->header;
  if (!initCompute()) {
    fail("reconstruct", "invalid input cloud or indices");
    return;
  }
  performReconstruction(points, polygons);
  deinitCompute();
}

template <typename PointInT>
void ScanReconstruction<PointInT>::performReconstruction(pcl::PolygonMesh& output) {
  pcl::PointCloud<PointInT> points;
  std::vector<pcl::Vertices> polygons;
  output.polygons.clear();
  if (!compute(points, polygons)) {
    output.cloud = pcl::PCLPointCloud2{};
    output.cloud.header = input_->header;
    return;
  }
  pcl::toPCLPointCloud2(points, output.cloud);
  output.polygons = std::move(polygons);
}

template <typename PointInT>
void ScanReconstruction<PointInT>::performReconstruction(pcl::PointCloud<PointInT>& points,
                                                         std::vector<pcl::Vertices>& polygons) {
  if (!compute(points, polygons)) {
    points.clear();
    polygons.clear();
  }
}

template <typename PointInT>
bool ScanReconstruction<PointInT>::compute(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) {
  points.clear();
  polygons.clear();
  points.header = input_->header;

  // The selected points in double precision; the pipeline drops (and counts) non-finite ones.
  std::vector<Eigen::Vector3d> xyz;
  xyz.reserve(indices_->size());
  std::size_t nonfinite = 0;
  for (const auto index : *indices_) {
    const PointInT& p = (*input_)[static_cast<std::size_t>(index)];
    const Eigen::Vector3d q(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z));
    if (!q.allFinite()) ++nonfinite;
    xyz.push_back(q);
  }
  skipped_points_ = nonfinite;

  Result result;
  try {
    result = surface::reconstructScan(xyz, options_);
  } catch (const std::exception& e) {
    fail("reconstruct", e.what());
    return false;
  }

  const std::size_t n = result.vertices.size();
  points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    PointInT& p = points[i];
    p.x = static_cast<float>(result.vertices[i].x());
    p.y = static_cast<float>(result.vertices[i].y());
    p.z = static_cast<float>(result.vertices[i].z());
  }
  points.width = static_cast<std::uint32_t>(n);
  points.height = 1;
  points.is_dense = true;

  if constexpr (pcl::traits::has_normal_v<PointInT>) {
    // Area-weighted vertex normals (the triangles are oriented consistently, so they agree with
    // the surface's side: outward on a closed model).
    std::vector<Eigen::Vector3d> normals(n, Eigen::Vector3d::Zero());
    for (const auto& t : result.triangles) {
      const Eigen::Vector3d& a = result.vertices[static_cast<std::size_t>(t[0])];
      const Eigen::Vector3d& b = result.vertices[static_cast<std::size_t>(t[1])];
      const Eigen::Vector3d& c = result.vertices[static_cast<std::size_t>(t[2])];
      const Eigen::Vector3d area = (b - a).cross(c - a);
      for (const auto v : t) normals[static_cast<std::size_t>(v)] += area;
    }
    // A vertex without area around it gets its shell's projection normal (the shells' vertices
    // come one shell after the other).
    std::size_t i = 0;
    for (std::size_t s = 0; s <= result.shells.size(); ++s) {
      const bool in_shell = s < result.shells.size();
      const std::size_t end = in_shell ? std::min(n, i + static_cast<std::size_t>(result.shells[s].vertices)) : n;
      const Eigen::Vector3d fallback = in_shell ? result.shells[s].normal : Eigen::Vector3d::UnitZ();
      for (; i < end; ++i) {
        const double length = normals[i].norm();
        const Eigen::Vector3d unit = length > 0.0 ? Eigen::Vector3d(normals[i] / length) : fallback;
        points[i].normal_x = static_cast<float>(unit.x());
        points[i].normal_y = static_cast<float>(unit.y());
        points[i].normal_z = static_cast<float>(unit.z());
      }
    }
  }

  polygons.resize(result.triangles.size());
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    polygons[t].vertices = {static_cast<pcl::index_t>(result.triangles[t][0]),
                            static_cast<pcl::index_t>(result.triangles[t][1]),
                            static_cast<pcl::index_t>(result.triangles[t][2])};
  }

  skipped_points_ = result.skipped_points;
  result_ = std::move(result);
  return true;
}

}  // namespace olsa
