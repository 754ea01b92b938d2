#pragma once
// The start temperature from the start's own statistics: the temperature at which a sample of bad
// steps (their rises of E) would be accepted with a given mean probability.

#include <vector>

namespace olsa::annealing {

/// T with mean over `rises` (each > 0, not empty) of exp(-rise / T) equal to `acceptance` in (0, 1),
/// to a relative 1e-12 (bisection on log T: the mean acceptance grows with T).
double temperatureForAcceptance(const std::vector<double>& rises, double acceptance);

}  // namespace olsa::annealing
