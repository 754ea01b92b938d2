// Property tests of the stitching module: boundary loops, consistent orientation, and the
// fill-the-gap stitching of shells (paper, section 4).
#include <olsa/mesh/boundary_loops.h>
#include <olsa/mesh/edge_table.h>
#include <olsa/stitching/stitching.h>
#include <olsa/triangulation/triangulation.h>

#include "random_caps.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace olsa::stitching {
namespace {

using mesh::boundaryLoops;

constexpr double kPi = 3.14159265358979323846;

using Vertices = std::vector<Eigen::Vector3d>;
using Triangles = std::vector<Triangle>;

// --- Mesh helpers ---------------------------------------------------------------------------------

double signedVolume(const Vertices& v, const Triangles& triangles) {
  double volume = 0.0;
  for (const auto& t : triangles) volume += v[t[0]].dot(v[t[1]].cross(v[t[2]]));
  return volume / 6.0;
}

/// An undirected edge as an ordered pair (by value: std::minmax returns references).
std::pair<std::int32_t, std::int32_t> edgeOf(std::int32_t a, std::int32_t b) { return {std::min(a, b), std::max(a, b)}; }

Triangle sortedTriple(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

/// Whether t and u are the same oriented triangle (any rotation of the indices).
bool sameOrientation(const Triangle& t, const Triangle& u) {
  for (int k = 0; k < 3; ++k)
    if (t[0] == u[k] && t[1] == u[(k + 1) % 3] && t[2] == u[(k + 2) % 3]) return true;
  return false;
}

Triangle flipped(Triangle t) {
  std::swap(t[1], t[2]);
  return t;
}

/// V - E + F over the vertices the triangles use.
long eulerCharacteristic(const Triangles& triangles) {
  std::set<std::int32_t> used;
  for (const auto& t : triangles) used.insert(t.begin(), t.end());
  const mesh::EdgeStatistics counts = mesh::edgeStatistics(triangles);
  return static_cast<long>(used.size()) - static_cast<long>(counts.edges) + static_cast<long>(triangles.size());
}

/// Twice the signed area of a loop projected on z = 0.
double loopArea2(const Vertices& v, const std::vector<std::int32_t>& loop) {
  double a = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto& p = v[loop[i]];
    const auto& q = v[loop[(i + 1) % loop.size()]];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a;
}

/// Every consecutive pair of a loop is an edge of exactly one triangle, in that direction.
bool loopFollowsBoundaryEdges(const Triangles& triangles, const std::vector<std::int32_t>& loop) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> directed;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const std::int32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    if (directed[{a, b}] != 1 || directed[{b, a}] != 0) return false;
  }
  return true;
}

/// An n x n grid of unit squares on z = 0, two counter-clockwise triangles per square; squares for
/// which `skip(i, j)` holds are left out.
template <class Skip>
void squareGrid(int n, Vertices& v, Triangles& t, Skip skip) {
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back({double(i), double(j), 0.0});
  auto id = [n](int i, int j) { return static_cast<std::int32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (skip(i, j)) continue;
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

void squareGrid(int n, Vertices& v, Triangles& t) {
  squareGrid(n, v, t, [](int, int) { return false; });
}

/// The icosahedron subdivided `levels` times and pushed onto the unit sphere, outward.
void icosphere(int levels, Vertices& v, Triangles& t) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
       {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& x : v) x.normalize();
  t = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
       {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> middle;
    auto mid = [&](std::int32_t a, std::int32_t b) {
      const auto key = edgeOf(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const auto id = static_cast<std::int32_t>(v.size() - 1);
      middle[key] = id;
      return id;
    };
    Triangles finer;
    for (const auto& f : t) {
      const std::int32_t a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      finer.push_back({f[0], a, c});
      finer.push_back({f[1], b, a});
      finer.push_back({f[2], c, b});
      finer.push_back({a, b, c});
    }
    t.swap(finer);
  }
}

// --- Shells: Delaunay triangulations of point sets over a plane ----------------------------------

struct Model {
  Vertices vertices;
  std::vector<Triangles> shells;
};

/// Appends the points as one shell: the Delaunay triangulation of their projection onto the plane
/// orthogonal to n, counter-clockwise seen from +n. Returns the shell's index.
std::size_t addShell(Model& m, const Vertices& points, const Eigen::Vector3d& n) {
  const Eigen::Vector3d nn = n.normalized();
  const Eigen::Vector3d helper = std::abs(nn.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = nn.cross(helper).normalized();
  const Eigen::Vector3d w = nn.cross(u);  // (u, w, n) right-handed
  std::vector<geometry::Point2> sites;
  for (const auto& p : points) sites.push_back({p.dot(u), p.dot(w)});
  triangulation::BuildReport report;
  const auto tri = triangulation::Triangulation::build(sites, &report);
  EXPECT_EQ(report.duplicate_sites, 0u);
  const auto base = static_cast<std::int32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), points.begin(), points.end());
  Triangles shell;
  for (std::int32_t t = 0; t < tri.triangleSlots(); ++t) {
    if (!tri.triangleAlive(t)) continue;
    shell.push_back({base + tri.origin(3 * t), base + tri.origin(3 * t + 1), base + tri.origin(3 * t + 2)});
  }
  m.shells.push_back(std::move(shell));
  return m.shells.size() - 1;
}

Eigen::Vector3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Vector3d p(g(rng), g(rng), g(rng));
  return p.normalized();
}

