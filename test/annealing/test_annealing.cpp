#include <olsa/annealing/approximate.h>
#include <olsa/annealing/parallel.h>
#include "spline_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace olsa::annealing {
namespace {

// A terrain with a ridge, a bump and noise, sampled on a jittered grid (scanners sample grids).
SubDomain terrain(int side, std::uint64_t seed, double noise = 0.002) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  SubDomain d;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double s = (i + (i > 0 && i + 1 < side ? jitter(rng) : 0.0)) / (side - 1);
      const double t = (j + (j > 0 && j + 1 < side ? jitter(rng) : 0.0)) / (side - 1);
      const double z = 0.3 * std::fabs(s - 0.5) + 0.2 * std::exp(-40.0 * ((s - 0.3) * (s - 0.3) + (t - 0.7) * (t - 0.7))) + n(rng);
      d.sites.push_back({s, t});
      d.heights.push_back(z);
    }
  return d;
}

Options quick(std::int32_t vertices, InitMode init, HeightMode heights) {
  Options o;
  o.vertices = vertices;
  o.iterations = 4000;
  o.init = init;
  o.heights = heights;
  o.seed = 7;
  return o;
}

// Squared residuals of the result against the data, by brute-force point location.
struct Residuals {
  double sse = 0.0;
  std::size_t covered = 0;
  std::vector<double> gradient;  // d(sse)/d(height_v) / -2 = sum lambda_v r
};
Residuals residuals(const SubDomain& d, const Result& r) {
  Residuals out;
  out.gradient.assign(r.sites.size(), 0.0);
  for (std::size_t i = 0; i < d.sites.size(); ++i) {
    const Point2 p = d.sites[i];
    for (const auto& tri : r.triangles) {
      const Point2 a = r.sites[tri[0]], b = r.sites[tri[1]], c = r.sites[tri[2]];
      const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      const double la = ((b.x - p.x) * (c.y - p.y) - (b.y - p.y) * (c.x - p.x)) / area;
      const double lb = ((c.x - p.x) * (a.y - p.y) - (c.y - p.y) * (a.x - p.x)) / area;
      const double lc = 1.0 - la - lb;
      const double eps = -1e-12;
      if (la < eps || lb < eps || lc < eps) continue;
      const double res = d.heights[i] - (la * r.heights[tri[0]] + lb * r.heights[tri[1]] + lc * r.heights[tri[2]]);
      out.sse += res * res;
      out.gradient[tri[0]] += la * res;
      out.gradient[tri[1]] += lb * res;
      out.gradient[tri[2]] += lc * res;
      ++out.covered;
      break;
    }
  }
  return out;
}

TEST(Annealing, ResultHasExactlyTheRequestedVerticesAndCoversEveryPoint) {
  const SubDomain d = terrain(40, 1);
  for (const InitMode init : {InitMode::Random, InitMode::Greedy, InitMode::GreedyMax})
    for (const HeightMode heights : {HeightMode::LeastSquares, HeightMode::Data})
      for (const std::int32_t v : {4, 37, 150}) {
        const Result r = approximate(d, quick(v, init, heights));
        ASSERT_EQ(r.sites.size(), static_cast<std::size_t>(v));
        ASSERT_EQ(r.stats.vertices, static_cast<std::size_t>(v));
        for (const auto& t : r.triangles) {
          const Point2 a = r.sites[t[0]], b = r.sites[t[1]], c = r.sites[t[2]];
          ASSERT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0);  // counter-clockwise
        }
        const Residuals res = residuals(d, r);
        EXPECT_EQ(res.covered, d.sites.size());
        EXPECT_NEAR(res.sse, r.stats.final_error, 1e-9 * std::max(1.0, res.sse));
      }
}

TEST(Annealing, ErrorNeverEndsAboveTheStartAndFallsOnATerrain) {
  const SubDomain d = terrain(50, 2);
  for (const InitMode init : {InitMode::Random, InitMode::Greedy}) {
    Options o = quick(120, init, HeightMode::LeastSquares);
    o.iterations = 20000;
    const Result r = approximate(d, o);
    EXPECT_LE(r.stats.final_error, r.stats.initial_error);
    if (init == InitMode::Random) {
      EXPECT_LT(r.stats.final_error, 0.6 * r.stats.initial_error);
    }
    ASSERT_GE(r.stats.level_errors.size(), 2u);
  }
}

