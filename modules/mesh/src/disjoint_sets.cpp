#include <olsa/mesh/disjoint_sets.h>

#include <numeric>

namespace olsa::mesh {

DisjointSets::DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }

std::size_t DisjointSets::find(std::size_t x) {
  while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
  return x;
}

bool DisjointSets::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (a < b) parent_[b] = a;
  else parent_[a] = b;
  return true;
}

ParityDisjointSets::ParityDisjointSets(std::size_t n) : parent_(n), parity_(n, 0) {
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
}

std::pair<std::size_t, int> ParityDisjointSets::find(std::size_t x) const {
  int p = 0;
  while (parent_[x] != x) {
    p ^= parity_[x];
    x = parent_[x];
  }
  return {x, p};
}

bool ParityDisjointSets::join(std::size_t a, std::size_t b, int relation) {
  const auto [ra, pa] = find(a);
  const auto [rb, pb] = find(b);
  if (ra == rb) return false;
  parent_[rb] = ra;
  parity_[rb] = pa ^ pb ^ relation;
  return true;
}

}  // namespace olsa::mesh
