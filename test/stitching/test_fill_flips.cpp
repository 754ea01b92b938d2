// stitching::unfoldFill: diagonals of fill triangles flipped onto the data; the shells, the vertices
// and the mesh's closedness, manifoldness and orientation stay.
#include <olsa/mesh/edge_table.h>
#include <olsa/stitching/fill_flips.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <vector>

namespace {

using Triangle = std::array<std::int32_t, 3>;
using olsa::stitching::SquaredDistanceToData;
using olsa::stitching::unfoldFill;

/// The triangle turned so that its smallest vertex comes first (same orientation).
Triangle rotated(Triangle t) {
  while (t[0] != *std::min_element(t.begin(), t.end())) t = {t[1], t[2], t[0]};
  return t;
}

std::set<Triangle> asSet(const std::vector<Triangle>& triangles) {
  std::set<Triangle> s;
  for (const Triangle& t : triangles) s.insert(rotated(t));
  return s;
}

/// A trough z = x^2 sampled on a grid: the data, and the squared distance to its nearest point.
SquaredDistanceToData troughData() {
  auto points = std::make_shared<std::vector<Eigen::Vector3d>>();
  for (int i = -30; i <= 30; ++i)
    for (int j = -30; j <= 30; ++j) {
      const double x = 0.05 * i, y = 0.05 * j;
      points->emplace_back(x, y, x * x);
    }
  return [points](const Eigen::Vector3d& q) {
    double best = HUGE_VAL;
    for (const Eigen::Vector3d& p : *points) best = std::min(best, (p - q).squaredNorm());
    return best;
  };
}

// p and q on the trough's rim, c and d on its floor: the chord p-q runs 1 above the floor, c-d lies
// on it.
const std::vector<Eigen::Vector3d> kQuad = {{-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, {0.0, -1.0, 0.0}};
constexpr std::int32_t p = 0, q = 1, c = 2, d = 3;

TEST(UnfoldFill, FlipsADiagonalOffTheDataOntoIt) {
  std::vector<Triangle> triangles = {{p, q, c}, {q, p, d}};
  EXPECT_EQ(unfoldFill(kQuad, triangles, 0, troughData()), 1u);
  EXPECT_EQ(asSet(triangles), asSet({{p, d, c}, {d, q, c}}));
  const auto stats = olsa::mesh::edgeStatistics(triangles);
  EXPECT_EQ(stats.inconsistent_edges, 0u);
  EXPECT_EQ(stats.boundary_edges, 4u);
}

TEST(UnfoldFill, LeavesAPairOnTheDataAsItIs) {
  const std::vector<Triangle> good = {{p, d, c}, {d, q, c}};
  std::vector<Triangle> triangles = good;
  EXPECT_EQ(unfoldFill(kQuad, triangles, 0, troughData()), 0u);
  EXPECT_EQ(triangles, good);
}

TEST(UnfoldFill, NeverChangesAShellTriangle) {
  const std::vector<Triangle> bad = {{p, q, c}, {q, p, d}};
  std::vector<Triangle> triangles = bad;
  EXPECT_EQ(unfoldFill(kQuad, triangles, 1, troughData()), 0u) << "the first triangle is a shell's";
  EXPECT_EQ(triangles, bad);
}

TEST(UnfoldFill, NeedsADistanceToTheData) {
  std::vector<Triangle> triangles = {{p, q, c}, {q, p, d}};
  EXPECT_EQ(unfoldFill(kQuad, triangles, 0, SquaredDistanceToData{}), 0u);
}

TEST(UnfoldFill, KeepsAClosedMeshClosedManifoldOrientedAndCloserToTheData) {
  // A latitude-longitude sphere with a random diagonal in every quad; the first fifth of the
  // triangles are "shells", the rest fill. The data: the unit sphere itself.
  const int rings = 8, sectors = 24;
  std::vector<Eigen::Vector3d> vertices = {{0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}};
  const double pi = 3.14159265358979323846;
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < sectors; ++s) {
      const double theta = pi * r / rings, phi = 2.0 * pi * s / sectors + 0.1 * r;
      vertices.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  const auto at = [&](int r, int s) { return static_cast<std::int32_t>(2 + (r - 1) * sectors + (s % sectors)); };
  std::mt19937_64 rng(5);
  std::vector<Triangle> triangles;
  for (int s = 0; s < sectors; ++s) triangles.push_back({0, at(1, s), at(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < sectors; ++s) {
      const std::int32_t a = at(r, s), b = at(r + 1, s), e = at(r + 1, s + 1), f = at(r, s + 1);
      if (rng() % 2) {
        triangles.push_back({a, b, e});
        triangles.push_back({a, e, f});
      } else {
        triangles.push_back({a, b, f});
        triangles.push_back({b, e, f});
      }
    }
  for (int s = 0; s < sectors; ++s) triangles.push_back({1, at(rings - 1, s + 1), at(rings - 1, s)});
  const SquaredDistanceToData sphere = [](const Eigen::Vector3d& x) { return (x.norm() - 1.0) * (x.norm() - 1.0); };
  const auto energy = [&](const std::vector<Triangle>& ts) {
    double sum = 0.0;
    for (const Triangle& t : ts) {
      const Eigen::Vector3d &A = vertices[t[0]], &B = vertices[t[1]], &C = vertices[t[2]];
      const double area = 0.5 * (B - A).cross(C - A).norm();
      sum += area * 0.25 * (sphere((A + B + C) / 3.0) + sphere(0.5 * (A + B)) + sphere(0.5 * (B + C)) + sphere(0.5 * (C + A)));
    }
    return sum;
  };
  const auto before = olsa::mesh::edgeStatistics(triangles);
  ASSERT_EQ(before.boundary_edges, 0u);
  ASSERT_EQ(before.inconsistent_edges, 0u);
  const std::vector<Triangle> start = triangles;
  const std::size_t shells = triangles.size() / 5;
  const std::size_t flips = unfoldFill(vertices, triangles, shells, sphere);
  EXPECT_GT(flips, 0u) << "random diagonals on a sphere: some are the farther chord";
  const auto after = olsa::mesh::edgeStatistics(triangles);
  EXPECT_EQ(after.boundary_edges, 0u);
  EXPECT_EQ(after.non_manifold_edges, 0u);
  EXPECT_EQ(after.non_manifold_vertices, 0u);
  EXPECT_EQ(after.inconsistent_edges, 0u);
  EXPECT_EQ(after.edges, before.edges);
  ASSERT_EQ(triangles.size(), start.size());
  for (std::size_t t = 0; t < shells; ++t) EXPECT_EQ(triangles[t], start[t]) << "shell triangle " << t;
  std::set<std::int32_t> used_before, used_after;
  for (const Triangle& t : start) used_before.insert(t.begin(), t.end());
  for (const Triangle& t : triangles) used_after.insert(t.begin(), t.end());
  EXPECT_EQ(used_after, used_before) << "every vertex stays in use";
  EXPECT_LT(energy(triangles), energy(start));
  // A second call finds nothing left to flip: the passes ran until none lowered the energy.
  std::vector<Triangle> again = triangles;
  EXPECT_EQ(unfoldFill(vertices, again, shells, sphere), 0u);
  EXPECT_EQ(again, triangles);
}

}  // namespace