TEST(Annealing, LeastSquaresHeightsZeroTheGradient) {
  const SubDomain d = terrain(30, 3);
  Options o = quick(60, InitMode::Random, HeightMode::LeastSquares);
  o.height_prior = 0.0;  // pure least squares
  const Result r = approximate(d, o);
  const Residuals res = residuals(d, r);
  double scale = 0.0;
  for (const double z : d.heights) scale += std::fabs(z);
  for (std::size_t v = 0; v < r.sites.size(); ++v) EXPECT_NEAR(res.gradient[v], 0.0, 1e-9 * scale) << "vertex " << v;
}

// Heights of vertices that few points constrain must not shoot off (a spike in the mesh that the
// vertical error cannot see). Airborne-like data: noisy, with many vertices per point.
double worstHeightExcursion(double prior) {
  const SubDomain d = terrain(30, 14, 0.05);
  Options o = quick(450, InitMode::Greedy, HeightMode::LeastSquares);
  o.iterations = 20000;
  o.height_prior = prior;
  o.domain = DomainMode::Hull;  // every vertex is kept, also those the data domain would leave unused
  const Result r = approximate(d, o);
  const auto [lo, hi] = std::minmax_element(d.heights.begin(), d.heights.end());
  double worst = 0.0;
  for (const double h : r.heights) worst = std::max({worst, *lo - h, h - *hi});
  return worst / (*hi - *lo);
}

TEST(Annealing, WeaklyConstrainedVerticesStayNearTheData) {
  // Measured when written: 8.9 data ranges outside without the prior, 0.03 with it.
  EXPECT_LT(worstHeightExcursion(0.5), 0.5);
  EXPECT_GT(worstHeightExcursion(0.0), 1.0) << "the case no longer produces a weakly constrained vertex";
}

TEST(Annealing, DataHeightsAreTheHeightsOfDataPoints) {
  const SubDomain d = terrain(25, 4);
  const Result r = approximate(d, quick(40, InitMode::Random, HeightMode::Data));
  for (std::size_t v = 0; v < r.sites.size(); ++v) {
    bool found = false;
    for (std::size_t i = 0; i < d.sites.size() && !found; ++i) found = d.sites[i] == r.sites[v] && d.heights[i] == r.heights[v];
    EXPECT_TRUE(found) << "vertex " << v;
  }
}

TEST(Annealing, PlanarDataIsFitExactly) {
  SubDomain d;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      d.sites.push_back({i * 0.1, j * 0.1});
      d.heights.push_back(1.0 + 0.5 * i * 0.1 - 0.25 * j * 0.1);
    }
  for (const InitMode init : {InitMode::Random, InitMode::Greedy}) {
    const Result r = approximate(d, quick(12, init, HeightMode::LeastSquares));
    EXPECT_EQ(r.sites.size(), 12u);
    EXPECT_LT(r.stats.final_error, 1e-20);
  }
}

TEST(Annealing, SameSeedSameResultBitForBitAndOtherSeedDiffers) {
  const SubDomain d = terrain(30, 5);
  Options o = quick(50, InitMode::Random, HeightMode::LeastSquares);
  const Result a = approximate(d, o), b = approximate(d, o);
  ASSERT_EQ(a.sites.size(), b.sites.size());
  for (std::size_t i = 0; i < a.sites.size(); ++i) {
    EXPECT_EQ(a.sites[i], b.sites[i]);
    EXPECT_EQ(a.heights[i], b.heights[i]);
  }
  EXPECT_EQ(a.triangles, b.triangles);
  o.seed = 8;
  const Result c = approximate(d, o);
  bool differs = false;
  for (std::size_t i = 0; i < a.sites.size() && !differs; ++i) differs = a.sites[i] != c.sites[i];
  EXPECT_TRUE(differs);
}

TEST(Annealing, IncrementalErrorMatchesRecomputationInEveryMode) {
  const SubDomain d = terrain(30, 6);
  for (const double mv : {0.0, 0.5, 1.0})
    for (const HeightMode heights : {HeightMode::LeastSquares, HeightMode::Data}) {
      Options o = quick(50, InitMode::Greedy, heights);
      o.move_vertex = mv;
      o.debug_checks = true;  // throws on drift or an invalid (or, for mv = 1, non-Delaunay) mesh
      o.steps_per_temperature = 200;
      EXPECT_NO_THROW(approximate(d, o)) << "move_vertex " << mv;
    }
}