/// A cap of the unit sphere: `rim` points evenly on the circle at height side * rim_height
/// (starting at angle `phase`) and `interior` random points with side * z > inner_height.
Vertices sphereCap(double side, double rim_height, int rim, double phase, int interior, double inner_height,
                   std::uint64_t seed) {
  Vertices points;
  const double z = side * rim_height, r = std::sqrt(1.0 - rim_height * rim_height);
  for (int i = 0; i < rim; ++i) {
    const double a = phase + 2.0 * kPi * i / rim;
    points.push_back({r * std::cos(a), r * std::sin(a), z});
  }
  std::mt19937_64 rng(seed);
  while (static_cast<int>(points.size()) < rim + interior) {
    const Eigen::Vector3d p = randomUnit(rng);
    if (side * p.z() > inner_height) points.push_back(p);
  }
  return points;
}

/// Two hemispherical caps of the unit sphere with differently sampled rims a small gap apart:
/// rim of 40 points at z = +0.02, rim of 47 points at z = -0.02 rotated. Both outward, unless
/// `lower_inward`.
Model twoHemispheres(bool lower_inward = false) {
  Model m;
  addShell(m, sphereCap(+1.0, 0.02, 40, 0.0, 160, 0.15, 11), Eigen::Vector3d::UnitZ());
  addShell(m, sphereCap(-1.0, 0.02, 47, 0.37, 190, 0.15, 12), Eigen::Vector3d(0.0, 0.0, lower_inward ? 1.0 : -1.0));
  return m;
}

/// The unit sphere cut into the six pieces of the cube faces (each point goes to the face of its
/// largest |coordinate|), each triangulated over its face, outward.
Model sixCubeFacePieces(int points_total, std::uint64_t seed) {
  std::vector<Vertices> pieces(6);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < points_total; ++i) {
    const Eigen::Vector3d p = randomUnit(rng);
    Eigen::Index axis = 0;
    p.cwiseAbs().maxCoeff(&axis);
    pieces[static_cast<std::size_t>(2 * axis + (p[axis] < 0 ? 1 : 0))].push_back(p);
  }
  Model m;
  for (std::size_t f = 0; f < 6; ++f) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[static_cast<Eigen::Index>(f / 2)] = f % 2 ? -1.0 : 1.0;
    addShell(m, pieces[f], n);
  }
  return m;
}

/// A flat disk of radius 1 on z = 0 cut into three 120-degree sectors, each shrunk away from the
/// cut lines by gap / 2 and sampled differently along its edges; every sector counter-clockwise
/// seen from +z. The three shells meet at the centre.
Model threeFlatSectors(double gap) {
  Model m;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int s = 0; s < 3; ++s) {
    const double a0 = 2.0 * kPi * s / 3.0, a1 = a0 + 2.0 * kPi / 3.0, mid = 0.5 * (a0 + a1);
    const Eigen::Vector3d d0(std::cos(a0), std::sin(a0), 0.0), d1(std::cos(a1), std::sin(a1), 0.0);
    const Eigen::Vector3d bis(std::cos(mid), std::sin(mid), 0.0);
    // The apex: gap / 2 from both cut lines.
    const Eigen::Vector3d apex = bis * (0.5 * gap / std::sin(kPi / 3.0));
    const int along = 9 + 3 * s;  // points per straight edge, different per sector
    Vertices points{apex};
    const double reach = 0.95;
    // Straight edges bulged out by a little (less than gap / 2), so that no three hull points are
    // collinear: no sliver triangles along the hull.
    const Eigen::Vector3d out0(d0.y(), -d0.x(), 0.0), out1(-d1.y(), d1.x(), 0.0);
    for (int k = 1; k <= along; ++k) {
      const double f = double(k) / along, bulge = 0.1 * gap * std::sin(kPi * f);
      points.push_back(apex + d0 * (reach * f) + out0 * bulge);
      points.push_back(apex + d1 * (reach * f) + out1 * bulge);
    }
    const Eigen::Vector3d e0 = apex + d0 * reach, e1 = apex + d1 * reach;
    const double b0 = std::atan2(e0.y(), e0.x()), b1raw = std::atan2(e1.y(), e1.x());
    const double b1 = b1raw < b0 ? b1raw + 2.0 * kPi : b1raw;
    const double radius = e0.norm();
    const int arc = 25 + 2 * s;  // the outer boundary stays longer than max_hole_edges
    for (int k = 1; k < arc; ++k) {
      const double a = b0 + (b1 - b0) * k / arc;
      points.push_back({radius * std::cos(a), radius * std::sin(a), 0.0});
    }
    // Interior points: random in the sector, well inside.
    for (int k = 0; k < 60;) {
      const double r = 0.1 + 0.75 * std::sqrt(unit(rng));
      const double a = a0 + 0.15 + (2.0 * kPi / 3.0 - 0.3) * unit(rng);
      const Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), 0.0);
      if ((p - apex).dot(bis) > 0.05) {
        points.push_back(p);
        ++k;
      }
    }
    addShell(m, points, Eigen::Vector3d::UnitZ());
  }
  return m;
}

