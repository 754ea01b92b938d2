// Options::seconds (the time budget), Options::quality (the presets of the automatic step count)
// and the progress of sub-domains run at once.
#include <olsa/annealing/approximate.h>
#include <olsa/annealing/parallel.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace olsa::annealing {
namespace {

/// Rolling hills sampled on a side x side grid over [0, 1]^2.
SubDomain hills(int side, double phase = 0.0) {
  SubDomain d;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double s = static_cast<double>(i) / (side - 1), t = static_cast<double>(j) / (side - 1);
      d.sites.push_back({s, t});
      d.heights.push_back(0.1 * std::sin(7.0 * s + phase) * std::cos(5.0 * t) + 0.05 * s * t);
    }
  return d;
}

/// A job of the default 2M steps (several seconds) unless a budget stops it.
Options longJob(std::int32_t vertices) {
  Options o;
  o.vertices = vertices;
  o.seed = 5;
  return o;
}

bool sameResult(const Result& a, const Result& b) {
  return a.sites == b.sites && a.heights == b.heights && a.triangles == b.triangles;
}

TEST(AnnealingQuality, PresetsScaleTheAutomaticCountByTheirFactors) {
  for (const std::int32_t v : {100, 400, 2000})
    for (const Quality q : {Quality::Fast, Quality::Default, Quality::Best})
      EXPECT_EQ(automaticIterations(v, 2000000, q),
                std::llround(static_cast<double>(defaultIterations(v, 2000000)) * qualityFactor(q)));
  EXPECT_EQ(automaticIterations(400, 2000000, Quality::Default), defaultIterations(400, 2000000));
  EXPECT_LT(qualityFactor(Quality::Fast), qualityFactor(Quality::Default));
  EXPECT_LT(qualityFactor(Quality::Default), qualityFactor(Quality::Best));
  for (const Quality q : {Quality::Fast, Quality::Default, Quality::Best}) EXPECT_EQ(parseQuality(toString(q)), q);
  EXPECT_FALSE(parseQuality("superb"));
}

TEST(AnnealingQuality, APresetSetsTheStepsAndIterationsOverrideIt) {
  const SubDomain d = hills(20);
  Options o = longJob(20);
  o.min_iterations = 0;  // 5,000 steps per vertex: 100,000 by default
  o.quality = Quality::Fast;
  EXPECT_EQ(approximate(d, o).stats.requested_iterations, automaticIterations(20, 0, Quality::Fast));
  o.quality = Quality::Best;
  o.iterations = 3000;
  EXPECT_EQ(approximate(d, o).stats.requested_iterations, 3000);
}

TEST(AnnealingTimeBudget, EndsEarlyWithAValidResultOfExactlyTheBudget) {
  const SubDomain d = hills(60);
  Options o = longJob(150);
  o.seconds = 0.4;
  const auto start = std::chrono::steady_clock::now();
  const Result r = approximate(d, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LE(wall, 1.1 * *o.seconds);
  EXPECT_LE(r.stats.seconds, 1.1 * *o.seconds);
  EXPECT_EQ(r.sites.size(), 150u);
  EXPECT_FALSE(r.triangles.empty());
  EXPECT_LT(r.stats.final_error, r.stats.initial_error);
  EXPECT_LT(r.stats.iterations, defaultIterations(150));
  EXPECT_EQ(r.stats.seconds_budget, 0.4);
  EXPECT_GT(r.stats.requested_iterations, 0);
  EXPECT_EQ(r.stats.steps_per_temperature, std::max<std::int64_t>(1, r.stats.requested_iterations / 100));
}

TEST(AnnealingTimeBudget, TheReportedStepsReproduceTheResult) {
  const SubDomain d = hills(40);
  Options o = longJob(80);
  o.seconds = 0.3;
  const Result budgeted = approximate(d, o);
  Options again = longJob(80);
  again.iterations = budgeted.stats.iterations;
  again.steps_per_temperature = budgeted.stats.steps_per_temperature;
  const Result rerun = approximate(d, again);
  EXPECT_TRUE(sameResult(budgeted, rerun));
  EXPECT_EQ(rerun.stats.level_errors, budgeted.stats.level_errors);
  EXPECT_FALSE(rerun.stats.stopped_by_time);
  // With iterations given, the budget only stops the steps: unstopped, the same result as without.
  again.seconds = 60.0;
  EXPECT_TRUE(sameResult(approximate(d, again), rerun));
}

TEST(AnnealingTimeBudget, BadBudgetsAndModesWithoutOneVertexCountAreRejected) {
  const SubDomain d = hills(10);
  Options o = longJob(20);
  for (const double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.seconds = bad;
    EXPECT_THROW(approximate(d, o), std::invalid_argument) << bad;
  }
  o.seconds = 1.0;
  EXPECT_THROW(approximateLevels(d, o, {10, 20}), std::invalid_argument);
  EXPECT_THROW(approximateToError(d, o, 0.01, ErrorNorm::Rms), std::invalid_argument);
}

TEST(AnnealingTimeBudget, SharesFillEveryThreadWithinTheBudget) {
  // Three equal sub-domains on two threads: the first thread runs two of them.
  const std::vector<double> equal = timeShares({100, 100, 100}, 1.0, 2);
  for (const double s : equal) EXPECT_DOUBLE_EQ(s, 0.5);
  // One large one: it has a thread to itself, the small ones share the other.
  const std::vector<double> large = timeShares({300, 100, 100}, 3.0, 2);
  EXPECT_DOUBLE_EQ(large[0], 3.0);
  EXPECT_DOUBLE_EQ(large[1], 1.0);
  EXPECT_DOUBLE_EQ(large[2], 1.0);
  const std::vector<double> one_thread = timeShares({100, 300}, 2.0, 1);
  EXPECT_DOUBLE_EQ(one_thread[0] + one_thread[1], 2.0);
}

TEST(AnnealingTimeBudget, SubDomainsInParallelKeepTheBudget) {
  const std::vector<SubDomain> domains = {hills(40, 0.0), hills(30, 1.0), hills(30, 2.0)};
  Options o = longJob(0);
  o.seconds = 0.6;
  const std::vector<std::int32_t> budgets = {80, 40, 40};
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Result> results = approximateAll(domains, o, budgets, 2);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LE(wall, 1.1 * *o.seconds);
  const std::vector<double> shares = timeShares(budgets, *o.seconds, 2);
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].sites.size(), static_cast<std::size_t>(budgets[i]));
    EXPECT_DOUBLE_EQ(results[i].stats.seconds_budget, shares[i]);
  }
}

TEST(AnnealingProgress, SubDomainsInParallelReportOneCallAtATimeAndSumTheirSteps) {
  const std::vector<SubDomain> domains = {hills(20, 0.0), hills(20, 1.0), hills(20, 2.0)};
  Options o = longJob(0);
  o.iterations = 20000;
  std::atomic<int> inside{0};
  bool overlapped = false;
  int calls = 0;
  Progress last;
  o.progress = [&](const Progress& p) {
    if (inside.fetch_add(1) != 0) overlapped = true;
    ++calls;
    last = p;
    inside.fetch_sub(1);
  };
  const std::vector<Result> results = approximateAll(domains, o, {30, 30, 30}, 2);
  EXPECT_FALSE(overlapped);
  EXPECT_GE(calls, 3);
  std::int64_t steps = 0;
  for (const Result& r : results) steps += r.stats.iterations;
  EXPECT_EQ(last.step, steps);  // the last call: every sub-domain done
  EXPECT_EQ(last.total_steps, 3 * 20000);
}

}  // namespace
}  // namespace olsa::annealing
