// olsa_peer_grid_collapse: the peer that the benchmark tables compare olsa with on range scans.
//
// A Stanford range-scan PLY carries the scanner's own grid (`element range_grid`, one cell per
// pixel, each listing 0 or 1 vertex index; `obj_info num_cols` / `num_rows` give its size, row
// major). The peer meshes that grid (every 2x2 block of cells gives two triangles when all four
// are sampled, split along the shorter diagonal, and one when three are; triangles with an edge
// over 5x the median candidate edge are dropped), then decimates it with CGAL's edge collapse
// (Lindstrom-Turk cost, Lindstrom-Turk placement inside Bounded_normal_change_placement, which
// refuses a collapse that turns a face normal by 90 degrees or more: plain Lindstrom-Turk folds
// more triangles over at the scans' outlines) to exactly V vertices and writes a binary PLY.
//
// Usage: olsa_peer_grid_collapse scan.ply V out.ply [-plain]
//   -plain  the Lindstrom-Turk placement without the normal-change bound.
// Exit codes: 0 success, 1 bad input or output error, 2 usage, 3 V could not be reached exactly.

#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SMS = CGAL::Surface_mesh_simplification;

using Triangle = std::array<int, 3>;

struct RangeScan {
  int cols = 0;
  int rows = 0;
  std::vector<Point> points;
  std::vector<int> grid;  // row-major, -1 where the cell holds no sample
};

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

// One property of a PLY element: a scalar, or a list (count type + item type).
struct PlyProperty {
  std::string name;
  bool is_list = false;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// Reads the header up to end_header: the elements in file order and the grid size.
std::vector<PlyElement> readPlyHeader(std::istream& in, RangeScan& scan) {
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) fail("not a PLY file (no 'ply' magic line)");
  std::vector<PlyElement> elements;
  bool ascii = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format != "ascii") fail("PLY format '" + format + "' is not supported (the peer reads ASCII range scans)");
      ascii = true;
    } else if (keyword == "obj_info") {
      std::string key;
      long long value = 0;
      words >> key;
      if (key == "num_cols" && (words >> value)) scan.cols = static_cast<int>(value);
      if (key == "num_rows" && (words >> value)) scan.rows = static_cast<int>(value);
    } else if (keyword == "element") {
      PlyElement element;
      if (!(words >> element.name >> element.count) || element.count < 0) fail("bad element line: " + line);
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty()) fail("property before any element: " + line);
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        property.is_list = true;
      }
      words >> property.name;
      elements.back().properties.push_back(property);
    } else if (keyword == "end_header") {
      if (!ascii) fail("no 'format ascii 1.0' line in the header");
      return elements;
    }
  }
  fail("no end_header line");
}

void readVertices(std::istream& in, const PlyElement& element, RangeScan& scan) {
  int ix = -1, iy = -1, iz = -1;
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    const PlyProperty& property = element.properties[p];
    if (property.is_list) fail("vertex property '" + property.name + "' is a list");
    if (property.name == "x") ix = static_cast<int>(p);
    if (property.name == "y") iy = static_cast<int>(p);
    if (property.name == "z") iz = static_cast<int>(p);
  }
  if (ix < 0 || iy < 0 || iz < 0) fail("vertex element lacks x, y or z");
  std::vector<double> values(element.properties.size());
  scan.points.reserve(static_cast<std::size_t>(element.count));
  for (long long v = 0; v < element.count; ++v) {
    for (double& value : values) {
      if (!(in >> value)) fail("file ends inside vertex " + std::to_string(v));
    }
    if (!std::isfinite(values[ix]) || !std::isfinite(values[iy]) || !std::isfinite(values[iz])) {
      fail("vertex " + std::to_string(v) + " is not finite");
    }
    scan.points.emplace_back(values[ix], values[iy], values[iz]);
  }
}