/// The unit square [x0, x0 + 1] x [0, 1] on z = 0: nx points along the bottom and top edges, ny
/// along the sides (edges bulged out by 0.001, so no hull points are collinear), and 80 random
/// interior points; counter-clockwise seen from +z.
Vertices flatSquare(double x0, int nx, int ny, std::uint64_t seed) {
  Vertices p;
  for (int i = 0; i < nx; ++i) {
    const double t = double(i) / nx, bulge = 0.001 * std::sin(kPi * t);
    p.push_back({x0 + t, -bulge, 0.0});
    p.push_back({x0 + 1.0 - t, 1.0 + bulge, 0.0});
  }
  for (int j = 0; j < ny; ++j) {
    const double t = double(j) / ny, bulge = 0.001 * std::sin(kPi * t);
    p.push_back({x0 + 1.0 + bulge, t, 0.0});
    p.push_back({x0 - bulge, 1.0 - t, 0.0});
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> inside(0.05, 0.95);
  for (int k = 0; k < 80; ++k) {
    const double x = inside(rng), y = inside(rng);
    p.push_back({x0 + x, y, 0.0});
  }
  return p;
}

std::size_t triangleCount(const Model& m) {
  std::size_t n = 0;
  for (const auto& s : m.shells) n += s.size();
  return n;
}

StitchResult stitch(const Model& m, const StitchOptions& options = {}) {
  return stitchShells(m.vertices, m.shells, bruteForceNearest(m.vertices, m.shells), options);
}

/// The result keeps every shell triangle (first, in order, possibly reversed) and accounts for
/// every triangle it adds.
void expectShellTrianglesKept(const Model& m, const StitchResult& r) {
  ASSERT_EQ(r.shell_triangles, triangleCount(m));
  ASSERT_EQ(r.triangles.size(), r.shell_triangles + r.strip_triangles + r.gap_triangles);
  std::size_t i = 0;
  for (const auto& shell : m.shells)
    for (const auto& t : shell) {
      EXPECT_EQ(sortedTriple(r.triangles[i]), sortedTriple(t)) << "shell triangle " << i << " changed";
      ++i;
    }
}

/// The counts the result reports are those of its triangles.
void expectCountsMatch(const StitchResult& r) {
  const mesh::EdgeStatistics c = mesh::edgeStatistics(r.triangles);
  EXPECT_EQ(r.boundary_edges, c.boundary_edges);
  EXPECT_EQ(r.non_manifold_edges, c.non_manifold_edges);
  EXPECT_EQ(r.non_manifold_vertices, c.non_manifold_vertices);
}

// --- boundaryLoops --------------------------------------------------------------------------------

TEST(BoundaryLoops, SquareGridHasOneCounterClockwiseLoopThroughEveryRimVertex) {
  Vertices v;
  Triangles t;
  const int n = 5;
  squareGrid(n, v, t);
  const auto loops = boundaryLoops(t);
  ASSERT_EQ(loops.size(), 1u);
  const auto& loop = loops[0];
  ASSERT_EQ(loop.size(), static_cast<std::size_t>(4 * n));
  std::set<std::int32_t> expected, got(loop.begin(), loop.end());
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].x() == 0 || v[i].y() == 0 || v[i].x() == n || v[i].y() == n) expected.insert(static_cast<std::int32_t>(i));
  EXPECT_EQ(got, expected);  // each rim vertex once
  EXPECT_NEAR(loopArea2(v, loop), 2.0 * n * n, 1e-9);  // counter-clockwise, the whole square
  EXPECT_TRUE(loopFollowsBoundaryEdges(t, loop));
}

TEST(BoundaryLoops, AnnulusHasAnOuterCounterClockwiseAndAnInnerClockwiseLoop) {
  Vertices v;
  Triangles t;
  squareGrid(4, v, t, [](int i, int j) { return i >= 1 && i <= 2 && j >= 1 && j <= 2; });
  const auto loops = boundaryLoops(t);
  ASSERT_EQ(loops.size(), 2u);
  std::vector<double> areas;
  for (const auto& loop : loops) {
    EXPECT_TRUE(loopFollowsBoundaryEdges(t, loop));
    EXPECT_EQ(std::set<std::int32_t>(loop.begin(), loop.end()).size(), loop.size());
    areas.push_back(loopArea2(v, loop));
  }
  std::sort(areas.begin(), areas.end());
  EXPECT_NEAR(areas[0], -2.0 * 4.0, 1e-9);  // the hole, 2 x 2, clockwise
  EXPECT_NEAR(areas[1], 2.0 * 16.0, 1e-9);  // the rim, 4 x 4, counter-clockwise
  std::vector<std::size_t> sizes{loops[0].size(), loops[1].size()};
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{8, 16}));
}

TEST(BoundaryLoops, ClosedSurfacesHaveNone) {
  const Triangles tetrahedron{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  EXPECT_TRUE(boundaryLoops(tetrahedron).empty());
  Vertices v;
  Triangles t;
  icosphere(1, v, t);
  EXPECT_TRUE(boundaryLoops(t).empty());
  EXPECT_TRUE(boundaryLoops({}).empty());
}

// --- orientConsistently ---------------------------------------------------------------------------

TEST(OrientConsistently, ClosedSphereWithRandomFlipsIsOrientedOutward) {
  Vertices v;
  Triangles outward;
  icosphere(2, v, outward);  // 320 triangles
  ASSERT_GT(signedVolume(v, outward), 0.0);
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    std::bernoulli_distribution coin(0.3);
    Triangles t = outward;
    std::size_t reversed = 0;
    for (auto& f : t)
      if (coin(rng)) {
        f = flipped(f);
        ++reversed;
      }
    ASSERT_GT(reversed, 0u);
    std::size_t conflicts = 99, components = 99;
    const std::size_t flips = orientConsistently(v, t, {}, &conflicts, &components);
    EXPECT_EQ(flips, reversed) << "seed " << seed;
    EXPECT_EQ(conflicts, 0u);
    EXPECT_EQ(components, 1u);
    EXPECT_EQ(mesh::edgeStatistics(t).inconsistent_edges, 0u);  // every directed edge once
    EXPECT_GT(signedVolume(v, t), 0.0);
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_TRUE(sameOrientation(t[i], outward[i])) << i;
  }
}

