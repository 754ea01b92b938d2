// A survey on a grid of tiles: every point in one tile, border vertices decided once for both
// tiles of a side, and merged meshes without cracks, the same for any number of threads.
#include <olsa/tiling/tiled_survey.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace olsa::tiling {
namespace {

double terrain(double x, double y) { return 30.0 * std::sin(x / 90.0) * std::cos(y / 70.0) + 0.05 * x + 4.0 * std::sin(y / 13.0); }

/// A deterministic survey: `per_tile` random points in each tile of a grid of 100 m x 80 m
/// tiles, plus points exactly on the grid lines (the hard case for binning and outlines).
std::vector<TilePoints> syntheticSurvey(const TileGrid& grid, int per_tile, std::uint64_t seed) {
  std::vector<TilePoints> tiles(static_cast<std::size_t>(grid.tiles()));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  auto add = [&](double x, double y) {
    const std::int32_t t = grid.tileOf({x, y});
    ASSERT_GE(t, 0);
    tiles[t].sites.push_back({x, y});
    tiles[t].heights.push_back(terrain(x, y) + noise(rng));
  };
  for (std::int32_t t = 0; t < grid.tiles(); ++t)
    for (int k = 0; k < per_tile; ++k)
      add(grid.lineX(grid.column(t)) + unit(rng) * grid.tile_width, grid.lineY(grid.row(t)) + unit(rng) * grid.tile_height);
  for (std::int32_t i = 0; i <= grid.columns; ++i)
    for (int k = 0; k < 20; ++k) add(grid.lineX(i), unit(rng) * grid.lineY(grid.rows));
  return tiles;
}

/// The segments of a side.
std::size_t segments(const SideVertices& side) { return side.sites.size() - 1; }

TileGrid grid4x4() {
  TileGrid g;
  g.tile_width = 100.0;
  g.tile_height = 80.0;
  g.columns = 4;
  g.rows = 4;
  return g;
}

SurveyOptions smallRun(unsigned threads) {
  SurveyOptions o;
  o.tile.iterations = 6000;
  o.tile.seed = 7;
  o.threads = threads;
  return o;
}

TileLoader loaderOf(const std::vector<TilePoints>& tiles) {
  return [&tiles](std::int32_t t) { return tiles[t]; };
}

TEST(TileGrid, EveryPointFallsInExactlyOneTileAlsoOnTheGridLines) {
  const TileGrid g = grid4x4();
  EXPECT_EQ(g.tileOf({0.0, 0.0}), 0);
  EXPECT_EQ(g.tileOf({100.0, 0.0}), 1);  // a line belongs to the tile on its upper side
  EXPECT_EQ(g.tileOf({99.99999999999999, 79.99999999999999}), 0);
  EXPECT_EQ(g.tileOf({400.0, 320.0}), 15);  // the grid's far corner: the last tile, closed
  EXPECT_EQ(g.tileOf({-1e-12, 5.0}), -1);
  EXPECT_EQ(g.tileOf({400.0000000001, 5.0}), -1);
  EXPECT_EQ(g.tileOf({std::nan(""), 5.0}), -1);
  // Against the grid lines themselves, with sizes whose multiples round.
  TileGrid odd;
  odd.tile_width = 0.1;
  odd.tile_height = 0.3;
  odd.columns = 50;
  odd.rows = 20;
  for (std::int32_t i = 0; i < odd.columns; ++i)
    for (const double x : {odd.lineX(i), std::nextafter(odd.lineX(i + 1), 0.0)}) {
      const std::int32_t t = odd.tileOf({x, odd.lineY(3)});
      ASSERT_EQ(odd.column(t), i) << "x " << x;
      ASSERT_EQ(odd.row(t), 3);
    }
  TileGrid bad = g;
  bad.tile_width = 0.0;
  EXPECT_THROW(validateGrid(bad), std::invalid_argument);
}

TEST(SurveyBorders, NeighbouringTilesGetTheSameVerticesOnTheirCommonSide) {
  const TileGrid g = grid4x4();
  const std::vector<TilePoints> tiles = syntheticSurvey(g, 800, 1);
  std::vector<StripPoint> strips;
  for (std::int32_t t = 0; t < g.tiles(); ++t) appendStripPoints(g, t, tiles[t].sites, tiles[t].heights, 8.0, strips);
  const SurveyBorders b = decideBorders(g, strips, std::vector<std::int32_t>(16, 200), 3.0, {});
  std::vector<Point2> left_sites, right_sites;
  std::vector<double> left_heights, right_heights;
  tileOutline(b, g.index(1, 2), left_sites, left_heights);
  tileOutline(b, g.index(2, 2), right_sites, right_heights);
  // The left tile's right side, upwards, against the right tile's left side, downwards.
  const SideVertices& side = b.vertical[2 * 5 + 2];
  ASSERT_GE(side.sites.size(), 3u);
  std::size_t found = 0;
  for (std::size_t k = 0; k < side.sites.size(); ++k) {
    for (std::size_t a = 0; a < left_sites.size(); ++a)
      if (left_sites[a] == side.sites[k]) {
        EXPECT_EQ(left_heights[a], side.heights[k]);
        ++found;
      }
    for (std::size_t a = 0; a < right_sites.size(); ++a)
      if (right_sites[a] == side.sites[k]) {
        EXPECT_EQ(right_heights[a], side.heights[k]);
        ++found;
      }
  }
  EXPECT_EQ(found, 2 * side.sites.size());
  // The same borders whatever the order of the strips.
  std::reverse(strips.begin(), strips.end());
  const SurveyBorders again = decideBorders(g, strips, std::vector<std::int32_t>(16, 200), 3.0, {});
  EXPECT_EQ(again.node_heights, b.node_heights);
  EXPECT_EQ(again.vertical[2 * 5 + 2].sites, side.sites);
  EXPECT_EQ(again.vertical[2 * 5 + 2].heights, side.heights);
}

TEST(SurveyBorders, ATilesOutlineNeedsOnlyTheStripsOfTheTilesAroundIt) {
  const TileGrid g = grid4x4();
  std::vector<TilePoints> tiles = syntheticSurvey(g, 800, 6);
  tiles[g.index(2, 1)].sites.resize(40);  // a sparse neighbour: its nodes' fallback too
  tiles[g.index(2, 1)].heights.resize(40);
  std::vector<StripPoint> all, near;
  std::vector<double> heights(16);
  for (std::int32_t t = 0; t < g.tiles(); ++t) {
    const std::size_t before = all.size();
    appendStripPoints(g, t, tiles[t].sites, tiles[t].heights, 8.0, all);
    const bool around = std::abs(g.column(t) - 1) <= 1 && std::abs(g.row(t) - 1) <= 1;  // tile (1, 1)'s 3 x 3
    if (around) near.insert(near.end(), all.begin() + static_cast<std::ptrdiff_t>(before), all.end());
    double sum = 0.0;
    for (const double h : tiles[t].heights) sum += h;
    heights[t] = sum / static_cast<double>(tiles[t].heights.size());
  }
  const std::vector<std::int32_t> budgets(16, 200);
  const SurveyBorders from_all = decideBorders(g, all, budgets, 3.0, {}, heights);
  const SurveyBorders from_near = decideBorders(g, near, budgets, 3.0, {}, heights);
  const SurveyBorders only_mine = decideBorders(g, near, budgets, 3.0, {}, heights, {g.index(1, 1)});
  std::vector<Point2> a_sites, b_sites;
  std::vector<double> a_heights, b_heights;
  tileOutline(from_all, g.index(1, 1), a_sites, a_heights);
  tileOutline(from_near, g.index(1, 1), b_sites, b_heights);
  EXPECT_EQ(a_sites, b_sites);
  EXPECT_EQ(a_heights, b_heights);
  tileOutline(only_mine, g.index(1, 1), b_sites, b_heights);  // deciding only this tile's borders
  EXPECT_EQ(a_sites, b_sites);
  EXPECT_EQ(a_heights, b_heights);
  EXPECT_TRUE(only_mine.horizontal[0].sites.empty());  // and not a far one's
  // And a far tile's does change: the test can tell.
  tileOutline(from_all, g.index(3, 3), a_sites, a_heights);
  tileOutline(from_near, g.index(3, 3), b_sites, b_heights);
  EXPECT_NE(a_heights, b_heights);
}

TEST(SurveyBorders, NodeHeightsOfAPlaneAreThePlanesHeights) {
  TileGrid g = grid4x4();
  g.columns = 2;
  g.rows = 2;
  std::vector<StripPoint> strips;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const Point2 p{unit(rng) * 200.0, unit(rng) * 160.0};
    strips.push_back({p, 1000.0 + 0.3 * p.x - 0.2 * p.y});
  }
  const SurveyBorders b = decideBorders(g, strips, std::vector<std::int32_t>(4, 100), 1.0, {});
  for (std::int32_t j = 0; j <= 2; ++j)
    for (std::int32_t i = 0; i <= 2; ++i)
      EXPECT_NEAR(b.node_heights[j * 3 + i], 1000.0 + 0.3 * g.lineX(i) - 0.2 * g.lineY(j), 1e-9) << i << ", " << j;
  for (const SideVertices& side : b.horizontal)
    for (std::size_t k = 0; k < side.sites.size(); ++k)
      EXPECT_NEAR(side.heights[k], 1000.0 + 0.3 * side.sites[k].x - 0.2 * side.sites[k].y, 1e-6);
}

