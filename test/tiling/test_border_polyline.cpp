// tiling::fitBorderPolyline: the 1D optimal polyline along a tile border (ends kept exactly,
// knots at sample positions under the gap rule, least-squares heights, deterministic).
#include <olsa/tiling/border_polyline.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using olsa::tiling::BorderPolyline;
using olsa::tiling::BorderSample;
using olsa::tiling::evaluatePolyline;
using olsa::tiling::fitBorderPolyline;
using olsa::tiling::polylineError;

/// Uniform in [0, 1) from the standard-specified mt19937 sequence (portable, unlike the
/// distributions).
double uniform(std::mt19937& random) { return static_cast<double>(random()) / 4294967296.0; }

/// Samples u = u0 + i * step, i = 0..n, with height f(u) plus uniform noise of the given size.
template <class F>
std::vector<BorderSample> sampled(F f, double u0, double step, int n, double noise, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<BorderSample> samples;
  for (int i = 0; i <= n; ++i) {
    const double u = u0 + i * step;
    samples.push_back({u, f(u) + noise * (2.0 * uniform(random) - 1.0)});
  }
  return samples;
}

/// Two terrain-like profiles: smooth waves, and a ridge with ripples.
double wavy(double u) { return 3.0 * std::sin(0.7 * u) + 0.5 * std::sin(3.1 * u) + 0.1 * u; }
double ridge(double u) { return 8.0 - std::abs(u - 4.2) * 1.5 + 0.3 * std::cos(5.0 * u); }

std::int32_t interiorCount(const BorderPolyline& p) { return static_cast<std::int32_t>(p.u.size()) - 2; }

double straightError(const std::vector<BorderSample>& samples, double u0, double h0, double u1, double h1) {
  BorderPolyline line;
  line.u = {u0, u1};
  line.h = {h0, h1};
  return polylineError(line, samples);
}

/// The objective the heights minimize: residuals plus the prior towards the (mean) height of the
/// samples at each interior knot.
double objective(const BorderPolyline& p, const std::vector<BorderSample>& samples, double prior) {
  double value = polylineError(p, samples);
  for (std::size_t k = 1; k + 1 < p.u.size(); ++k) {
    double sum = 0.0;
    int count = 0;
    for (const BorderSample& s : samples)
      if (s.u == p.u[k]) {
        sum += s.h;
        ++count;
      }
    const double d = sum / count;
    value += prior * (p.h[k] - d) * (p.h[k] - d);
  }
  return value;
}

/// The most knots the gap rule admits (earliest first), as the tests understand the rule.
std::int32_t admissibleCount(std::vector<double> positions, double u0, double u1, double min_gap) {
  std::sort(positions.begin(), positions.end());
  std::int32_t count = 0;
  double last = u0;
  for (const double u : positions)
    if (u > u0 && u < u1 && u > last && u - last >= min_gap && u1 - u >= min_gap) {
      ++count;
      last = u;
    }
  return count;
}

/// Positions strictly increasing, interior knots at sample positions, the gap rule kept.
void expectWellFormed(const BorderPolyline& p, const std::vector<BorderSample>& samples, double min_gap) {
  ASSERT_EQ(p.u.size(), p.h.size());
  ASSERT_GE(p.u.size(), 2u);
  for (std::size_t k = 1; k < p.u.size(); ++k) {
    EXPECT_LT(p.u[k - 1], p.u[k]);
    EXPECT_GE(p.u[k] - p.u[k - 1], min_gap) << "knot " << k;
  }
  for (std::size_t k = 1; k + 1 < p.u.size(); ++k) {
    const bool on_sample =
        std::any_of(samples.begin(), samples.end(), [&](const BorderSample& s) { return s.u == p.u[k]; });
    EXPECT_TRUE(on_sample) << "knot " << k << " at " << p.u[k];
  }
  EXPECT_DOUBLE_EQ(p.error, polylineError(p, samples));
}

