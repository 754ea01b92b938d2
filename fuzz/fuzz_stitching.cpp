// libFuzzer target: stitching of shells (topology::stitchShells). The bytes choose a seed, a number
// of caps (2 to 8), points per cap and a noise level; random points on the unit sphere go to the
// cap of their nearest of the random directions, each cap is triangulated over its projection
// (Delaunay, counter-clockwise seen from its direction) and the caps are stitched. Whatever the
// layout: no crash, every index in range, no edge in three triangles, every shell triangle kept
// (possibly reversed), and the counts in the result agree with the triangles; any failure aborts.
#include <olsa/topology/stitching.h>
#include <olsa/triangulation/triangulation.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using olsa::topology::Triangle;

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "fuzz_stitching: %s\n", what.c_str());
  std::abort();
}

Triangle canonical(Triangle t) {
  // Rotation- and orientation-free key of a triangle.
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 11) return 0;
  std::uint64_t seed = 0;
  std::memcpy(&seed, data, 8);
  const int caps = 2 + data[8] % 7;
  const int per_cap = 8 + data[9] % 120;
  const double noise = (data[10] % 16) * 0.002;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto unit = [&] {
    Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
    return Eigen::Vector3d(p.normalized());
  };
  std::vector<Eigen::Vector3d> directions;
  for (int c = 0; c < caps; ++c) directions.push_back(unit());
  // Points to the cap of their nearest direction.
  std::vector<std::vector<Eigen::Vector3d>> members(static_cast<std::size_t>(caps));
  for (int i = 0; i < caps * per_cap; ++i) {
    const Eigen::Vector3d p = unit() * (1.0 + noise * gauss(rng));
    std::size_t best = 0;
    for (std::size_t c = 1; c < directions.size(); ++c)
      if (p.dot(directions[c]) > p.dot(directions[best])) best = c;
    members[best].push_back(p);
  }
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<Triangle>> shells;
  for (std::size_t c = 0; c < members.size(); ++c) {
    const Eigen::Vector3d n = directions[c];
    const Eigen::Vector3d helper = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = n.cross(helper).normalized(), w = n.cross(u);
    std::vector<olsa::geometry::Point2> sites;
    for (const auto& p : members[c]) sites.push_back({p.dot(u), p.dot(w)});
    olsa::triangulation::Triangulation tri;
    olsa::triangulation::BuildReport report;
    try {
      tri = olsa::triangulation::Triangulation::build(sites, &report);
    } catch (const std::invalid_argument&) {
      continue;  // fewer than 3 distinct or collinear sites: no shell
    }
    if (report.duplicate_sites != 0) continue;  // vertex i is site i only without duplicates
    const auto base = static_cast<std::int32_t>(vertices.size());
    vertices.insert(vertices.end(), members[c].begin(), members[c].end());
    std::vector<Triangle> shell;
    for (std::int32_t t = 0; t < tri.triangleSlots(); ++t) {
      if (!tri.triangleAlive(t)) continue;
      shell.push_back({base + tri.origin(3 * t), base + tri.origin(3 * t + 1), base + tri.origin(3 * t + 2)});
    }
    shells.push_back(std::move(shell));
  }
  if (shells.size() < 2) return 0;
  const auto result = olsa::topology::stitchShells(vertices, shells, olsa::topology::bruteForceNearest(vertices, shells));

  // Indices in range, no repeated vertex in a triangle.
  for (const auto& t : result.triangles)
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= vertices.size()) die("vertex index out of range");
      if (t[k] == t[(k + 1) % 3]) die("triangle with a repeated vertex");
    }
  // Every shell triangle kept, up to orientation.
  std::multiset<Triangle> kept;
  for (std::size_t i = 0; i < result.shell_triangles && i < result.triangles.size(); ++i) kept.insert(canonical(result.triangles[i]));
  std::size_t shell_count = 0;
  for (const auto& shell : shells)
    for (const auto& t : shell) {
      ++shell_count;
      const auto it = kept.find(canonical(t));
      if (it == kept.end()) die("a shell triangle was lost");
      kept.erase(it);
    }
  if (shell_count != result.shell_triangles) die("shell triangle count differs");
  if (result.triangles.size() != result.shell_triangles + result.strip_triangles + result.hole_triangles)
    die("triangle counts do not add up");
  // The manifold guarantees of the stitching.
  const auto counts = olsa::topology::countEdges(result.triangles);
  if (counts.non_manifold != 0) die("an edge in three or more triangles");
  if (counts.boundary != result.boundary_edges) die("boundary edge count differs");
  return 0;
}
