#pragma once
// The whole pipeline of the paper on a general cloud: cut (section 2), optimize every sub-domain
// in parallel (section 3), stitch the shells (section 4). PCL-free interface (Eigen points in
// double precision); olsa::ScanReconstruction is the PCL face.
//
//   cuts: none (one sub-domain, the given plane choice), given half-spaces, automatic
//         half-spaces (segmentation::chooseCuts), surface patches (segmentation::choosePatches), or the
//         cleaner stitched model of the last two (CutMode::Best);
//   each sub-domain: its points, projected along its cut's normal (the remainder: its
//         least-squares plane, normal pointing away from the cloud's centroid), checked for
//         fold-over unless `force`;
//   budget: the vertex budget split over the sub-domains (annealing::splitBudget), each share
//         capped at its distinct sites;
//   optimize: annealing::approximateAll, sub-domain i with seed + i (thread count free);
//   trim (patches; optional otherwise): each shell loses the hull triangles its data does not
//         cover (webbing over concavities of its projection);
//   stitch: stitching::stitchShells, nearest boundary vertices by a FLANN kd-tree (patches: with
//         the front fill, whose triangles must lie within reach of the cloud, a second kd-tree).
//
// Precision: points are re-centred on the first finite point before anything else.

#include <olsa/annealing/options.h>
#include <olsa/annealing/parallel.h>
#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/half_space_cuts.h>
#include <olsa/segmentation/patches.h>
#include <olsa/stitching/shell_trimming.h>
#include <olsa/stitching/stitching.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::surface {

/// How the cloud is split: not at all, by given half-spaces, by half-spaces chosen automatically
/// (segmentation::chooseCuts), into surface patches grown from the normals (segmentation::choosePatches),
/// or the better of the last two (Best):
///   - a cloud that is one height field (chooseCuts makes no cut) stays one field;
///   - otherwise the surface patches run first; if their model is one closed component (at
///     every level of a hierarchy) it is kept: nothing can be cleaner, and a tie keeps them;
///   - otherwise the half-space cuts run too, and the model with fewer connected components,
///     then fewer boundary edges (summed over the levels), is kept (keptSplit). At a tie, or if
///     the half-space cutting gives up, the patches: they were closer to the data on every
///     closed object measured (docs/benchmarks.md). The caps win where a few small patches close
///     on their own (the dragon). If both refuse the cloud, the error gives both reasons (one if
///     they are the same).
///   Up to twice the time on a closed object; ScanResult::trials tells how each split did.
enum class CutMode : std::uint8_t { None, Given, Automatic, Patches, Best };

/// How one split of CutMode::Best did.
struct SplitTrial {
  CutMode mode = CutMode::Automatic;  ///< Automatic or Patches
  bool failed = false;                ///< it refused the cloud (message says why)
  std::string message;
  std::size_t components = 0, boundary_edges = 0;  ///< summed over the levels
  bool kept = false;
};

struct ScanOptions {
  annealing::Options annealing;                 ///< annealing.vertices is the whole model's budget
  CutMode cut_mode = CutMode::None;
  std::vector<segmentation::HalfSpace> cuts;        ///< CutMode::Given, world coordinates
  segmentation::AutoCutOptions auto_cuts;           ///< CutMode::Automatic
  segmentation::PatchOptions patches;               ///< CutMode::Patches (threads 0: ScanOptions::threads)
  /// CutMode::Patches (and the patch trial of Best): the scan's own normals, one per input point
  /// (oriented consistently, outward on a closed object); empty: estimated and oriented by
  /// propagation.
  std::vector<Eigen::Vector3d> normals;
  PlaneChoice plane = PlaneChoice::leastSquares();  ///< CutMode::None
  annealing::BudgetRule budget_rule = annealing::BudgetRule::Points;
  stitching::StitchOptions stitch;
  /// Remove the hull triangles of each shell that its data does not cover, from the outline
  /// inwards (stitching::keepSupportedTriangles), before stitching. Default: for surface patches
  /// only. Caps of automatic cuts keep their hulls: their skirts hold points (they span steep
  /// walls, not empty space), and trimming them opened seams the stitching could not close
  /// (docs/benchmarks.md).
  enum class Trim : std::uint8_t { Default, Never, Always } trim = Trim::Default;
  stitching::TrimOptions trim_options;
  /// Grow fill triangles over the whole boundary before closing gaps loop by loop
  /// (stitching::fillFront, each triangle checked against a kd-tree of the cloud: it must lie on
  /// the scanned surface). Default: for surface patches only (measured, docs/benchmarks.md: the
  /// dragon's patches have 3 boundary edges with it and trimming, 222 in a run with neither; on
  /// caps it left the chef with 9).
  enum class FrontFill : std::uint8_t { Default, Never, Always } front_fill = FrontFill::Default;
  /// With more than one sub-domain, each one's automatic step count is at least this (instead of
  /// annealing.min_iterations): 5,000 steps per vertex of its share, so the whole model takes
  /// about what one field of its size would, not 2M per part (34 surface patches of the dragon).
  std::int64_t sub_domain_min_iterations = 200000;
  bool force = false;       ///< optimize sub-domains that fail the height-field check
  unsigned threads = 0;     ///< 0: hardware concurrency
};

