#pragma once
// A deterministic, evenly spread sample of a sub-domain's points: every k-th point along a Hilbert
// curve through them, so that the sample thins the cloud alike everywhere.

#include <olsa/geometry/projection.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace olsa::annealing {

/// `count` indices of `domain`'s points (all of them, in order, if count >= their number).
std::vector<std::uint32_t> hilbertSample(const geometry::SubDomain& domain, std::size_t count);

}  // namespace olsa::annealing