void readGrid(std::istream& in, const PlyElement& element, RangeScan& scan) {
  if (element.properties.size() != 1 || !element.properties[0].is_list) {
    fail("range_grid must have exactly one list property (vertex_indices)");
  }
  if (scan.cols <= 0 || scan.rows <= 0) fail("no obj_info num_cols / num_rows lines in the header");
  const long long cells = static_cast<long long>(scan.cols) * scan.rows;
  if (element.count != cells) {
    fail("range_grid has " + std::to_string(element.count) + " cells, num_cols x num_rows = " + std::to_string(cells));
  }
  scan.grid.assign(static_cast<std::size_t>(cells), -1);
  for (long long c = 0; c < cells; ++c) {
    long long n = 0;
    if (!(in >> n)) fail("file ends inside range_grid cell " + std::to_string(c));
    if (n != 0 && n != 1) {
      fail("range_grid cell " + std::to_string(c) + " lists " + std::to_string(n) + " vertices (expected 0 or 1)");
    }
    if (n == 0) continue;
    long long index = 0;
    if (!(in >> index)) fail("file ends inside range_grid cell " + std::to_string(c));
    if (index < 0 || index >= static_cast<long long>(scan.points.size())) {
      fail("range_grid cell " + std::to_string(c) + " names vertex " + std::to_string(index) + " of " +
           std::to_string(scan.points.size()));
    }
    scan.grid[static_cast<std::size_t>(c)] = static_cast<int>(index);
  }
}

// Any other element: skips its values (a list is its count followed by that many items).
void skipElement(std::istream& in, const PlyElement& element) {
  for (long long i = 0; i < element.count; ++i) {
    for (const PlyProperty& property : element.properties) {
      double value = 0;
      if (!(in >> value)) fail("file ends inside element '" + element.name + "'");
      const long long items = property.is_list ? static_cast<long long>(value) : 0;
      for (long long k = 0; k < items; ++k) {
        if (!(in >> value)) fail("file ends inside element '" + element.name + "'");
      }
    }
  }
}

// Reads the vertex positions and the range grid of an ASCII Stanford range scan.
RangeScan readRangeScan(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot open " + path);
  RangeScan scan;
  bool have_vertices = false;
  bool have_grid = false;
  for (const PlyElement& element : readPlyHeader(in, scan)) {
    if (element.name == "vertex") {
      readVertices(in, element, scan);
      have_vertices = true;
    } else if (element.name == "range_grid") {
      if (!have_vertices) fail("range_grid comes before the vertex element");
      readGrid(in, element, scan);
      have_grid = true;
    } else {
      skipElement(in, element);
    }
  }
  if (!have_vertices) fail("no vertex element");
  if (!have_grid) fail("no range_grid element: not a range scan");
  return scan;
}

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

double longestEdge(const std::vector<Point>& points, const Triangle& t) {
  return std::max({distance(points[t[0]], points[t[1]]), distance(points[t[1]], points[t[2]]),
                   distance(points[t[2]], points[t[0]])});
}

// Triangulates every 2x2 block of grid cells (a b / c d): four samples give two triangles split
// along the shorter diagonal, three give one. Every triangle winds the same way in grid order
// (a -> b -> c), so the mesh is consistently oriented; in the Stanford scans' frame that is facing
// the scanner (+z).
std::vector<Triangle> gridTriangles(const RangeScan& scan) {
  std::vector<Triangle> triangles;
  const auto cell = [&](int r, int c) { return scan.grid[static_cast<std::size_t>(r) * scan.cols + c]; };
  for (int r = 0; r + 1 < scan.rows; ++r) {
    for (int c = 0; c + 1 < scan.cols; ++c) {
      const int a = cell(r, c), b = cell(r, c + 1), cc = cell(r + 1, c), d = cell(r + 1, c + 1);
      const int present = (a >= 0) + (b >= 0) + (cc >= 0) + (d >= 0);
      if (present == 4) {
        if (distance(scan.points[a], scan.points[d]) <= distance(scan.points[b], scan.points[cc])) {
          triangles.push_back({a, d, cc});
          triangles.push_back({a, b, d});
        } else {
          triangles.push_back({a, b, cc});
          triangles.push_back({b, d, cc});
        }
      } else if (present == 3) {
        if (a < 0) triangles.push_back({b, d, cc});
        if (b < 0) triangles.push_back({a, d, cc});
        if (cc < 0) triangles.push_back({a, b, d});
        if (d < 0) triangles.push_back({a, b, cc});
      }
    }
  }
  return triangles;
}