TEST(TiledSurvey, TheMergedMeshHasNoCrackAndEveryTileItsExactBudget) {
  const TileGrid g = grid4x4();
  const std::vector<TilePoints> tiles = syntheticSurvey(g, 1500, 2);
  std::vector<std::int32_t> budgets(16, 80);
  budgets[5] = 120;
  const SurveyResult r = approximateSurvey(g, loaderOf(tiles), budgets, smallRun(2));
  std::size_t outer_segments = 0;
  for (std::int32_t i = 0; i < g.columns; ++i)
    outer_segments += segments(r.borders.horizontal[i]) + segments(r.borders.horizontal[g.rows * g.columns + i]);
  for (std::int32_t j = 0; j < g.rows; ++j)
    outer_segments += segments(r.borders.vertical[j * 5]) + segments(r.borders.vertical[j * 5 + 4]);
  for (std::int32_t t = 0; t < g.tiles(); ++t) {
    ASSERT_TRUE(r.tiles[t].meshed);
    EXPECT_EQ(r.tiles[t].result.sites.size(), static_cast<std::size_t>(budgets[t])) << "tile " << t;
    EXPECT_LE(r.tiles[t].result.stats.final_error, r.tiles[t].result.stats.initial_error);
  }
  const MergedMesh m = mergeTiles(r.tiles);
  std::size_t merged_count = 0;
  for (const TileResult& t : r.tiles) merged_count += t.result.sites.size() - static_cast<std::size_t>(t.owned_below);
  EXPECT_EQ(m.sites.size(), merged_count);  // what a process without the meshes can tell
  const SeamReport seams = checkSeams(m, g);
  EXPECT_EQ(seams.open_edges, 0u);
  EXPECT_EQ(seams.non_manifold_edges, 0u);
  EXPECT_EQ(seams.outer_edges, outer_segments);
  EXPECT_EQ(m.height_conflicts, 0u);
  double area = 0.0;
  for (const auto& t : m.triangles) {
    const Point2 &a = m.sites[t[0]], &b = m.sites[t[1]], &c = m.sites[t[2]];
    const double doubled = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GT(doubled, 0.0);
    area += 0.5 * doubled;
  }
  EXPECT_NEAR(area, 400.0 * 320.0, 1e-6);
}

