#include <olsa/segmentation/height_field_check.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace olsa::segmentation {

HeightFieldCheck checkHeightField(const geometry::SubDomain& domain, double spread_cells) {
  HeightFieldCheck check;
  const std::size_t n = domain.sites.size();
  if (n < 2) return check;
  double lo_s = domain.sites[0].x, hi_s = lo_s, lo_t = domain.sites[0].y, hi_t = lo_t;
  for (const auto& p : domain.sites) {
    lo_s = std::min(lo_s, p.x);
    hi_s = std::max(hi_s, p.x);
    lo_t = std::min(lo_t, p.y);
    hi_t = std::max(hi_t, p.y);
  }
  const double area = std::max((hi_s - lo_s) * (hi_t - lo_t), 1e-300);
  check.spacing = std::sqrt(area / static_cast<double>(n));
  const double cell = 2.0 * check.spacing;
  // Heights range per cell.
  struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    std::size_t count = 0;
  };
  auto key = [&](const geometry::Point2& p) {
    const auto i = static_cast<std::int64_t>(std::floor((p.x - lo_s) / cell));
    const auto j = static_cast<std::int64_t>(std::floor((p.y - lo_t) / cell));
    return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint64_t>(j & 0xFFFFFFFF);
  };
  std::unordered_map<std::uint64_t, Range> cells;
  cells.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Range& r = cells[key(domain.sites[i])];
    r.lo = std::min(r.lo, domain.heights[i]);
    r.hi = std::max(r.hi, domain.heights[i]);
    ++r.count;
  }
  check.occupied_cells = cells.size();
  const double limit = spread_cells * cell;
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Range& r = cells[key(domain.sites[i])];
    if (r.hi - r.lo <= limit) continue;
    ++check.folded_points;
    const auto& p = domain.sites[i];
    if (!any) {
      check.min_s = check.max_s = p.x;
      check.min_t = check.max_t = p.y;
      any = true;
    }
    check.min_s = std::min(check.min_s, p.x);
    check.max_s = std::max(check.max_s, p.x);
    check.min_t = std::min(check.min_t, p.y);
    check.max_t = std::max(check.max_t, p.y);
  }
  for (const auto& [k, r] : cells)
    if (r.hi - r.lo > limit) ++check.folded_cells;
  return check;
}

}  // namespace olsa::segmentation
