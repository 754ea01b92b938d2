#include <olsa/annealing/parallel.h>
#include <olsa/triangulation/triangulation.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>

namespace olsa::annealing {

namespace {
double hullArea(const SubDomain& d, const std::vector<std::int32_t>& hull) {
  double area = 0.0;
  for (std::size_t i = 1; i + 1 < hull.size(); ++i) {
    const Point2 &a = d.sites[hull[0]], &b = d.sites[hull[i]], &c = d.sites[hull[i + 1]];
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  return area;
}
}  // namespace

std::vector<std::int32_t> splitBudget(const std::vector<SubDomain>& domains, std::int32_t total, BudgetRule rule) {
  const std::size_t n = domains.size();
  std::vector<std::int32_t> budget(n, 0), cap(n, 0);
  std::vector<double> weight(n, 0.0);
  std::int64_t corners = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t distinct = 0;
    const auto hull = triangulation::strictConvexHull(domains[i].sites, &distinct);
    if (hull.empty()) throw std::invalid_argument("olsa: sub-domain " + std::to_string(i) + " has fewer than 3 non-collinear sites");
    budget[i] = static_cast<std::int32_t>(hull.size());
    cap[i] = static_cast<std::int32_t>(std::min<std::size_t>(distinct, std::numeric_limits<std::int32_t>::max()));
    corners += budget[i];
    weight[i] = rule == BudgetRule::Points ? static_cast<double>(domains[i].sites.size()) : hullArea(domains[i], hull);
  }
  if (total < corners)
    throw std::invalid_argument("olsa: vertex budget " + std::to_string(total) + " is below the " + std::to_string(corners) +
                                " hull corners of the sub-domains");
  const double sum = std::accumulate(weight.begin(), weight.end(), 0.0);
  const std::int64_t rest = total - corners;
  std::vector<std::pair<double, std::size_t>> remainder;
  std::int64_t given = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double share = sum > 0.0 ? static_cast<double>(rest) * weight[i] / sum : static_cast<double>(rest) / static_cast<double>(n);
    const auto whole = static_cast<std::int64_t>(std::floor(share));
    budget[i] += static_cast<std::int32_t>(whole);
    given += whole;
    remainder.push_back({share - static_cast<double>(whole), i});
  }
  std::sort(remainder.begin(), remainder.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  for (std::size_t k = 0; given < rest; ++k, ++given) ++budget[remainder[k % n].second];
  // No share above its sub-domain's distinct sites: the excess goes, one vertex at a time, to the
  // sub-domains with most room (ties by index: deterministic).
  std::int64_t excess = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (budget[i] > cap[i]) {
      excess += budget[i] - cap[i];
      budget[i] = cap[i];
    }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cap[a] - budget[a] > cap[b] - budget[b]; });
  while (excess > 0) {
    bool placed = false;
    for (const std::size_t i : order) {
      if (excess == 0) break;
      if (budget[i] < cap[i]) {
        ++budget[i];
        --excess;
        placed = true;
      }
    }
    if (!placed) throw std::invalid_argument("olsa: vertex budget above the distinct sites of all sub-domains");
  }
  return budget;
}

namespace {

/// The threads that run n sub-domains: `threads`, 0 for the hardware concurrency, at most n.
unsigned threadCount(unsigned threads, std::size_t n) {
  const unsigned count = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<std::size_t>(count, n));
}

