// The presets of the automatic step count (olsa_reconstruct -quality).
#include <olsa/annealing/options.h>

#include <cmath>

namespace olsa::annealing {

double qualityFactor(Quality quality) {
  switch (quality) {
    case Quality::Fast: return 0.25;
    case Quality::Default: return 1.0;
    case Quality::Best: return 8.0;
  }
  return 1.0;
}

std::int64_t automaticIterations(std::int32_t vertices, std::int64_t min_iterations, Quality quality) {
  const double steps = static_cast<double>(defaultIterations(vertices, min_iterations)) * qualityFactor(quality);
  return static_cast<std::int64_t>(std::llround(steps));
}

}  // namespace olsa::annealing
