#include <olsa/mesh/boundary_loops.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

namespace olsa::mesh {
namespace {

using Triangles = std::vector<Triangle>;

/// Whether every step of the loop is a boundary edge, directed as in its triangle.
bool followsBoundaryEdges(const Triangles& t, const std::vector<std::int32_t>& loop) {
  const EdgeTable table(t);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const std::int32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    if (table.count(a, b) != 1) return false;
    bool directed = false;
    for (const auto& tri : t)
      for (int k = 0; k < 3; ++k) directed = directed || (tri[k] == a && tri[(k + 1) % 3] == b);
    if (!directed) return false;
  }
  return true;
}

TEST(BoundaryLoops, ASquareGivesOneLoopInItsTrianglesDirection) {
  const Triangles square{{0, 1, 2}, {0, 2, 3}};
  const auto loops = boundaryLoops(square);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 4u);
  EXPECT_TRUE(followsBoundaryEdges(square, loops[0]));
}

TEST(BoundaryLoops, ClosedSurfacesHaveNone) {
  EXPECT_TRUE(boundaryLoops(Triangles{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}}).empty());
  EXPECT_TRUE(boundaryLoops({}).empty());
}

TEST(BoundaryLoops, TwoTrianglesTouchingAtAVertexGiveTwoLoops) {
  const Triangles bowtie{{0, 1, 2}, {0, 3, 4}};
  const auto loops = boundaryLoops(bowtie);
  ASSERT_EQ(loops.size(), 2u);
  for (const auto& loop : loops) {
    EXPECT_EQ(loop.size(), 3u);
    EXPECT_TRUE(followsBoundaryEdges(bowtie, loop));
  }
}

TEST(BoundaryLoops, LoopsTouchingAtAVertexAreSeparatedWhateverTheTriangleOrder) {
  // A square (0 1 2 3, two triangles) and a triangle (0 4 5) share vertex 0: two loops, each
  // vertex once per loop, for every order of the triangles and every rotation of their indices.
  const Triangles base{{1, 2, 3}, {1, 3, 0}, {0, 4, 5}};
  std::vector<int> order{0, 1, 2};
  do {
    for (int rotation = 0; rotation < 3; ++rotation) {
      Triangles t;
      for (const int i : order) {
        const Triangle& b = base[static_cast<std::size_t>(i)];
        t.push_back({b[rotation % 3], b[(rotation + 1) % 3], b[(rotation + 2) % 3]});
      }
      const auto loops = boundaryLoops(t);
      ASSERT_EQ(loops.size(), 2u);
      std::vector<std::size_t> sizes;
      for (const auto& loop : loops) {
        EXPECT_EQ(std::set<std::int32_t>(loop.begin(), loop.end()).size(), loop.size());
        EXPECT_TRUE(followsBoundaryEdges(t, loop));
        sizes.push_back(loop.size());
      }
      std::sort(sizes.begin(), sizes.end());
      EXPECT_EQ(sizes, (std::vector<std::size_t>{3, 4}));
    }
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST(BoundaryLoops, NonManifoldEdgesAreNotBoundary) {
  const Triangles fin{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  for (const auto& loop : boundaryLoops(fin))
    for (std::size_t i = 0; i < loop.size(); ++i)
      EXPECT_NE(edgeKey(loop[i], loop[(i + 1) % loop.size()]), edgeKey(0, 1));
}

TEST(BoundaryLoops, ARepeatedVertexTriangleIsIgnored) {
  const Triangles square{{0, 1, 2}, {0, 2, 3}, {0, 0, 1}};
  const auto loops = boundaryLoops(square);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
}

}  // namespace
}  // namespace olsa::mesh
