#pragma once
// Implementation of olsa::LinearSplineApproximation (see the header). Included by
// src/linear_spline_approximation.cpp for the precompiled point types, or by users with
// PCL_NO_PRECOMPILE for others.

#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/surface/linear_spline_approximation.h>
#include <olsa/surface/impl/reconstruction_base.hpp>

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/point_traits.h>
#include <pcl/surface/impl/reconstruction.hpp>  // the base's virtual functions for every PointInT

#include <Eigen/Geometry>

#include <cmath>
#include <exception>
#include <string>

namespace olsa {

template <typename PointInT>
LinearSplineApproximation<PointInT>::LinearSplineApproximation() = default;

template <typename PointInT>
const annealing::Statistics& LinearSplineApproximation<PointInT>::getStatistics() const {
  static const Statistics none;
  return this->result_.levels.empty() ? none : this->result_.finest().shells.front().stats;
}

template <typename PointInT>
const geometry::ProjectionFrame& LinearSplineApproximation<PointInT>::getProjectionFrame() const {
  static const geometry::ProjectionFrame none;
  return this->result_.levels.empty() ? none : this->result_.finest().shells.front().frame;
}

template <typename PointInT>
surface::ReconstructOptions LinearSplineApproximation<PointInT>::pipelineOptions() const {
  surface::ReconstructOptions options = this->options_;
  options.split = surface::Split::None;
  switch (plane_source_) {
    case PlaneSource::Automatic:
      options.plane = surface::PlaneChoice::automatic();
      break;
    case PlaneSource::LeastSquares:
      options.plane = surface::PlaneChoice::leastSquares();
      break;
    case PlaneSource::Given:
      options.plane = surface::PlaneChoice::fromPlane(plane_);
      break;
    case PlaneSource::SensorViewpoint: {
      const Eigen::Quaterniond orientation = input_->sensor_orientation_.template cast<double>();
      options.plane = surface::PlaneChoice::fromViewDirection(orientation.normalized() * Eigen::Vector3d::UnitZ());
      break;
    }
  }
  return options;
}

}  // namespace olsa
