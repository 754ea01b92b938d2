#pragma once
// Parameters, statistics and result of the simulated-annealing linear spline approximation.

#include <olsa/geometry/predicates.h>
#include <olsa/geometry/projection.h>

#include <array>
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

struct Progress {
  std::int64_t step = 0;
  std::int64_t total_steps = 0;
  double temperature = 0.0;
  double error = 0.0;
  double initial_error = 0.0;
  double seconds = 0.0;
};

struct Options {
  std::int32_t vertices = 400;            ///< exact vertex count of the result
  std::int64_t iterations = -1;           ///< annealing steps; -1: automatic (see defaultIterations)
  /// The least automatic step count. A sub-domain of a stitched model is a part of one job, and
  /// the pipeline lowers this for it (surface::ScanOptions::sub_domain_min_iterations).
  std::int64_t min_iterations = 2000000;
  std::uint64_t seed = 1;
  double move_vertex = 0.7;               ///< probability that a step moves a vertex (else: edge swap)
  double local_factor = -1.0;             ///< global move if platelet error < local_factor * E; -1: 1 / vertices
  double cooling = 0.95;                  ///< temperature factor between levels
  std::int64_t steps_per_temperature = -1;  ///< -1: iterations / 100
  double start_temperature_factor = -1.0;   ///< multiplies T0; -1: 1 for a random start, 0.3 for greedy
  std::int64_t trial_steps = 300;         ///< steps sampled to estimate T0
  InitMode init = InitMode::Greedy;
  HeightMode heights = HeightMode::LeastSquares;
  std::int64_t refit_every = 0;           ///< global least-squares refit every K steps (0: at the end
                                          ///< only; -1: at the end of every temperature level)
  /// Least-squares heights minimize E + w * sum over vertices of (h - data height)^2: a vertex
  /// that few points constrain (they sit near the other corners of its triangles) stays near the
  /// data instead of shooting off into a spike; w = 0.5 weighs like half a point at the vertex,
  /// negligible wherever a vertex has points around it. 0: pure least squares.
  double height_prior = 0.5;
  bool debug_checks = false;              ///< recompute E from scratch every level and compare
  /// Sites that must be vertices of the result and are never moved or removed: the coarser level
  /// of a hierarchy (see approximateLevels). They must lie in the closed convex hull of the data.
  /// `fixed_heights` (same size) start their heights; least squares refits them like any other.
  std::vector<Point2> fixed_sites;
  std::vector<double> fixed_heights;
  std::function<void(const Progress&)> progress;  ///< called once per temperature level
};

/// Steps used when Options::iterations is -1: 5,000 per vertex, at least `min_iterations` and at
/// most 4M (or `min_iterations`, if larger).
std::int64_t defaultIterations(std::int32_t vertices, std::int64_t min_iterations = 2000000);

struct Statistics {
  std::size_t points = 0;
  std::size_t vertices = 0;
  std::size_t triangles = 0;  ///< of the result (Result::triangles.size())
  double initial_error = 0.0;  ///< E of the initial configuration (with its heights)
  double final_error = 0.0;
  double initial_rms = 0.0;
  double final_rms = 0.0;
  double final_max = 0.0;      ///< max |residual|
  std::int64_t requested_iterations = 0;  ///< steps asked for (Options::iterations or the automatic count)
  std::int64_t iterations = 0;           ///< steps run (fewer if the annealing froze)
  std::int64_t accepted = 0;
  double initial_temperature = 0.0;
  double seconds = 0.0;
  double init_seconds = 0.0;    ///< building the initial configuration
  double anneal_seconds = 0.0;  ///< the annealing loop alone (steps per second = iterations / this)
  std::vector<double> level_errors;  ///< E at the end of each temperature level (first: the start)
};

/// The optimized triangulation of a sub-domain, in its projection frame.
struct Result {
  std::vector<Point2> sites;                        ///< vertex sites
  std::vector<double> heights;                      ///< vertex heights
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< counter-clockwise vertex indices
  /// Per triangle (same order): the sum of squared vertical residuals of the points the model's
  /// buckets give it, and how many points that is (each point belongs to exactly one triangle).
  std::vector<double> triangle_errors;
  std::vector<std::size_t> triangle_points;
  Statistics stats;
};

/// Multiresolution hierarchy (paper, end of section 3): one result per vertex budget in `levels`
/// (strictly increasing); the vertex sites of each level contain those of the previous one, whose
/// positions are kept while the new vertices are placed and annealed. Each level is seeded with
/// `options.seed + level index`.
std::vector<Result> approximateLevels(const SubDomain& domain, const Options& options,
                                      const std::vector<std::int32_t>& levels);

enum class ErrorNorm : std::uint8_t { Rms, Max };

/// The words of olsa_reconstruct's options for InitMode (-init: "random", "greedy", "greedy_max"),
/// HeightMode (-heights: "lsq", "data") and ErrorNorm (-max_error_norm: "rms", "max"); each parse
/// is the inverse of its toString and gives nothing for any other word.
const char* toString(InitMode mode);
const char* toString(HeightMode mode);
const char* toString(ErrorNorm norm);
std::optional<InitMode> parseInitMode(std::string_view word);
std::optional<HeightMode> parseHeightMode(std::string_view word);
std::optional<ErrorNorm> parseErrorNorm(std::string_view word);

/// Error-bounded mode: the smallest vertex budget whose result has a vertical error (RMS or max
/// |residual|) of at most `max_error`, found by growing a hierarchy by factors of 1.5 from the
/// hull and then bisecting between the last level that fails and the first that meets the bound,
/// each probe refining the failing level (so coarse work is reused, never restarted). Bisection
/// stops when the bracket is within 1 % (or 1 vertex). options.vertices is ignored. Throws
/// std::invalid_argument if even every distinct site as a vertex cannot meet the bound.
Result approximateToError(const SubDomain& domain, const Options& options, double max_error, ErrorNorm norm);

/// Optimizes a sub-domain. Throws std::invalid_argument with a message naming the problem (fewer
/// than 3 points, sizes differ, non-finite values, all sites collinear, vertex budget below the hull
/// size or above the number of distinct sites, bad option values).
Result approximate(const SubDomain& domain, const Options& options);

}  // namespace olsa::annealing
