// islandMass(): small components of the data away from the rest, priced at their distance.
#include "data_islands.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace olsa::annealing {
namespace {

using Entries = std::vector<std::pair<std::uint32_t, float>>;

/// A 100 x 100 grid of unit cells; the body fills cells [2, 42)^2 at height 0, one point a cell.
struct Scene {
  CellGrid grid{100, 100, 1.0};
  Entries entries;
  void add(std::int64_t x, std::int64_t y, float h, int points = 1) {
    for (int k = 0; k < points; ++k) entries.push_back({static_cast<std::uint32_t>(x * grid.nt + y), h});
  }
  Scene() {
    for (std::int64_t x = 2; x < 42; ++x)
      for (std::int64_t y = 2; y < 42; ++y) add(x, y, 0.0f);
  }
  std::vector<float> mass(double reach) {
    std::sort(entries.begin(), entries.end());
    return islandMass(entries, grid, reach);
  }
};

double total(const std::vector<float>& m) { return std::accumulate(m.begin(), m.end(), 0.0); }

TEST(DataIslands, AFarIslandWeighsItsPointsTimesItsDistanceBeyondTheReach) {
  Scene scene;
  // 3 x 3 cells of 2 points, 20 cells beside the body (planar gap of 19 cells between them).
  for (std::int64_t x = 61; x < 64; ++x)
    for (std::int64_t y = 10; y < 13; ++y) scene.add(x, y, 0.0f, 2);
  const std::vector<float> m = scene.mass(/*reach=*/2.0);
  ASSERT_FALSE(m.empty());
  // Cells 41 and 61 are 20 apart: the distance counted from cell edge to cell edge is 19.
  EXPECT_NEAR(total(m), 18 * (19.0 * 19.0 - 2.0 * 2.0), 1e-3 * 18 * 361);
  for (std::int64_t x = 0; x < 60; ++x) EXPECT_EQ(m[static_cast<std::size_t>(x * 100 + 11)], 0.0f) << "the body has no mass";
}

TEST(DataIslands, AnIslandWithinFourReachesOrAboveAHeightGapNearbyIsNotPriced) {
  Scene scene;
  for (std::int64_t x = 48; x < 51; ++x)
    for (std::int64_t y = 10; y < 13; ++y) scene.add(x, y, 0.0f, 2);  // 6 cells out: within 4 x 2
  EXPECT_TRUE(scene.mass(2.0).empty());
  Scene roof;
  for (std::int64_t x = 10; x < 13; ++x)
    for (std::int64_t y = 10; y < 13; ++y) roof.add(x, y, 5.0f, 2);  // 5 above the body: near
  EXPECT_TRUE(roof.mass(2.0).empty());
}

TEST(DataIslands, AHighIslandOverTheBodyIsSeparateAndPricedByItsHeight) {
  Scene scene;
  for (std::int64_t x = 10; x < 13; ++x)
    for (std::int64_t y = 10; y < 13; ++y) scene.add(x, y, 30.0f, 2);  // 30 above, same cells
  const std::vector<float> m = scene.mass(2.0);
  ASSERT_FALSE(m.empty());
  EXPECT_NEAR(total(m), 18 * (30.0 * 30.0 - 4.0), 1e-3 * 18 * 900);
}

TEST(DataIslands, ScanLinesTwoCellsApartAreOneComponent) {
  // The body as every other row only (airborne scan lines): each line is 2.4 % of the points and
  // 1 cell from the next, beyond four reaches of 0.2; joined, there is no island.
  Scene lines;
  lines.entries.clear();
  for (std::int64_t x = 2; x <= 82; x += 2)
    for (std::int64_t y = 2; y < 42; ++y) lines.add(x, y, 0.0f);
  EXPECT_TRUE(lines.mass(0.2).empty());
}

TEST(DataIslands, TinyAndLargeComponentsAreNotIslands) {
  Scene two;  // a second body of a third of the points: not an island (not below a twentieth)
  for (std::int64_t x = 70; x < 93; ++x)
    for (std::int64_t y = 2; y < 42; ++y) two.add(x, y, 0.0f);
  EXPECT_TRUE(two.mass(1.0).empty());
  Scene noise;  // two points far out: fewer than 3
  noise.add(80, 80, 0.0f, 2);
  EXPECT_TRUE(noise.mass(1.0).empty());
}

}  // namespace
}  // namespace olsa::annealing
