#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/height_field_check.h>
#include <olsa/segmentation/normals.h>
#include <olsa/geometry/principal_axes.h>
#include <olsa/triangulation/triangulation.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace olsa::segmentation {

namespace {

/// Any unit vector orthogonal to n, deterministic.
Eigen::Vector3d orthogonal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a = std::abs(n.x()) <= std::abs(n.y()) && std::abs(n.x()) <= std::abs(n.z()) ? Eigen::Vector3d::UnitX()
                            : std::abs(n.y()) <= std::abs(n.z())                                   ? Eigen::Vector3d::UnitY()
                                                                                                    : Eigen::Vector3d::UnitZ();
  return n.cross(a).normalized();
}

Eigen::Vector3d centroidOf(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const std::size_t i : indices) c += points[i];
  return indices.empty() ? c : c / static_cast<double>(indices.size());
}


geometry::SubDomain project(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices,
                             std::size_t count, const Eigen::Vector3d& n, const Eigen::Vector3d& origin) {
  const Eigen::Vector3d u = orthogonal(n), v = n.cross(u);
  geometry::SubDomain d;
  d.sites.reserve(count);
  d.heights.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d p = points[indices[k]] - origin;
    d.sites.push_back({p.dot(u), p.dot(v)});
    d.heights.push_back(p.dot(n));
  }
  return d;
}

bool passes(const geometry::SubDomain& d, const AutoCutOptions& options) {
  return checkHeightField(d, options.spread_cells).isHeightField(options.max_folded_share);
}

/// The share of a cap's points whose sites lie outside the convex hull of its rim (the points
/// within two spacings above its lowest height, i.e. along the cut). A cap that overhangs its
/// plane, or bulges out beyond its cut, has points there; its shell's hull would then not end
/// at the cut but at the bulge, with steep skirts down to the cut. 1 for a degenerate rim.
double overhangShare(const geometry::SubDomain& d) {
  const std::size_t n = d.sites.size();
  if (n < 3) return 1.0;
  const geometry::SubDomainBounds box = geometry::boundsOf(d);
  const double lo_h = box.lo_h;
  const double spacing = std::sqrt(box.area() / static_cast<double>(n));
  std::vector<geometry::Point2> rim;
  for (std::size_t i = 0; i < n; ++i)
    if (d.heights[i] <= lo_h + 2.0 * spacing) rim.push_back(d.sites[i]);
  const std::vector<std::int32_t> hull = triangulation::strictConvexHull(rim);
  if (hull.size() < 3) return 1.0;
  std::vector<geometry::Point2> h;  // counter-clockwise (strictConvexHull's order)
  for (const std::int32_t i : hull) h.push_back(rim[static_cast<std::size_t>(i)]);
  // Point in convex polygon: the wedge at h[0] by bisection, then the edge across it.
  auto inside = [&](const geometry::Point2& p) {
    const std::size_t m = h.size();
    if (geometry::orient2d(h[0], h[1], p) < 0 || geometry::orient2d(h[0], h[m - 1], p) > 0) return false;
    std::size_t lo = 1, hi = m - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (geometry::orient2d(h[0], h[mid], p) >= 0 ? lo : hi) = mid;
    }
    return geometry::orient2d(h[lo], h[hi], p) >= 0;
  };
  std::size_t outside = 0;
  for (const auto& p : d.sites) outside += inside(p) ? 0 : 1;
  return static_cast<double>(outside) / static_cast<double>(n);
}

}  // namespace

bool isHeightFieldAlong(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices,
                        const Eigen::Vector3d& normal, const AutoCutOptions& options) {
  if (indices.size() < 3) return false;
  return foldedShareAlong(points, indices, normal, options.spread_cells) <= options.max_folded_share;
}

double foldedShareAlong(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices,
                        const Eigen::Vector3d& normal, double spread_cells) {
  if (indices.size() < 3) return 1.0;
  const Eigen::Vector3d n = normal.squaredNorm() > 0 ? normal.normalized() : Eigen::Vector3d(geometry::principalFrame(points, indices).col(2));
  return checkHeightField(project(points, indices, indices.size(), n, centroidOf(points, indices)), spread_cells).foldedShare();
}

namespace {

// The search for the largest height-field cap along one direction, with its scratch buffers.
struct CapSearch {
  const std::vector<Eigen::Vector3d>& points;
  const std::vector<Eigen::Vector3d>& normals;
  const AutoCutOptions& options;
  double min_cos = 0.0;  // the current normal-angle limit
  std::vector<std::size_t> order, steep_prefix;
  std::vector<double> level;

  CapSearch(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& nrm, const AutoCutOptions& o)
      : points(p), normals(nrm), options(o), level(p.size(), 0.0) {}

  bool steep(std::size_t p, const Eigen::Vector3d& n) const {
    return normals[p].squaredNorm() > 0.0 && std::abs(normals[p].dot(n)) < min_cos;
  }
  bool facesAlong(const std::vector<std::size_t>& indices, const Eigen::Vector3d& n) const {
    std::size_t bad = 0;
    for (const std::size_t p : indices) bad += steep(p, n) ? 1 : 0;
    return static_cast<double>(bad) <= options.max_steep_share * static_cast<double>(indices.size());
  }

