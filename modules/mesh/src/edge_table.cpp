#include <olsa/mesh/edge_table.h>

#include <olsa/mesh/disjoint_sets.h>

#include <algorithm>
#include <tuple>

namespace olsa::mesh {

EdgeTable::EdgeTable(const std::vector<Triangle>& triangles) {
  uses_.reserve(triangles.size() * 2);
  for (const auto& t : triangles) add(t);
}

void EdgeTable::add(const Triangle& t) {
  if (hasRepeatedVertex(t)) return;
  for (int k = 0; k < 3; ++k) {
    const std::int32_t a = t[k], b = t[(k + 1) % 3];
    EdgeUse& use = uses_[edgeKey(a, b)];
    ++use.triangles;
    use.forward += a < b ? 1 : 0;
  }
}

int EdgeTable::count(std::int32_t a, std::int32_t b) const {
  const auto it = uses_.find(edgeKey(a, b));
  return it == uses_.end() ? 0 : it->second.triangles;
}

bool EdgeTable::fits(const Triangle& t) const {
  for (int k = 0; k < 3; ++k)
    if (count(t[k], t[(k + 1) % 3]) >= 2) return false;
  return true;
}

EdgeTriangles edgeTriangles(const std::vector<Triangle>& triangles) {
  EdgeTriangles users;
  users.reserve(triangles.size() * 2);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (hasRepeatedVertex(triangles[t])) continue;
    for (int k = 0; k < 3; ++k)
      users[edgeKey(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(static_cast<std::int32_t>(t));
  }
  return users;
}

namespace {

/// Vertices whose link (the opposite edges of their triangles) falls into more than one
/// connected piece: two fans of triangles touching at the vertex.
std::size_t countNonManifoldVertices(const std::vector<Triangle>& triangles) {
  std::vector<std::tuple<std::int32_t, std::int32_t, std::int32_t>> link;  // (vertex, b, c)
  link.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    if (hasRepeatedVertex(t)) continue;
    for (int k = 0; k < 3; ++k) link.emplace_back(t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
  }
  std::sort(link.begin(), link.end());
  std::size_t count = 0;
  std::vector<std::int32_t> ends;
  for (std::size_t i = 0; i < link.size();) {
    std::size_t j = i;
    ends.clear();
    for (; j < link.size() && std::get<0>(link[j]) == std::get<0>(link[i]); ++j) {
      ends.push_back(std::get<1>(link[j]));
      ends.push_back(std::get<2>(link[j]));
    }
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    auto local = [&](std::int32_t v) {
      return static_cast<std::size_t>(std::lower_bound(ends.begin(), ends.end(), v) - ends.begin());
    };
    DisjointSets pieces(ends.size());
    std::size_t piece_count = ends.size();
    for (std::size_t k = i; k < j; ++k)
      if (pieces.unite(local(std::get<1>(link[k])), local(std::get<2>(link[k])))) --piece_count;
    if (piece_count > 1) ++count;
    i = j;
  }
  return count;
}

}  // namespace

EdgeStatistics edgeStatistics(const std::vector<Triangle>& triangles) {
  EdgeStatistics out;
  std::int32_t largest = -1;
  for (const auto& t : triangles) {
    largest = std::max({largest, t[0], t[1], t[2]});
    if (hasRepeatedVertex(t)) ++out.repeated_vertex_triangles;
  }
  const EdgeTable table(triangles);
  DisjointSets boundary(static_cast<std::size_t>(largest + 1));
  std::vector<char> on_boundary(static_cast<std::size_t>(largest + 1), 0);
  out.edges = table.edges().size();
  for (const auto& [key, use] : table.edges()) {
    if (use.boundary()) {
      ++out.boundary_edges;
      const auto a = static_cast<std::size_t>(key >> 32), b = static_cast<std::size_t>(key & 0xffffffffu);
      on_boundary[a] = on_boundary[b] = 1;
      boundary.unite(a, b);
    }
    if (use.nonManifold()) ++out.non_manifold_edges;
    if (use.inconsistent()) ++out.inconsistent_edges;
  }
  for (std::size_t v = 0; v < on_boundary.size(); ++v)
    if (on_boundary[v] && boundary.isRoot(v)) ++out.boundary_components;
  out.non_manifold_vertices = countNonManifoldVertices(triangles);
  return out;
}

}  // namespace olsa::mesh
