// A fixed outline instead of the convex hull (Options::outline_sites, the tiles of a survey): its
// vertices and heights come back exactly, nothing else lands on it, and two tiles that share a
// side meet edge to edge.
#include <olsa/annealing/approximate.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace olsa::annealing {
namespace {

double terrain(double x, double y) { return 0.2 * std::sin(3.0 * x) * std::cos(2.0 * y) + 0.05 * x; }

/// A grid of points on [x0, x0 + 1] x [0, 1] with noise, including points on the square's sides.
SubDomain gridTile(double x0, int side, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.002);
  SubDomain d;
  for (int j = 0; j <= side; ++j)
    for (int i = 0; i <= side; ++i) {
      const double x = x0 + static_cast<double>(i) / side, y = static_cast<double>(j) / side;
      d.sites.push_back({x, y});
      d.heights.push_back(terrain(x, y) + noise(rng));
    }
  return d;
}

/// The square [x0, x0 + 1] x [0, 1] counter-clockwise with `per_side` - 1 vertices inside each
/// side, the heights of the terrain there.
void squareOutline(double x0, int per_side, Options& o) {
  o.outline_sites.clear();
  o.outline_heights.clear();
  auto add = [&](double x, double y) {
    o.outline_sites.push_back({x, y});
    o.outline_heights.push_back(terrain(x, y));
  };
  for (int k = 0; k < per_side; ++k) add(x0 + static_cast<double>(k) / per_side, 0.0);
  for (int k = 0; k < per_side; ++k) add(x0 + 1.0, static_cast<double>(k) / per_side);
  // The same doubles as the ascending sides (1 - k / n is not always (n - k) / n).
  for (int k = 0; k < per_side; ++k) add(x0 + static_cast<double>(per_side - k) / per_side, 1.0);
  for (int k = 0; k < per_side; ++k) add(x0, static_cast<double>(per_side - k) / per_side);
}

bool onSquareSide(const Point2& p, double x0) { return p.x == x0 || p.x == x0 + 1.0 || p.y == 0.0 || p.y == 1.0; }

Options tileOptions(double x0) {
  Options o;
  o.vertices = 120;
  o.iterations = 20000;
  o.debug_checks = true;
  squareOutline(x0, 5, o);
  return o;
}

/// Edges (by corner sites) of the triangles and how many triangles use each.
std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, int> edgeUses(const std::vector<Result>& tiles) {
  std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, int> uses;
  for (const Result& r : tiles)
    for (const auto& t : r.triangles)
      for (int k = 0; k < 3; ++k) {
        std::pair<double, double> a{r.sites[t[k]].x, r.sites[t[k]].y}, b{r.sites[t[(k + 1) % 3]].x, r.sites[t[(k + 1) % 3]].y};
        if (b < a) std::swap(a, b);
        ++uses[{a, b}];
      }
  return uses;
}

