#pragma once
// Random sphere caps for stitching tests and the stitching fuzzer: random points on the unit
// sphere (radius perturbed by `noise`) go to the cap of their nearest of `caps` random
// directions; each cap is Delaunay-triangulated over its projection, counter-clockwise seen from
// its direction. Caps with fewer than 3 usable sites, or duplicates, are left out.
#include <olsa/stitching/stitching.h>
#include <olsa/triangulation/triangulation.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace olsa::test {

inline void randomSphereCaps(std::uint64_t seed, int caps, int per_cap, double noise, std::vector<Eigen::Vector3d>& vertices,
                             std::vector<std::vector<stitching::Triangle>>& shells) {
  vertices.clear();
  shells.clear();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto unit = [&] {
    Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
    return Eigen::Vector3d(p.normalized());
  };
  std::vector<Eigen::Vector3d> directions;
  for (int c = 0; c < caps; ++c) directions.push_back(unit());
  std::vector<std::vector<Eigen::Vector3d>> members(static_cast<std::size_t>(caps));
  for (int i = 0; i < caps * per_cap; ++i) {
    const Eigen::Vector3d p = unit() * (1.0 + noise * gauss(rng));
    std::size_t best = 0;
    for (std::size_t c = 1; c < directions.size(); ++c)
      if (p.dot(directions[c]) > p.dot(directions[best])) best = c;
    members[best].push_back(p);
  }
  for (std::size_t c = 0; c < members.size(); ++c) {
    const Eigen::Vector3d n = directions[c];
    const Eigen::Vector3d helper = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = n.cross(helper).normalized(), w = n.cross(u);
    std::vector<geometry::Point2> sites;
    for (const auto& p : members[c]) sites.push_back({p.dot(u), p.dot(w)});
    triangulation::Triangulation tri;
    triangulation::BuildReport report;
    try {
      tri = triangulation::Triangulation::build(sites, &report);
    } catch (const std::invalid_argument&) {
      continue;  // fewer than 3 distinct or collinear sites: no shell
    }
    if (report.duplicate_sites != 0) continue;  // vertex i is site i only without duplicates
    const auto base = static_cast<std::int32_t>(vertices.size());
    vertices.insert(vertices.end(), members[c].begin(), members[c].end());
    std::vector<stitching::Triangle> shell;
    for (std::int32_t t = 0; t < tri.triangleSlots(); ++t) {
      if (!tri.triangleAlive(t)) continue;
      shell.push_back({base + tri.origin(3 * t), base + tri.origin(3 * t + 1), base + tri.origin(3 * t + 2)});
    }
    shells.push_back(std::move(shell));
  }
}

}  // namespace olsa::test
