#include <olsa/mesh/disjoint_sets.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

namespace olsa::mesh {
namespace {

TEST(DisjointSets, EveryElementStartsAlone) {
  DisjointSets sets(5);
  EXPECT_EQ(sets.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(sets.find(i), i);
    EXPECT_TRUE(sets.isRoot(i));
  }
}

TEST(DisjointSets, UniteReportsWhetherTheSetsWereApart) {
  DisjointSets sets(4);
  EXPECT_TRUE(sets.unite(0, 1));
  EXPECT_TRUE(sets.unite(2, 3));
  EXPECT_FALSE(sets.unite(1, 0));
  EXPECT_TRUE(sets.unite(3, 1));
  EXPECT_FALSE(sets.unite(0, 2));
}

TEST(DisjointSets, TheRootIsTheSmallestElementWhateverTheOrderOfUnions) {
  // Random unions in random orders: the same partition gives the same roots, the minimum of each set.
  const std::size_t n = 200;
  std::mt19937 rng(7);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (int k = 0; k < 150; ++k) pairs.push_back({pick(rng), pick(rng)});
  std::vector<std::size_t> first_roots;
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(pairs.begin(), pairs.end(), rng);
    DisjointSets sets(n);
    for (const auto& [a, b] : pairs) trial % 2 ? sets.unite(a, b) : sets.unite(b, a);
    std::vector<std::size_t> roots(n);
    for (std::size_t i = 0; i < n; ++i) roots[i] = sets.find(i);
    for (std::size_t i = 0; i < n; ++i) EXPECT_LE(roots[i], i);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(roots[roots[i]], roots[i]);
    if (trial == 0) first_roots = roots;
    EXPECT_EQ(roots, first_roots) << "trial " << trial;
  }
}

TEST(ParityDisjointSets, ParitiesFollowTheJoinedRelations) {
  // A chain 0 -1- 1 -0- 2 -1- 3: parities relative to 0 are 0, 1, 1, 0.
  ParityDisjointSets sets(5);
  EXPECT_TRUE(sets.join(0, 1, 1));
  EXPECT_TRUE(sets.join(1, 2, 0));
  EXPECT_TRUE(sets.join(2, 3, 1));
  const int expected[] = {0, 1, 1, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(sets.find(i).first, 0u);
    EXPECT_EQ(sets.find(i).second, expected[i]) << i;
  }
  EXPECT_EQ(sets.find(4), std::make_pair(std::size_t{4}, 0));
}

TEST(ParityDisjointSets, AJoinWithinOneSetChangesNothing) {
  ParityDisjointSets sets(3);
  sets.join(0, 1, 1);
  sets.join(1, 2, 1);
  EXPECT_FALSE(sets.join(0, 2, 1));  // contradicts parity(0) ^ parity(2) == 0: refused, kept
  EXPECT_EQ(sets.find(2).second, 0);
}

TEST(ParityDisjointSets, TheFirstArgumentsRootStaysTheRoot) {
  ParityDisjointSets sets(4);
  sets.join(3, 2, 1);  // root 3
  sets.join(1, 0, 0);  // root 1
  sets.join(2, 0, 1);  // 2's root (3) stays
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(sets.find(i).first, 3u);
  EXPECT_EQ(sets.find(3).second, 0);
  EXPECT_EQ(sets.find(2).second, 1);
  EXPECT_EQ(sets.find(0).second, 0);  // parity(2) ^ parity(0) == 1
  EXPECT_EQ(sets.find(1).second, 0);
}

}  // namespace
}  // namespace olsa::mesh