TEST(BorderPolyline, ReproducesPolylineWithKnotsAtSamplePositions) {
  const double step = 0.01;
  const std::vector<double> knot_u = {0.0, 1.37, 2.51, 4.2, 5.33, 7.0, 8.12, 10.0};
  const std::vector<double> knot_h = {1.0, 2.5, 0.3, 1.8, 1.7, -0.6, 0.9, 0.4};
  BorderPolyline truth;
  truth.u = knot_u;
  truth.h = knot_h;
  // Samples at the true knots exactly (the knots' u are among them), else on a grid.
  std::vector<BorderSample> samples;
  for (int i = 0; i <= 1000; ++i) samples.push_back({i * step, 0.0});
  for (std::size_t k = 1; k + 1 < knot_u.size(); ++k) samples.push_back({knot_u[k], 0.0});
  for (BorderSample& s : samples) s.h = evaluatePolyline(truth, s.u);

  for (const std::int32_t knots : {6, 9}) {
    const BorderPolyline fit = fitBorderPolyline(samples, 0.0, 1.0, 10.0, 0.4, knots, 0.0, 0.0);
    expectWellFormed(fit, samples, 0.0);
    EXPECT_EQ(interiorCount(fit), knots);
    EXPECT_LT(fit.error, 1e-20) << knots << " knots";
    for (std::size_t k = 1; k + 1 < knot_u.size(); ++k) {
      double nearest = 1e9;
      for (const double u : fit.u) nearest = std::min(nearest, std::abs(u - knot_u[k]));
      EXPECT_LE(nearest, step * 1.000001) << "true knot " << knot_u[k] << " with " << knots << " knots";
    }
  }
}

TEST(BorderPolyline, ExactKnotCountWhenCandidatesSuffice) {
  const auto samples = sampled(wavy, 0.0, 0.01, 1000, 0.05, 1);
  for (const std::int32_t knots : {0, 1, 10, 37, 100}) {
    const BorderPolyline fit = fitBorderPolyline(samples, 0.0, wavy(0.0), 10.0, wavy(10.0), knots, 0.0, 0.0);
    EXPECT_EQ(interiorCount(fit), knots);
    expectWellFormed(fit, samples, 0.0);
  }
}

TEST(BorderPolyline, AllAdmissibleKnotsWhenTheGapRuleLimits) {
  // Irregular positions, so that a knot placed by error alone could block two admissible ones.
  std::mt19937 random(7);
  std::vector<BorderSample> samples;
  std::vector<double> positions;
  for (int i = 0; i < 300; ++i) {
    const double u = 20.0 * uniform(random);
    samples.push_back({u, ridge(u * 0.5) + 0.2 * uniform(random)});
    positions.push_back(u);
  }
  for (const double min_gap : {0.35, 0.7, 1.3, 6.0}) {
    const std::int32_t admissible = admissibleCount(positions, 0.0, 20.0, min_gap);
    ASSERT_GT(admissible, 1);
    for (const std::int32_t requested : {admissible - 1, admissible, admissible + 1, 1000}) {
      const BorderPolyline fit = fitBorderPolyline(samples, 0.0, 8.0, 20.0, 1.0, requested, min_gap, 0.0);
      EXPECT_EQ(interiorCount(fit), std::min(requested, admissible)) << "min_gap " << min_gap;
      expectWellFormed(fit, samples, min_gap);
    }
  }
}

TEST(BorderPolyline, MinGapRespectedFromNeighboursAndEnds) {
  const auto samples = sampled(wavy, 0.0, 0.01, 1000, 0.05, 2);
  for (const double min_gap : {0.05, 0.3, 0.999}) {
    const BorderPolyline fit = fitBorderPolyline(samples, 0.0, 0.0, 10.0, 1.0, 20, min_gap, 0.0);
    expectWellFormed(fit, samples, min_gap);
    EXPECT_GE(fit.u[1] - fit.u[0], min_gap);
    EXPECT_GE(fit.u.back() - fit.u[fit.u.size() - 2], min_gap);
  }
}