TEST(OrientConsistently, InsideOutClosedSurfaceIsTurnedOutward) {
  Vertices v;
  Triangles t;
  icosphere(1, v, t);
  // Off-centre: the outward decision must not depend on the origin.
  for (auto& p : v) p += Eigen::Vector3d(5.0, -3.0, 2.0);
  for (auto& f : t) f = flipped(f);
  std::size_t components = 0;
  EXPECT_EQ(orientConsistently(v, t, {}, nullptr, &components), t.size());
  EXPECT_EQ(components, 1u);
  EXPECT_GT(signedVolume(v, t), 0.0);
  // Already outward: nothing to do.
  EXPECT_EQ(orientConsistently(v, t, {}), 0u);
}

TEST(OrientConsistently, OpenDiskKeepsTheMajorityOrientation) {
  Vertices v;
  Triangles up;
  squareGrid(6, v, up);  // 72 triangles, all counter-clockwise seen from +z
  std::mt19937_64 rng(7);
  std::vector<std::size_t> index(up.size());
  for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
  std::shuffle(index.begin(), index.end(), rng);
  Triangles t = up;
  const std::size_t minority = 20;
  for (std::size_t k = 0; k < minority; ++k) t[index[k]] = flipped(t[index[k]]);
  std::size_t conflicts = 99, components = 99;
  EXPECT_EQ(orientConsistently(v, t, {}, &conflicts, &components), minority);
  EXPECT_EQ(conflicts, 0u);
  EXPECT_EQ(components, 1u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_TRUE(sameOrientation(t[i], up[i])) << i;
}

TEST(OrientConsistently, OpenDiskFollowsTheVotingWeights) {
  Vertices v;
  Triangles up;
  squareGrid(6, v, up);
  Triangles t = up;
  std::vector<double> weight(t.size(), 0.0);
  // A minority of 10 flipped triangles holds all the weight: its orientation wins.
  for (std::size_t i = 0; i < 10; ++i) {
    t[i] = flipped(t[i]);
    weight[i] = 1.0;
  }
  EXPECT_EQ(orientConsistently(v, t, weight), up.size() - 10);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_TRUE(sameOrientation(t[i], flipped(up[i]))) << i;
}

TEST(OrientConsistently, CountsComponentsAndOrientsEachOnItsOwn) {
  // An outward sphere, an inside-out sphere far away, and a flat grid: three components.
  Vertices v;
  Triangles a;
  icosphere(1, v, a);
  const auto n = static_cast<std::int32_t>(v.size());
  Vertices v2 = v;
  for (auto& p : v2) p += Eigen::Vector3d(10.0, 0.0, 0.0);
  Triangles b;
  for (const auto& f : a) b.push_back(flipped({f[0] + n, f[1] + n, f[2] + n}));
  v.insert(v.end(), v2.begin(), v2.end());
  Vertices gv;
  Triangles g;
  squareGrid(2, gv, g);
  const auto m = static_cast<std::int32_t>(v.size());
  for (auto& p : gv) v.push_back(p + Eigen::Vector3d(0.0, 10.0, 0.0));
  for (auto& f : g) f = {f[0] + m, f[1] + m, f[2] + m};
  Triangles all = a;
  all.insert(all.end(), b.begin(), b.end());
  all.insert(all.end(), g.begin(), g.end());
  std::size_t components = 0, conflicts = 99;
  EXPECT_EQ(orientConsistently(v, all, {}, &conflicts, &components), b.size());
  EXPECT_EQ(components, 3u);
  EXPECT_EQ(conflicts, 0u);
  EXPECT_EQ(mesh::edgeStatistics(all).inconsistent_edges, 0u);
}

TEST(OrientConsistently, MoebiusStripReportsConflicts) {
  const int n = 16;
  const double width = 0.2;
  Vertices v;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n, twist = 0.5 * a;
    const Eigen::Vector3d centre(std::cos(a), std::sin(a), 0.0), radial = centre;
    const Eigen::Vector3d d = std::cos(twist) * radial + std::sin(twist) * Eigen::Vector3d::UnitZ();
    v.push_back(centre + width * d);  // top i = 2 i
    v.push_back(centre - width * d);  // bottom i = 2 i + 1
  }
  Triangles t;
  for (int i = 0; i < n; ++i) {
    const std::int32_t top = 2 * i, bottom = 2 * i + 1;
    // After a half turn the strip comes back upside down: top of n is bottom of 0.
    const std::int32_t next_top = i + 1 < n ? 2 * (i + 1) : 1, next_bottom = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    t.push_back({top, bottom, next_bottom});
    t.push_back({top, next_bottom, next_top});
  }
  ASSERT_EQ(mesh::edgeStatistics(t).non_manifold_edges, 0u);
  ASSERT_EQ(mesh::edgeStatistics(t).boundary_edges, static_cast<std::size_t>(2 * n));  // one boundary curve of 2n edges
  std::size_t conflicts = 0, components = 0;
  orientConsistently(v, t, {}, &conflicts, &components);
  EXPECT_GE(conflicts, 1u);
  EXPECT_EQ(components, 1u);
  EXPECT_GE(mesh::edgeStatistics(t).inconsistent_edges, 1u);  // non-orientable: some edge stays inconsistent
}

// --- stitchShells ---------------------------------------------------------------------------------

