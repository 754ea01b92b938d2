#pragma once
// The one reconstruction pipeline: surface::reconstruct(points, options). The paper's steps on a
// general cloud: split (section 2), optimize every sub-domain in parallel (section 3), stitch the
// shells (section 4); a single height field is the case without a split. Each run gives one
// vertex count, a hierarchy (ReconstructOptions::levels) or the smallest model within an error
// bound (ReconstructOptions::max_error). PCL-free interface (Eigen points in double precision);
// olsa::LinearSplineApproximation and olsa::ScanReconstruction are the PCL faces.
//
//   split: none (one sub-domain, the given plane choice), given half-spaces, automatic
//         half-spaces (segmentation::chooseCuts), surface patches (segmentation::choosePatches), or the
//         cleaner stitched model of the last two (Split::Auto);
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

#include <olsa/annealing/approximate.h>
#include <olsa/annealing/parallel.h>
#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/half_space_cuts.h>
#include <olsa/segmentation/patches.h>
#include <olsa/segmentation/plane_choice.h>
#include <olsa/stitching/shell_trimming.h>
#include <olsa/stitching/stitching.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace olsa::surface {

/// How the cloud is split (the words of olsa_reconstruct -cuts, see toString): not at all (one
/// height field), by given half-spaces, by half-spaces chosen automatically (segmentation::chooseCuts),
/// into surface patches grown from the normals (segmentation::choosePatches), or the better of the
/// last two (Auto):
///   - a cloud that is one height field (chooseCuts makes no cut) stays one field;
///   - otherwise the surface patches run first; if their model is one closed component (at
///     every level of a hierarchy) it is kept: nothing can be cleaner, and a tie keeps them;
///   - otherwise the half-space cuts run too, and the model with fewer connected components
///     (not counting specks, components with fewer than 1 % of the triangles), then fewer
///     boundary edges (summed over the levels), is kept (keptSplit). At a tie, or if
///     the half-space cutting gives up, the patches: they were closer to the data on every
///     closed object measured (docs/benchmarks.md). The caps win where a few small patches close
///     on their own. If both refuse the cloud, the error gives both reasons (one if they are the
///     same).
///   Up to twice the time on a closed object; Reconstruction::trials tells how each split did.
enum class Split : std::uint8_t { None, Given, HalfSpaces, Patches, Auto };
/// "none", "given", "halfspaces", "patches", "auto".
const char* toString(Split split);
/// The inverse of toString; nothing for any other word.
std::optional<Split> parseSplit(std::string_view word);

/// Removing the hull triangles of each shell that its data does not cover
/// (stitching::keepSupportedTriangles), before stitching: by default for surface patches only.
enum class Trim : std::uint8_t { Default, Never, Always };
/// "default", "off", "on".
const char* toString(Trim trim);
std::optional<Trim> parseTrim(std::string_view word);

/// Growing fill triangles over the whole boundary before closing gaps loop by loop
/// (stitching::fillFront): by default for surface patches only.
enum class FrontFill : std::uint8_t { Default, Never, Always };
/// "default", "off", "on".
const char* toString(FrontFill fill);
std::optional<FrontFill> parseFrontFill(std::string_view word);

/// How one split of Split::Auto did.
struct SplitTrial {
  Split split = Split::HalfSpaces;  ///< HalfSpaces or Patches
  bool failed = false;              ///< it refused the cloud (message says why)
  std::string message;
  std::size_t components = 0, boundary_edges = 0;  ///< summed over the levels
  std::size_t small_components = 0;  ///< components with fewer than 1 % of their level's triangles
  bool kept = false;
};

struct ReconstructOptions {
  /// annealing.vertices is the whole model's budget; annealing.seconds the optimize stage's
  /// (several sub-domains: annealing::timeShares; Split::Auto: half for the surface patches, the
  /// rest for the half-space cuts if they run), not with `levels` or `max_error`.
  annealing::Options annealing;
  Split split = Split::None;
  /// Non-empty: a hierarchy, one model per vertex count (strictly increasing, each >= 3; every
  /// level's vertices contain the previous level's); annealing.vertices is then ignored.
  std::vector<std::int32_t> levels;
  /// Set: the error-bounded mode, every sub-domain with the smallest budget whose own vertical
  /// error (max_error_norm) is at most this; annealing.vertices is then ignored.
  std::optional<double> max_error;
  annealing::ErrorNorm max_error_norm = annealing::ErrorNorm::Rms;
  /// Split::None: the projection plane; automatic: the least-squares plane unless an axis plane
  /// folds clearly less (segmentation::chooseProjectionPlane).
  PlaneChoice plane = PlaneChoice::automatic();
  std::vector<segmentation::HalfSpace> cuts;        ///< Split::Given, world coordinates
  segmentation::AutoCutOptions auto_cuts;           ///< Split::HalfSpaces
  segmentation::PatchOptions patches;               ///< Split::Patches (threads 0: ReconstructOptions::threads)
  /// Split::Patches (and the patch trial of Auto): the scan's own normals, one per input point
  /// (oriented consistently, outward on a closed object); empty: estimated and oriented by
  /// propagation.
  std::vector<Eigen::Vector3d> normals;
  annealing::BudgetRule budget_rule = annealing::BudgetRule::Points;
  stitching::StitchOptions stitch;
  /// Default: for surface patches only. Caps of automatic cuts keep their hulls: their skirts
  /// hold points (they span steep walls, not empty space), and trimming them opened seams the
  /// stitching could not close (docs/benchmarks.md).
  Trim trim = Trim::Default;
  stitching::TrimOptions trim_options;
  /// Default: for surface patches only (each fill triangle checked against a kd-tree of the
  /// cloud: it must lie on the scanned surface; docs/benchmarks.md, "front fill").
  FrontFill front_fill = FrontFill::Default;
  /// With more than one sub-domain, each one's automatic step count is at least this (instead of
  /// annealing.min_iterations): annealing::defaultIterations of its share of the vertices, so the
  /// whole model takes about what one field of its size would, not the minimum per part.
  std::int64_t sub_domain_min_iterations = 20000;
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
  geometry::ProjectionFrame frame;           ///< projection frame (world coordinates)
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  ///< that frame's plane a, b, c, d (unit normal)
  double folded_share = 0.0;           ///< height-field check of its projection
  std::string plane_name;              ///< how its plane was chosen: PlaneChoice::describe, "automatic: z axis", ...
  annealing::Statistics stats;
};