TEST(TiledSurvey, OneThreadAndTwoGiveTheSameBytes) {
  const TileGrid g = grid4x4();
  const std::vector<TilePoints> tiles = syntheticSurvey(g, 600, 3);
  const std::vector<std::int32_t> budgets(16, 50);
  const MergedMesh one = mergeTiles(approximateSurvey(g, loaderOf(tiles), budgets, smallRun(1)).tiles);
  const MergedMesh two = mergeTiles(approximateSurvey(g, loaderOf(tiles), budgets, smallRun(2)).tiles);
  EXPECT_EQ(one.sites, two.sites);
  EXPECT_EQ(one.heights, two.heights);
  EXPECT_EQ(one.triangles, two.triangles);
}

TEST(TiledSurvey, AnEmptyTileIsLeftOutAndItsSidesStayOpen) {
  const TileGrid g = grid4x4();
  std::vector<TilePoints> tiles = syntheticSurvey(g, 600, 4);
  tiles[g.index(1, 1)] = {};
  const SurveyResult r = approximateSurvey(g, loaderOf(tiles), std::vector<std::int32_t>(16, 50), smallRun(2));
  EXPECT_FALSE(r.tiles[g.index(1, 1)].meshed);
  const SeamReport seams = checkSeams(mergeTiles(r.tiles), g);
  const std::size_t hole = segments(r.borders.horizontal[1 * 4 + 1]) + segments(r.borders.horizontal[2 * 4 + 1]) +
                           segments(r.borders.vertical[1 * 5 + 1]) + segments(r.borders.vertical[1 * 5 + 2]);
  EXPECT_EQ(seams.open_edges, hole);
  EXPECT_EQ(seams.non_manifold_edges, 0u);
}

TEST(TiledSurvey, ABadTileIsNamed) {
  const TileGrid g = grid4x4();
  const std::vector<TilePoints> tiles = syntheticSurvey(g, 600, 5);
  std::vector<std::int32_t> budgets(16, 50);
  budgets[g.index(3, 2)] = 3;  // below its four corners
  try {
    approximateSurvey(g, loaderOf(tiles), budgets, smallRun(2));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tile (3, 2)"), std::string::npos) << e.what();
  }
  // A point given to the wrong tile, and a loader that fails.
  std::vector<TilePoints> wrong = tiles;
  wrong[0].sites.push_back({150.0, 10.0});
  wrong[0].heights.push_back(0.0);
  EXPECT_THROW(approximateSurvey(g, loaderOf(wrong), std::vector<std::int32_t>(16, 50), smallRun(2)), std::invalid_argument);
  const TileLoader failing = [&](std::int32_t t) -> TilePoints {
    if (t == 6) throw std::runtime_error("cannot read tile_6.las");
    return tiles[t];
  };
  EXPECT_THROW(approximateSurvey(g, failing, std::vector<std::int32_t>(16, 50), smallRun(2)), std::runtime_error);
  EXPECT_THROW(approximateSurvey(g, loaderOf(tiles), std::vector<std::int32_t>(15, 50), smallRun(2)), std::invalid_argument);
}

}  // namespace
}  // namespace olsa::tiling
