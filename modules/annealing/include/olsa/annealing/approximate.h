#pragma once
// The entry points of the simulated-annealing linear spline approximation of one sub-domain: one
// vertex budget, a nested hierarchy of budgets, or the smallest budget within an error bound.
// Several sub-domains in parallel: parallel.h.

#include <olsa/annealing/options.h>
#include <olsa/annealing/result.h>

#include <cstdint>
#include <vector>

namespace olsa::annealing {

/// Optimizes a sub-domain. Throws std::invalid_argument with a message naming the problem (fewer
/// than 3 points, sizes differ, non-finite values, all sites collinear, vertex budget below the hull
/// size or above the number of distinct sites, bad option values).
Result approximate(const SubDomain& domain, const Options& options);

/// Multiresolution hierarchy (paper, end of section 3): one result per vertex budget in `levels`
/// (strictly increasing); the vertex sites of each level contain those of the previous one, whose
/// positions are kept while the new vertices are placed and annealed. Each level is seeded with
/// `options.seed + level index`.
std::vector<Result> approximateLevels(const SubDomain& domain, const Options& options,
                                      const std::vector<std::int32_t>& levels);

/// Error-bounded mode: the smallest vertex budget whose result has a vertical error (RMS or max
/// |residual|) of at most `max_error`, found by growing a hierarchy by factors of 1.5 from the
/// hull (or Options::outline_sites) and then bisecting between the last level that fails and the first that meets the bound,
/// each probe refining the failing level (so coarse work is reused, never restarted). Bisection
/// stops when the bracket is within 1 % (or 1 vertex). options.vertices is ignored. Throws
/// std::invalid_argument if even every distinct site as a vertex cannot meet the bound.
Result approximateToError(const SubDomain& domain, const Options& options, double max_error, ErrorNorm norm);

}  // namespace olsa::annealing
