#pragma once
// olsa::ReconstructionBase: what olsa's PCL surface reconstructions share: the optimizer's
// parameters (one setter/getter pair each, written here once), the one pipeline
// (surface::reconstruct) and its last result. PCL's SurfaceReconstruction::reconstruct
// dereferences the input before checking it and leaves the output as it was on failure; ours
// check first, report with PCL_ERROR("[olsa::<class>::reconstruct] ...") and always leave an empty
// mesh on failure. A subclass says how it splits the cloud (pipelineOptions()) and its name
// (getClassName()).
//
// The mesh: the vertices as PointInT (x, y, z; with normals in PointInT, the area-weighted vertex
// normal, or its shell's projection normal for a vertex without area) and pcl::Vertices.

#include <olsa/annealing/options.h>
#include <olsa/io/attributes.h>
#include <olsa/surface/scan_pipeline.h>

#include <pcl/PolygonMesh.h>
#include <pcl/Vertices.h>
#include <pcl/point_cloud.h>
#include <pcl/surface/reconstruction.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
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

  using InitMode = annealing::InitMode;
  using HeightMode = annealing::HeightMode;
  using DomainMode = annealing::DomainMode;
  using ProgressCallback = std::function<void(const annealing::Progress&)>;

  ReconstructionBase();
  ~ReconstructionBase() override = default;

  /// Fills `output` with the mesh; on any failure prints PCL_ERROR and leaves `output` empty (no
  /// vertices, no polygons). Does not need a search tree.
  void reconstruct(pcl::PolygonMesh& output) override;
  /// The same, with the vertices as a point cloud and the triangles as index triples.
  void reconstruct(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) override;

  // --- Optimizer parameters: olsa::annealing::Options (its defaults apply until set) ------------
  /// Exact vertex count of the mesh (with a split: of the whole model, split over the
  /// sub-domains); at least the hull corners, at most the distinct sites.
  void setNumberOfVertices(int vertices) { options_.annealing.vertices = vertices; }
  int getNumberOfVertices() const { return options_.annealing.vertices; }
  /// Annealing steps (each sub-domain's); empty (default): automatic (annealing::defaultIterations).
  void setIterations(std::optional<std::int64_t> iterations) { options_.annealing.iterations = iterations; }
  std::optional<std::int64_t> getIterations() const { return options_.annealing.iterations; }
  /// The preset of the automatic step count (annealing::qualityFactor); empty (default): Default.
  void setQuality(std::optional<annealing::Quality> quality) { options_.annealing.quality = quality; }
  std::optional<annealing::Quality> getQuality() const { return options_.annealing.quality; }
  /// A time budget in seconds for the optimization (annealing::Options::seconds; with a split,
  /// shared by the sub-domains, annealing::timeShares); empty (default): none. Not with levels
  /// or an error bound.
  void setSeconds(std::optional<double> seconds) { options_.annealing.seconds = seconds; }
  std::optional<double> getSeconds() const { return options_.annealing.seconds; }
  /// The same seed gives the same mesh (sub-domain i uses seed + i).
  void setSeed(std::uint64_t seed) { options_.annealing.seed = seed; }
  std::uint64_t getSeed() const { return options_.annealing.seed; }
  /// Probability that a step moves a vertex (else it swaps an edge).
  void setMoveVertexProbability(double p) { options_.annealing.move_vertex = p; }
  double getMoveVertexProbability() const { return options_.annealing.move_vertex; }
  /// Move a vertex anywhere when its platelet error < factor * E; empty: automatic (1 / vertices).
  void setLocalFactor(std::optional<double> factor) { options_.annealing.local_factor = factor; }
  std::optional<double> getLocalFactor() const { return options_.annealing.local_factor; }
  /// Temperature factor between levels, in (0, 1).
  void setCooling(double cooling) { options_.annealing.cooling = cooling; }
  double getCooling() const { return options_.annealing.cooling; }
  /// Steps per temperature level; empty: automatic (iterations / 100).
  void setStepsPerTemperature(std::optional<std::int64_t> steps) { options_.annealing.steps_per_temperature = steps; }
  std::optional<std::int64_t> getStepsPerTemperature() const { return options_.annealing.steps_per_temperature; }
  /// The start temperature accepts the sampled bad steps with this mean probability, in (0, 1);
  /// empty: automatic (annealing::Options::start_acceptance).
  void setStartAcceptance(std::optional<double> acceptance) { options_.annealing.start_acceptance = acceptance; }
  std::optional<double> getStartAcceptance() const { return options_.annealing.start_acceptance; }
  /// Multiplies the start temperature; empty: 1.
  void setStartTemperatureFactor(std::optional<double> factor) { options_.annealing.start_temperature_factor = factor; }
  std::optional<double> getStartTemperatureFactor() const { return options_.annealing.start_temperature_factor; }
  /// Steps sampled to estimate the start temperature.
  void setTrialSteps(std::int64_t steps) { options_.annealing.trial_steps = steps; }
  std::int64_t getTrialSteps() const { return options_.annealing.trial_steps; }
  void setInitMode(InitMode mode) { options_.annealing.init = mode; }
  InitMode getInitMode() const { return options_.annealing.init; }
  void setHeightMode(HeightMode mode) { options_.annealing.heights = mode; }
  HeightMode getHeightMode() const { return options_.annealing.heights; }
  /// Hull (the paper, the default) or Data: only triangles whose surface lies near the data are
  /// output, every vertex on them (annealing::DomainMode).
  void setDomain(DomainMode mode) { options_.annealing.domain = mode; }
  DomainMode getDomain() const { return options_.annealing.domain; }
  /// Global least-squares refit every K steps (0: at the end only; annealing::kRefitEveryLevel:
  /// at the end of every temperature level).
  void setRefitEvery(std::int64_t steps) { options_.annealing.refit_every = steps; }
  std::int64_t getRefitEvery() const { return options_.annealing.refit_every; }
  /// Least-squares heights: weight of the pull toward the data heights (annealing::Options).
  void setHeightPrior(double weight) { options_.annealing.height_prior = weight; }
  double getHeightPrior() const { return options_.annealing.height_prior; }
  /// Recompute E from scratch every level and compare (slow; for tests).
  void setDebugChecks(bool on) { options_.annealing.debug_checks = on; }
  bool getDebugChecks() const { return options_.annealing.debug_checks; }
  /// Called once per temperature level (of a single sub-domain only: several run in parallel).
  void setProgressCallback(ProgressCallback callback) { options_.annealing.progress = std::move(callback); }
  /// All optimizer parameters at once (vertices: the whole model's budget).
  void setOptions(const annealing::Options& options) { options_.annealing = options; }
  const annealing::Options& getOptions() const { return options_.annealing; }
  /// Optimize what fails the height-field check (by default refused with PCL_ERROR).
  void setForce(bool force) { options_.force = force; }
  bool getForce() const { return options_.force; }

  // --- Results of the last reconstruct() -------------------------------------------------------
  /// Non-finite input points skipped by the last reconstruction.
  std::size_t getSkippedPoints() const { return skipped_points_; }
  /// The message of the last failure ("" after a success).
  const std::string& getLastError() const { return last_error_; }
  /// The mesh vertices of the last reconstruction in double precision (world coordinates; empty
  /// after a failure): float32 cannot hold UTM-sized coordinates exactly.
  const std::vector<Eigen::Vector3d>& getWorldVertices() const;
  /// The last successful reconstruction (every level, shells, stitching counts, split trials).
  const surface::Reconstruction& getReconstruction() const { return result_; }

 protected:
  void performReconstruction(pcl::PolygonMesh& output) override;
  void performReconstruction(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) override;

  /// The pipeline's options for this run: options_ with the subclass's split and plane.
  virtual surface::ReconstructOptions pipelineOptions() const = 0;
  /// Both reconstruct()s: clears the results, checks the input, copies its header into `header`
  /// and runs initCompute(); false after fail().
  bool begin(pcl::PCLHeader& header);
  /// Runs surface::reconstruct on the selected points; fills `points` and `polygons`, or returns
  /// false after fail().
  bool compute(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons);
  /// PCL_ERROR("[olsa::<class>::<function>] message") and getLastError(); a leading "olsa: " of
  /// the core's messages is dropped (the bracket says it).
  void fail(const char* function, const std::string& message);

  /// The points of indices_ in double precision; `nonfinite` counts those with NaN/Inf (kept:
  /// the pipeline drops and counts them itself).
  std::vector<Eigen::Vector3d> selectedPoints(std::size_t& nonfinite) const;
  /// The colours (with rgb in PointInT) and intensities (with intensity) of the finite selected
  /// points, and those points.
  io::Attributes selectedAttributes(std::vector<Eigen::Vector3d>& finite_points) const;
  /// Vertices (as float32 PointInT) and triangles into `points` and `polygons`; with normals in
  /// PointInT, the area-weighted vertex normal, or fallback_normal(i) for a vertex without area;
  /// with rgb or intensity, the vertex's from `attributes` (see surface::transferAttributes).
  static void fillMesh(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<std::int32_t, 3>>& triangles,
                       const std::function<Eigen::Vector3d(std::size_t)>& fallback_normal, const io::Attributes& attributes,
                       pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons);

  surface::ReconstructOptions options_;
  surface::Reconstruction result_;
  std::size_t skipped_points_ = 0;
  std::string last_error_;
};

}  // namespace olsa

#ifdef PCL_NO_PRECOMPILE
#include <olsa/surface/impl/reconstruction_base.hpp>
#endif
