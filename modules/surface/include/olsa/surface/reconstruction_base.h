#pragma once
// olsa::ReconstructionBase: what olsa's PCL surface reconstructions share. PCL's
// SurfaceReconstruction::reconstruct dereferences the input before checking it and leaves the
// output as it was on failure; ours check first, report with
// PCL_ERROR("[olsa::<class>::reconstruct] ...") and always leave an empty mesh on failure. A
// subclass implements compute() (the pipeline: PointInT points and polygons out, false after
// fail()) and resetResults() (its own result fields), plus getClassName().
//
// Helpers for compute(): selectedPoints() (the input's points of indices_ in double precision)
// and fillMesh() (vertices and triangles into PointInT points, with area-weighted vertex normals
// when PointInT has normals, and pcl::Vertices).

#include <pcl/PolygonMesh.h>
#include <pcl/Vertices.h>
#include <pcl/point_cloud.h>
#include <pcl/surface/reconstruction.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace olsa {

template <typename PointInT>
class ReconstructionBase : public pcl::SurfaceReconstruction<PointInT> {
 public:
  using pcl::SurfaceReconstruction<PointInT>::input_;
  using pcl::SurfaceReconstruction<PointInT>::indices_;
  using pcl::SurfaceReconstruction<PointInT>::initCompute;
  using pcl::SurfaceReconstruction<PointInT>::deinitCompute;

  ReconstructionBase();
  ~ReconstructionBase() override = default;

  /// Fills `output` with the mesh; on any failure prints PCL_ERROR and leaves `output` empty (no
  /// vertices, no polygons). Does not need a search tree.
  void reconstruct(pcl::PolygonMesh& output) override;
  /// The same, with the vertices as a point cloud and the triangles as index triples.
  void reconstruct(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) override;

  /// Non-finite input points skipped by the last reconstruction.
  std::size_t getSkippedPoints() const { return skipped_points_; }
  /// The message of the last failure ("" after a success).
  const std::string& getLastError() const { return last_error_; }

 protected:
  void performReconstruction(pcl::PolygonMesh& output) override;
  void performReconstruction(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) override;

  /// Runs the pipeline; fills `points` and `polygons`, or returns false after fail().
  virtual bool compute(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) = 0;
  /// Clears the subclass's results of the last run (called before every run).
  virtual void resetResults() = 0;
  /// Both reconstruct()s: clears the results, checks the input, copies its header into `header`
  /// and runs initCompute(); false after fail().
  bool begin(pcl::PCLHeader& header);
  /// PCL_ERROR("[olsa::<class>::<function>] message") and getLastError(); a leading "olsa: " of
  /// the core's messages is dropped (the bracket says it).
  void fail(const char* function, const std::string& message);

  /// The points of indices_ in double precision; `nonfinite` counts those with NaN/Inf (kept:
  /// the pipelines drop and count them themselves).
  std::vector<Eigen::Vector3d> selectedPoints(std::size_t& nonfinite) const;
  /// Vertices (as float32 PointInT) and triangles into `points` and `polygons`; with normals in
  /// PointInT, the area-weighted vertex normal, or fallback_normal(i) for a vertex without area.
  static void fillMesh(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<std::int32_t, 3>>& triangles,
                       const std::function<Eigen::Vector3d(std::size_t)>& fallback_normal, pcl::PointCloud<PointInT>& points,
                       std::vector<pcl::Vertices>& polygons);

  std::size_t skipped_points_ = 0;
  std::string last_error_;
};

}  // namespace olsa

#ifdef PCL_NO_PRECOMPILE
#include <olsa/surface/impl/reconstruction_base.hpp>
#endif
