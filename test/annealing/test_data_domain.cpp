// The data domain (DomainMode::Data): the output covers the data, not its convex hull.
#include <olsa/annealing/approximate.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace olsa::annealing {
namespace {

constexpr int kSide = 60;
constexpr double kSpacing = 1.0 / (kSide - 1);

bool inNotch(double s, double t, double margin) { return s > 0.6 + margin && t > 0.6 + margin; }
bool inHole(double s, double t, double margin) { return std::hypot(s - 0.3, t - 0.3) < 0.15 - margin; }

/// A smooth surface on a grid over [0, 1]^2 with an L-shaped outline (the notch s, t > 0.6 is empty)
/// and a round hole.
SubDomain notchedGridWithHole() {
  SubDomain d;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const double s = i * kSpacing, t = j * kSpacing;
      if (inNotch(s, t, 0.0) || inHole(s, t, 0.0)) continue;
      d.sites.push_back({s, t});
      d.heights.push_back(0.2 * std::sin(3.0 * s) * std::cos(2.0 * t));
    }
  return d;
}

Options dataDomain(std::int32_t vertices) {
  Options o;
  o.vertices = vertices;
  o.iterations = 30000;
  o.seed = 3;
  o.domain = DomainMode::Data;
  return o;
}

/// Whether any output triangle reaches into the region (its centroid or an edge midpoint).
template <class Region>
bool reachesInto(const Result& r, const Region& region) {
  for (const auto& tri : r.triangles) {
    const Point2 a = r.sites[tri[0]], b = r.sites[tri[1]], c = r.sites[tri[2]];
    const Point2 probes[] = {{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3},
                             {(a.x + b.x) / 2, (a.y + b.y) / 2},
                             {(b.x + c.x) / 2, (b.y + c.y) / 2},
                             {(c.x + a.x) / 2, (c.y + a.y) / 2}};
    for (const Point2& p : probes)
      if (region(p.x, p.y)) {
        return true;
      }
  }
  return false;
}

TEST(DataDomain, KeepsTheHoleAndTheConcaveOutlineAtTheExactVertexCount) {
  const SubDomain d = notchedGridWithHole();
  // The data reaches a voxel (1.5 spacings) and its neighbours beyond the last point, and a
  // surface triangle may overhang by less than half its area: 3 spacings in, nothing may reach.
  const auto notch = [](double s, double t) { return inNotch(s, t, 3.0 * kSpacing); };
  const auto hole = [](double s, double t) { return inHole(s, t, 3.0 * kSpacing); };
  Options hull = dataDomain(80);
  hull.domain = DomainMode::Hull;
  const Result webbed = approximate(d, hull);
  ASSERT_TRUE(reachesInto(webbed, notch));  // the convex hull spans the notch and the hole
  ASSERT_TRUE(reachesInto(webbed, hole));

  const Result r = approximate(d, dataDomain(80));
  EXPECT_EQ(r.sites.size(), 80u);
  std::set<std::int32_t> used;
  for (const auto& tri : r.triangles) used.insert(tri.begin(), tri.end());
  EXPECT_EQ(used.size(), 80u) << "every vertex is used by an output triangle";
  EXPECT_FALSE(reachesInto(r, notch));
  EXPECT_FALSE(reachesInto(r, hole));
}

TEST(DataDomain, AStepGetsNoSkirt) {
  // Two levels 0.5 apart (30 spacings) that meet at s = 0.5 with no point on the wall between.
  SubDomain d;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const double s = (i + 0.5 * (j % 2)) * kSpacing * 0.98, t = j * kSpacing;
      d.sites.push_back({s, t});
      d.heights.push_back(s < 0.5 ? 0.0 : 0.5);
    }
  auto spans = [](const Result& r) {
    for (const auto& tri : r.triangles) {
      const double lo = std::min({r.heights[tri[0]], r.heights[tri[1]], r.heights[tri[2]]});
      const double hi = std::max({r.heights[tri[0]], r.heights[tri[1]], r.heights[tri[2]]});
      if (hi - lo > 0.25) return true;
    }
    return false;
  };
  Options hull = dataDomain(60);
  hull.domain = DomainMode::Hull;
  ASSERT_TRUE(spans(approximate(d, hull)));  // the hull's triangles climb the wall
  const Result r = approximate(d, dataDomain(60));
  EXPECT_EQ(r.sites.size(), 60u);
  EXPECT_FALSE(spans(r));
}

/// Whether p lies in an output triangle's projection (closed).
bool covered(const Result& r, const Point2& p) {
  for (const auto& tri : r.triangles) {
    const Point2 a = r.sites[tri[0]], b = r.sites[tri[1]], c = r.sites[tri[2]];
    const auto side = [&](const Point2& u, const Point2& v) { return (v.x - u.x) * (p.y - u.y) - (v.y - u.y) * (p.x - u.x); };
    if (side(a, b) >= 0 && side(b, c) >= 0 && side(c, a) >= 0) return true;
  }
  return false;
}

TEST(DataDomain, AnIslandAwayFromTheBodyIsCoveredNotLeftOut) {
  // The body: a wavy surface over the unit square that has work for every vertex. The island: 4 x 4
  // points 24 spacings beside it on the same surface continued, so that a web from the body fits
  // them; left out, each would lie about 0.4 from the mesh, not a reach of 3 spacings away.
  const auto surface = [](double s, double t) { return 0.2 * std::sin(9.0 * s) * std::cos(6.0 * t); };
  SubDomain d;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const double s = i * kSpacing, t = j * kSpacing;
      d.sites.push_back({s, t});
      d.heights.push_back(surface(s, t));
    }
  std::vector<Point2> island;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      island.push_back({1.4 + i * kSpacing, 0.4 + j * kSpacing});
      d.sites.push_back(island.back());
      d.heights.push_back(surface(island.back().x, island.back().y));
    }
  const std::int32_t vertices = 40;
  // The automatic count would be 150,000 steps; at 30,000 the island was left out on 2 of 5 seeds
  // once far overhangs cost more (support_far_cap 4), at 100,000 on none.
  Options options = dataDomain(vertices);
  options.iterations = 100000;
  const Result r = approximate(d, options);
  EXPECT_EQ(r.sites.size(), static_cast<std::size_t>(vertices));
  std::set<std::int32_t> used;
  for (const auto& tri : r.triangles) used.insert(tri.begin(), tri.end());
  EXPECT_EQ(used.size(), static_cast<std::size_t>(vertices)) << "every vertex is used by an output triangle";
  std::size_t inside = 0;
  for (const Point2& p : island) inside += covered(r, p) ? 1 : 0;
  EXPECT_GE(3 * inside, island.size()) << "the island is meshed, not left out";
  // No webbing to it: nothing output over the empty band between body and island.
  EXPECT_FALSE(reachesInto(r, [](double s, double t) { return s > 1.0 + 3 * kSpacing && s < 1.4 - 3 * kSpacing && t >= 0.0; }));
}

TEST(DataDomain, TheSameSeedGivesTheSameMesh) {
  const SubDomain d = notchedGridWithHole();
  const Result a = approximate(d, dataDomain(50)), b = approximate(d, dataDomain(50));
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.heights, b.heights);
}

}  // namespace
}  // namespace olsa::annealing
