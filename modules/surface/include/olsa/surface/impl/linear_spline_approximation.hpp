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
void LinearSplineApproximation<PointInT>::resetResults() {
  stats_ = Statistics{};
  world_vertices_.clear();
  frame_ = geometry::ProjectionFrame{};
}

template <typename PointInT>
bool LinearSplineApproximation<PointInT>::compute(pcl::PointCloud<PointInT>& points,
                                                  std::vector<pcl::Vertices>& polygons) {
  // The selected points in double precision; the pipeline drops (and counts) non-finite ones.
  std::size_t nonfinite = 0;
  const std::vector<Eigen::Vector3d> xyz = selectedPoints(nonfinite);
  skipped_points_ = nonfinite;

  surface::PlaneChoice plane;
  switch (plane_source_) {
    case PlaneSource::LeastSquares:
      plane = surface::PlaneChoice::leastSquares();
      break;
    case PlaneSource::Given:
      plane = surface::PlaneChoice::fromPlane(plane_);
      break;
    case PlaneSource::SensorViewpoint: {
      const Eigen::Quaterniond orientation = input_->sensor_orientation_.template cast<double>();
      const Eigen::Vector3d view = orientation.normalized() * Eigen::Vector3d::UnitZ();
      plane = surface::PlaneChoice::fromViewDirection(view);
      break;
    }
  }

  surface::HeightFieldResult result;
  try {
    result = surface::reconstructHeightField(xyz, plane, options_, force_);
  } catch (const std::exception& e) {
    fail("reconstruct", e.what());
    return false;
  }

  // Triangles counter-clockwise seen from +n: a vertex without area gets +n as its normal.
  const Eigen::Vector3d n = result.frame.n;
  fillMesh(result.vertices, result.triangles, [&n](std::size_t) { return n; }, points, polygons);

  stats_ = result.result.stats;
  skipped_points_ = result.skipped_points;
  world_vertices_ = std::move(result.vertices);
  frame_ = result.frame;
  return true;
}

}  // namespace olsa
