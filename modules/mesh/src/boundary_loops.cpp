#include <olsa/mesh/boundary_loops.h>

#include <cstddef>
#include <unordered_map>

namespace olsa::mesh {

std::vector<std::vector<std::int32_t>> boundaryLoops(const std::vector<Triangle>& triangles) {
  const EdgeTriangles users = edgeTriangles(triangles);
  auto usersOf = [&users](std::int32_t a, std::int32_t b) -> std::size_t {
    const auto it = users.find(edgeKey(a, b));
    return it == users.end() ? 0 : it->second.size();
  };
  // Boundary edges in triangle order (directed as in their triangle), by their start vertex.
  struct Edge {
    std::int32_t from, to, triangle;
  };
  std::vector<Edge> edges;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3 && !hasRepeatedVertex(triangles[t]); ++k)
      if (usersOf(triangles[t][k], triangles[t][(k + 1) % 3]) == 1)
        edges.push_back({triangles[t][k], triangles[t][(k + 1) % 3], static_cast<std::int32_t>(t)});
  std::unordered_map<std::uint64_t, std::size_t> edge_index;  // directed boundary edge -> index
  std::unordered_map<std::int32_t, std::vector<std::size_t>> outgoing;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    edge_index[directedKey(edges[e].from, edges[e].to)] = e;
    outgoing[edges[e].from].push_back(e);
  }
  // The boundary edge that follows e: turn around e.to through e's fan of triangles (across
  // edges with two triangles) until a boundary edge leaves e.to. A non-manifold edge ends the
  // turn (then any unused outgoing edge).
  auto following = [&](std::size_t e) -> std::size_t {
    const std::int32_t v = edges[e].to;
    std::int32_t t = edges[e].triangle;
    for (std::size_t guard = 0; guard <= triangles.size(); ++guard) {
      const Triangle& tri = triangles[static_cast<std::size_t>(t)];
      int k = 0;
      while (tri[k] != v) ++k;
      const std::int32_t x = tri[(k + 1) % 3];  // the edge v -> x of this triangle
      const auto found = users.find(edgeKey(v, x));
      const std::size_t count = found == users.end() ? 0 : found->second.size();
      if (count == 1) {
        const auto it = edge_index.find(directedKey(v, x));
        return it == edge_index.end() ? edges.size() : it->second;
      }
      if (count != 2) break;
      const auto& list = found->second;
      t = list[0] == t ? list[1] : list[0];
    }
    return edges.size();
  };
  std::vector<char> used(edges.size(), 0);
  std::vector<std::vector<std::int32_t>> loops;
  for (std::size_t first = 0; first < edges.size(); ++first) {
    if (used[first]) continue;
    std::vector<std::int32_t> loop;
    std::size_t e = first;
    while (true) {
      used[e] = 1;
      loop.push_back(edges[e].from);
      std::size_t next = following(e);
      if (next < edges.size() && used[next]) {
        if (next == first) break;  // closed
        next = edges.size();
      }
      if (next == edges.size()) {
        const auto out = outgoing.find(edges[e].to);
        if (out != outgoing.end())
          for (const std::size_t candidate : out->second)
            if (!used[candidate]) {
              next = candidate;
              break;
            }
      }
      if (next == edges.size()) break;  // back at the start, or inconsistent orientation: an open chain
      e = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace olsa::mesh