TEST(StitchShells, TwoHemispheresWithDifferentRimsCloseIntoOneOutwardSphere) {
  const Model m = twoHemispheres();
  const StitchResult r = stitch(m);
  expectShellTrianglesKept(m, r);
  expectCountsMatch(r);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.orientation_conflicts, 0u);
  EXPECT_EQ(mesh::edgeStatistics(r.triangles).inconsistent_edges, 0u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(eulerCharacteristic(r.triangles), 2);  // a sphere
  EXPECT_GT(r.strip_triangles, 0u);
  // The band between the rims: one triangle per rim edge.
  EXPECT_EQ(r.strip_triangles + r.gap_triangles, 40u + 47u);
  // Both shells were outward and the strip follows them: nothing is flipped.
  EXPECT_EQ(r.flipped_triangles, 0u);
  // Positive volume, close to the sphere's (4/3 pi, less what the chords cut off).
  const double volume = signedVolume(m.vertices, r.triangles);
  EXPECT_GT(volume, 0.9 * 4.0 / 3.0 * kPi);
  EXPECT_LT(volume, 4.0 / 3.0 * kPi);
  // Every fill triangle joins the two rims (z = +-0.02) and lies in the gap.
  for (std::size_t i = r.shell_triangles; i < r.triangles.size(); ++i) {
    bool upper = false, lower = false;
    for (const std::int32_t k : r.triangles[i]) {
      EXPECT_NEAR(std::abs(m.vertices[k].z()), 0.02, 1e-12) << "fill triangle " << i << " leaves the rims";
      (m.vertices[k].z() > 0 ? upper : lower) = true;
    }
    EXPECT_TRUE(upper && lower) << "fill triangle " << i << " does not join the two shells";
  }
}

TEST(StitchShells, AnInsideOutShellIsFlippedToMatchTheOutwardModel) {
  const Model m = twoHemispheres(/*lower_inward=*/true);
  const StitchResult r = stitch(m);
  expectShellTrianglesKept(m, r);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(mesh::edgeStatistics(r.triangles).inconsistent_edges, 0u);
  EXPECT_GT(signedVolume(m.vertices, r.triangles), 0.0);
  // Exactly the lower shell is reversed.
  const std::size_t upper = m.shells[0].size();
  std::size_t reversed_shell = 0;
  for (std::size_t i = 0; i < r.shell_triangles; ++i) {
    const Triangle& original = i < upper ? m.shells[0][i] : m.shells[1][i - upper];
    if (!sameOrientation(r.triangles[i], original)) ++reversed_shell;
    EXPECT_EQ(sameOrientation(r.triangles[i], original), i < upper) << i;
  }
  EXPECT_EQ(reversed_shell, m.shells[1].size());
  EXPECT_GE(r.flipped_triangles, reversed_shell) << "flipped_triangles must count every reversed shell triangle";
}

TEST(StitchShells, IsDeterministic) {
  const Model m = twoHemispheres();
  const StitchResult a = stitch(m), b = stitch(m);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.strip_triangles, b.strip_triangles);
  EXPECT_EQ(a.gap_triangles, b.gap_triangles);
  const Model six = sixCubeFacePieces(1500, 3);
  EXPECT_EQ(stitch(six).triangles, stitch(six).triangles);
}

TEST(StitchShells, AHoleInsideOneShellStaysOpen) {
  Model m = twoHemispheres();
  // Remove every triangle of the upper shell with a corner above z = 0.8: a round hole of the data
  // around the pole, longer than the notches that are closed (max_notch_edges).
  Triangles& upper = m.shells[0];
  Triangles kept;
  for (const auto& t : upper) {
    bool high = false;
    for (const std::int32_t k : t) high = high || m.vertices[k].z() > 0.8;
    if (!high) kept.push_back(t);
  }
  ASSERT_LT(kept.size(), upper.size());
  upper = kept;
  std::vector<std::vector<std::int32_t>> loops = boundaryLoops(upper);
  ASSERT_EQ(loops.size(), 2u);
  const auto hole = loops[0].size() == 40 ? loops[1] : loops[0];
  ASSERT_GT(hole.size(), static_cast<std::size_t>(StitchOptions{}.max_notch_edges));

  const StitchResult r = stitch(m);
  expectShellTrianglesKept(m, r);
  expectCountsMatch(r);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(mesh::edgeStatistics(r.triangles).inconsistent_edges, 0u);
  EXPECT_EQ(r.boundary_edges, hole.size()) << "only the hole stays open";
  // Its edges are still in exactly one triangle: nothing was attached to them.
  std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
  for (const auto& t : r.triangles)
    for (int k = 0; k < 3; ++k) ++uses[edgeOf(t[k], t[(k + 1) % 3])];
  for (std::size_t i = 0; i < hole.size(); ++i)
    EXPECT_EQ(uses[edgeOf(hole[i], hole[(i + 1) % hole.size()])], 1) << "hole edge " << i << " was filled";
  // No fill triangle touches the hole.
  const std::set<std::int32_t> hole_vertices(hole.begin(), hole.end());
  for (std::size_t i = r.shell_triangles; i < r.triangles.size(); ++i)
    for (const std::int32_t k : r.triangles[i]) EXPECT_EQ(hole_vertices.count(k), 0u) << "fill triangle " << i;
  EXPECT_GT(signedVolume(m.vertices, r.triangles), 0.0);
}

TEST(StitchShells, SixPiecesOfASphereStitchWithoutNonManifoldEdges) {
  for (const std::uint64_t seed : {3u, 4u, 5u}) {
    const Model m = sixCubeFacePieces(1500, seed);
    const StitchResult r = stitch(m);
    expectShellTrianglesKept(m, r);
    expectCountsMatch(r);
    EXPECT_EQ(r.non_manifold_edges, 0u) << "seed " << seed;
    EXPECT_EQ(r.orientation_conflicts, 0u) << "seed " << seed;
    EXPECT_EQ(mesh::edgeStatistics(r.triangles).inconsistent_edges, 0u) << "seed " << seed;
    EXPECT_EQ(r.components, 1u) << "seed " << seed;
    EXPECT_GT(signedVolume(m.vertices, r.triangles), 0.0) << "seed " << seed;
  }
}

