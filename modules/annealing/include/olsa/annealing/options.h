#pragma once
// The parameters of the simulated-annealing linear spline approximation (approximate.h), with
// their command-line words. Its statistics and result: result.h.

#include <olsa/geometry/predicates.h>
#include <olsa/geometry/projection.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace olsa::annealing {

using geometry::Point2;

enum class InitMode : std::uint8_t {
  Random,     ///< paper 3.1: hull corners plus random data sites, Delaunay connectivity
  Greedy,     ///< greedy insertion: the worst point of the triangle with the largest squared error
  GreedyMax,  ///< Garland-Heckbert: the point of largest |residual| overall
};

enum class HeightMode : std::uint8_t {
  LeastSquares,  ///< vertex heights minimize the squared residuals (local after a step, global refits)
  Data,          ///< vertex heights are the heights of the data points they sit on (the paper)
};

using geometry::SubDomain;  ///< a sub-domain's points in its projection frame

/// Which triangles of the optimized triangulation are surface (Options::domain). The paper's
/// domain is the convex hull of the sites: every hull triangle is output, also over gaps,
/// concavities of the outline and across occlusion jumps. The data domain keeps only triangles
/// whose surface lies near the data (at least Options::support_share of it, sampled against the
/// height ranges of the points around it) and optimizes for that: the points under a triangle that
/// is not surface cost their residual plus a reach each (leaving data out is never cheaper than
/// fitting it), the uncovered part of a surface triangle costs like the points it lacks, and the
/// vertex budget is spent on vertices that surface triangles use. Where the data domain finds no
/// place on the data for the budget (a few points per vertex, a fold forced through), the hull
/// domain's result is returned instead (Statistics::hull_fallback). Automatic is the data domain
/// for one height field and for surface patches, and the hull for the sub-domains of half-space
/// cuts (their seams along the cuts are built on hull shells; surface::reconstruct decides).
enum class DomainMode : std::uint8_t { Hull, Data, Automatic };

/// The vertical error a bound applies to (approximateToError): RMS or the largest |residual|.
enum class ErrorNorm : std::uint8_t { Rms, Max };

struct Progress {
  std::int64_t step = 0;
  std::int64_t total_steps = 0;
  double temperature = 0.0;
  double error = 0.0;
  double initial_error = 0.0;
  double seconds = 0.0;
};

/// Presets of the automatic step count (olsa_reconstruct -quality): a factor on
/// defaultIterations, qualityFactor.
enum class Quality : std::uint8_t { Fast, Default, Best };

/// Options::refit_every: refit at the end of every temperature level.
inline constexpr std::int64_t kRefitEveryLevel = -1;

