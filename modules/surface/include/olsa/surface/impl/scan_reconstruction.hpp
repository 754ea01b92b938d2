#pragma once
// Implementation of olsa::ScanReconstruction (see the header). Included by
// src/scan_reconstruction.cpp for the precompiled point types, or by users with
// PCL_NO_PRECOMPILE for others.

#include <olsa/surface/scan_pipeline.h>
#include <olsa/surface/scan_reconstruction.h>
#include <olsa/surface/impl/reconstruction_base.hpp>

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
ScanReconstruction<PointInT>::ScanReconstruction() = default;

template <typename PointInT>
void ScanReconstruction<PointInT>::resetResults() {
  result_ = Result{};
}

template <typename PointInT>
bool ScanReconstruction<PointInT>::compute(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) {
  // The selected points in double precision; the pipeline drops (and counts) non-finite ones.
  std::size_t nonfinite = 0;
  const std::vector<Eigen::Vector3d> xyz = selectedPoints(nonfinite);
  skipped_points_ = nonfinite;

  Result result;
  try {
    if constexpr (pcl::traits::has_normal_v<PointInT>) {
      if ((options_.cut_mode == CutMode::Patches || options_.cut_mode == CutMode::Best) && use_input_normals_) {
        // The input's normals, in the order of the selected points.
        surface::ScanOptions with_normals = options_;
        with_normals.normals.clear();
        with_normals.normals.reserve(xyz.size());
        for (const auto index : *indices_) {
          const PointInT& p = (*input_)[static_cast<std::size_t>(index)];
          with_normals.normals.emplace_back(p.normal_x, p.normal_y, p.normal_z);
        }
        result = surface::reconstructScan(xyz, with_normals);
      } else {
        result = surface::reconstructScan(xyz, options_);
      }
    } else {
      result = surface::reconstructScan(xyz, options_);
    }
  } catch (const std::exception& e) {
    fail("reconstruct", e.what());
    return false;
  }

  // A vertex without area around it gets its shell's projection normal (the shells' vertices
  // come one shell after the other).
  std::vector<std::size_t> shell_end;
  for (const auto& shell : result.shells)
    shell_end.push_back((shell_end.empty() ? 0 : shell_end.back()) + static_cast<std::size_t>(shell.vertices));
  fillMesh(result.vertices, result.triangles,
           [&](std::size_t i) {
             const auto it = std::upper_bound(shell_end.begin(), shell_end.end(), i);
             return it == shell_end.end() ? Eigen::Vector3d(Eigen::Vector3d::UnitZ())
                                          : result.shells[static_cast<std::size_t>(it - shell_end.begin())].normal;
           },
           points, polygons);

  skipped_points_ = result.skipped_points;
  result_ = std::move(result);
  return true;
}

}  // namespace olsa
