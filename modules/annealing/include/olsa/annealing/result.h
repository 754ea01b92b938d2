#pragma once
// What the simulated-annealing linear spline approximation gives (approximate.h): the optimized
// triangulation of a sub-domain and the statistics of the run.

#include <olsa/geometry/predicates.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace olsa::annealing {

using geometry::Point2;

struct Statistics {
  std::size_t points = 0;
  std::size_t vertices = 0;
  std::size_t triangles = 0;  ///< of the result (Result::triangles.size())
  double initial_error = 0.0;  ///< E of the initial configuration (with its heights)
  double final_error = 0.0;
  double initial_rms = 0.0;
  double final_rms = 0.0;
  double final_max = 0.0;      ///< max |residual|
  /// Steps asked for (Options::iterations or the automatic count), or those a time budget's plan
  /// sized the temperature levels for (Options::seconds).
  std::int64_t requested_iterations = 0;
  std::int64_t iterations = 0;           ///< steps run (fewer if the annealing froze or the clock stopped it)
  std::int64_t steps_per_temperature = 0;  ///< steps per temperature level of the schedule run
  double seconds_budget = 0.0;           ///< Options::seconds as given to this call; 0: no budget
  bool stopped_by_time = false;          ///< the budget ended the annealing before its steps ran out
  std::int64_t accepted = 0;
  double initial_temperature = 0.0;
  double seconds = 0.0;
  double init_seconds = 0.0;    ///< building the initial configuration
  double anneal_seconds = 0.0;  ///< the annealing loop alone (steps per second = iterations / this)
  std::vector<double> level_errors;  ///< E at the end of each temperature level (first: the start)
  /// Options::domain asked for the data domain, which found no place on the data for the budget
  /// (a few points per vertex, a forced fold): the result is the hull domain's.
  bool hull_fallback = false;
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
  /// The data domain (DomainMode::Data): the optimizer's triangles that are not surface and so not
  /// in `triangles`, by their corner sites (for pictures; empty with the hull domain).
  std::vector<std::array<Point2, 3>> removed_triangles;
  Statistics stats;
};

}  // namespace olsa::annealing