TEST(Outline, ItsVerticesAndHeightsComeBackExactlyAndNoOtherVertexLiesOnIt) {
  const SubDomain d = gridTile(0.0, 40, 1);
  const Options o = tileOptions(0.0);
  const Result r = approximate(d, o);
  ASSERT_EQ(r.sites.size(), 120u);
  EXPECT_LE(r.stats.final_error, r.stats.initial_error);
  for (std::size_t i = 0; i < o.outline_sites.size(); ++i) {
    EXPECT_EQ(r.sites[i], o.outline_sites[i]) << "outline vertex " << i;
    EXPECT_EQ(r.heights[i], o.outline_heights[i]) << "outline vertex " << i;
  }
  for (std::size_t i = o.outline_sites.size(); i < r.sites.size(); ++i)
    EXPECT_FALSE(onSquareSide(r.sites[i], 0.0)) << "vertex " << i << " at " << r.sites[i].x << ", " << r.sites[i].y;
  // The triangles tile the square, and its boundary edges are the outline's sides.
  double area = 0.0;
  for (const auto& t : r.triangles) {
    const Point2 &a = r.sites[t[0]], &b = r.sites[t[1]], &c = r.sites[t[2]];
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
  std::size_t boundary = 0;
  for (const auto& [edge, count] : edgeUses({r})) {
    if (count != 1) continue;
    ++boundary;
    EXPECT_TRUE(onSquareSide({edge.first.first, edge.first.second}, 0.0) &&
                onSquareSide({edge.second.first, edge.second.second}, 0.0));
  }
  EXPECT_EQ(boundary, o.outline_sites.size());
}

TEST(Outline, TwoTilesWithTheSameSharedSideMeetEdgeToEdge) {
  const Result left = approximate(gridTile(0.0, 30, 2), tileOptions(0.0));
  const Result right = approximate(gridTile(1.0, 30, 3), tileOptions(1.0));
  std::size_t shared = 0, once_inside = 0;
  for (const auto& [edge, count] : edgeUses({left, right})) {
    const bool on_shared_side = edge.first.first == 1.0 && edge.second.first == 1.0;
    if (on_shared_side) {
      ++shared;
      EXPECT_EQ(count, 2) << "shared edge at y " << edge.first.second << " - " << edge.second.second;
    } else if (count == 1 && !(onSquareSide({edge.first.first, edge.first.second}, 0.0) &&
                               onSquareSide({edge.second.first, edge.second.second}, 0.0)) &&
               !(onSquareSide({edge.first.first, edge.first.second}, 1.0) &&
                 onSquareSide({edge.second.first, edge.second.second}, 1.0))) {
      ++once_inside;
    }
  }
  EXPECT_EQ(shared, 5u);  // the five segments of the common side, no more (no T-junction)
  EXPECT_EQ(once_inside, 0u);
}

TEST(Outline, LeastSquaresRefitsKeepItsHeightsAndTheRunIsRepeatable) {
  const SubDomain d = gridTile(0.0, 30, 4);
  Options o = tileOptions(0.0);
  o.refit_every = kRefitEveryLevel;
  const Result a = approximate(d, o), b = approximate(d, o);
  for (std::size_t i = 0; i < o.outline_sites.size(); ++i) EXPECT_EQ(a.heights[i], o.outline_heights[i]);
  EXPECT_EQ(a.sites, b.sites);
  EXPECT_EQ(a.heights, b.heights);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(Outline, BadOutlinesAndBudgetsAreRejected) {
  const SubDomain d = gridTile(0.0, 20, 5);
  auto rejects = [&](Options o, const char* what) {
    EXPECT_THROW(approximate(d, o), std::invalid_argument) << what;
  };
  Options o = tileOptions(0.0);
  Options clockwise = o;
  std::reverse(clockwise.outline_sites.begin(), clockwise.outline_sites.end());
  std::reverse(clockwise.outline_heights.begin(), clockwise.outline_heights.end());
  rejects(clockwise, "clockwise");
  Options dent = o;
  dent.outline_sites[2].y = 0.1;  // a side vertex pushed inwards
  rejects(dent, "not convex");
  Options twice = o;
  const auto sites = twice.outline_sites;
  const auto heights = twice.outline_heights;
  twice.outline_sites.clear();
  twice.outline_heights.clear();
  for (int turn = 0; turn < 2; ++turn)
    for (std::size_t i = 0; i < sites.size(); i += 5) {  // the corners only, wound twice
      twice.outline_sites.push_back({sites[i].x + 1e-3 * turn, sites[i].y});
      twice.outline_heights.push_back(heights[i]);
    }
  rejects(twice, "winds twice");
  Options small = o;
  for (auto& p : small.outline_sites) p = {0.5 * p.x, 0.5 * p.y};
  rejects(small, "points outside");
  Options sizes = o;
  sizes.outline_heights.pop_back();
  rejects(sizes, "sizes differ");
  Options nan = o;
  nan.outline_heights[3] = std::nan("");
  rejects(nan, "not finite");
  Options random = o;
  random.init = InitMode::Random;
  rejects(random, "random start");
  Options data = o;
  data.domain = DomainMode::Data;
  rejects(data, "data domain");
  Options few = o;
  few.vertices = 19;  // below the 20 outline vertices
  rejects(few, "budget below the outline");
  Options many = o;
  many.vertices = 20 + 19 * 19 + 1;  // the outline plus every site strictly inside, plus one
  rejects(many, "budget above the places");
  many.vertices = 20 + 19 * 19;
  many.iterations = 100;
  EXPECT_EQ(approximate(d, many).sites.size(), static_cast<std::size_t>(many.vertices));
}

}  // namespace
}  // namespace olsa::annealing
