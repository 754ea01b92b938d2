// check_tile_seams dir origin_x,origin_y tile_size columns,rows
// Checks the files olsa_tiles wrote into `dir`, independently of the library's own seam check:
// every two neighbouring tiles have the same vertices on their common side, bit for bit (x, y and
// z), and dir/merged.ply (all tiles as one mesh) has no edge in one triangle except along the
// grid's outer boundary, and none in more than two. Exit status 0 when all holds.
#include <olsa/io/mesh_io.h>
#include <olsa/mesh/edge_table.h>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Key = std::tuple<double, double, double>;

struct Tile {
  bool present = false;
  std::vector<Eigen::Vector3d> vertices;
};

bool load(const std::string& path, std::vector<Eigen::Vector3d>& vertices, std::vector<olsa::mesh::Triangle>* triangles) {
  pcl::PolygonMesh mesh;
  std::string error;
  if (!olsa::io::loadMesh(path, mesh, &error) || !olsa::io::meshVertices(mesh, vertices, &error)) {
    std::fprintf(stderr, "check_tile_seams: %s\n", error.c_str());
    return false;
  }
  if (triangles)
    for (const auto& p : mesh.polygons)
      triangles->push_back({static_cast<std::int32_t>(p.vertices[0]), static_cast<std::int32_t>(p.vertices[1]),
                            static_cast<std::int32_t>(p.vertices[2])});
  return true;
}

/// The vertices of `tile` on the line x = at (vertical) or y = at, as exact triples.
std::set<Key> onLine(const Tile& tile, bool vertical, double at) {
  std::set<Key> out;
  for (const auto& v : tile.vertices)
    if ((vertical ? v.x() : v.y()) == at) out.insert({v.x(), v.y(), v.z()});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  double ox = 0, oy = 0, size = 0;
  int columns = 0, rows = 0;
  if (argc != 5 || std::sscanf(argv[2], "%lf,%lf", &ox, &oy) != 2 || std::sscanf(argv[3], "%lf", &size) != 1 ||
      std::sscanf(argv[4], "%d,%d", &columns, &rows) != 2) {
    std::fprintf(stderr, "usage: check_tile_seams dir origin_x,origin_y tile_size columns,rows\n");
    return 2;
  }
  const std::string dir = argv[1];
  // The grid lines as olsa_tiles computes them: origin + index * size.
  auto line_x = [&](int i) { return static_cast<double>(i) * size + ox; };
  auto line_y = [&](int j) { return static_cast<double>(j) * size + oy; };
  std::vector<Tile> tiles(static_cast<std::size_t>(columns) * rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      Tile& t = tiles[static_cast<std::size_t>(r) * columns + c];
      t.present = load(dir + "/tile_" + std::to_string(c) + "_" + std::to_string(r) + ".ply", t.vertices, nullptr);
      if (!t.present) return 1;
    }
  int failures = 0;
  std::size_t shared = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const Tile& t = tiles[static_cast<std::size_t>(r) * columns + c];
      if (c + 1 < columns) {
        const auto a = onLine(t, true, line_x(c + 1)), b = onLine(tiles[static_cast<std::size_t>(r) * columns + c + 1], true, line_x(c + 1));
        shared += a.size();
        if (a != b || a.size() < 2) {
          std::fprintf(stderr, "tiles (%d, %d) and (%d, %d): %zu and %zu vertices on their common side, not the same\n", c, r, c + 1, r,
                       a.size(), b.size());
          ++failures;
        }
      }
      if (r + 1 < rows) {
        const auto a = onLine(t, false, line_y(r + 1)), b = onLine(tiles[static_cast<std::size_t>(r + 1) * columns + c], false, line_y(r + 1));
        shared += a.size();
        if (a != b || a.size() < 2) {
          std::fprintf(stderr, "tiles (%d, %d) and (%d, %d): %zu and %zu vertices on their common side, not the same\n", c, r, c, r + 1,
                       a.size(), b.size());
          ++failures;
        }
      }
    }
  std::vector<Eigen::Vector3d> vertices;
  std::vector<olsa::mesh::Triangle> triangles;
  if (!load(dir + "/merged.ply", vertices, &triangles)) return 1;
  std::size_t open = 0, outer = 0, non_manifold = 0;
  const olsa::mesh::EdgeTable table(triangles);
  for (const auto& [key, use] : table.edges()) {
    if (use.nonManifold()) ++non_manifold;
    if (!use.boundary()) continue;
    const Eigen::Vector3d &a = vertices[key >> 32], &b = vertices[key & 0xFFFFFFFFu];
    const bool on_outer = (a.x() == line_x(0) && b.x() == line_x(0)) || (a.x() == line_x(columns) && b.x() == line_x(columns)) ||
                          (a.y() == line_y(0) && b.y() == line_y(0)) || (a.y() == line_y(rows) && b.y() == line_y(rows));
    ++(on_outer ? outer : open);
  }
  std::printf("shared_side_vertices=%zu outer_edges=%zu open_edges=%zu non_manifold_edges=%zu\n", shared, outer, open, non_manifold);
  if (open != 0 || non_manifold != 0 || outer == 0) ++failures;
  return failures == 0 ? 0 : 1;
}
