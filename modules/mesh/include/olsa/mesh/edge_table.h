#pragma once
// The edges of a triangle set: every undirected edge with the number of triangles that use it
// and the number that run along it from its smaller vertex to its larger one; from these the
// boundary (in one triangle), non-manifold (in more than two) and inconsistently oriented edges
// (used twice in one direction) of a mesh.
//
// A triangle with a repeated vertex, (a, a, b) or (a, a, a), has no area and no edges: it adds
// nothing to the table (nor to any vertex's fan) and is only counted, as
// EdgeStatistics::repeated_vertex_triangles. Its vertices are still referenced. So (a, b, c) next
// to (a, a, b) leaves a-b a boundary edge, and every count below is the same as for the mesh
// without its repeated-vertex triangles.

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace olsa::mesh {

using Triangle = std::array<std::int32_t, 3>;

/// A directed edge a -> b as a 64-bit key.
inline std::uint64_t directedKey(std::int32_t a, std::int32_t b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}
/// An undirected edge as a 64-bit key (its smaller vertex first).
inline std::uint64_t edgeKey(std::int32_t a, std::int32_t b) { return a < b ? directedKey(a, b) : directedKey(b, a); }

inline bool hasRepeatedVertex(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

/// How many triangles use an undirected edge, and how many of them run from its smaller vertex
/// to its larger one.
struct EdgeUse {
  int triangles = 0;
  int forward = 0;
  int backward() const { return triangles - forward; }
  bool boundary() const { return triangles == 1; }
  bool nonManifold() const { return triangles > 2; }
  bool inconsistent() const { return forward > 1 || backward() > 1; }
};

/// Undirected edge (edgeKey) -> its use, growing triangle by triangle.
class EdgeTable {
 public:
  EdgeTable() = default;
  explicit EdgeTable(const std::vector<Triangle>& triangles);

  /// Adds the three edges of t (nothing for a triangle with a repeated vertex).
  void add(const Triangle& t);
  /// Triangles using the edge a-b (either direction).
  int count(std::int32_t a, std::int32_t b) const;
  /// Whether adding t keeps every edge in at most two triangles.
  bool fits(const Triangle& t) const;
  const std::unordered_map<std::uint64_t, EdgeUse>& edges() const { return uses_; }

 private:
  std::unordered_map<std::uint64_t, EdgeUse> uses_;
};

/// Undirected edge (edgeKey) -> the triangles using it, in increasing order (the same rule:
/// triangles with a repeated vertex use no edge).
using EdgeTriangles = std::unordered_map<std::uint64_t, std::vector<std::int32_t>>;
EdgeTriangles edgeTriangles(const std::vector<Triangle>& triangles);

struct EdgeStatistics {
  std::size_t edges = 0;                      ///< distinct undirected edges
  std::size_t boundary_edges = 0;             ///< in exactly one triangle
  std::size_t non_manifold_edges = 0;         ///< in more than two triangles
  std::size_t inconsistent_edges = 0;         ///< undirected edges used twice or more in one direction
  std::size_t boundary_components = 0;        ///< connected components of the boundary edges
  std::size_t non_manifold_vertices = 0;      ///< vertices whose triangles form more than one fan
  std::size_t repeated_vertex_triangles = 0;  ///< triangles with a repeated vertex (no edges)
};

/// The counts above for a triangle set (indices must be >= 0).
EdgeStatistics edgeStatistics(const std::vector<Triangle>& triangles);

}  // namespace olsa::mesh