TEST(BorderPolyline, EndsAreExactlyTheGivenDoubles) {
  const double u0 = 0.1 + 0.2;  // not a round double
  const double u1 = 7.0 / 3.0;
  const double h0 = 1000.1;  // h0 + (h1 - h0) != h1
  const double h1 = 1e-3;
  const auto samples = sampled(wavy, 0.25, 0.003, 800, 0.05, 3);
  for (const std::int32_t knots : {0, 5}) {
    const BorderPolyline fit = fitBorderPolyline(samples, u0, h0, u1, h1, knots, 0.0, 0.1);
    EXPECT_EQ(fit.u.front(), u0);
    EXPECT_EQ(fit.u.back(), u1);
    EXPECT_EQ(fit.h.front(), h0);
    EXPECT_EQ(fit.h.back(), h1);
    for (std::size_t k = 1; k + 1 < fit.u.size(); ++k) {
      EXPECT_GT(fit.u[k], u0);
      EXPECT_LT(fit.u[k], u1);
    }
  }
}

TEST(BorderPolyline, HeightsAreLeastSquaresOptimal) {
  auto samples = sampled(ridge, 0.0, 0.02, 500, 0.3, 4);
  samples.push_back({3.0, 9.0});  // a second sample at a grid position (a knot there: prior to their mean)
  for (const double prior : {0.0, 0.5, 20.0}) {
    const BorderPolyline fit = fitBorderPolyline(samples, 0.0, 6.0, 10.0, 2.0, 12, 0.0, prior);
    ASSERT_EQ(interiorCount(fit), 12);
    const double best = objective(fit, samples, prior);
    for (std::size_t k = 1; k + 1 < fit.u.size(); ++k)
      for (const double sign : {-1.0, 1.0}) {
        BorderPolyline moved = fit;
        moved.h[k] += sign * 1e-6 * std::max(1.0, std::abs(fit.h[k]));
        EXPECT_GE(objective(moved, samples, prior), best * (1.0 - 1e-14)) << "knot " << k << ", prior " << prior;
      }
  }
}

TEST(BorderPolyline, ErrorNeverAboveTheStraightLine) {
  // A strong prior pulling knots to outlier samples, exactly collinear data, noisy curves.
  auto outliers = sampled([](double u) { return 0.5 * u; }, 0.0, 0.05, 200, 0.0, 5);
  for (std::size_t i = 10; i < outliers.size(); i += 20) outliers[i].h += (i % 40 == 10 ? 5.0 : -5.0);
  auto collinear = sampled([](double u) { return 0.3 * u + 2.0; }, 0.0, 0.01, 1000, 0.0, 6);
  auto noisy = sampled(wavy, 0.0, 0.01, 1000, 0.2, 7);
  for (const auto* samples : {&outliers, &collinear, &noisy})
    for (const double prior : {0.0, 1.0, 1e6})
      for (const std::int32_t knots : {1, 4, 30}) {
        const double h0 = (*samples)[0].h;
        const double h1 = samples->back().h;
        const double u1 = samples->back().u;
        const BorderPolyline fit = fitBorderPolyline(*samples, 0.0, h0, u1, h1, knots, 0.0, prior);
        EXPECT_LE(fit.error, straightError(*samples, 0.0, h0, u1, h1)) << "prior " << prior << ", knots " << knots;
        EXPECT_DOUBLE_EQ(fit.error, polylineError(fit, *samples));
      }
}

