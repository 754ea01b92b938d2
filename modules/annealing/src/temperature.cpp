#include "temperature.h"

#include <algorithm>
#include <cmath>

namespace olsa::annealing {

double temperatureForAcceptance(const std::vector<double>& rises, double acceptance) {
  auto mean_acceptance = [&](double t) {
    double sum = 0.0;
    for (const double d : rises) sum += std::exp(-d / t);
    return sum / static_cast<double>(rises.size());
  };
  // At T = min / 1e3 every rise is accepted with probability < e^-1000; at max * 1e3, > 0.999.
  const auto [lo_it, hi_it] = std::minmax_element(rises.begin(), rises.end());
  double lo = std::log(*lo_it * 1e-3), hi = std::log(*hi_it * 1e3);
  while (hi - lo > 1e-13) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (mean_acceptance(std::exp(mid)) < acceptance ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

}  // namespace olsa::annealing
