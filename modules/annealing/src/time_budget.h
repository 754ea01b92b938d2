#pragma once
// Options::seconds inside one run: the step count planned from the measured step rate, and the
// deadline that stops the annealing loop whatever the plan.
#include <chrono>
#include <cstdint>

namespace olsa::annealing::detail {

using Clock = std::chrono::steady_clock;

/// When the annealing loop of a run started at `start` with a budget of `seconds` must stop: a
/// share of the budget is kept for the end of the run (refit, exact vertex count, output).
Clock::time_point loopDeadline(Clock::time_point start, double seconds);

/// The steps that fit between now and `deadline` at `steps_per_second` (with a margin: the rate is
/// an estimate), at least a small floor and at most `cap`.
std::int64_t plannedIterations(double steps_per_second, Clock::time_point deadline, std::int64_t cap);

/// Stops the annealing loop once the clock passes a time, read every kCheckEvery steps only.
class Deadline {
 public:
  static constexpr std::int64_t kCheckEvery = 1024;

  Deadline() = default;  ///< never passes
  explicit Deadline(Clock::time_point at) : at_(at), active_(true) {}

  /// Whether the deadline has passed, as last read (the clock is read when `step` is a multiple
  /// of kCheckEvery); once passed, it stays passed.
  bool passed(std::int64_t step) {
    if (fired_) return true;
    if (!active_ || step % kCheckEvery != 0) return false;
    fired_ = Clock::now() >= at_;
    return fired_;
  }
  bool fired() const { return fired_; }

 private:
  Clock::time_point at_{};
  bool active_ = false;
  bool fired_ = false;
};

}  // namespace olsa::annealing::detail