TEST(BorderPolyline, MoreKnotsNeverGiveLargerError) {
  const auto wavy_samples = sampled(wavy, 0.0, 0.01, 2000, 0.3, 8);
  const auto ridge_samples = sampled(ridge, 0.0, 0.005, 2000, 0.1, 9);
  for (const auto* samples : {&wavy_samples, &ridge_samples}) {
    const double u1 = samples->back().u;
    auto fitError = [&](std::int32_t knots, double prior) {
      return fitBorderPolyline(*samples, 0.0, 0.0, u1, 1.0, knots, 0.0, prior).error;
    };
    EXPECT_LE(fitError(8, 0.0), fitError(2, 0.0));
    EXPECT_LE(fitError(8, 1e-3), fitError(2, 1e-3));
    double previous = fitError(0, 0.0);
    for (std::int32_t knots = 1; knots <= 16; ++knots) {
      const double error = fitError(knots, 0.0);
      EXPECT_LE(error, previous) << knots << " knots";
      previous = error;
    }
  }
}

TEST(BorderPolyline, DeterministicAndIndependentOfSampleOrder) {
  auto samples = sampled(wavy, 0.0, 0.01, 1500, 0.2, 10);
  for (std::size_t i = 0; i < 1500; i += 5) samples.push_back({samples[i].u, samples[i].h + 0.3});  // shared u
  const BorderPolyline first = fitBorderPolyline(samples, 0.0, 0.0, 15.0, 1.0, 25, 0.1, 0.01);
  const BorderPolyline second = fitBorderPolyline(samples, 0.0, 0.0, 15.0, 1.0, 25, 0.1, 0.01);
  EXPECT_EQ(first.u, second.u);
  EXPECT_EQ(first.h, second.h);
  EXPECT_EQ(first.error, second.error);
  std::mt19937 random(11);
  std::shuffle(samples.begin(), samples.end(), random);
  const BorderPolyline shuffled = fitBorderPolyline(samples, 0.0, 0.0, 15.0, 1.0, 25, 0.1, 0.01);
  EXPECT_EQ(first.u, shuffled.u);
  EXPECT_EQ(first.h, shuffled.h);
  EXPECT_NEAR(first.error, shuffled.error, 1e-12 * first.error);
}

TEST(BorderPolyline, InvariantUnderLargeOffset) {
  const double du = 5e5;
  const double dh = 1000.0;
  const auto samples = sampled(ridge, 0.0, 0.01, 1000, 0.2, 12);
  std::vector<BorderSample> shifted = samples;
  for (BorderSample& s : shifted) {
    s.u += du;
    s.h += dh;
  }
  // A gap that is no multiple of the spacing: the gap rule compares the doubles as given, so a
  // tie there could go either way after the shift.
  const BorderPolyline fit = fitBorderPolyline(samples, 0.0, 7.0, 10.0, 3.0, 15, 0.055, 0.01);
  const BorderPolyline far = fitBorderPolyline(shifted, du, 7.0 + dh, 10.0 + du, 3.0 + dh, 15, 0.055, 0.01);
  ASSERT_EQ(fit.u.size(), far.u.size());
  for (std::size_t k = 0; k < fit.u.size(); ++k) {
    EXPECT_NEAR(far.u[k] - du, fit.u[k], 1e-9) << "knot " << k;
    EXPECT_NEAR(far.h[k], fit.h[k] + dh, 1e-9 * (fit.h[k] + dh)) << "knot " << k;
  }
  EXPECT_NEAR(far.error, fit.error, 1e-6 * fit.error);
}

TEST(BorderPolyline, SamplesOutsideTheEndsIgnored) {
  const auto inside = sampled(wavy, 2.0, 0.01, 600, 0.1, 13);
  std::vector<BorderSample> with_outside = sampled([](double) { return 50.0; }, -3.0, 0.01, 499, 0.0, 0);
  with_outside.insert(with_outside.end(), inside.begin(), inside.end());
  for (const BorderSample& s : sampled([](double) { return -40.0; }, 8.001, 0.01, 300, 0.0, 0))
    with_outside.push_back(s);
  const BorderPolyline expected = fitBorderPolyline(inside, 2.0, 1.0, 8.0, 0.0, 9, 0.0, 0.1);
  const BorderPolyline fit = fitBorderPolyline(with_outside, 2.0, 1.0, 8.0, 0.0, 9, 0.0, 0.1);
  EXPECT_EQ(fit.u, expected.u);
  EXPECT_EQ(fit.h, expected.h);
  EXPECT_EQ(fit.error, expected.error);
}

