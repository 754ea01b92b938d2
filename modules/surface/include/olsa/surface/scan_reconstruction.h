#pragma once
// olsa::ScanReconstruction: the whole pipeline of the paper on a general scan (a closed object, or
// any cloud that is not one height field) as a PCL surface reconstruction: cut it into height-field
// sub-domains with half-spaces, optimize every sub-domain by simulated annealing in parallel, and
// stitch the shells into one mesh (see olsa/surface/scan_pipeline.h).
//
//   olsa::ScanReconstruction<pcl::PointXYZ> scan;
//   scan.setInputCloud(cloud);
//   scan.setBestSplit(true);          // or setSurfacePatches, setAutomaticCuts, setCuts; default: none
//   scan.setNumberOfVertices(2000);   // the whole model's budget
//   pcl::PolygonMesh mesh;
//   scan.reconstruct(mesh);           // empty mesh + PCL_ERROR on failure
//   scan.getResult().stitch.boundary_edges;
//
// The input points (all of them, or those of setIndices) are cut in one of five ways
// (getCutMode()): not at all (CutMode::None: one sub-domain projected onto the least-squares plane
// of the input, exactly as olsa::LinearSplineApproximation does), by the given half-spaces
// (setCuts: CutMode::Given), by half-spaces chosen automatically (setAutomaticCuts(true):
// CutMode::Automatic, segmentation::chooseCuts), or into surface patches (setSurfacePatches(true):
// CutMode::Patches, segmentation::choosePatches: connected parts facing one of six directions, each
// projected along its mean normal and trimmed to its data; for PointInT with normals the input's
// own, see setUseInputNormals), or the better of the last two (setBestSplit(true): CutMode::Best,
// see surface::CutMode). Cuts are applied in order to what is left; each cut
// selects the points in its half-space, projected along its normal, and the remainder is projected
// onto its own least-squares plane (see olsa/segmentation/half_space_cuts.h). Every sub-domain must pass
// the height-field check unless setForce(true). The vertex budget getNumberOfVertices() is split over
// the sub-domains (setBudgetRule), each sub-domain is optimized with its share of the budget and
// the annealing parameters below (the step count getIterations() applies to each sub-domain; seed
// getSeed() + sub-domain index, so the mesh does not depend on setNumberOfThreads), and the shells
// are joined by fill-the-gap triangles (setStitchOptions). The mesh has exactly
// getNumberOfVertices() vertices (unless the budget exceeds the distinct sites: an error).
//
// The output vertices are new points (not input points): mesh.cloud holds them as PointInT (x, y, z
// set; normal_x/y/z, if PointInT has them, the area-weighted vertex normal; other fields
// default-initialized), shell after shell. The polygons are the shells' triangles followed by the
// fill-the-gap triangles, oriented consistently over the whole model: each closed component
// outward (positive signed volume), each open one the way most of its shells' area came in. With
// CutMode::None that is LinearSplineApproximation's convention: counter-clockwise seen from the
// side the least-squares plane's normal n points to (n has a positive largest component).
//
// Non-finite points are skipped (getSkippedPoints()). Everything is computed in double precision
// after re-centring; getWorldVertices() gives the vertices in double precision, as float32 cannot
// hold UTM-sized coordinates exactly. getResult() describes the last run without the mesh: the
// cuts used, one summary per shell (points, vertices, projection normal, statistics) and the
// stitching counts (boundary edges, non-manifold edges, components).
//
// Precompiled for pcl::PointXYZ, pcl::PointXYZI and pcl::PointNormal; for other point types
// define PCL_NO_PRECOMPILE or include <olsa/surface/impl/scan_reconstruction.hpp>.

#include <olsa/annealing/options.h>
#include <olsa/annealing/parallel.h>
#include <olsa/surface/scan_pipeline.h>
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/half_space_cuts.h>
#include <olsa/stitching/stitching.h>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <olsa/surface/reconstruction_base.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace olsa {

template <typename PointInT>
class ScanReconstruction : public ReconstructionBase<PointInT> {
 public:
  using Ptr = std::shared_ptr<ScanReconstruction<PointInT>>;
  using ConstPtr = std::shared_ptr<const ScanReconstruction<PointInT>>;
  using PointCloudIn = pcl::PointCloud<PointInT>;
  using InitMode = annealing::InitMode;
  using HeightMode = annealing::HeightMode;
  using BudgetRule = annealing::BudgetRule;
  using CutMode = surface::CutMode;
  using HalfSpace = segmentation::HalfSpace;
  using Result = surface::ScanResult;

  using ReconstructionBase<PointInT>::input_;
  using ReconstructionBase<PointInT>::indices_;

  ScanReconstruction();
  ~ScanReconstruction() override = default;

  // reconstruct(pcl::PolygonMesh&) and reconstruct(points, polygons): see ReconstructionBase (an
  // empty mesh and PCL_ERROR on any failure; no search tree needed).