TEST(StitchShells, SixPiecesOfASphereCloseTheGapsWhereThreeMeet) {
  // The gaps at the cube's corners run through three shells and are short: step 5 closes them.
  for (const std::uint64_t seed : {3u, 4u, 5u}) {
    const Model m = sixCubeFacePieces(1500, seed);
    const StitchResult r = stitch(m);
    EXPECT_EQ(r.boundary_edges, 0u) << "seed " << seed;
    for (const auto& loop : boundaryLoops(r.triangles)) {
      std::string text;
      for (const std::int32_t v : loop) text += " " + std::to_string(v);
      ADD_FAILURE() << "seed " << seed << ": open loop of " << loop.size() << " edges:" << text;
    }
    if (r.boundary_edges == 0) {
      EXPECT_EQ(eulerCharacteristic(r.triangles), 2) << "seed " << seed;
    }
  }
}

TEST(StitchShells, TwoFlatSquaresSideBySideAreJoinedOnlyAcrossTheGap) {
  // An open model cut in two (a terrain with a cut plane x = 1.01): the strip may only fill the
  // gap 1 <= x <= 1.02; the outer boundary stays open and nothing folds over.
  Model m;
  addShell(m, flatSquare(0.0, 10, 10, 1), Eigen::Vector3d::UnitZ());
  addShell(m, flatSquare(1.02, 13, 13, 2), Eigen::Vector3d::UnitZ());
  const StitchResult r = stitch(m);
  expectShellTrianglesKept(m, r);
  expectCountsMatch(r);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.orientation_conflicts, 0u);
  EXPECT_EQ(boundaryLoops(r.triangles).size(), 1u);
  EXPECT_EQ(eulerCharacteristic(r.triangles), 1);  // a disk, not a closed pillow
  EXPECT_EQ(r.strip_triangles + r.gap_triangles, 10u + 13u);  // one per boundary edge facing the gap
  std::size_t outside = 0, down = 0;
  for (std::size_t i = 0; i < r.triangles.size(); ++i) {
    const Triangle& t = r.triangles[i];
    const Eigen::Vector3d normal = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    if (!(normal.z() > 0.0)) ++down;
    if (i < r.shell_triangles) continue;
    for (const std::int32_t k : t)
      if (m.vertices[k].x() < 1.0 - 1e-9 || m.vertices[k].x() > 1.021 + 1e-9) {
        ++outside;
        break;
      }
  }
  EXPECT_EQ(outside, 0u) << "fill triangles reaching beyond the gap, of " << r.strip_triangles + r.gap_triangles;
  EXPECT_EQ(down, 0u) << "triangles facing -z, of " << r.triangles.size();
}

TEST(StitchShells, ThreeFlatSectorsMeetingAtACentreGiveOneDisk) {
  const Model m = threeFlatSectors(0.02);
  const StitchResult r = stitch(m);
  expectShellTrianglesKept(m, r);
  expectCountsMatch(r);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(mesh::edgeStatistics(r.triangles).inconsistent_edges, 0u);
  // One boundary: the outer rim (too long to be a gap), a disk.
  const auto loops = boundaryLoops(r.triangles);
  EXPECT_EQ(loops.size(), 1u);
  EXPECT_EQ(eulerCharacteristic(r.triangles), 1);
  // Flat and open: the shells' orientation (counter-clockwise seen from +z) is kept everywhere.
  EXPECT_EQ(r.flipped_triangles, 0u);
  for (const auto& t : r.triangles) {
    const Eigen::Vector3d normal = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    EXPECT_GT(normal.z(), 0.0);
  }
}

TEST(StitchShells, GapsLongerThanMaxHoleEdgesStayOpen) {
  // The six pieces of the sphere with max_hole_edges = 2: no gap is that short, so nothing is
  // closed by ear clipping and the corners where three pieces meet stay open.
  const Model m = sixCubeFacePieces(1500, 3);
  StitchOptions options;
  options.max_hole_edges = 2;
  const StitchResult open = stitch(m, options);
  expectShellTrianglesKept(m, open);
  expectCountsMatch(open);
  EXPECT_EQ(open.gap_triangles, 0u);
  EXPECT_EQ(open.non_manifold_edges, 0u);
  EXPECT_GT(open.boundary_edges, 0u);
  const StitchResult closed = stitch(m);
  EXPECT_GT(closed.gap_triangles, 0u);
  EXPECT_LT(closed.boundary_edges, open.boundary_edges);
}

TEST(StitchShells, OneShellComesBackOriented) {
  Model m;
  addShell(m, sphereCap(+1.0, 0.02, 30, 0.0, 80, 0.2, 4), Eigen::Vector3d::UnitZ());
  const StitchResult r = stitch(m);
  expectShellTrianglesKept(m, r);
  EXPECT_EQ(r.strip_triangles + r.gap_triangles, 0u);
  EXPECT_EQ(r.boundary_edges, 30u);
  EXPECT_EQ(r.flipped_triangles, 0u);
  EXPECT_EQ(r.components, 1u);
}

TEST(StitchShells, RejectsIndicesOutOfRangeAndSharedVertices) {
  const Vertices v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  auto none = [](std::int32_t, std::int32_t) { return std::int32_t{-1}; };
  EXPECT_THROW(stitchShells(v, {{{0, 1, 6}}}, none), std::invalid_argument);
  EXPECT_THROW(stitchShells(v, {{{0, -1, 2}}}, none), std::invalid_argument);
  EXPECT_THROW(stitchShells(v, {{{0, 1, 2}}, {{1, 4, 3}}}, none), std::invalid_argument);  // vertex 1 in both
  EXPECT_NO_THROW(stitchShells(v, {{{0, 1, 2}}, {{3, 4, 5}}}, none));
  EXPECT_NO_THROW(stitchShells(v, {}, none));
}