// Drops every triangle with an edge longer than `factor` times the median edge of all candidates
// (the jumps across occlusion edges and the background).
std::vector<Triangle> dropLongEdges(const std::vector<Point>& points, const std::vector<Triangle>& triangles,
                                    double factor, double& median_edge) {
  std::vector<double> edges;
  edges.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) edges.push_back(distance(points[t[k]], points[t[(k + 1) % 3]]));
  }
  if (edges.empty()) fail("the range grid holds no 2x2 block with three or more samples");
  std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
  median_edge = edges[edges.size() / 2];
  std::vector<Triangle> kept;
  kept.reserve(triangles.size());
  for (const Triangle& t : triangles) {
    if (longestEdge(points, t) <= factor * median_edge) kept.push_back(t);
  }
  return kept;
}

struct BuildCounts {
  std::size_t refused_faces = 0;
  std::size_t duplicated_vertices = 0;
};

// A Surface_mesh of the triangles with only the vertices they use; a vertex whose triangles form
// more than one fan is split into one vertex per fan (a halfedge mesh holds one fan per vertex).
Mesh buildMesh(const std::vector<Point>& points, const std::vector<Triangle>& triangles, BuildCounts& counts) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex_of(points.size(), Mesh::null_vertex());
  for (const Triangle& t : triangles) {
    for (int index : t) {
      if (vertex_of[index] == Mesh::null_vertex()) vertex_of[index] = mesh.add_vertex(points[index]);
    }
  }
  for (const Triangle& t : triangles) {
    if (mesh.add_face(vertex_of[t[0]], vertex_of[t[1]], vertex_of[t[2]]) == Mesh::null_face()) ++counts.refused_faces;
  }
  // A vertex left without a face (all its triangles refused) must not count.
  for (Mesh::Vertex_index v : mesh.vertices()) {
    if (mesh.is_isolated(v)) mesh.remove_vertex(v);
  }
  counts.duplicated_vertices = CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices(mesh);
  mesh.collect_garbage();
  return mesh;
}

// Stops the collapse when the mesh's live vertex count has come down to the target (each collapse
// removes exactly one vertex).
class VertexCountStop {
 public:
  VertexCountStop(const Mesh& mesh, std::size_t target) : mesh_(mesh), target_(target) {}
  template <typename F, typename Profile>
  bool operator()(const F&, const Profile&, std::size_t, std::size_t) const {
    return mesh_.number_of_vertices() <= target_;
  }

 private:
  const Mesh& mesh_;
  std::size_t target_;
};

void collapse(Mesh& mesh, std::size_t target, bool plain) {
  const VertexCountStop stop(mesh, target);
  const SMS::LindstromTurk_cost<Mesh> cost;
  const SMS::LindstromTurk_placement<Mesh> placement;
  if (plain) {
    SMS::edge_collapse(mesh, stop, CGAL::parameters::get_cost(cost).get_placement(placement));
  } else {
    const SMS::Bounded_normal_change_placement<SMS::LindstromTurk_placement<Mesh>> bounded_placement(placement);
    SMS::edge_collapse(mesh, stop, CGAL::parameters::get_cost(cost).get_placement(bounded_placement));
  }
  mesh.collect_garbage();
}