  // --- Optimizer parameters: olsa::annealing::Options (its defaults apply until set) ------------
  /// Exact vertex count of the whole mesh, split over the sub-domains; at least the sum of their
  /// hull corners, at most their distinct sites.
  void setNumberOfVertices(int vertices) { options_.annealing.vertices = vertices; }
  int getNumberOfVertices() const { return options_.annealing.vertices; }
  /// Annealing steps per sub-domain; -1 (default): automatic, annealing::defaultIterations of the
  /// sub-domain's share of the vertices (with several sub-domains at least
  /// ScanOptions::sub_domain_min_iterations each, not 2M).
  void setIterations(std::int64_t iterations) { options_.annealing.iterations = iterations; }
  std::int64_t getIterations() const { return options_.annealing.iterations; }
  /// Seed of the random generator (sub-domain i uses seed + i); the same seed gives the same mesh.
  void setSeed(std::uint64_t seed) { options_.annealing.seed = seed; }
  std::uint64_t getSeed() const { return options_.annealing.seed; }
  /// Probability that a step moves a vertex rather than swapping an edge, in [0, 1].
  void setMoveVertexProbability(double p) { options_.annealing.move_vertex = p; }
  double getMoveVertexProbability() const { return options_.annealing.move_vertex; }
  /// A vertex moves globally if its platelet error < factor * E; -1 (default): automatic.
  void setLocalFactor(double factor) { options_.annealing.local_factor = factor; }
  double getLocalFactor() const { return options_.annealing.local_factor; }
  /// Temperature factor between levels, in (0, 1).
  void setCooling(double cooling) { options_.annealing.cooling = cooling; }
  double getCooling() const { return options_.annealing.cooling; }
  /// Steps per temperature level; -1 (default): iterations / 100.
  void setStepsPerTemperature(std::int64_t steps) { options_.annealing.steps_per_temperature = steps; }
  std::int64_t getStepsPerTemperature() const { return options_.annealing.steps_per_temperature; }
  /// Multiplies the estimated start temperature; -1 (default): automatic (by init mode).
  void setStartTemperatureFactor(double factor) { options_.annealing.start_temperature_factor = factor; }
  double getStartTemperatureFactor() const { return options_.annealing.start_temperature_factor; }
  /// Steps sampled to estimate the start temperature.
  void setTrialSteps(std::int64_t steps) { options_.annealing.trial_steps = steps; }
  std::int64_t getTrialSteps() const { return options_.annealing.trial_steps; }
  /// Initial configuration (random, greedy, greedy_max).
  void setInitMode(InitMode mode) { options_.annealing.init = mode; }
  InitMode getInitMode() const { return options_.annealing.init; }
  /// Vertex heights: least squares or the data heights the vertices sit on.
  void setHeightMode(HeightMode mode) { options_.annealing.heights = mode; }
  HeightMode getHeightMode() const { return options_.annealing.heights; }
  /// Global least-squares refit every K steps; 0: at the end only.
  void setRefitEvery(std::int64_t steps) { options_.annealing.refit_every = steps; }
  std::int64_t getRefitEvery() const { return options_.annealing.refit_every; }
  /// Weight of the pull of least-squares heights toward the data heights (see
  /// annealing::Options::height_prior; 0: pure least squares).
  void setHeightPrior(double weight) { options_.annealing.height_prior = weight; }
  double getHeightPrior() const { return options_.annealing.height_prior; }
  /// Recompute E and check the triangulation every level (slow).
  void setDebugChecks(bool on) { options_.annealing.debug_checks = on; }
  bool getDebugChecks() const { return options_.annealing.debug_checks; }
  /// All optimizer parameters at once (vertices: the whole model's budget). Its progress callback
  /// is not called: the sub-domains run on several threads.
  void setOptions(const annealing::Options& options) { options_.annealing = options; }
  const annealing::Options& getOptions() const { return options_.annealing; }

