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
surface::ReconstructOptions ScanReconstruction<PointInT>::pipelineOptions() const {
  surface::ReconstructOptions options = options_;
  if constexpr (pcl::traits::has_normal_v<PointInT>) {
    if ((options.split == Split::Patches || options.split == Split::Auto) && use_input_normals_) {
      // The input's normals, in the order of the selected points.
      options.normals.clear();
      options.normals.reserve(indices_->size());
      for (const auto index : *indices_) {
        const PointInT& p = (*input_)[static_cast<std::size_t>(index)];
        options.normals.emplace_back(p.normal_x, p.normal_y, p.normal_z);
      }
    }
  }
  return options;
}

}  // namespace olsa
