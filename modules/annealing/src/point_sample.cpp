#include "point_sample.h"

#include "hilbert.h"

#include <algorithm>

namespace olsa::annealing {

std::vector<std::uint32_t> hilbertSample(const geometry::SubDomain& domain, std::size_t count) {
  const std::size_t n = domain.sites.size();
  std::vector<std::uint32_t> sample;
  if (count >= n) {
    sample.resize(n);
    for (std::size_t i = 0; i < n; ++i) sample[i] = static_cast<std::uint32_t>(i);
    return sample;
  }
  // 1. The points along the curve (ties in the key broken by index: deterministic).
  const triangulation::HilbertFrame frame(domain.sites);
  std::vector<std::uint64_t> keyed(n);
  for (std::size_t i = 0; i < n; ++i) keyed[i] = frame.key(domain.sites[i], static_cast<std::uint32_t>(i));
  std::sort(keyed.begin(), keyed.end());
  // 2. Every (n / count)-th of them, at evenly spaced ranks.
  sample.reserve(count);
  for (std::size_t k = 0; k < count; ++k) sample.push_back(static_cast<std::uint32_t>(keyed[k * n / count] & 0xFFFFFFFFu));
  std::sort(sample.begin(), sample.end());
  return sample;
}

}  // namespace olsa::annealing