TEST(Annealing, BadInputIsRejectedWithAMessage) {
  SubDomain d = terrain(10, 7);
  auto expectRejects = [](const SubDomain& dom, const Options& o, const char* what) {
    try {
      approximate(dom, o);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("olsa:"), std::string::npos) << e.what();
    }
  };
  expectRejects(SubDomain{{{0, 0}, {1, 1}}, {0, 0}}, quick(3, InitMode::Random, HeightMode::Data), "two points");
  expectRejects(SubDomain{{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {0, 1, 2, 3}}, quick(3, InitMode::Random, HeightMode::Data), "collinear");
  expectRejects(SubDomain{{{0, 0}, {0, 0}, {0, 0}}, {0, 1, 2}}, quick(3, InitMode::Random, HeightMode::Data), "identical");
  {
    // Collinear up to rounding (a 3D line projected onto a plane): exact predicates see a hull,
    // a sliver 1e-14 wide; least squares over it has no solution.
    SubDomain line;
    for (int i = 0; i < 50; ++i) {
      line.sites.push_back({0.01 * i, 0.02 * i + (i % 7 == 3 ? 1e-14 : 0.0)});
      line.heights.push_back(0.03 * i);
    }
    try {
      approximate(line, quick(10, InitMode::Greedy, HeightMode::LeastSquares));
      ADD_FAILURE() << "accepted a line";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("collinear up to rounding"), std::string::npos) << e.what();
    }
  }
  expectRejects(d, quick(3, InitMode::Random, HeightMode::Data), "budget below the hull");
  expectRejects(d, quick(101, InitMode::Random, HeightMode::Data), "budget above the distinct sites");
  SubDomain nan = d;
  nan.heights[5] = std::nan("");
  expectRejects(nan, quick(10, InitMode::Random, HeightMode::Data), "NaN height");
  SubDomain mismatch = d;
  mismatch.heights.pop_back();
  expectRejects(mismatch, quick(10, InitMode::Random, HeightMode::Data), "sizes differ");
  Options bad = quick(10, InitMode::Random, HeightMode::Data);
  bad.cooling = 1.5;
  expectRejects(d, bad, "cooling");
  bad = quick(10, InitMode::Random, HeightMode::Data);
  bad.move_vertex = -0.1;
  expectRejects(d, bad, "move_vertex");
}

TEST(Annealing, DuplicateSitesWithDifferentHeightsAreKeptAsData) {
  // First and last returns: the same site twice with different heights (airborne LiDAR).
  SubDomain d = terrain(20, 8);
  const std::size_t n = d.sites.size();
  for (std::size_t i = 0; i < n; i += 3) {
    d.sites.push_back(d.sites[i]);
    d.heights.push_back(d.heights[i] + 0.05);
  }
  const Result r = approximate(d, quick(40, InitMode::Greedy, HeightMode::LeastSquares));
  EXPECT_EQ(r.sites.size(), 40u);
  EXPECT_EQ(residuals(d, r).covered, d.sites.size());
}

// Points in pairs a rounding error apart with different heights (a rotated frame projects the two
// points of an overhang so): two vertices that close make a sliver standing vertical over the
// plane, whose corners round to one point when written. No edge of the result is that short.
TEST(Annealing, NoTwoJoinedVerticesAreCloserThanAMillionthOfTheSpacing) {
  SubDomain d = terrain(40, 5);
  const std::size_t n = d.sites.size();
  for (std::size_t i = 0; i < n; ++i) {
    d.sites.push_back({d.sites[i].x + 1e-14, d.sites[i].y});
    d.heights.push_back(d.heights[i] + 0.05);
  }
  const double spacing = std::sqrt(1.0 / static_cast<double>(d.sites.size()));
  for (const DomainMode domain : {DomainMode::Hull, DomainMode::Data})
    for (const std::uint64_t seed : {1u, 2u}) {
      Options o;
      o.vertices = 120;
      o.iterations = 30000;
      o.domain = domain;
      o.seed = seed;
      const Result r = approximate(d, o);
      double shortest = INFINITY;
      for (const auto& t : r.triangles)
        for (int k = 0; k < 3; ++k) {
          const Point2 a = r.sites[t[k]], b = r.sites[t[(k + 1) % 3]];
          shortest = std::min(shortest, std::hypot(a.x - b.x, a.y - b.y));
        }
      EXPECT_GT(shortest, 1e-6 * spacing) << "seed " << seed;
    }
}

