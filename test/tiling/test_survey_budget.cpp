// A survey's vertex total split by need: the split's sum, floor and proportions, the complexity
// it follows, and a merged mesh with exactly the total.
#include <olsa/tiling/survey_budget.h>
#include <olsa/tiling/tiled_survey.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace olsa::tiling {
namespace {

TEST(SurveyBudget, TheSplitSumsToTheTotalWithTheLeastForEveryMeshedTile) {
  const std::vector<double> complexity = {4.0, 1.0, 0.0, 9.0, 1000.0};
  const std::vector<char> meshed = {1, 1, 1, 1, 0};
  for (const std::int32_t total : {64, 65, 100, 1001, 99999}) {
    const std::vector<std::int32_t> split = splitSurveyBudget(complexity, meshed, total);
    EXPECT_EQ(std::accumulate(split.begin(), split.end(), std::int64_t{0}), total);
    EXPECT_EQ(split[4], 0);  // not meshed
    for (int t = 0; t < 4; ++t) EXPECT_GE(split[t], kLeastTileVertices);
  }
  // Above the floors, in proportion to the square roots 2 : 1 : 0 : 3.
  const std::vector<std::int32_t> split = splitSurveyBudget(complexity, meshed, 4 * kLeastTileVertices + 6000);
  EXPECT_EQ(split[0] - kLeastTileVertices, 2000);
  EXPECT_EQ(split[1] - kLeastTileVertices, 1000);
  EXPECT_EQ(split[2], kLeastTileVertices);
  EXPECT_EQ(split[3] - kLeastTileVertices, 3000);
  // Nothing to go by: evenly.
  const std::vector<std::int32_t> even = splitSurveyBudget({0.0, 0.0, 0.0}, {1, 1, 1}, 300);
  EXPECT_EQ(even, (std::vector<std::int32_t>{100, 100, 100}));
  EXPECT_THROW(splitSurveyBudget(complexity, meshed, 4 * kLeastTileVertices - 1), std::invalid_argument);
  EXPECT_THROW(splitSurveyBudget(complexity, {0, 0, 0, 0, 0}, 1000), std::invalid_argument);
}

/// Points on [0, 100]^2 over `relief`, a seeded grid with jitter.
TilePoints field(double (*relief)(double, double), std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  TilePoints p;
  for (int k = 0; k < 4000; ++k) {
    const Point2 s{100.0 * unit(rng), 100.0 * unit(rng)};
    p.sites.push_back(s);
    p.heights.push_back(relief(s.x, s.y));
  }
  return p;
}

double plane(double x, double y) { return 3.0 + 0.2 * x - 0.1 * y; }
double hills(double x, double y) { return 10.0 * std::sin(x / 9.0) * std::cos(y / 7.0); }

TileGrid hundredMetreGrid(std::int32_t columns, std::int32_t rows) {
  TileGrid g;
  g.tile_width = 100.0;
  g.tile_height = 100.0;
  g.columns = columns;
  g.rows = rows;
  return g;
}

/// A field per tile (the hills where `rough`, else a plane), seed `seed` + tile, shifted into it.
std::vector<TilePoints> survey(const TileGrid& g, bool (*rough)(std::int32_t), std::uint64_t seed) {
  std::vector<TilePoints> tiles(static_cast<std::size_t>(g.tiles()));
  for (std::int32_t t = 0; t < g.tiles(); ++t) {
    const TilePoints base = field(rough(t) ? hills : plane, seed + static_cast<std::uint64_t>(t));
    for (std::size_t k = 0; k < base.sites.size(); ++k) {
      tiles[t].sites.push_back({std::min(base.sites[k].x + g.lineX(g.column(t)), std::nextafter(g.lineX(g.column(t) + 1), 0.0)),
                                std::min(base.sites[k].y + g.lineY(g.row(t)), std::nextafter(g.lineY(g.row(t) + 1), 0.0))});
      tiles[t].heights.push_back(base.heights[k]);
    }
  }
  return tiles;
}

TEST(SurveyBudget, ComplexityFollowsTheRelief) {
  const TilePoints flat = field(plane, 1), bumpy = field(hills, 1);
  EXPECT_LT(tileComplexity(flat.sites, flat.heights, 64), 1e-12);
  EXPECT_GT(tileComplexity(bumpy.sites, bumpy.heights, 64), 1.0);
  EXPECT_EQ(tileComplexity({{0, 0}, {1, 1}}, {0.0, 1.0}, 64), 0.0);                       // too few points
  EXPECT_EQ(tileComplexity({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {0.0, 1.0, 2.0, 3.0}, 64), 0.0);  // collinear
  EXPECT_EQ(complexityVertices(1000, 4), 500);
  EXPECT_EQ(complexityVertices(10, 4), 16);
  EXPECT_EQ(complexityVertices(1 << 30, 4), 8192);
}

TEST(SurveyBudget, ATotalGivesTheMergedMeshExactlyThatManyVerticesAndTheRoughTilesMore) {
  const TileGrid g = hundredMetreGrid(3, 2);
  // Tile t: the hills where t is odd, a plane elsewhere.
  const std::vector<TilePoints> tiles = survey(g, [](std::int32_t t) { return t % 2 == 1; }, 10);
  SurveyOptions o;
  o.tile.iterations = 4000;
  o.threads = 2;
  for (const std::int32_t total : {300, 451}) {
    const SurveyResult r = approximateSurvey(g, [&](std::int32_t t) { return tiles[t]; }, total, o);
    const MergedMesh m = mergeTiles(r.tiles);
    EXPECT_EQ(m.sites.size(), static_cast<std::size_t>(total));
    EXPECT_EQ(checkSeams(m, g).open_edges, 0u);
    EXPECT_GT(r.tiles[1].result.sites.size(), r.tiles[0].result.sites.size() + 20) << "total " << total;
    EXPECT_GT(r.tiles[3].result.sites.size(), r.tiles[2].result.sites.size() + 20) << "total " << total;
  }
}

TEST(SurveyBudget, AnErrorBoundGivesEveryTileWhatItNeedsWithoutCracks) {
  const TileGrid g = hundredMetreGrid(2, 2);
  const std::vector<TilePoints> tiles = survey(g, [](std::int32_t t) { return t == 1 || t == 2; }, 20);
  SurveyOptions o;
  o.tile.iterations = 3000;
  o.threads = 2;
  o.max_error = 0.5;
  const SurveyResult r = approximateSurveyToError(g, [&](std::int32_t t) { return tiles[t]; }, o);
  for (std::int32_t t = 0; t < 4; ++t) EXPECT_LE(r.tiles[t].result.stats.final_rms, 0.5) << "tile " << t;
  EXPECT_GT(r.tiles[1].result.sites.size(), r.tiles[0].result.sites.size() + 20);
  EXPECT_GT(r.tiles[2].result.sites.size(), r.tiles[3].result.sites.size() + 20);
  EXPECT_EQ(checkSeams(mergeTiles(r.tiles), g).open_edges, 0u);
  o.max_error = 0.0;
  EXPECT_THROW(approximateSurveyToError(g, [&](std::int32_t t) { return tiles[t]; }, o), std::invalid_argument);
}

}  // namespace
}  // namespace olsa::tiling
