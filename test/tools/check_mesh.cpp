// check_mesh mesh.ply expected_vertices [--closed | --stats | --normal nx,ny,nz]
// Checks a mesh written by the tools. Exit status 0 when all holds.
//   (default)  a mesh written by olsa_triangulate: the vertex count, Euler's formula for a
//              triangulated disc (every face a triangle, every index valid, no edge used twice in
//              the same direction), and every triangle counter-clockwise seen from +n of the
//              least-squares plane of the vertices, or of the plane normal to `--normal` (the
//              tool's documented orientation).
//   --stats    any triangle mesh (olsa_reconstruct -cuts): the vertex count, every face a
//              triangle with three distinct valid indices; prints the counts below as key=value.
//   --closed   as --stats, and the mesh is a closed, consistently oriented, outward surface: no
//              boundary, non-manifold or inconsistent edge, no non-manifold or unused vertex,
//              Euler characteristic 2 per connected component (spheres), positive signed volume.
// The key=value line: vertices, triangles, edges, boundary_edges, non_manifold_edges,
// inconsistent_edges (used twice in one direction), non_manifold_vertices (whose opposite edges
// are not one path or cycle), unused_vertices, components (over shared vertices), euler, volume.
#include <olsa/geometry/predicates.h>
#include <olsa/io/mesh_io.h>
#include <olsa/geometry/projection.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// --stats / --closed.
int checkSurface(const pcl::PolygonMesh& mesh, const std::vector<Eigen::Vector3d>& vertices, bool closed) {
  const std::size_t n = vertices.size();
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> undirected, directed;
  std::vector<char> used(n, 0);
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : vertices) centre += p;
  if (n > 0) centre /= static_cast<double>(n);
  double volume = 0.0;
  for (const auto& polygon : mesh.polygons) {
    const auto& v = polygon.vertices;
    if (v.size() != 3) {
      std::fprintf(stderr, "check_mesh: a face with %zu vertices\n", v.size());
      return 1;
    }
    for (int i = 0; i < 3; ++i) {
      const auto index = static_cast<long long>(v[i]);
      if (index < 0 || index >= static_cast<long long>(n)) {
        std::fprintf(stderr, "check_mesh: vertex index %lld out of range (%zu vertices)\n", index, n);
        return 1;
      }
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      std::fprintf(stderr, "check_mesh: a face repeats a vertex (%u %u %u)\n", static_cast<unsigned>(v[0]),
                   static_cast<unsigned>(v[1]), static_cast<unsigned>(v[2]));
      return 1;
    }
    for (int i = 0; i < 3; ++i) {
      const auto a = static_cast<std::uint32_t>(v[i]), b = static_cast<std::uint32_t>(v[(i + 1) % 3]);
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      used[a] = 1;
      parent[findRoot(parent, a)] = findRoot(parent, b);
    }
    volume += (vertices[v[0]] - centre).dot((vertices[v[1]] - centre).cross(vertices[v[2]] - centre)) / 6.0;
  }
  // A vertex is manifold when the edges opposite it (its link) form one path or one cycle.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> link(n);
  for (const auto& polygon : mesh.polygons) {
    const auto& v = polygon.vertices;
    for (int i = 0; i < 3; ++i)
      link[static_cast<std::size_t>(v[i])].push_back(
          {static_cast<std::uint32_t>(v[(i + 1) % 3]), static_cast<std::uint32_t>(v[(i + 2) % 3])});
  }
  std::size_t pinched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (link[i].empty()) continue;
    std::map<std::uint32_t, std::size_t> id;
    for (const auto& [a, b] : link[i]) {
      id.emplace(a, id.size());
      id.emplace(b, id.size());
    }
    std::vector<std::size_t> degree(id.size(), 0), root(id.size());
    std::iota(root.begin(), root.end(), std::size_t{0});
    for (const auto& [a, b] : link[i]) {
      ++degree[id[a]];
      ++degree[id[b]];
      root[findRoot(root, id[a])] = findRoot(root, id[b]);
    }
    std::size_t parts = 0;
    bool bad = false;
    for (std::size_t k = 0; k < id.size(); ++k) {
      if (findRoot(root, k) == k) ++parts;
      bad = bad || degree[k] > 2;
    }
    if (bad || parts != 1) ++pinched;
  }
  std::size_t boundary = 0, non_manifold = 0, inconsistent = 0, unused = 0, components = 0;
  for (const auto& [edge, count] : undirected) {
    if (count == 1) ++boundary;
    if (count > 2) ++non_manifold;
  }
  for (const auto& [edge, count] : directed)
    if (count > 1) ++inconsistent;
  for (std::size_t i = 0; i < n; ++i) {
    if (!used[i]) ++unused;
    else if (findRoot(parent, i) == i) ++components;
  }
  const long euler = static_cast<long>(n - unused) - static_cast<long>(undirected.size()) +
                     static_cast<long>(mesh.polygons.size());
  std::printf("check_mesh: vertices=%zu triangles=%zu edges=%zu boundary_edges=%zu non_manifold_edges=%zu "
              "inconsistent_edges=%zu non_manifold_vertices=%zu unused_vertices=%zu components=%zu euler=%ld volume=%.9g\n",
              n, mesh.polygons.size(), undirected.size(), boundary, non_manifold, inconsistent, pinched, unused, components,
              euler, volume);
  if (!closed) return 0;
  bool ok = true;
  auto require = [&ok](bool condition, const char* what) {
    if (!condition) {
      std::fprintf(stderr, "check_mesh: not a closed outward surface: %s\n", what);
      ok = false;
    }
  };
  require(boundary == 0, "boundary edges");
  require(non_manifold == 0, "non-manifold edges");
  require(inconsistent == 0, "edges used twice in one direction (inconsistent orientation)");
  require(pinched == 0, "non-manifold vertices (sheets meeting at a vertex)");
  require(unused == 0, "unused vertices");
  require(euler == 2 * static_cast<long>(components), "Euler characteristic != 2 per component");
  require(volume > 0.0, "signed volume <= 0 (inward)");
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const bool closed = argc == 4 && std::strcmp(argv[3], "--closed") == 0;
  const bool stats = argc == 4 && std::strcmp(argv[3], "--stats") == 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  const bool given_normal = argc == 5 && std::strcmp(argv[3], "--normal") == 0 &&
                            std::sscanf(argv[4], "%lf,%lf,%lf", &normal.x(), &normal.y(), &normal.z()) == 3;
  if (argc != 3 && !closed && !stats && !given_normal) {
    std::fprintf(stderr, "usage: check_mesh mesh.ply expected_vertices [--closed | --stats | --normal nx,ny,nz]\n");
    return 2;
  }
  pcl::PolygonMesh mesh;
  std::string error;
  std::vector<Eigen::Vector3d> vertices;
  if (!olsa::io::loadMesh(argv[1], mesh, &error) || !olsa::io::meshVertices(mesh, vertices, &error)) {
    std::fprintf(stderr, "check_mesh: %s\n", error.c_str());
    return 1;
  }
  const std::size_t expected = std::strtoul(argv[2], nullptr, 10);
  if (vertices.size() != expected) {
    std::fprintf(stderr, "check_mesh: %zu vertices, expected %zu\n", vertices.size(), expected);
    return 1;
  }
  if (closed || stats) return checkSurface(mesh, vertices, closed);

  const olsa::geometry::ProjectionFrame frame =
      given_normal ? olsa::geometry::frameFromPlane(Eigen::Vector4d(normal.x(), normal.y(), normal.z(), 0.0), vertices)
                   : olsa::geometry::fitLeastSquaresPlane(vertices);
  const olsa::geometry::SubDomain projected = olsa::geometry::toSites(vertices, frame);
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  std::size_t clockwise = 0;
  for (const auto& polygon : mesh.polygons) {
    const auto& v = polygon.vertices;
    if (v.size() != 3) {
      std::fprintf(stderr, "check_mesh: a face with %zu vertices\n", v.size());
      return 1;
    }
    for (int i = 0; i < 3; ++i) {
      if (!directed.emplace(v[i], v[(i + 1) % 3]).second) {
        std::fprintf(stderr, "check_mesh: directed edge %u-%u used twice (inconsistent orientation)\n",
                     static_cast<unsigned>(v[i]), static_cast<unsigned>(v[(i + 1) % 3]));
        return 1;
      }
    }
    if (olsa::geometry::orient2d(projected.sites[v[0]], projected.sites[v[1]], projected.sites[v[2]]) <= 0) ++clockwise;
  }
  // V - E + F = 1 for a triangulated disc; E = (3F + boundary edges) / 2.
  std::size_t boundary = 0;
  for (const auto& e : directed) boundary += directed.count({e.second, e.first}) ? 0 : 1;
  const std::size_t edges = (3 * mesh.polygons.size() + boundary) / 2;
  const long euler = static_cast<long>(vertices.size()) - static_cast<long>(edges) + static_cast<long>(mesh.polygons.size());
  std::printf("check_mesh: %zu vertices, %zu triangles, %zu boundary edges, Euler %ld, %zu not counter-clockwise\n",
              vertices.size(), mesh.polygons.size(), boundary, euler, clockwise);
  if (euler != 1 || clockwise != 0) return 1;
  return 0;
}