TEST(StitchShells, BruteForceNearestFindsTheClosestBoundaryVertexOfAnotherShell) {
  const Model m = twoHemispheres();
  const auto nearest = bruteForceNearest(m.vertices, m.shells);
  const auto upper_rim = boundaryLoops(m.shells[0]).at(0);
  const auto lower_rim = boundaryLoops(m.shells[1]).at(0);
  const std::set<std::int32_t> lower(lower_rim.begin(), lower_rim.end());
  for (const std::int32_t u : upper_rim) {
    const std::int32_t w = nearest(u, 0);
    ASSERT_EQ(lower.count(w), 1u);
    for (const std::int32_t x : lower_rim)
      EXPECT_LE((m.vertices[w] - m.vertices[u]).squaredNorm(), (m.vertices[x] - m.vertices[u]).squaredNorm());
  }
  // With one shell there is no other shell.
  Model one;
  addShell(one, sphereCap(+1.0, 0.02, 10, 0.0, 10, 0.2, 4), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(bruteForceNearest(one.vertices, one.shells)(one.shells[0][0][0], 0), -1);
}

}  // namespace
}  // namespace olsa::stitching

// Found by fuzz_stitching: with small caps two boundary loops touch at a vertex, and a strip
// between them made a triangle with that vertex twice; another input had an open chain of boundary
// edges (not a loop) filled, giving an edge a third triangle. Fill triangles never repeat a vertex,
// and no edge gets a third triangle, on those inputs and on a sweep of small random cap layouts.
TEST(StitchShells, LoopsSharingAVertexGiveNoTriangleWithARepeatedVertex) {
  auto check = [](std::uint64_t seed, int caps, int per_cap, double noise) {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::vector<olsa::stitching::Triangle>> shells;
    olsa::test::randomSphereCaps(seed, caps, per_cap, noise, vertices, shells);
    if (shells.size() < 2) return;
    const auto result = olsa::stitching::stitchShells(vertices, shells, olsa::stitching::bruteForceNearest(vertices, shells));
    for (const auto& t : result.triangles)
      EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) << "seed " << seed;
    EXPECT_EQ(olsa::mesh::edgeStatistics(result.triangles).non_manifold_edges, 0u) << "seed " << seed;
  };
  check(0x00710000ff000002ULL, 5, 8, 0.006);  // the fuzzer's input
  check(0x0300000310030003ULL, 4, 11, 0.0);     // and another: an open chain of boundary edges was filled
  for (std::uint64_t seed = 1; seed <= 40; ++seed) check(seed, 2 + static_cast<int>(seed % 7), 8 + static_cast<int>(seed % 13), 0.004);
}

TEST(StitchShells, NeverClosesALoneTriangleWithItsOwnTwin) {
  using olsa::stitching::Triangle;
  // A shell of one triangle far from a flat square: its loop of three edges is a "notch" the gap
  // closing would fill, and the only triangle that fills it is its own twin turned round, a
  // pillow of no volume. No fill triangle may repeat an existing triangle's corners.
  std::vector<Eigen::Vector3d> vertices = {{10, 0, 0}, {11, 0, 0}, {10, 1, 0}};
  std::vector<std::vector<Triangle>> shells = {{{0, 1, 2}}, {}};
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) vertices.emplace_back(0.25 * i, 0.25 * j, 0.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const std::int32_t a = 3 + i + 5 * j;
      shells[1].push_back({a, a + 1, a + 6});
      shells[1].push_back({a, a + 6, a + 5});
    }
  const auto result = olsa::stitching::stitchShells(vertices, shells, olsa::stitching::bruteForceNearest(vertices, shells));
  std::set<Triangle> corners;
  for (Triangle t : result.triangles) {
    std::sort(t.begin(), t.end());
    EXPECT_TRUE(corners.insert(t).second) << "two triangles on corners " << t[0] << " " << t[1] << " " << t[2];
  }
  EXPECT_EQ(result.triangles.size(), 33u);  // the shells' own triangles, nothing to fill
}