/// One optimized sub-domain.
struct ShellSummary {
  std::size_t points = 0;
  std::int32_t vertices = 0;
  std::size_t triangles = 0;          ///< after trimming
  std::size_t trimmed_triangles = 0;  ///< hull triangles removed (off the data)
  int cut = -1;                        ///< the cut that selected it, -1 for the remainder
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< projection normal (world)
  double folded_share = 0.0;           ///< height-field check of its projection
  annealing::Statistics stats;
};

struct ScanResult {
  std::vector<Eigen::Vector3d> vertices;       ///< world coordinates, double precision
  std::vector<stitching::Triangle> triangles;   ///< oriented consistently
  std::vector<segmentation::HalfSpace> cuts;       ///< the cuts used (world coordinates)
  std::vector<ShellSummary> shells;
  stitching::StitchResult stitch;               ///< statistics (its triangle list is moved into `triangles`)
  std::size_t skipped_points = 0;              ///< non-finite input points
  /// The whole cloud is one height field over its least-squares plane (an open sheet, e.g. a
  /// terrain cut by a given plane): every sub-domain faces that plane's normal and the stitching
  /// keeps the orientation (StitchOptions::keep_orientation).
  bool open_sheet = false;
  /// The split actually used (CutMode::Best: Automatic or Patches) and, for Best, both trials.
  CutMode cut_mode = CutMode::None;
  std::vector<SplitTrial> trials;
  double seconds_cutting = 0.0, seconds_optimizing = 0.0, seconds_stitching = 0.0;
  /// Sum over the shells (vertical error, each in its own frame).
  double initialError() const;
  double finalError() const;
  std::int64_t iterations() const;
  std::int64_t accepted() const;
};

/// The trial CutMode::Best keeps: of those that did not fail, the fewest components, then the
/// fewest boundary edges, Patches at a tie; trials.size() if all failed.
std::size_t keptSplit(const std::vector<SplitTrial>& trials);

/// Runs the pipeline. Throws std::invalid_argument ("olsa: ...") on bad input, a sub-domain that
/// is not a height field (unless force), automatic cutting that gives up, or a budget below the
/// sub-domains' hull corners.
ScanResult reconstructScan(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options);

/// The nested hierarchy of a whole model (paper, Figure 6, for every sub-domain): one stitched
/// result per vertex count in `levels` (strictly increasing). The cuts are chosen once; each level's
/// budget is split over the sub-domains so that no sub-domain gets fewer vertices than at the
/// level before, and each sub-domain runs its own hierarchy (annealing::approximateLevels, seed +
/// its index), so every level's vertices contain the previous level's. The shells of each level
/// are stitched on their own (the fill triangles use shell vertices only). Throws as
/// reconstructScan, and for levels that are not strictly increasing counts >= 3.
std::vector<ScanResult> reconstructScanLevels(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options,
                                              const std::vector<std::int32_t>& levels);

/// Error-bounded mode for a whole model: every sub-domain gets the smallest budget whose own
/// vertical error (RMS or max |residual|, in its frame) is at most `max_error`
/// (annealing::approximateAllToError), so the model's does too; options.annealing.vertices is
/// ignored (the result says how many vertices it took). Throws as reconstructScan.
ScanResult reconstructScanToError(const std::vector<Eigen::Vector3d>& points, const ScanOptions& options,
                                  double max_error, annealing::ErrorNorm norm);

}  // namespace olsa::surface