  // --- Cuts ----------------------------------------------------------------------------------------
  /// Cut with these half-spaces (world coordinates), applied in order to what is left; the points
  /// no cut selects are the last sub-domain. Sets CutMode::Given.
  void setCuts(const std::vector<HalfSpace>& cuts) {
    options_.cuts = cuts;
    options_.cut_mode = CutMode::Given;
  }
  /// The given half-spaces (meaningful when getCutMode() == CutMode::Given).
  const std::vector<HalfSpace>& getCuts() const { return options_.cuts; }
  /// Choose the cuts automatically (segmentation::chooseCuts; a failure to find them is an error unless
  /// setForce(true)). false: back to no cuts, if the cuts were automatic.
  void setAutomaticCuts(bool automatic) {
    switchCutMode(CutMode::Automatic, automatic);
  }
  bool getAutomaticCuts() const { return options_.cut_mode == CutMode::Automatic; }
  /// Split into surface patches instead of half-spaces (segmentation::choosePatches: connected parts
  /// facing one of six directions; CutMode::Patches). false: back to no cuts, if it was patches.
  /// For a point type with normals (pcl::PointNormal) the input's own normals are used (see
  /// setUseInputNormals); otherwise they are estimated and oriented by propagation.
  void setSurfacePatches(bool patches) {
    switchCutMode(CutMode::Patches, patches);
  }
  bool getSurfacePatches() const { return options_.cut_mode == CutMode::Patches; }
  /// Choose between the automatic splits (CutMode::Best): a cloud that is one height field stays
  /// one field; otherwise the surface patches, kept if their model is one closed component, else
  /// also the half-space cuts, and the stitched model with fewer components, then fewer boundary
  /// edges (at a tie the patches). getResult().trials tells how each did. false: back to no cuts,
  /// if it was this.
  void setBestSplit(bool best) {
    switchCutMode(CutMode::Best, best);
  }
  bool getBestSplit() const { return options_.cut_mode == CutMode::Best; }
  /// Whether surface patches start from the input's normals when PointInT has them (default
  /// true; they must be oriented consistently, outward on a closed object).
  void setUseInputNormals(bool use) { use_input_normals_ = use; }
  bool getUseInputNormals() const { return use_input_normals_; }
  void setPatchOptions(const segmentation::PatchOptions& options) { options_.patches = options; }
  const segmentation::PatchOptions& getPatchOptions() const { return options_.patches; }
  /// None (default: one height field), Given (setCuts), Automatic (setAutomaticCuts), Patches
  /// (setSurfacePatches) or Best (setBestSplit).
  CutMode getCutMode() const { return options_.cut_mode; }
  /// Parameters of the automatic cuts (folded share allowed per cap, minimum cap size, ...).
  void setAutoCutOptions(const segmentation::AutoCutOptions& options) { options_.auto_cuts = options; }
  const segmentation::AutoCutOptions& getAutoCutOptions() const { return options_.auto_cuts; }

  // --- Budget, stitching, threads ------------------------------------------------------------------
  /// How the vertices are split over the sub-domains: by point count (default) or hull area.
  void setBudgetRule(BudgetRule rule) { options_.budget_rule = rule; }
  BudgetRule getBudgetRule() const { return options_.budget_rule; }
  /// Parameters of the fill-the-gap stitching (longest gap closed, longest strip between rungs).
  void setStitchOptions(const stitching::StitchOptions& options) { options_.stitch = options; }
  const stitching::StitchOptions& getStitchOptions() const { return options_.stitch; }
  /// Sub-domains optimized in parallel; 0 (default): hardware concurrency. The mesh is the same
  /// for every thread count.
  void setNumberOfThreads(unsigned threads) { options_.threads = threads; }
  unsigned getNumberOfThreads() const { return options_.threads; }
  /// Optimize sub-domains that fold over their projection plane, and what automatic cutting
  /// leaves when it gives up (by default both are refused with PCL_ERROR).
  void setForce(bool force) { options_.force = force; }
  bool getForce() const { return options_.force; }
  /// Everything at once (cuts, cut mode, projection plane of CutMode::None, budget rule, stitching,
  /// patches, trimming of the shells' hulls, front fill, threads, force and the annealing parameters).
  void setScanOptions(const surface::ScanOptions& options) { options_ = options; }
  const surface::ScanOptions& getScanOptions() const { return options_; }

  // --- Results of the last reconstruct() -------------------------------------------------------
  /// The last successful reconstruction without the mesh: the cuts used (world coordinates), one
  /// summary per shell, the stitching counts, the double-precision vertices and the triangles
  /// (empty after a failure).
  const Result& getResult() const { return result_; }
  // getSkippedPoints() and getLastError(): see ReconstructionBase.
  /// The mesh vertices of the last reconstruction in double precision (world coordinates).
  const std::vector<Eigen::Vector3d>& getWorldVertices() const { return result_.vertices; }

 protected:
  std::string getClassName() const override { return "ScanReconstruction"; }

 private:
  /// On: this mode; off: back to no cuts if it was this mode (else unchanged).
  void switchCutMode(CutMode mode, bool on) {
    if (on) options_.cut_mode = mode;
    else if (options_.cut_mode == mode) options_.cut_mode = CutMode::None;
  }

  using ReconstructionBase<PointInT>::fail;
  using ReconstructionBase<PointInT>::fillMesh;
  using ReconstructionBase<PointInT>::selectedPoints;
  using ReconstructionBase<PointInT>::skipped_points_;

  bool compute(pcl::PointCloud<PointInT>& points, std::vector<pcl::Vertices>& polygons) override;
  void resetResults() override;

  surface::ScanOptions options_;
  bool use_input_normals_ = true;

  Result result_;
};

}  // namespace olsa

#ifdef PCL_NO_PRECOMPILE
#include <olsa/surface/impl/scan_reconstruction.hpp>
#endif
