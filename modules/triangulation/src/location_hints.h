#pragma once
// Jump-and-walk hints: a coarse grid over the domain remembering, per cell, a triangle recently
// seen there. A walk from the cell's hint is short whatever the size of the triangulation, so a
// global move to a random site costs O(1) location instead of O(sqrt(triangles)).
// Hints may go stale (the slot was reused elsewhere); that only lengthens a walk.

#include <olsa/triangulation/triangulation.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace olsa::triangulation {

class LocationHints {
 public:
  LocationHints() = default;
  /// A grid of about `cells` cells over the bounding box of the triangulation's corners.
  LocationHints(const Triangulation& tri, std::int32_t cells) {
    const auto& corners = tri.corners();
    if (corners.empty()) return;
    Point2 lo = tri.site(corners[0]), hi = lo;
    for (const std::int32_t c : corners) {
      const Point2 p = tri.site(c);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    const double w = hi.x - lo.x, h = hi.y - lo.y;
    const double aspect = w > 0.0 && h > 0.0 ? w / h : 1.0;
    nx_ = std::max<std::int32_t>(1, static_cast<std::int32_t>(std::sqrt(cells * aspect)));
    ny_ = std::max<std::int32_t>(1, cells / nx_);
    origin_ = lo;
    sx_ = w > 0.0 ? nx_ / w : 0.0;
    sy_ = h > 0.0 ? ny_ / h : 0.0;
    hint_.assign(static_cast<std::size_t>(nx_) * ny_, kNone);
    // Seed every cell with the owner of its centre.
    std::int32_t t = kNone;
    for (std::int32_t j = 0; j < ny_; ++j)
      for (std::int32_t i = 0; i < nx_; ++i) {
        const Point2 c{lo.x + (i + 0.5) / std::max(sx_, 1e-300), lo.y + (j + 0.5) / std::max(sy_, 1e-300)};
        const std::int32_t owner = tri.locateOwner(c, t);
        if (owner != kNone) t = owner;
        hint_[static_cast<std::size_t>(j) * nx_ + i] = t;
      }
  }
  /// A triangle slot near p (kNone without a grid).
  std::int32_t hint(const Point2& p) const { return hint_.empty() ? kNone : hint_[cell(p)]; }
  /// Remembers that triangle t lies at p.
  void remember(const Point2& p, std::int32_t t) {
    if (!hint_.empty()) hint_[cell(p)] = t;
  }

 private:
  std::size_t cell(const Point2& p) const {
    const auto i = std::clamp<std::int32_t>(static_cast<std::int32_t>((p.x - origin_.x) * sx_), 0, nx_ - 1);
    const auto j = std::clamp<std::int32_t>(static_cast<std::int32_t>((p.y - origin_.y) * sy_), 0, ny_ - 1);
    return static_cast<std::size_t>(j) * nx_ + i;
  }
  std::vector<std::int32_t> hint_;
  std::int32_t nx_ = 0, ny_ = 0;
  Point2 origin_;
  double sx_ = 0.0, sy_ = 0.0;
};

}  // namespace olsa::triangulation