namespace olsa::stitching {
namespace {

/// A bipyramid over the regular `sides`-gon of radius 1 around (0, 0, z): apex `low` below it,
/// `high` above, outward.
void addBipyramid(std::vector<Eigen::Vector3d>& v, std::vector<Triangle>& t, double z, std::int32_t low, std::int32_t high,
                  int sides = 3) {
  const auto a = static_cast<std::int32_t>(v.size());
  for (int k = 0; k < sides; ++k) v.emplace_back(std::cos(6.283185307 * k / sides), std::sin(6.283185307 * k / sides), z);
  for (int k = 0; k < sides; ++k) {
    const std::int32_t p = a + k, q = a + (k + 1) % sides;
    t.push_back({p, q, high});
    t.push_back({q, p, low});
  }
}

/// Two closed bipyramids of `upper` and `lower` sides touching at one apex (vertex 0), stitched
/// as one shell: vertex 0 has a fan of `upper` and one of `lower` triangles.
struct TouchingBipyramids {
  std::vector<Eigen::Vector3d> v{{0, 0, 0}, {0, 0, 2}, {0, 0, -2}};
  StitchResult r;
  TouchingBipyramids(int upper, int lower) {
    std::vector<Triangle> shell;
    addBipyramid(v, shell, 1.0, 0, 1, upper);
    addBipyramid(v, shell, -1.0, 2, 0, lower);
    r = stitchShells(v, {shell}, [](std::int32_t, std::int32_t) { return std::int32_t{-1}; });
  }
};

TEST(StitchShells, APinchedClosedFanBecomesALidOverItsRimAndEveryVertexStaysInUse) {
  for (const int sides : {3, 5, 8, 12}) {
    const TouchingBipyramids touching(sides, sides);
    const std::vector<Eigen::Vector3d>& v = touching.v;
    const StitchResult& r = touching.r;
    EXPECT_EQ(r.flattened_tents, 1u) << sides;
    EXPECT_EQ(r.non_manifold_vertices, 0u) << sides;
    EXPECT_EQ(r.boundary_edges, 0u) << sides;
    EXPECT_EQ(r.non_manifold_edges, 0u) << sides;
    EXPECT_EQ(r.orientation_conflicts, 0u) << sides;
    // One fan of `sides` goes, a lid of sides - 2 triangles over its rim comes.
    EXPECT_EQ(r.triangles.size(), static_cast<std::size_t>(4 * sides - sides + (sides - 2))) << sides;
    EXPECT_EQ(r.shell_triangles + r.strip_triangles + r.gap_triangles, r.triangles.size()) << sides;
    std::set<std::int32_t> used;
    for (const Triangle& t : r.triangles) used.insert(t.begin(), t.end());
    EXPECT_EQ(used.size(), v.size()) << "the apex keeps its other fan, " << sides;
    // Both closed pieces stay outward: positive signed volume about the origin.
    double volume = 0.0;
    for (const Triangle& t : r.triangles) volume += v[t[0]].dot(v[t[1]].cross(v[t[2]]));
    EXPECT_GT(volume, 0.0) << sides;
  }
}

TEST(StitchShells, ATentWhoseRimTriangleExistsIsLeftAlone) {
  // A closed tetrahedron touching a bipyramid at its apex: flattening it would repeat its base.
  std::vector<Eigen::Vector3d> v{{0, 0, 0}, {0, 0, -2}};
  std::vector<Triangle> shell;
  addBipyramid(v, shell, -1.0, 1, 0);
  const auto a = static_cast<std::int32_t>(v.size());
  for (int k = 0; k < 3; ++k) v.emplace_back(std::cos(2.0943951 * k), std::sin(2.0943951 * k), 1.0);
  for (int k = 0; k < 3; ++k) shell.push_back({a + (k + 1) % 3, a + k, 0});  // the tent, apex below
  shell.push_back({a, a + 1, a + 2});                                         // its base, facing up
  auto none = [](std::int32_t, std::int32_t) { return std::int32_t{-1}; };
  const StitchResult r = stitchShells(v, {shell}, none);
  EXPECT_EQ(r.flattened_tents, 1u) << "the bipyramid's tent goes instead";
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.triangles.size(), 10u - 3u + 1u);
}

TEST(StitchShells, ThreeFansAtOneVertexLeaveOneAfterTwoRounds) {
  // Three closed bipyramids (4, 6 and 8 sides) sharing one apex, far apart otherwise.
  std::vector<Eigen::Vector3d> v{{0, 0, 0}, {0, 0, 2}, {0, 0, -2}, {0, 0, 0}};
  std::vector<Triangle> shell;
  addBipyramid(v, shell, 1.0, 0, 1, 4);
  addBipyramid(v, shell, -1.0, 2, 0, 6);
  // The third lies beside the first two, its low apex at vertex 0 as well.
  const auto first = static_cast<std::int32_t>(v.size());
  addBipyramid(v, shell, 0.0, 0, 3, 8);
  for (std::size_t i = static_cast<std::size_t>(first); i < v.size(); ++i) v[i] += Eigen::Vector3d(3.0, 0.0, 0.0);
  v[3] = {3.0, 0.0, 1.0};
  auto none = [](std::int32_t, std::int32_t) { return std::int32_t{-1}; };
  const StitchResult r = stitchShells(v, {shell}, none);
  EXPECT_EQ(r.flattened_tents, 2u) << "the fans of 4 and 6 become lids, the one of 8 keeps the apex";
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.triangles.size(), 36u - 4u + 2u - 6u + 4u);
  std::set<std::int32_t> used;
  for (const Triangle& t : r.triangles) used.insert(t.begin(), t.end());
  EXPECT_EQ(used.size(), v.size());
}

TEST(StitchShells, AClosedFanOfThreeBesideALoneTriangleIsFlattened) {
  // A closed bipyramid whose top apex (vertex 0) is also a corner of one far triangle of its own.
  std::vector<Eigen::Vector3d> v{{0, 0, 2}, {0, 0, -2}, {5, 0, 2}, {5, 1, 2}};
  std::vector<Triangle> shell;
  addBipyramid(v, shell, 0.0, 1, 0);
  shell.push_back({0, 2, 3});
  auto none = [](std::int32_t, std::int32_t) { return std::int32_t{-1}; };
  const StitchResult r = stitchShells(v, {shell}, none);
  EXPECT_EQ(r.flattened_tents, 1u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  std::set<std::int32_t> used;
  for (const Triangle& t : r.triangles) used.insert(t.begin(), t.end());
  EXPECT_EQ(used.size(), v.size()) << "the apex keeps its lone triangle";
}

TEST(StitchShells, AFanLargerThanTwelveTrianglesStaysPinched) {
  const StitchResult r = TouchingBipyramids(13, 14).r;
  EXPECT_EQ(r.flattened_tents, 0u);
  EXPECT_EQ(r.non_manifold_vertices, 1u);
}

}  // namespace
}  // namespace olsa::stitching
