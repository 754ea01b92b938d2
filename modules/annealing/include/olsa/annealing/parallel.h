#pragma once
// Several independent sub-domains optimized in parallel (the scan pipeline's middle step).
// Each sub-domain is optimized on its own with seed = options.seed + its index, so the results
// are the same whatever the number of threads. Options::progress is called for all the
// sub-domains of a call as one (the steps and errors of those started so far summed), one call
// at a time.

#include <olsa/annealing/approximate.h>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace olsa::annealing {

enum class BudgetRule : std::uint8_t {
  Points,  ///< in proportion to the number of points
  Area,    ///< in proportion to the area of the convex hull of the sites
};
/// "points", "area" (olsa_reconstruct -budget); parseBudgetRule is its inverse.
const char* toString(BudgetRule rule);
std::optional<BudgetRule> parseBudgetRule(std::string_view word);

/// Splits `total` vertices over the sub-domains: each gets at least its hull corners, the rest in
/// proportion to `rule` (largest remainders, ties by index: deterministic), and none more than its
/// distinct sites (the excess goes to those with room). Throws std::invalid_argument if `total` is
/// below the sum of the hull corners or above the sum of the distinct sites.
std::vector<std::int32_t> splitBudget(const std::vector<SubDomain>& domains, std::int32_t total, BudgetRule rule);

/// Options::seconds over sub-domains with these vertex budgets run on `threads` threads (0:
/// hardware concurrency), each taking the next sub-domain in index order when it comes free:
/// every sub-domain's share is in proportion to its vertices, scaled so that the threads, each
/// sub-domain taking its share, are all done within `seconds` (the longest thread exactly then).
std::vector<double> timeShares(const std::vector<std::int32_t>& budgets, double seconds, unsigned threads = 0);

/// Optimizes every sub-domain with its budget on up to `threads` threads (0: hardware
/// concurrency). With Options::seconds, sub-domain i runs with timeShares(...)[i] seconds. The
/// first failure (std::invalid_argument, naming the sub-domain) is rethrown.
std::vector<Result> approximateAll(const std::vector<SubDomain>& domains, const Options& options,
                                   const std::vector<std::int32_t>& budgets, unsigned threads = 0);

/// approximateLevels for every sub-domain on up to `threads` threads: sub-domain i runs the
/// hierarchy levels[i] (strictly increasing) with seed = options.seed + i; the result holds one
/// Result per level of each sub-domain. Same determinism and errors as approximateAll.
std::vector<std::vector<Result>> approximateAllLevels(const std::vector<SubDomain>& domains, const Options& options,
                                                      const std::vector<std::vector<std::int32_t>>& levels,
                                                      unsigned threads = 0);

/// approximateToError for every sub-domain on up to `threads` threads (seed = options.seed + i):
/// each sub-domain gets the smallest budget whose own vertical error meets `max_error`, so the
/// error over all of them does too (RMS: a weighted mean of squares; max: the largest). Same
/// determinism and errors as approximateAll.
std::vector<Result> approximateAllToError(const std::vector<SubDomain>& domains, const Options& options, double max_error,
                                          ErrorNorm norm, unsigned threads = 0);

}  // namespace olsa::annealing