TEST(BorderPolyline, DuplicatePositionsHandled) {
  // Each position three times with different heights (none of them their mean); some
  // positions only once.
  const auto base = sampled(ridge, 0.0, 0.02, 500, 0.0, 0);
  std::vector<BorderSample> samples;
  std::map<double, std::vector<double>> by_u;
  for (std::size_t i = 0; i < base.size(); ++i)
    for (int copy = 0; copy < (i % 7 == 0 ? 1 : 3); ++copy) {
      samples.push_back({base[i].u, base[i].h + (copy == 0 ? 0.0 : copy == 1 ? 0.1 : 0.5)});
      by_u[base[i].u].push_back(samples.back().h);
    }
  for (const double prior : {0.0, 2.0}) {
    const BorderPolyline fit = fitBorderPolyline(samples, 0.0, 6.0, 10.0, 2.0, 300, 0.0, prior);
    expectWellFormed(fit, samples, 0.0);
    EXPECT_EQ(interiorCount(fit), 300);
    // Optimal heights with duplicates (the prior uses their mean).
    const double best = objective(fit, samples, prior);
    for (std::size_t k = 1; k + 1 < fit.u.size(); k += 13)
      for (const double sign : {-1.0, 1.0}) {
        BorderPolyline moved = fit;
        moved.h[k] += sign * 1e-6 * std::max(1.0, std::abs(fit.h[k]));
        EXPECT_GE(objective(moved, samples, prior), best * (1.0 - 1e-14));
      }
  }
  // More knots than distinct interior positions: all of them, each once.
  const BorderPolyline all = fitBorderPolyline(samples, 0.0, 6.0, 10.0, 2.0, 10000, 0.0, 0.0);
  const auto inside =
      std::count_if(by_u.begin(), by_u.end(), [](const auto& e) { return e.first > 0.0 && e.first < 10.0; });
  EXPECT_EQ(interiorCount(all), static_cast<std::int32_t>(inside));
}

TEST(BorderPolyline, RandomInputsKeepTheRules) {
  // Small random borders: clustered and repeated positions, samples beyond the ends, gaps from
  // none to binding, priors from none to strong.
  std::mt19937 random(21);
  for (int trial = 0; trial < 300; ++trial) {
    const double u0 = -50.0 + 100.0 * uniform(random);
    const double u1 = u0 + 0.5 + 20.0 * uniform(random);
    const int n = static_cast<int>(60.0 * uniform(random));
    std::vector<BorderSample> samples;
    std::vector<double> positions;
    for (int i = 0; i < n; ++i) {
      const double u = uniform(random) < 0.2 && !samples.empty() ? samples.back().u
                                                                  : u0 - 1.0 + (u1 - u0 + 2.0) * uniform(random);
      samples.push_back({u, 10.0 * std::sin(u) + uniform(random)});
      positions.push_back(u);
    }
    const double min_gap = uniform(random) < 0.3 ? 0.0 : (u1 - u0) * 0.3 * uniform(random);
    const double prior = uniform(random) < 0.5 ? 0.0 : 100.0 * uniform(random);
    const auto knots = static_cast<std::int32_t>(12.0 * uniform(random));
    const double h0 = 5.0 * uniform(random);
    const double h1 = -5.0 * uniform(random);
    const BorderPolyline fit = fitBorderPolyline(samples, u0, h0, u1, h1, knots, min_gap, prior);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectWellFormed(fit, samples, min_gap);
    EXPECT_EQ(fit.u.front(), u0);
    EXPECT_EQ(fit.u.back(), u1);
    EXPECT_EQ(fit.h.front(), h0);
    EXPECT_EQ(fit.h.back(), h1);
    EXPECT_LE(fit.error, straightError(samples, u0, h0, u1, h1));
    // The count rule, unless the straight segment won (it has no interior knots).
    if (interiorCount(fit) > 0 || knots == 0) {
      EXPECT_EQ(interiorCount(fit), std::min(knots, admissibleCount(positions, u0, u1, min_gap)));
    }
  }
}

