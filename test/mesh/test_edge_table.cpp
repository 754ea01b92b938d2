#include <olsa/mesh/edge_table.h>

#include <gtest/gtest.h>

#include <vector>

namespace olsa::mesh {
namespace {

using Triangles = std::vector<Triangle>;

/// An n x n grid of unit squares, two counter-clockwise triangles each; vertex i + (n + 1) j.
Triangles grid(int n) {
  Triangles t;
  auto id = [n](int i, int j) { return static_cast<std::int32_t>(i + (n + 1) * j); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return t;
}

TEST(EdgeTable, CountsTrianglesPerUndirectedEdgeAndTheirDirections) {
  EdgeTable table(Triangles{{0, 1, 2}, {2, 1, 3}});
  EXPECT_EQ(table.count(1, 2), 2);
  EXPECT_EQ(table.count(2, 1), 2);
  EXPECT_EQ(table.count(0, 1), 1);
  EXPECT_EQ(table.count(0, 3), 0);
  const EdgeUse shared = table.edges().at(edgeKey(1, 2));
  EXPECT_EQ(shared.forward, 1);  // 1 -> 2 in the first triangle
  EXPECT_EQ(shared.backward(), 1);
  EXPECT_FALSE(shared.inconsistent());
  EXPECT_TRUE(table.fits({0, 1, 4}));
  table.add({1, 2, 5});
  EXPECT_FALSE(table.fits({1, 2, 6}));  // 1-2 would get a fourth triangle
}

TEST(EdgeTable, ATriangleWithARepeatedVertexAddsNoEdge) {
  EdgeTable table;
  table.add({0, 0, 1});
  table.add({2, 2, 2});
  EXPECT_TRUE(table.edges().empty());
  EXPECT_EQ(edgeTriangles(Triangles{{0, 0, 1}, {0, 1, 2}}).at(edgeKey(0, 1)), (std::vector<std::int32_t>{1}));
}

TEST(EdgeStatistics, GridHasItsRimAsOneBoundaryComponentAndNoDefect) {
  const EdgeStatistics s = edgeStatistics(grid(3));
  EXPECT_EQ(s.edges, 33u);  // E = (3 F + B) / 2 = (54 + 12) / 2
  EXPECT_EQ(s.boundary_edges, 12u);
  EXPECT_EQ(s.boundary_components, 1u);
  EXPECT_EQ(s.non_manifold_edges, 0u);
  EXPECT_EQ(s.inconsistent_edges, 0u);
  EXPECT_EQ(s.non_manifold_vertices, 0u);
  EXPECT_EQ(s.repeated_vertex_triangles, 0u);
}

TEST(EdgeStatistics, AFlippedTriangleMakesItsInteriorEdgesInconsistent) {
  Triangles t = grid(3);
  std::swap(t[0][1], t[0][2]);  // one rim edge and two interior edges: each interior one now twice one way
  const EdgeStatistics s = edgeStatistics(t);
  EXPECT_EQ(s.inconsistent_edges, 2u);
  EXPECT_EQ(s.boundary_edges, 12u);
}

TEST(EdgeStatistics, AnEdgeUsedTwiceEachWayIsOneInconsistentEdge) {
  const EdgeStatistics s = edgeStatistics(Triangles{{0, 1, 2}, {0, 1, 3}, {1, 0, 4}, {1, 0, 5}});
  EXPECT_EQ(s.non_manifold_edges, 1u);
  EXPECT_EQ(s.inconsistent_edges, 1u);
  EXPECT_EQ(s.boundary_edges, 8u);
}

TEST(EdgeStatistics, RepeatedVertexTrianglesAreCountedButHaveNoEdges) {
  // A square of two triangles plus a repeated-vertex triangle on its diagonal and one on a rim
  // edge: the counts are those of the square alone.
  const Triangles square{{0, 1, 2}, {0, 2, 3}};
  Triangles with = square;
  with.push_back({0, 2, 2});
  with.push_back({0, 0, 1});
  with.push_back({3, 3, 3});
  const EdgeStatistics a = edgeStatistics(square), b = edgeStatistics(with);
  EXPECT_EQ(b.repeated_vertex_triangles, 3u);
  EXPECT_EQ(b.edges, a.edges);
  EXPECT_EQ(b.boundary_edges, 4u);
  EXPECT_EQ(b.boundary_components, 1u);
  EXPECT_EQ(b.inconsistent_edges, 0u);
  EXPECT_EQ(b.non_manifold_edges, 0u);
  EXPECT_EQ(b.non_manifold_vertices, 0u);
}

TEST(EdgeStatistics, TwoFansTouchingAtAVertexMakeItNonManifold) {
  const EdgeStatistics s = edgeStatistics(Triangles{{0, 1, 2}, {0, 3, 4}});
  EXPECT_EQ(s.non_manifold_vertices, 1u);
  EXPECT_EQ(s.boundary_edges, 6u);
  EXPECT_EQ(s.boundary_components, 1u);  // the boundary edges are connected through vertex 0
}

TEST(EdgeStatistics, ClosedTetrahedronHasNoBoundary) {
  const EdgeStatistics s = edgeStatistics(Triangles{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}});
  EXPECT_EQ(s.edges, 6u);
  EXPECT_EQ(s.boundary_edges, 0u);
  EXPECT_EQ(s.boundary_components, 0u);
  EXPECT_EQ(s.inconsistent_edges, 0u);
  EXPECT_EQ(s.non_manifold_vertices, 0u);
  EXPECT_EQ(edgeStatistics({}).edges, 0u);
}

}  // namespace
}  // namespace olsa::mesh
