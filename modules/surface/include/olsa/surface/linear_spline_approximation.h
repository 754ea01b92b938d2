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
// Precompiled for pcl::PointXYZ, pcl::PointXYZI and pcl::PointNormal; for other point types
// define PCL_NO_PRECOMPILE or include <olsa/surface/impl/linear_spline_approximation.hpp>.

#include <olsa/annealing/options.h>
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
  using InitMode = annealing::InitMode;
  using HeightMode = annealing::HeightMode;
  using Statistics = annealing::Statistics;
  using ProgressCallback = std::function<void(const annealing::Progress&)>;

  using ReconstructionBase<PointInT>::input_;
  using ReconstructionBase<PointInT>::indices_;

  /// Where the projection plane comes from.
  enum class PlaneSource : std::uint8_t { LeastSquares, Given, SensorViewpoint };

  LinearSplineApproximation();
  ~LinearSplineApproximation() override = default;

  // reconstruct(pcl::PolygonMesh&) and reconstruct(points, polygons): see ReconstructionBase (an
  // empty mesh and PCL_ERROR on any failure; no search tree needed).

  // --- Optimizer parameters: olsa::annealing::Options (its defaults apply until set) ------------
  /// Exact vertex count of the mesh; at least the hull's corner count, at most the distinct sites.
  void setNumberOfVertices(int vertices) { options_.vertices = vertices; }
  int getNumberOfVertices() const { return options_.vertices; }
  /// Annealing steps; -1 (default): automatic, annealing::defaultIterations(vertices).
  void setIterations(std::int64_t iterations) { options_.iterations = iterations; }
  std::int64_t getIterations() const { return options_.iterations; }
  /// Seed of the random generator; the same seed gives the same mesh.
  void setSeed(std::uint64_t seed) { options_.seed = seed; }
  std::uint64_t getSeed() const { return options_.seed; }
  /// Probability that a step moves a vertex rather than swapping an edge, in [0, 1].
  void setMoveVertexProbability(double p) { options_.move_vertex = p; }
  double getMoveVertexProbability() const { return options_.move_vertex; }
  /// A vertex moves globally if its platelet error < factor * E; -1 (default): automatic.
  void setLocalFactor(double factor) { options_.local_factor = factor; }
  double getLocalFactor() const { return options_.local_factor; }
  /// Temperature factor between levels, in (0, 1).
  void setCooling(double cooling) { options_.cooling = cooling; }
  double getCooling() const { return options_.cooling; }
  /// Steps per temperature level; -1 (default): iterations / 100.
  void setStepsPerTemperature(std::int64_t steps) { options_.steps_per_temperature = steps; }
  std::int64_t getStepsPerTemperature() const { return options_.steps_per_temperature; }
  /// Multiplies the estimated start temperature; -1 (default): automatic (by init mode).
  void setStartTemperatureFactor(double factor) { options_.start_temperature_factor = factor; }
  double getStartTemperatureFactor() const { return options_.start_temperature_factor; }
  /// Steps sampled to estimate the start temperature.
  void setTrialSteps(std::int64_t steps) { options_.trial_steps = steps; }
  std::int64_t getTrialSteps() const { return options_.trial_steps; }
  /// Initial configuration (random, greedy, greedy_max).
  void setInitMode(InitMode mode) { options_.init = mode; }
  InitMode getInitMode() const { return options_.init; }
  /// Vertex heights: least squares or the data heights the vertices sit on.
  void setHeightMode(HeightMode mode) { options_.heights = mode; }
  HeightMode getHeightMode() const { return options_.heights; }
  /// Global least-squares refit every K steps; 0: at the end only.
  void setRefitEvery(std::int64_t steps) { options_.refit_every = steps; }
  std::int64_t getRefitEvery() const { return options_.refit_every; }
  /// Weight of the pull of least-squares heights toward the data heights (see
  /// annealing::Options::height_prior; 0: pure least squares).
  void setHeightPrior(double weight) { options_.height_prior = weight; }
  double getHeightPrior() const { return options_.height_prior; }
  /// Optimize even if the cloud folds over its projection plane (by default such a cloud is
  /// refused with PCL_ERROR: see surface::requireHeightField).
  void setForce(bool force) { force_ = force; }
  bool getForce() const { return force_; }
  /// Recompute E and check the triangulation every level (slow).
  void setDebugChecks(bool on) { options_.debug_checks = on; }
  bool getDebugChecks() const { return options_.debug_checks; }
  /// Called once per temperature level (default: none).
  void setProgressCallback(ProgressCallback callback) { options_.progress = std::move(callback); }
  /// All optimizer parameters at once.
  void setOptions(const annealing::Options& options) { options_ = options; }
  const annealing::Options& getOptions() const { return options_; }

  // --- Projection plane ----------------------------------------------------------------------------
  /// Project onto a*x + b*y + c*z + d = 0 (normal (a, b, c), its sign kept: the mesh faces it).
  void setProjectionPlane(double a, double b, double c, double d) { setProjectionPlane(Eigen::Vector4d(a, b, c, d)); }
  void setProjectionPlane(const Eigen::Vector4d& abcd) {
    plane_ = abcd;
    plane_source_ = PlaneSource::Given;
  }
  /// The given plane (meaningful when getPlaneSource() == PlaneSource::Given).
  const Eigen::Vector4d& getProjectionPlane() const { return plane_; }
  /// Back to the default: the least-squares plane of the input.
  void setUseLeastSquaresPlane() { plane_source_ = PlaneSource::LeastSquares; }
  /// Project along the input cloud's sensor view direction, sensor_orientation_ * (0, 0, 1); the
  /// plane normal is its opposite (the mesh faces the sensor). false: back to least squares.
  void setUseSensorViewpoint(bool use) {
    if (use) {
      plane_source_ = PlaneSource::SensorViewpoint;
    } else if (plane_source_ == PlaneSource::SensorViewpoint) {
      plane_source_ = PlaneSource::LeastSquares;
    }
  }
  bool getUseSensorViewpoint() const { return plane_source_ == PlaneSource::SensorViewpoint; }
  PlaneSource getPlaneSource() const { return plane_source_; }

  // --- Results of the last reconstruct() -------------------------------------------------------
  /// Statistics of the last successful reconstruction (all zero after a failure).
  const Statistics& getStatistics() const { return stats_; }
  // getSkippedPoints() and getLastError(): see ReconstructionBase.
  /// The mesh vertices of the last reconstruction in double precision (world coordinates).
  const std::vector<Eigen::Vector3d>& getWorldVertices() const { return world_vertices_; }
  /// The projection frame (world coordinates) of the last reconstruction.
  const geometry::ProjectionFrame& getProjectionFrame() const { return frame_; }

 protected:
  std::string getClassName() const override { return "LinearSplineApproximation"; }

 private:
  using ReconstructionBase<PointInT>::fail;
  using ReconstructionBase<PointInT>::fillMesh;
  using ReconstructionBase<PointInT>::selectedPoints;
  using ReconstructionBase<PointInT>::skipped_points_;

  bool compute(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) override;
  void resetResults() override;

  annealing::Options options_;
  bool force_ = false;
  PlaneSource plane_source_ = PlaneSource::LeastSquares;
  Eigen::Vector4d plane_ = Eigen::Vector4d(0.0, 0.0, 1.0, 0.0);

  Statistics stats_;
  std::vector<Eigen::Vector3d> world_vertices_;
  geometry::ProjectionFrame frame_;
};

}  // namespace olsa

#ifdef PCL_NO_PRECOMPILE
#include <olsa/surface/impl/linear_spline_approximation.hpp>
#endif