TEST(BorderPolyline, EmptySamplesGiveTheStraightLine) {
  const BorderPolyline fit = fitBorderPolyline({}, 1.0, 2.0, 3.0, 4.0, 10, 0.0, 0.0);
  EXPECT_EQ(fit.u, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(fit.h, (std::vector<double>{2.0, 4.0}));
  EXPECT_EQ(fit.error, 0.0);
  EXPECT_DOUBLE_EQ(evaluatePolyline(fit, 2.5), 3.5);
}

TEST(BorderPolyline, EvaluatesLinearlyAndClampsOutside) {
  BorderPolyline p;
  p.u = {0.0, 1.0, 3.0};
  p.h = {0.0, 2.0, -2.0};
  EXPECT_DOUBLE_EQ(evaluatePolyline(p, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(evaluatePolyline(p, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(evaluatePolyline(p, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(evaluatePolyline(p, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(evaluatePolyline(p, 4.0), -2.0);
  EXPECT_DOUBLE_EQ(polylineError(p, {{0.5, 2.0}, {2.0, 1.0}, {5.0, 100.0}}), 2.0);
}

/// Expects std::invalid_argument with a message starting "olsa: " and naming `what`.
template <class F>
void expectRejected(F call, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << "accepted: " << what;
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("olsa: ", 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(BorderPolyline, RejectsBadInput) {
  const double nan = std::nan("");
  const double inf = HUGE_VAL;
  const std::vector<BorderSample> good = {{0.5, 1.0}};
  auto fit = [](std::vector<BorderSample> s, double u0, double h0, double u1, double h1, std::int32_t k, double gap,
                double prior) { return [=] { fitBorderPolyline(s, u0, h0, u1, h1, k, gap, prior); }; };
  expectRejected(fit({{nan, 1.0}}, 0, 0, 1, 0, 1, 0, 0), "sample");
  expectRejected(fit({{0.5, inf}}, 0, 0, 1, 0, 1, 0, 0), "sample");
  expectRejected(fit({{5.0, nan}}, 0, 0, 1, 0, 1, 0, 0), "sample");  // outside the ends, still rejected
  expectRejected(fit(good, nan, 0, 1, 0, 1, 0, 0), "end");
  expectRejected(fit(good, 0, 0, inf, 0, 1, 0, 0), "end");
  expectRejected(fit(good, 0, nan, 1, 0, 1, 0, 0), "end");
  expectRejected(fit(good, 0, 0, 1, -inf, 1, 0, 0), "end");
  expectRejected(fit(good, 1, 0, 1, 0, 1, 0, 0), "u0 < u1");
  expectRejected(fit(good, 2, 0, 1, 0, 1, 0, 0), "u0 < u1");
  expectRejected(fit(good, -1e308, 0, 1e308, 0, 1, 0, 0), "too far apart");
  expectRejected(fit(good, 0, 0, 1, 0, -1, 0, 0), "interior_knots");
  expectRejected(fit(good, 0, 0, 1, 0, 1, -0.1, 0), "min_gap");
  expectRejected(fit(good, 0, 0, 1, 0, 1, nan, 0), "min_gap");
  expectRejected(fit(good, 0, 0, 1, 0, 1, inf, 0), "min_gap");
  expectRejected(fit(good, 0, 0, 1, 0, 1, 0, -1.0), "height_prior");
  expectRejected(fit(good, 0, 0, 1, 0, 1, 0, nan), "height_prior");
  expectRejected(fit(good, 0, 0, 1, 0, 1, 0, inf), "height_prior");
  EXPECT_NO_THROW(fitBorderPolyline(good, 0, 0, 1, 0, 0, 0, 0));
}

}  // namespace
