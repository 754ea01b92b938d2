#pragma once
// Disjoint sets (union-find) over the elements 0 .. n-1.

#include <cstddef>
#include <utility>
#include <vector>

namespace olsa::mesh {

/// Union-find with path halving. `unite` keeps the smaller root, so the root of every set is its
/// smallest element, whatever the order of the unions: a root may be used as the set's name in
/// an ordered container and the order does not depend on how the sets were joined.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n = 0);

  std::size_t size() const { return parent_.size(); }
  /// The root (smallest element) of x's set.
  std::size_t find(std::size_t x);
  /// Joins the sets of a and b; false if they were one set already.
  bool unite(std::size_t a, std::size_t b);
  /// Whether x is the root of its set.
  bool isRoot(std::size_t x) const { return parent_[x] == x; }

 private:
  std::vector<std::size_t> parent_;
};

/// Union-find in which each element carries a parity relative to its set (e.g. "flipped or not"
/// relative to a reference shell). `join(a, b, relation)` makes parity(a) ^ parity(b) == relation
/// and keeps a's root as the root of the union: the parities are relative to that root, so the
/// first argument decides which element of a set has parity 0.
class ParityDisjointSets {
 public:
  explicit ParityDisjointSets(std::size_t n = 0);

  /// The root of x's set and the parity of x relative to it.
  std::pair<std::size_t, int> find(std::size_t x) const;
  /// Joins a and b with parity(a) ^ parity(b) == relation (0 or 1); false (and nothing changes)
  /// if they were one set already.
  bool join(std::size_t a, std::size_t b, int relation);

 private:
  std::vector<std::size_t> parent_;
  std::vector<int> parity_;  // relative to the parent
};

}  // namespace olsa::mesh