/// One stitched model: a level of the hierarchy, or the only one.
struct Model {
  std::vector<Eigen::Vector3d> vertices;       ///< world coordinates, double precision
  std::vector<stitching::Triangle> triangles;   ///< oriented consistently
  std::vector<ShellSummary> shells;
  stitching::StitchResult stitch;               ///< statistics (its triangle list is moved into `triangles`)
  /// Sums over the shells (vertical error, each in its own frame).
  double initialError() const;
  double finalError() const;
  std::int64_t iterations() const;
  std::int64_t accepted() const;
  std::size_t points() const;
  double finalMax() const;       ///< the largest |residual| over the shells
  double annealSeconds() const;  ///< the annealing loops alone, summed
};

/// A single sub-domain as the optimizer saw it (for pictures): its projected points and the
/// optimizer's result of the finest level (sites, heights, triangles, per-triangle errors).
struct FieldView {
  annealing::SubDomain points;
  annealing::Result result;
};

struct Reconstruction {
  std::vector<Model> levels;                   ///< coarse first; one without ReconstructOptions::levels
  const Model& finest() const { return levels.back(); }
  std::vector<segmentation::HalfSpace> cuts;       ///< the cuts used (world coordinates)
  std::size_t skipped_points = 0;              ///< non-finite input points
  /// The whole cloud is one height field over its least-squares plane (an open sheet, e.g. a
  /// terrain cut by a given plane): every sub-domain faces that plane's normal and the stitching
  /// keeps the orientation (StitchOptions::keep_orientation).
  bool open_sheet = false;
  /// The split actually used (Split::Auto: None, HalfSpaces or Patches) and, for Auto, each trial.
  Split split = Split::None;
  std::vector<SplitTrial> trials;
  /// Annealing steps each sub-domain was asked for: ReconstructOptions::annealing.iterations if
  /// set, else the automatic count (annealing::defaultIterations) of the finest level's single
  /// sub-domain; -1 when several sub-domains each had their own automatic count (see their
  /// ShellSummary::stats.requested_iterations).
  std::int64_t requested_iterations = -1;
  bool iterations_automatic = true;
  /// With a single sub-domain: what the optimizer saw and gave (empty otherwise).
  std::optional<FieldView> field;
  double seconds_cutting = 0.0, seconds_optimizing = 0.0, seconds_stitching = 0.0;
};

/// The trial Split::Auto keeps: of those that did not fail, the fewest components (specks not
/// counted), then the fewest boundary edges, Patches at a tie; trials.size() if all failed.
std::size_t keptSplit(const std::vector<SplitTrial>& trials);

/// The domain the shells anneal in: `asked`, or for DomainMode::Automatic the data domain for one
/// field and for surface patches, the hull for the sub-domains of half-space or given cuts (their
/// seams along the cuts are built on hull shells).
annealing::DomainMode shellDomain(annealing::DomainMode asked, std::size_t sub_domains, bool patches);

/// Runs the pipeline. Throws std::invalid_argument ("olsa: ...") on bad input, a sub-domain that
/// is not a height field (unless force), automatic cutting that gives up, a budget below the
/// sub-domains' hull corners, levels that are not strictly increasing counts >= 3, or an error
/// bound that cannot be met.
///
/// Hierarchy: the split is chosen once; each level's budget is split over the sub-domains so that
/// no sub-domain gets fewer vertices than at the level before, and each sub-domain runs its own
/// hierarchy (annealing::approximateLevels, seed + its index), so every level's vertices contain
/// the previous level's; each level is stitched on its own. Error bound: every sub-domain gets the
/// smallest budget whose own vertical error is at most max_error (annealing::approximateAllToError),
/// so the model's does too.
Reconstruction reconstruct(const std::vector<Eigen::Vector3d>& points, const ReconstructOptions& options);

}  // namespace olsa::surface
