// check_reconstruct_mesh mesh.ply report.json expected_vertices [disc]
// Checks a mesh written by olsa_reconstruct against its -report: the vertex count, triangles
// (every face a triangle, valid indices, no directed edge twice), with `disc` a triangulated disc
// (V - E + F = 1: the hull domain; the data domain has holes and islands),
// and every triangle counter-clockwise seen from +n, the normal of the report's "plane" (the
// projection plane the tool used; its documented orientation). Exit status 0 when all holds.
#include <olsa/io/mesh_io.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

/// The four numbers of `"plane": [a, b, c, d]` in the report.
bool readPlane(const std::string& path, Eigen::Vector4d& plane) {
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t key = text.find("\"plane\"");
  if (key == std::string::npos) return false;
  const std::size_t open = text.find('[', key);
  if (open == std::string::npos) return false;
  const char* p = text.c_str() + open + 1;
  for (int i = 0; i < 4; ++i) {
    char* end = nullptr;
    plane[i] = std::strtod(p, &end);
    if (end == p) return false;
    p = end;
    while (*p == ',' || *p == ' ') ++p;
  }
  return *p == ']';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: check_reconstruct_mesh mesh.ply report.json expected_vertices [disc]\n");
    return 2;
  }
  pcl::PolygonMesh mesh;
  std::string error;
  std::vector<Eigen::Vector3d> vertices;
  if (!olsa::io::loadMesh(argv[1], mesh, &error) || !olsa::io::meshVertices(mesh, vertices, &error)) {
    std::fprintf(stderr, "check_reconstruct_mesh: %s\n", error.c_str());
    return 1;
  }
  Eigen::Vector4d plane;
  if (!readPlane(argv[2], plane)) {
    std::fprintf(stderr, "check_reconstruct_mesh: no \"plane\": [a, b, c, d] in %s\n", argv[2]);
    return 1;
  }
  const Eigen::Vector3d n = plane.head<3>().normalized();
  const std::size_t expected = std::strtoul(argv[3], nullptr, 10);
  if (vertices.size() != expected) {
    std::fprintf(stderr, "check_reconstruct_mesh: %zu vertices, expected %zu\n", vertices.size(), expected);
    return 1;
  }
  std::set<std::pair<std::size_t, std::size_t>> directed;
  std::size_t clockwise = 0;
  for (const auto& polygon : mesh.polygons) {
    const auto& v = polygon.vertices;
    if (v.size() != 3) {
      std::fprintf(stderr, "check_reconstruct_mesh: a face with %zu vertices\n", v.size());
      return 1;
    }
    std::size_t idx[3];
    for (int i = 0; i < 3; ++i) {
      idx[i] = static_cast<std::size_t>(v[static_cast<std::size_t>(i)]);
      if (idx[i] >= vertices.size()) {
        std::fprintf(stderr, "check_reconstruct_mesh: vertex index %zu out of range\n", idx[i]);
        return 1;
      }
    }
    for (int i = 0; i < 3; ++i) {
      if (!directed.emplace(idx[i], idx[(i + 1) % 3]).second) {
        std::fprintf(stderr, "check_reconstruct_mesh: directed edge %zu-%zu used twice\n", idx[i], idx[(i + 1) % 3]);
        return 1;
      }
    }
    const Eigen::Vector3d normal = (vertices[idx[1]] - vertices[idx[0]]).cross(vertices[idx[2]] - vertices[idx[0]]);
    if (!(normal.dot(n) > 0.0)) ++clockwise;
  }
  std::size_t boundary = 0;
  for (const auto& e : directed) boundary += directed.count({e.second, e.first}) ? 0 : 1;
  const std::size_t edges = (3 * mesh.polygons.size() + boundary) / 2;
  const long euler = static_cast<long>(vertices.size()) - static_cast<long>(edges) + static_cast<long>(mesh.polygons.size());
  std::printf("check_reconstruct_mesh: %zu vertices, %zu triangles, %zu boundary edges, Euler %ld, %zu not "
              "counter-clockwise seen from n = (%.6f, %.6f, %.6f)\n",
              vertices.size(), mesh.polygons.size(), boundary, euler, clockwise, n.x(), n.y(), n.z());
  const bool disc = argc > 4 && std::string(argv[4]) == "disc";
  return (!disc || euler == 1) && clockwise == 0 ? 0 : 1;
}
