// stitching::fillFront: gaps between shells closed triangle by triangle, without handles, folds or
// triangles off the surface; the outline of the data stays open.
#include <olsa/mesh/edge_table.h>
#include <olsa/stitching/front_fill.h>
#include <olsa/stitching/stitching.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

namespace {

using olsa::stitching::Triangle;

/// A flat grid of (n + 1) x (n + 1) vertices with spacing h from (x0, y0), counter-clockwise seen
/// from +z, cells listed in `skip` (i + n * j) left out.
void addGrid(std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles, double x0, double y0, int n, double h,
             const std::set<int>& skip = {}) {
  const auto base = static_cast<std::int32_t>(vertices.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) vertices.emplace_back(x0 + i * h, y0 + j * h, 0.0);
  auto id = [&](int i, int j) { return base + i + (n + 1) * j; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (skip.count(i + n * j)) continue;
      triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

struct Counts {
  std::size_t boundary, non_manifold, inconsistent;
  long euler;
};

Counts countsOf(const std::vector<Eigen::Vector3d>& vertices, const std::vector<Triangle>& triangles) {
  const auto e = olsa::mesh::edgeStatistics(triangles);
  std::set<std::int32_t> used;
  for (const auto& t : triangles) used.insert(t.begin(), t.end());
  (void)vertices;
  return {e.boundary_edges, e.non_manifold_edges, e.inconsistent_edges,
          static_cast<long>(used.size()) - static_cast<long>(e.edges) + static_cast<long>(triangles.size())};
}

void expectFacingUp(const std::vector<Eigen::Vector3d>& v, const std::vector<Triangle>& triangles, std::size_t from) {
  for (std::size_t t = from; t < triangles.size(); ++t) {
    const auto& tr = triangles[t];
    const Eigen::Vector3d n = (v[tr[1]] - v[tr[0]]).cross(v[tr[2]] - v[tr[0]]);
    EXPECT_GT(n.normalized().z(), 0.99) << "fill triangle " << t;
  }
}

TEST(FrontFill, ClosesTheGapBetweenTwoSheetsAndLeavesTheOutlineOpen) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  addGrid(vertices, triangles, 0.0, 0.0, 10, 0.1);
  addGrid(vertices, triangles, 1.08, 0.0, 10, 0.1);  // a gap of 0.08 beside the first
  const std::size_t before = triangles.size();
  const std::size_t added = olsa::stitching::fillFront(vertices, triangles);
  EXPECT_EQ(added, triangles.size() - before);
  EXPECT_GE(added, 20u);  // at least one triangle per gap edge on each side
  const Counts c = countsOf(vertices, triangles);
  // The outline of the joined rectangle: 21 + 21 edges along the long sides, 10 + 10 at the ends.
  EXPECT_EQ(c.boundary, 62u);
  EXPECT_EQ(c.non_manifold, 0u);
  EXPECT_EQ(c.inconsistent, 0u);
  EXPECT_EQ(c.euler, 1);  // one disk
  expectFacingUp(vertices, triangles, before);
}

TEST(FrontFill, FillsSmallHolesInsideASheet) {
  // Two one-cell holes two cells apart: each is filled on its own, the sheet stays a disk.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  addGrid(vertices, triangles, 0.0, 0.0, 8, 0.1, {3 + 8 * 3, 5 + 8 * 3});
  const std::size_t before = triangles.size();
  EXPECT_EQ(olsa::stitching::fillFront(vertices, triangles), 4u);
  const Counts c = countsOf(vertices, triangles);
  EXPECT_EQ(c.boundary, 32u);  // the outline only
  EXPECT_EQ(c.non_manifold, 0u);
  EXPECT_EQ(c.inconsistent, 0u);
  EXPECT_EQ(c.euler, 1);
  expectFacingUp(vertices, triangles, before);
}

TEST(FrontFill, NothingOffTheSurfaceAndNothingTooWide) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  addGrid(vertices, triangles, 0.0, 0.0, 10, 0.1);
  addGrid(vertices, triangles, 1.08, 0.0, 10, 0.1);
  // The caller says the gap holds no data: nothing is filled.
  olsa::stitching::FrontFillOptions options;
  options.on_surface = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    return std::max({a.x(), b.x(), c.x()}) <= 1.0 || std::min({a.x(), b.x(), c.x()}) >= 1.08;
  };
  std::vector<Triangle> copy = triangles;
  EXPECT_EQ(olsa::stitching::fillFront(vertices, copy, options), 0u);
  // A gap four edges wide is a hole of the data, not a seam: it stays open.
  std::vector<Eigen::Vector3d> far_vertices;
  std::vector<Triangle> far_triangles;
  addGrid(far_vertices, far_triangles, 0.0, 0.0, 10, 0.1);
  addGrid(far_vertices, far_triangles, 1.4, 0.0, 10, 0.1);
  EXPECT_EQ(olsa::stitching::fillFront(far_vertices, far_triangles), 0u);
}

TEST(FrontFill, NeverFoldsOverASheet) {
  // A second sheet lying over the first (a fold, not a gap): joining them would fold back.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
  addGrid(vertices, triangles, 0.0, 0.0, 6, 0.1);
  const auto base = static_cast<std::int32_t>(vertices.size());
  std::vector<Triangle> upper;
  addGrid(vertices, upper, 0.05, 0.05, 6, 0.1);
  for (std::size_t i = static_cast<std::size_t>(base); i < vertices.size(); ++i) vertices[i].z() = 0.02;
  triangles.insert(triangles.end(), upper.begin(), upper.end());
  const std::size_t before = triangles.size();
  olsa::stitching::fillFront(vertices, triangles);
  for (std::size_t t = before; t < triangles.size(); ++t) {
    const auto& tr = triangles[t];
    const Eigen::Vector3d n = (vertices[tr[1]] - vertices[tr[0]]).cross(vertices[tr[2]] - vertices[tr[0]]);
    EXPECT_GT(n.normalized().z(), -0.2) << "a fill triangle faces down";
  }
  const Counts c = countsOf(vertices, triangles);
  EXPECT_EQ(c.non_manifold, 0u);
  EXPECT_EQ(c.inconsistent, 0u);
}

}  // namespace
