#include "time_budget.h"

#include <algorithm>
#include <cmath>

namespace olsa::annealing::detail {

namespace {
/// The share of the budget kept after the loop for the end of the run.
constexpr double kEndShare = 0.08;
/// The share of the time to the deadline that the plan fills: the trial steps' rate is an
/// estimate, and a plan that runs out before the deadline is reproducible by its step count.
constexpr double kPlanShare = 0.9;
/// The fewest steps planned, however little time is left (the deadline still stops them).
constexpr std::int64_t kMinPlannedSteps = 1000;
}  // namespace

Clock::time_point loopDeadline(Clock::time_point start, double seconds) {
  const std::chrono::duration<double> loop(seconds * (1.0 - kEndShare));
  return start + std::chrono::duration_cast<Clock::duration>(loop);
}

std::int64_t plannedIterations(double steps_per_second, Clock::time_point deadline, std::int64_t cap) {
  const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
  const double steps = steps_per_second * std::max(left, 0.0) * kPlanShare;
  const std::int64_t floor = std::min(kMinPlannedSteps, cap);
  if (!(steps < static_cast<double>(cap))) return cap;  // also an infinite rate
  return std::max(floor, static_cast<std::int64_t>(steps));
}

}  // namespace olsa::annealing::detail
