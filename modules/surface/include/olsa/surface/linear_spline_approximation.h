#pragma once
// olsa::LinearSplineApproximation: the simulated-annealing optimal linear spline approximation
// of a height-field-like scan as a PCL surface reconstruction.
//
//   olsa::LinearSplineApproximation<pcl::PointXYZ> lsa;
//   lsa.setInputCloud(cloud);
//   lsa.setNumberOfVertices(400);
//   pcl::PolygonMesh mesh;
//   lsa.reconstruct(mesh);            // empty mesh + PCL_ERROR on failure
//   lsa.getStatistics().final_rms;
//
// The input points (all of them, or those of setIndices) are projected onto a plane: by default
// their least-squares plane, or setProjectionPlane(a, b, c, d), or the PCD sensor's view
// direction (setUseSensorViewpoint(true)). The optimizer then finds a triangulation with exactly
// getNumberOfVertices() vertices, and heights for them, minimizing the squared height residuals
// of the points. The output vertices are new points (not input points): mesh.cloud holds them as
// PointInT (x, y, z set; normal_x/y/z, if PointInT has them, the area-weighted vertex normal;
// other fields default-initialized). Every triangle is counter-clockwise seen from the side the
// plane normal n points to, so its right-hand normal points along +n. With the least-squares
// plane n has a positive largest component; with setProjectionPlane it is (a, b, c); with the
// sensor viewpoint it is -(sensor_orientation * (0, 0, 1)), i.e. the mesh faces the sensor.
//
// Non-finite points are skipped (getSkippedPoints()). Everything is computed in double precision
// after re-centring (see olsa/surface/height_field_reconstruction.h); getWorldVertices() gives
// the vertices in double precision, as float32 cannot hold UTM-sized coordinates exactly.
//
// Precompiled for pcl::PointXYZ, pcl::PointXYZI, pcl::PointNormal, pcl::PointXYZRGB and
// pcl::PointXYZRGBNormal; for other point types
// define PCL_NO_PRECOMPILE or include <olsa/surface/impl/linear_spline_approximation.hpp>.

#include <olsa/annealing/options.h>
#include <olsa/annealing/result.h>
#include <olsa/geometry/projection.h>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <olsa/surface/reconstruction_base.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace olsa {

template <typename PointInT>
class LinearSplineApproximation : public ReconstructionBase<PointInT> {
 public:
  using Ptr = std::shared_ptr<LinearSplineApproximation<PointInT>>;
  using ConstPtr = std::shared_ptr<const LinearSplineApproximation<PointInT>>;
  using PointCloudIn = pcl::PointCloud<PointInT>;
  using Statistics = annealing::Statistics;

  using ReconstructionBase<PointInT>::input_;
  using ReconstructionBase<PointInT>::indices_;

  enum class PlaneSource : std::uint8_t { Automatic, LeastSquares, Given, SensorViewpoint };

  LinearSplineApproximation();
  ~LinearSplineApproximation() override = default;

  // reconstruct(pcl::PolygonMesh&) and reconstruct(points, polygons), the optimizer's parameters
  // (setNumberOfVertices, setIterations, setSeed, ..., setForce) and getWorldVertices(): see
  // ReconstructionBase.

  // --- Projection plane ----------------------------------------------------------------------------
  /// Project onto a*x + b*y + c*z + d = 0 (normal (a, b, c), its sign kept: the mesh faces it).
  void setProjectionPlane(double a, double b, double c, double d) { setProjectionPlane(Eigen::Vector4d(a, b, c, d)); }
  void setProjectionPlane(const Eigen::Vector4d& abcd) {
    plane_ = abcd;
    plane_source_ = PlaneSource::Given;
  }
  /// The given plane (meaningful when getPlaneSource() == PlaneSource::Given).
  const Eigen::Vector4d& getProjectionPlane() const { return plane_; }
  /// The least-squares plane of the input (the paper's choice).
  void setUseLeastSquaresPlane() { plane_source_ = PlaneSource::LeastSquares; }
  /// Back to the default: the least-squares plane, or the plane normal to a coordinate axis where
  /// that one folds clearly less (segmentation::chooseProjectionPlane; a range scan in its
  /// scanner's frame, an airborne tile).
  void setUseAutomaticPlane() { plane_source_ = PlaneSource::Automatic; }
  /// Project along the input cloud's sensor view direction, sensor_orientation_ * (0, 0, 1); the
  /// plane normal is its opposite (the mesh faces the sensor). false: back to the automatic plane.
  void setUseSensorViewpoint(bool use) {
    if (use) {
      plane_source_ = PlaneSource::SensorViewpoint;
    } else if (plane_source_ == PlaneSource::SensorViewpoint) {
      plane_source_ = PlaneSource::Automatic;
    }
  }
  bool getUseSensorViewpoint() const { return plane_source_ == PlaneSource::SensorViewpoint; }
  PlaneSource getPlaneSource() const { return plane_source_; }

  // --- Results of the last reconstruct() -------------------------------------------------------
  /// The optimizer's statistics of the last reconstruction (all zero after a failure).
  const Statistics& getStatistics() const;
  /// The projection frame of the last reconstruction (world coordinates).
  const geometry::ProjectionFrame& getProjectionFrame() const;

 protected:
  std::string getClassName() const override { return "LinearSplineApproximation"; }

 private:
  surface::ReconstructOptions pipelineOptions() const override;

  PlaneSource plane_source_ = PlaneSource::Automatic;
  Eigen::Vector4d plane_ = Eigen::Vector4d(0.0, 0.0, 1.0, 0.0);
};

}  // namespace olsa

#ifdef PCL_NO_PRECOMPILE
#include <olsa/surface/impl/linear_spline_approximation.hpp>
#endif