struct Options {
  std::int32_t vertices = 400;            ///< exact vertex count of the result
  std::optional<std::int64_t> iterations;  ///< annealing steps; empty: automatic (defaultIterations)
  /// The least automatic step count. A sub-domain of a stitched model is a part of one job, and
  /// the pipeline lowers this for it (surface::ReconstructOptions::sub_domain_min_iterations).
  std::int64_t min_iterations = 150000;
  /// The automatic step count's preset (qualityFactor); ignored when `iterations` is set.
  /// Empty: Quality::Default (and, with `seconds`, Quality::Best's count caps the plan).
  std::optional<Quality> quality;
  /// A time budget in seconds (> 0) for the whole call, anytime. Without `iterations`, the
  /// temperature levels are sized for the steps the measured rate of the trial steps fits into
  /// the budget (Statistics::requested_iterations, steps_per_temperature: a hundredth of it) and
  /// follow each other, colder, until the budget or the automatic count of `quality` (Best's
  /// without one) runs out; with `iterations`, the budget only stops them. Either way the run
  /// then ends as usual (refit, exact vertex count), and the same seed with iterations =
  /// Statistics::iterations and steps_per_temperature = Statistics::steps_per_temperature, and
  /// no budget, gives the same result.
  std::optional<double> seconds;
  std::uint64_t seed = 1;
  double move_vertex = 0.7;               ///< probability that a step moves a vertex (else: edge swap)
  std::optional<double> local_factor;     ///< global move if platelet error < local_factor * E; empty: 1 / vertices
  double cooling = 0.95;                  ///< temperature factor between levels
  std::optional<std::int64_t> steps_per_temperature;  ///< empty: iterations / 100
  /// The start temperature T0 is the one at which the bad steps among `trial_steps` sampled steps
  /// are accepted with this mean probability; empty: 1/2 for a random start (the paper's rule),
  /// less for a greedy start.
  std::optional<double> start_acceptance;
  std::optional<double> start_temperature_factor;     ///< multiplies T0; empty: 1
  std::int64_t trial_steps = 300;         ///< steps sampled to estimate T0
  InitMode init = InitMode::Greedy;
  HeightMode heights = HeightMode::LeastSquares;
  /// Global least-squares refit every K steps; 0: at the end only; kRefitEveryLevel: at the end of
  /// every temperature level.
  std::int64_t refit_every = 0;
  /// Least-squares heights minimize E + w * sum over vertices of (h - data height)^2: a vertex
  /// that few points constrain (they sit near the other corners of its triangles) stays near the
  /// data instead of shooting off into a spike; w = 0.5 weighs like half a point at the vertex,
  /// negligible wherever a vertex has points around it. 0: pure least squares.
  double height_prior = 0.5;
  DomainMode domain = DomainMode::Automatic;   ///< see DomainMode
  /// The data domain's geometry, in point spacings (sqrt of the occupied area per point): a
  /// triangle is surface when `support_share` of its samples lie within `support_near` spacings plus
  /// `support_chord` times its size (sqrt(2 area): a coarse triangle is a chord of a curved
  /// surface) of the height ranges of the points in cells of `support_cell` spacings around them.
  double support_share = 0.7;
  double support_near = 2.0;
  double support_chord = 0.1;
  double support_cell = 1.5;
  /// The data domain's costs, in point spacings: a missing point of a surface triangle's uncovered
  /// part costs `support_reach` squared, times (its sample's height distance from the data over the
  /// near distance)^2 up to `support_far_cap` (a sample over no data: the cap; 1: the reach squared
  /// whatever the distance), a point under a triangle that is not surface `outside_reach` squared on
  /// top of its residual.
  double support_reach = 2.0;
  double support_far_cap = 4.0;
  double outside_reach = 3.0;
  /// The cold tail, the levels after the first (1 - tail_share) of the automatic schedule's 100
  /// (the last tail_share of the steps), runs on all points and (the data domain) with exactly
  /// `vertices` used by the surface throughout; before it the surface may use fewer, and the
  /// budget is spent on the surface as the tail begins.
  double tail_share = 0.1;
  /// Before the tail, the steps run on an even sample of at most `sample_per_vertex` points per
  /// vertex (each counting for the points it stands for): a step's cost stops growing with the
  /// points per triangle while precision does not matter yet. 0: all points throughout.
  std::int32_t sample_per_vertex = 256;
  bool debug_checks = false;              ///< recompute E from scratch every level and compare
  /// Sites that must be vertices of the result and are never moved or removed: the coarser level
  /// of a hierarchy (see approximateLevels). They must lie in the closed convex hull of the data.
  /// `fixed_heights` (same size) start their heights; least squares refits them like any other.
  std::vector<Point2> fixed_sites;
  std::vector<double> fixed_heights;
  /// A fixed outline instead of the convex hull of the sites (a tile of a survey, olsa/tiling):
  /// the vertices of a convex polygon, counter-clockwise, collinear ones allowed along its sides,
  /// enclosing every site. They are vertices of the result with exactly `outline_heights` (no
  /// least squares changes them), and no other vertex is placed on the outline: tiles given the
  /// same vertices along a common side meet edge to edge. Takes the hull domain (Automatic
  /// resolves to it) and a greedy start.
  std::vector<Point2> outline_sites;
  std::vector<double> outline_heights;
  std::function<void(const Progress&)> progress;  ///< called once per temperature level
};

/// The automatic step count (defaultIterations): per vertex, growing above kStepsGrowFrom
/// vertices with (V / kStepsGrowFrom)^kStepsGrowth, and its largest total.
inline constexpr std::int64_t kDefaultStepsPerVertex = 400;
inline constexpr std::int32_t kStepsGrowFrom = 400;
inline constexpr double kStepsGrowth = 1.3;
inline constexpr std::int64_t kMaxDefaultIterations = 1500000;

/// Steps used when Options::iterations is empty: kDefaultStepsPerVertex per vertex, times
/// (V / kStepsGrowFrom)^kStepsGrowth above kStepsGrowFrom vertices, at least `min_iterations` and
/// at most kMaxDefaultIterations (or `min_iterations`, if larger).
std::int64_t defaultIterations(std::int32_t vertices, std::int64_t min_iterations = 150000);

/// The factor of a preset on the automatic step count: the one table of the presets.
double qualityFactor(Quality quality);

/// The automatic step count of a preset: defaultIterations(vertices, min_iterations) times
/// qualityFactor(quality), rounded.
std::int64_t automaticIterations(std::int32_t vertices, std::int64_t min_iterations, Quality quality);

/// The words of olsa_reconstruct's options for Quality (-quality: "fast", "default", "best"),
/// InitMode (-init: "random", "greedy", "greedy_max"),
/// HeightMode (-heights: "lsq", "data"), ErrorNorm (-max_error_norm: "rms", "max") and DomainMode
/// (-domain: "hull", "data", "auto"); each parse
/// is the inverse of its toString and gives nothing for any other word.
const char* toString(Quality quality);
std::optional<Quality> parseQuality(std::string_view word);
const char* toString(InitMode mode);
const char* toString(HeightMode mode);
const char* toString(ErrorNorm norm);
const char* toString(DomainMode mode);
std::optional<InitMode> parseInitMode(std::string_view word);
std::optional<DomainMode> parseDomainMode(std::string_view word);
std::optional<HeightMode> parseHeightMode(std::string_view word);
std::optional<ErrorNorm> parseErrorNorm(std::string_view word);

}  // namespace olsa::annealing
