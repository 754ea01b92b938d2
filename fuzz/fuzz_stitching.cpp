// libFuzzer target: stitching of shells (stitching::stitchShells). The bytes choose a seed, a number
// of caps (2 to 8), points per cap and a noise level; random points on the unit sphere go to the
// cap of their nearest of the random directions, each cap is triangulated over its projection
// (Delaunay, counter-clockwise seen from its direction) and the caps are stitched. Whatever the
// layout: no crash, every index in range, no edge in three triangles, every shell triangle kept
// (possibly reversed), and the counts in the result agree with the triangles; any failure aborts.
#include <olsa/mesh/edge_table.h>
#include <olsa/stitching/stitching.h>

#include "random_caps.h"  // test/stitching: randomSphereCaps

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using olsa::stitching::Triangle;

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
  // Bit 4 of byte 10: as for surface patches, the shells keep their (outward) orientation and the
  // front fill grows over the boundary before the gaps are closed.
  olsa::stitching::StitchOptions options;
  options.keep_orientation = options.front_fill = (data[10] & 0x10) != 0;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<Triangle>> shells;
  olsa::test::randomSphereCaps(seed, caps, per_cap, noise, vertices, shells);
  if (shells.size() < 2) return 0;
  const auto result = olsa::stitching::stitchShells(vertices, shells, olsa::stitching::bruteForceNearest(vertices, shells), options);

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
  if (result.triangles.size() != result.shell_triangles + result.strip_triangles + result.gap_triangles)
    die("triangle counts do not add up");
  // The manifold guarantees of the stitching.
  const auto counts = olsa::mesh::edgeStatistics(result.triangles);
  if (counts.non_manifold_edges != 0) die("an edge in three or more triangles");
  if (counts.boundary_edges != result.boundary_edges) die("boundary edge count differs");
  return 0;
}
