#pragma once
// Sites that are collinear up to rounding: a line in 3D (or a wall seen edge-on) projects onto
// sites that exact predicates find non-collinear only because the projection rounded them. Their
// hull is a sliver: every triangle over it is degenerate and least squares has no solution.
#include <olsa/geometry/predicates.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace olsa::annealing::detail {

/// Whether the hull (counter-clockwise corner indices into `sites`) is thinner than 1e-10 of its
/// extent: area at most 1e-10 * (bounding-box diagonal of the corners)^2.
inline bool isFlatHull(const std::vector<geometry::Point2>& sites, const std::vector<std::int32_t>& hull) {
  if (hull.size() < 3) return true;
  double area = 0.0, lo_x = sites[hull[0]].x, hi_x = lo_x, lo_y = sites[hull[0]].y, hi_y = lo_y;
  const geometry::Point2& o = sites[hull[0]];
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const geometry::Point2& a = sites[hull[k]];
    const geometry::Point2& b = sites[hull[(k + 1) % hull.size()]];
    area += 0.5 * ((a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x));
    lo_x = std::min(lo_x, a.x);
    hi_x = std::max(hi_x, a.x);
    lo_y = std::min(lo_y, a.y);
    hi_y = std::max(hi_y, a.y);
  }
  const double diagonal2 = (hi_x - lo_x) * (hi_x - lo_x) + (hi_y - lo_y) * (hi_y - lo_y);
  return !(std::abs(area) > 1e-10 * diagonal2);
}

}  // namespace olsa::annealing::detail