  // The number of points of the largest cap of `rest` along n that passes (a cap is a prefix of
  // `order`, the points by decreasing height along n), never splitting points of equal height.
  std::size_t largestCap(const std::vector<std::size_t>& rest, const Eigen::Vector3d& n, const Eigen::Vector3d& origin) {
    // Points by decreasing height along n.
    order = rest;
    for (const std::size_t p : rest) level[p] = (points[p] - origin).dot(n);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return level[a] > level[b] || (level[a] == level[b] && a < b);
    });
    // Bisection on the number of points; the steep points' prefix counts reject a cap before its
    // fold check.
    steep_prefix.assign(order.size() + 1, 0);
    for (std::size_t q = 0; q < order.size(); ++q) steep_prefix[q + 1] = steep_prefix[q] + (steep(order[q], n) ? 1 : 0);
    auto capPasses = [&](std::size_t count) {
      if (count < 3) return false;
      if (static_cast<double>(steep_prefix[count]) > options.max_steep_share * static_cast<double>(count)) return false;
      const geometry::SubDomain cap = project(points, order, count, n, origin);
      return passes(cap, options) && (options.max_overhang_share >= 1.0 || overhangShare(cap) <= options.max_overhang_share);
    };
    std::size_t lo = 0, hi = order.size();
    if (capPasses(hi)) {
      lo = hi;
    } else {
      for (int step = 0; step < options.bisection_steps && hi - lo > 1; ++step) {
        const std::size_t mid = lo + (hi - lo) / 2;
        (capPasses(mid) ? lo : hi) = mid;
      }
    }
    // Never split points of equal height: move the cap's end to a gap in the levels.
    while (lo > 0 && lo < order.size() && level[order[lo - 1]] == level[order[lo]]) --lo;
    return lo;
  }

  // The offset of the plane along n between the cap of `count` >= 1 points (the last largestCap())
  // and the next point.
  double capOffset(std::size_t count, const Eigen::Vector3d& n, const Eigen::Vector3d& origin) const {
    const double below = count < order.size() ? level[order[count]] : level[order[count - 1]] - 1.0;
    return -(0.5 * (level[order[count - 1]] + below) + n.dot(origin));
  }
};

}  // namespace

AutoCutResult chooseCuts(const std::vector<Eigen::Vector3d>& points, const AutoCutOptions& options) {
  AutoCutResult result;
  const std::vector<Eigen::Vector3d> normals = options.max_normal_angle < 90.0 ? estimateNormals(points, options.normal_neighbours)
                                                                                : std::vector<Eigen::Vector3d>(points.size(), Eigen::Vector3d::Zero());
  // Relaxation: the normal-angle limit first, then wider ones, the fold check alone last.
  std::vector<double> angles = {options.max_normal_angle};
  for (const double a : {75.0, 90.0})
    if (a > angles.back()) angles.push_back(a);
  std::vector<std::size_t> rest(points.size());
  std::iota(rest.begin(), rest.end(), std::size_t{0});
  // A single scan's limit first: a height field as a whole needs no cut.
  {
    AutoCutOptions scan = options;
    scan.max_folded_share = options.scan_folded_share;
    if (rest.size() < 3 || isHeightFieldAlong(points, rest, Eigen::Vector3d::Zero(), scan)) {
      result.complete = true;
      return result;
    }
  }
  CapSearch search(points, normals, options);
  const std::size_t stragglers = std::max<std::size_t>(options.min_points, points.size() / 200);
  while (true) {
    if (rest.size() < 3) {
      result.complete = true;
      return result;
    }
    if (static_cast<int>(result.cuts.size()) >= options.max_cuts) {
      result.message = "no height-field decomposition within " + std::to_string(options.max_cuts) + " cuts (" +
                       std::to_string(rest.size()) + " points left)";
      return result;
    }
    const Eigen::Matrix3d axes = geometry::principalFrame(points, rest);
    const Eigen::Vector3d origin = centroidOf(points, rest);
    std::size_t best_count = 0;
    Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();
    double best_offset = 0.0;
    for (const double angle : angles) {
      search.min_cos = angle >= 90.0 ? 0.0 : std::cos(angle * 3.14159265358979323846 / 180.0);
      // What is left may be a sub-domain as it is.
      if (isHeightFieldAlong(points, rest, Eigen::Vector3d::Zero(), options) && search.facesAlong(rest, axes.col(2))) {
        result.complete = true;
        return result;
      }
      // The 26 directions of the principal frame's cube: the largest cap wins.
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          for (int k = -1; k <= 1; ++k) {
            if (i == 0 && j == 0 && k == 0) continue;
            const Eigen::Vector3d n = (axes * Eigen::Vector3d(i, j, k)).normalized();
            const std::size_t count = search.largestCap(rest, n, origin);
            if (count <= best_count) continue;
            best_count = count;
            best_n = n;
            best_offset = search.capOffset(count, n, origin);
          }
      if (best_count >= options.min_points) break;
    }
    if (best_count < options.min_points) {
      if (rest.size() <= stragglers && !result.cuts.empty()) {
        // A few stragglers (between caps, or noise) that no cap takes: the last sub-domain.
        result.complete = true;
        return result;
      }
      result.message = "no cap of at least " + std::to_string(options.min_points) +
                       " points is a height field (" + std::to_string(rest.size()) + " points left)";
      return result;
    }
    HalfSpace cut;
    cut.normal = best_n;
    cut.offset = best_offset;
    result.cuts.push_back(cut);
    std::vector<std::size_t> remaining;
    for (const std::size_t p : rest)
      if (!cut.contains(points[p])) remaining.push_back(p);
    rest.swap(remaining);
  }
}

}  // namespace olsa::segmentation
