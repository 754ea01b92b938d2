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
//   scan.getResult().finest().stitch.boundary_edges;
//
// The input points (all of them, or those of setIndices) are cut in one of five ways
// (getSplit()): not at all (Split::None: one sub-domain projected onto the least-squares plane
// of the input, exactly as olsa::LinearSplineApproximation does), by the given half-spaces
// (setCuts: Split::Given), by half-spaces chosen automatically (setAutomaticCuts(true):
// Split::HalfSpaces, segmentation::chooseCuts), or into surface patches (setSurfacePatches(true):
// Split::Patches, segmentation::choosePatches: connected parts facing one of six directions, each
// projected along its mean normal and trimmed to its data; for PointInT with normals the input's
// own, see setUseInputNormals), or the better of the last two (setBestSplit(true): Split::Auto,
// see surface::Split). Cuts are applied in order to what is left; each cut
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
// Split::None that is LinearSplineApproximation's convention: counter-clockwise seen from the
// side the least-squares plane's normal n points to (n has a positive largest component).
//
// Non-finite points are skipped (getSkippedPoints()). Everything is computed in double precision
// after re-centring; getWorldVertices() gives the vertices in double precision, as float32 cannot
// hold UTM-sized coordinates exactly. getResult() describes the last run without the mesh: the
// cuts used, one summary per shell (points, vertices, projection normal, statistics) and the
// stitching counts (boundary edges, non-manifold edges, components).
//
// Precompiled for pcl::PointXYZ, pcl::PointXYZI, pcl::PointNormal, pcl::PointXYZRGB and
// pcl::PointXYZRGBNormal; for other point types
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
  using BudgetRule = annealing::BudgetRule;
  using Split = surface::Split;
  using HalfSpace = segmentation::HalfSpace;
  using Result = surface::Reconstruction;

  using ReconstructionBase<PointInT>::input_;
  using ReconstructionBase<PointInT>::indices_;

  ScanReconstruction();
  ~ScanReconstruction() override = default;

  // reconstruct(pcl::PolygonMesh&) and reconstruct(points, polygons), the optimizer's parameters
  // (setNumberOfVertices: the whole model's budget; setIterations: each sub-domain's steps,
  // automatic by default from its share, with several sub-domains at least
  // ReconstructOptions::sub_domain_min_iterations; setSeed: sub-domain i uses seed + i; ...;
  // setForce: also what automatic cutting leaves when it gives up) and getWorldVertices(): see
  // ReconstructionBase.

  // --- Cuts ----------------------------------------------------------------------------------------
  /// Cut with these half-spaces (world coordinates), applied in order to what is left; the points
  /// no cut selects are the last sub-domain. Sets Split::Given.
  void setCuts(const std::vector<HalfSpace>& cuts) {
    options_.cuts = cuts;
    options_.split = Split::Given;
  }
  /// The given half-spaces (meaningful when getSplit() == Split::Given).
  const std::vector<HalfSpace>& getCuts() const { return options_.cuts; }
  /// Choose the cuts automatically (segmentation::chooseCuts; a failure to find them is an error unless
  /// setForce(true)). false: back to no cuts, if the cuts were automatic.
  void setAutomaticCuts(bool automatic) {
    switchSplit(Split::HalfSpaces, automatic);
  }
  bool getAutomaticCuts() const { return options_.split == Split::HalfSpaces; }
  /// Split into surface patches instead of half-spaces (segmentation::choosePatches: connected parts
  /// facing one of six directions; Split::Patches). false: back to no cuts, if it was patches.
  /// For a point type with normals (pcl::PointNormal) the input's own normals are used (see
  /// setUseInputNormals); otherwise they are estimated and oriented by propagation.
  void setSurfacePatches(bool patches) {
    switchSplit(Split::Patches, patches);
  }
  bool getSurfacePatches() const { return options_.split == Split::Patches; }
  /// Choose between the automatic splits (Split::Auto): a cloud that is one height field stays
  /// one field; otherwise the surface patches, kept if their model is one closed component, else
  /// also the half-space cuts, and the stitched model with fewer components, then fewer boundary
  /// edges (at a tie the patches). getResult().trials tells how each did. false: back to no cuts,
  /// if it was this.
  void setBestSplit(bool best) {
    switchSplit(Split::Auto, best);
  }
  bool getBestSplit() const { return options_.split == Split::Auto; }
  /// Whether surface patches start from the input's normals when PointInT has them (default
  /// true; they must be oriented consistently, outward on a closed object).
  void setUseInputNormals(bool use) { use_input_normals_ = use; }
  bool getUseInputNormals() const { return use_input_normals_; }
  void setPatchOptions(const segmentation::PatchOptions& options) { options_.patches = options; }
  const segmentation::PatchOptions& getPatchOptions() const { return options_.patches; }
  /// None (default: one height field), Given (setCuts), HalfSpaces (setAutomaticCuts), Patches
  /// (setSurfacePatches) or Auto (setBestSplit).
  Split getSplit() const { return options_.split; }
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
  /// Everything at once (cuts, cut mode, projection plane of Split::None, budget rule, stitching,
  /// patches, trimming of the shells' hulls, front fill, threads, force and the annealing parameters).
  void setReconstructOptions(const surface::ReconstructOptions& options) { options_ = options; }
  const surface::ReconstructOptions& getReconstructOptions() const { return options_; }

  // --- Results of the last reconstruct() -------------------------------------------------------
  /// The last successful reconstruction (every level, the cuts used in world coordinates, one
  /// summary per shell, the stitching counts, the split trials, the double-precision vertices and
  /// the triangles; empty after a failure). The same as getReconstruction().
  const Result& getResult() const { return this->result_; }
  // getSkippedPoints(), getLastError() and getWorldVertices(): see ReconstructionBase.

 protected:
  std::string getClassName() const override { return "ScanReconstruction"; }

 private:
  /// On: this mode; off: back to no cuts if it was this mode (else unchanged).
  void switchSplit(Split mode, bool on) {
    if (on) options_.split = mode;
    else if (options_.split == mode) options_.split = Split::None;
  }

  using ReconstructionBase<PointInT>::options_;

  surface::ReconstructOptions pipelineOptions() const override;

  bool use_input_normals_ = true;
};

}  // namespace olsa

#ifdef PCL_NO_PRECOMPILE
#include <olsa/surface/impl/scan_reconstruction.hpp>
#endif