/// Runs job(i) for i in [0, n) on up to `threads` threads (0: hardware concurrency), taking the
/// sub-domains in index order as threads come free; the first failure, in index order, is
/// rethrown (std::invalid_argument naming the sub-domain).
template <class Job>
void forEachSubDomain(std::size_t n, unsigned threads, const Job& job) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        job(i);
      } catch (const std::invalid_argument& e) {
        errors[i] = std::make_exception_ptr(std::invalid_argument(std::string(e.what()) + " (sub-domain " + std::to_string(i) + ")"));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const unsigned count = threadCount(threads, n);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < count; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// The progress of sub-domains optimized at once, reported as one: the steps, step totals and
/// errors summed over the sub-domains started so far, the seconds since the start of them all;
/// one call at a time (under a lock), on whichever thread the sub-domain runs.
class CombinedProgress {
 public:
  CombinedProgress(const Options& options, std::size_t n)
      : report_(options.progress), latest_(n), start_(std::chrono::steady_clock::now()) {}

  std::function<void(const Progress&)> forSubDomain(std::size_t i) {
    if (!report_) return nullptr;
    return [this, i](const Progress& p) {
      const std::lock_guard<std::mutex> lock(mutex_);
      latest_[i] = p;
      Progress sum;
      for (const Progress& q : latest_) {
        sum.step += q.step;
        sum.total_steps += q.total_steps;
        sum.error += q.error;
        sum.initial_error += q.initial_error;
      }
      sum.temperature = p.temperature;
      sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      report_(sum);
    };
  }

 private:
  std::function<void(const Progress&)> report_;
  std::vector<Progress> latest_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

/// The options of sub-domain i of n: its seed and its part of the combined progress.
Options subDomainOptions(const Options& options, std::size_t i, std::size_t n, CombinedProgress& progress) {
  Options o = options;
  o.seed = options.seed + i;
  if (n > 1) o.progress = progress.forSubDomain(i);
  return o;
}

}  // namespace

std::vector<double> timeShares(const std::vector<std::int32_t>& budgets, double seconds, unsigned threads) {
  const std::size_t n = budgets.size();
  std::vector<double> free_at(std::max(1u, threadCount(threads, n)), 0.0);
  for (const std::int32_t v : budgets) {
    const auto first_free = std::min_element(free_at.begin(), free_at.end());  // ties: the lowest thread
    *first_free += static_cast<double>(std::max(v, 1));
  }
  const double makespan = *std::max_element(free_at.begin(), free_at.end());
  std::vector<double> shares(n);
  for (std::size_t i = 0; i < n; ++i) shares[i] = seconds * static_cast<double>(std::max(budgets[i], 1)) / makespan;
  return shares;
}

std::vector<Result> approximateAll(const std::vector<SubDomain>& domains, const Options& options,
                                   const std::vector<std::int32_t>& budgets, unsigned threads) {
  if (budgets.size() != domains.size()) throw std::invalid_argument("olsa: one budget per sub-domain is needed");
  std::vector<Result> results(domains.size());
  CombinedProgress progress(options, domains.size());
  std::vector<double> shares;
  if (options.seconds) shares = timeShares(budgets, *options.seconds, threads);
  forEachSubDomain(domains.size(), threads, [&](std::size_t i) {
    Options o = subDomainOptions(options, i, domains.size(), progress);
    o.vertices = budgets[i];
    if (options.seconds) o.seconds = shares[i];
    results[i] = approximate(domains[i], o);
  });
  return results;
}

std::vector<std::vector<Result>> approximateAllLevels(const std::vector<SubDomain>& domains, const Options& options,
                                                      const std::vector<std::vector<std::int32_t>>& levels,
                                                      unsigned threads) {
  if (levels.size() != domains.size()) throw std::invalid_argument("olsa: one list of levels per sub-domain is needed");
  std::vector<std::vector<Result>> results(domains.size());
  CombinedProgress progress(options, domains.size());
  forEachSubDomain(domains.size(), threads, [&](std::size_t i) {
    results[i] = approximateLevels(domains[i], subDomainOptions(options, i, domains.size(), progress), levels[i]);
  });
  return results;
}

std::vector<Result> approximateAllToError(const std::vector<SubDomain>& domains, const Options& options, double max_error,
                                          ErrorNorm norm, unsigned threads) {
  std::vector<Result> results(domains.size());
  CombinedProgress progress(options, domains.size());
  forEachSubDomain(domains.size(), threads, [&](std::size_t i) {
    results[i] = approximateToError(domains[i], subDomainOptions(options, i, domains.size(), progress), max_error, norm);
  });
  return results;
}

}  // namespace olsa::annealing