// Binary little-endian PLY, float32 positions, one uchar-int list per triangle.
void writePly(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail("cannot write " + path);
  out << "ply\nformat binary_little_endian 1.0\ncomment olsa_peer_grid_collapse\n"
      << "element vertex " << mesh.number_of_vertices() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  static_assert(sizeof(float) == 4 && sizeof(std::int32_t) == 4, "PLY float / int are 4 bytes");
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    const float xyz[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
    out.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  }
  for (Mesh::Face_index f : mesh.faces()) {
    const unsigned char three = 3;
    out.write(reinterpret_cast<const char*>(&three), 1);
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const std::int32_t index = static_cast<std::int32_t>(static_cast<std::uint32_t>(v));
      out.write(reinterpret_cast<const char*>(&index), sizeof(index));
    }
  }
  if (!out) fail("error while writing " + path);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int usage() {
  std::fprintf(stderr,
               "usage: olsa_peer_grid_collapse scan.ply V out.ply [-plain]\n"
               "  Meshes the range grid of an ASCII Stanford range scan (2x2 cells, no edge over 5x the\n"
               "  median) and decimates it with CGAL edge collapse (Lindstrom-Turk cost and placement,\n"
               "  the placement bounded to turn no face normal by more than 90 degrees) to exactly V vertices.\n"
               "  -plain  the Lindstrom-Turk placement without the bound\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) return usage();
  bool plain = false;
  if (argc == 5) {
    if (std::strcmp(argv[4], "-plain") != 0) return usage();
    plain = true;
  }
  char* end = nullptr;
  const long long requested = std::strtoll(argv[2], &end, 10);
  if (end == argv[2] || *end != '\0' || requested < 3) {
    std::fprintf(stderr, "olsa_peer_grid_collapse: V must be an integer >= 3, got '%s'\n", argv[2]);
    return 2;
  }
  const std::size_t target = static_cast<std::size_t>(requested);
  try {
    const auto start = std::chrono::steady_clock::now();
    const RangeScan scan = readRangeScan(argv[1]);
    double median_edge = 0;
    const std::vector<Triangle> candidates = gridTriangles(scan);
    const std::vector<Triangle> triangles = dropLongEdges(scan.points, candidates, 5.0, median_edge);
    BuildCounts counts;
    Mesh mesh = buildMesh(scan.points, triangles, counts);
    const double mesh_seconds = secondsSince(start);
    std::printf("grid %dx%d, %zu points; %zu candidate triangles, median edge %.6g, %zu kept; "
                "mesh %zu vertices, %zu triangles (%zu refused, %zu vertices split at non-manifold points)\n",
                scan.cols, scan.rows, scan.points.size(), candidates.size(), median_edge, triangles.size(),
                static_cast<std::size_t>(mesh.number_of_vertices()), static_cast<std::size_t>(mesh.number_of_faces()),
                counts.refused_faces, counts.duplicated_vertices);
    if (mesh.number_of_vertices() < target) {
      std::fprintf(stderr, "olsa_peer_grid_collapse: the grid mesh has only %zu vertices, fewer than V = %zu\n",
                   static_cast<std::size_t>(mesh.number_of_vertices()), target);
      return 3;
    }
    const auto collapse_start = std::chrono::steady_clock::now();
    collapse(mesh, target, plain);
    const double collapse_seconds = secondsSince(collapse_start);
    writePly(mesh, argv[3]);
    const double seconds = secondsSince(start);
    std::printf("vertices %zu triangles %zu\nseconds %.3f (grid mesh %.3f, edge collapse %.3f)\n",
                static_cast<std::size_t>(mesh.number_of_vertices()), static_cast<std::size_t>(mesh.number_of_faces()),
                seconds, mesh_seconds, collapse_seconds);
    if (mesh.number_of_vertices() != target) {
      std::fprintf(stderr, "olsa_peer_grid_collapse: edge collapse stopped at %zu vertices, not V = %zu (no collapsible edge left)\n",
                   static_cast<std::size_t>(mesh.number_of_vertices()), target);
      return 3;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "olsa_peer_grid_collapse: %s\n", error.what());
    return 1;
  }
  return 0;
}