TEST(AnnealingHierarchy, EachLevelContainsTheCoarserOneAndTheErrorFalls) {
  const SubDomain d = terrain(40, 10);
  Options o = quick(0, InitMode::Greedy, HeightMode::LeastSquares);
  o.iterations = 5000;
  const std::vector<std::int32_t> levels = {30, 60, 120};
  const std::vector<Result> r = approximateLevels(d, o, levels);
  ASSERT_EQ(r.size(), levels.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(r[i].sites.size(), static_cast<std::size_t>(levels[i]));
    if (i == 0) continue;
    // The coarse vertices come first, at the same positions.
    for (std::size_t v = 0; v < r[i - 1].sites.size(); ++v) ASSERT_EQ(r[i].sites[v], r[i - 1].sites[v]) << "level " << i;
    EXPECT_LT(r[i].stats.final_error, r[i - 1].stats.final_error);
  }
  EXPECT_THROW(approximateLevels(d, o, {60, 30}), std::invalid_argument);
}

TEST(Annealing, FixedSitesStayAndBudgetBelowThemIsRejected) {
  const SubDomain d = terrain(30, 11);
  Options o = quick(40, InitMode::Random, HeightMode::LeastSquares);
  o.fixed_sites = {{0.5, 0.5}, {0.25, 0.75}, {0.8, 0.1}};
  o.fixed_heights = {0.1, 0.2, 0.3};
  const Result r = approximate(d, o);
  for (const Point2& p : o.fixed_sites) EXPECT_NE(std::find(r.sites.begin(), r.sites.end(), p), r.sites.end());
  o.vertices = 6;  // 4 corners + 3 fixed sites
  EXPECT_THROW(approximate(d, o), std::invalid_argument);
  o.vertices = 40;
  o.fixed_sites.push_back({2.0, 2.0});
  o.fixed_heights.push_back(0.0);
  EXPECT_THROW(approximate(d, o), std::invalid_argument);  // outside the hull
}

TEST(AnnealingErrorBound, FindsASmallBudgetMeetingTheBound) {
  const SubDomain d = terrain(40, 12);
  Options o = quick(0, InitMode::Greedy, HeightMode::LeastSquares);
  o.iterations = 3000;
  const Result at100 = approximate(d, [&] { Options x = o; x.vertices = 100; return x; }());
  const double bound = at100.stats.final_rms;
  const Result r = approximateToError(d, o, bound, ErrorNorm::Rms);
  EXPECT_LE(r.stats.final_rms, bound);
  EXPECT_LT(r.sites.size(), 400u);  // far from every site
  const Result rmax = approximateToError(d, o, 2.0 * at100.stats.final_max, ErrorNorm::Max);
  EXPECT_LE(rmax.stats.final_max, 2.0 * at100.stats.final_max);
  EXPECT_THROW(approximateToError(d, o, -1.0, ErrorNorm::Rms), std::invalid_argument);
}

TEST(SplineModel, TrianglesAreDrawnInProportionToTheirError) {
  const SubDomain d = terrain(20, 13);
  Options o = quick(25, InitMode::Random, HeightMode::Data);
  o.iterations = 0;
  const Result r = approximate(d, o);
  SplineModel model(d, triangulation::Triangulation::build(r.sites), r.heights, r.heights);
  const Triangulation& tri = model.triangulation();
  std::vector<double> hits(tri.triangleSlots(), 0.0);
  const int samples = 200000;
  for (int i = 0; i < samples; ++i) {
    const std::int32_t t = model.sampleTriangleByError((i + 0.5) / samples);
    ASSERT_NE(t, kNone);
    hits[t] += 1.0;
  }
  for (std::int32_t t = 0; t < tri.triangleSlots(); ++t)
    EXPECT_NEAR(hits[t] / samples, model.triangleError(t) / model.error(), 2.0 / samples) << "triangle " << t;
}

TEST(AnnealingParallel, ResultsDoNotDependOnTheThreadCount) {
  std::vector<SubDomain> domains = {terrain(20, 21), terrain(25, 22), terrain(15, 23)};
  const std::vector<std::int32_t> budgets = splitBudget(domains, 90, BudgetRule::Points);
  ASSERT_EQ(budgets.size(), 3u);
  EXPECT_EQ(budgets[0] + budgets[1] + budgets[2], 90);
  EXPECT_GT(budgets[1], budgets[0]);  // more points, more vertices
  EXPECT_GT(budgets[0], budgets[2]);
  Options o = quick(0, InitMode::Greedy, HeightMode::LeastSquares);
  const auto one = approximateAll(domains, o, budgets, 1);
  const auto two = approximateAll(domains, o, budgets, 2);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].sites.size(), static_cast<std::size_t>(budgets[i]));
    EXPECT_EQ(one[i].sites, two[i].sites);
    EXPECT_EQ(one[i].heights, two[i].heights);
    EXPECT_EQ(one[i].triangles, two[i].triangles);
  }
  EXPECT_THROW(splitBudget(domains, 11, BudgetRule::Area), std::invalid_argument);  // below 3 x 4 corners
  const auto area = splitBudget(domains, 90, BudgetRule::Area);
  EXPECT_EQ(area[0] + area[1] + area[2], 90);
}

TEST(SplineModel, OptimalHeightMinimizesThePlateletError) {
  const SubDomain d = terrain(20, 9);
  Options o = quick(30, InitMode::Random, HeightMode::Data);
  o.iterations = 0;
  const Result r = approximate(d, o);
  SplineModel model(d, triangulation::Triangulation::build(r.sites), r.heights, r.heights);
  for (std::int32_t v = 0; v < model.triangulation().vertexSlots(); ++v) {
    if (model.triangulation().kind(v) == triangulation::VertexKind::Corner) continue;
    const double h = model.optimalHeight(v);
    auto plateletAt = [&](double height) {
      model.beginStep();
      model.setHeight(v, height, model.dataHeight(v));
      model.settle(kNone, HeightMode::Data);
      const double e = model.plateletError(v);
      model.reject();
      return e;
    };
    const double best = plateletAt(h);
    EXPECT_LE(best, plateletAt(h + 1e-3) + 1e-15);
    EXPECT_LE(best, plateletAt(h - 1e-3) + 1e-15);
  }
}

}  // namespace
}  // namespace olsa::annealing

namespace olsa::annealing {
namespace {

// On a regular grid, swaps and moves change the number of triangles (collinear hull sites become
// vertices or stop being vertices): the statistics must count the triangles returned.
TEST(AnnealingStatistics, TriangleCountIsThatOfTheResultOnAGrid) {
  SubDomain grid;
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 50; ++i) {
      grid.sites.push_back({static_cast<double>(i), static_cast<double>(j)});
      grid.heights.push_back(0.01 * i * j + std::sin(0.3 * i));
    }
  Options o;
  o.vertices = 60;
  o.iterations = 20000;
  const Result r = approximate(grid, o);
  EXPECT_EQ(r.stats.triangles, r.triangles.size());
  EXPECT_EQ(r.stats.vertices, r.sites.size());
}

// Per-triangle errors come from the model's buckets: one entry per triangle, the points add up to
// all points, the squared errors to E.
TEST(AnnealingResult, PerTriangleErrorsAddUpToTheError) {
  const SubDomain d = terrain(30, 3);
  const Result r = approximate(d, quick(40, InitMode::Greedy, HeightMode::LeastSquares));
  ASSERT_EQ(r.triangle_errors.size(), r.triangles.size());
  ASSERT_EQ(r.triangle_points.size(), r.triangles.size());
  std::size_t points = 0;
  double error = 0.0;
  for (std::size_t t = 0; t < r.triangles.size(); ++t) {
    points += r.triangle_points[t];
    error += r.triangle_errors[t];
    EXPECT_GE(r.triangle_errors[t], 0.0);
  }
  EXPECT_EQ(points, d.sites.size());
  EXPECT_NEAR(error, r.stats.final_error, 1e-9 * std::max(1.0, r.stats.final_error));
}

}  // namespace
}  // namespace olsa::annealing
