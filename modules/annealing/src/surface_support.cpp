#include "surface_support.h"

#include "data_islands.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace olsa::annealing {
namespace {

/// Occupied area of the sites on a square grid of cell `c` (cells holding a site, times c^2).
double occupiedArea(const SubDomain& d, double lo_s, double lo_t, double c) {
  std::vector<std::int64_t> keys;
  keys.reserve(d.sites.size());
  for (const auto& p : d.sites) {
    const auto i = static_cast<std::int64_t>(std::floor((p.x - lo_s) / c));
    const auto j = static_cast<std::int64_t>(std::floor((p.y - lo_t) / c));
    keys.push_back(i * (std::int64_t{1} << 31) + j);
  }
  std::sort(keys.begin(), keys.end());
  const auto cells = static_cast<double>(std::unique(keys.begin(), keys.end()) - keys.begin());
  return cells * c * c;
}

/// The sample lattice of share(): for n = 1..kMaxSamplesPerSide, the n x n sub-triangles'
/// centroids as fractions (u, v) along the triangle's two edges, n^2 of them from offset n.
constexpr int kMaxSamplesPerSide = 12;
struct SampleLattice {
  std::vector<std::pair<double, double>> uv;
  std::size_t offset[kMaxSamplesPerSide + 2] = {};
  SampleLattice() {
    for (int n = 1; n <= kMaxSamplesPerSide; ++n) {
      offset[n] = uv.size();
      for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j)
          for (int down = 0; down < (i + j + 1 < n ? 2 : 1); ++down)
            uv.emplace_back((i + (down ? 2.0 : 1.0) / 3.0) / n, (j + (down ? 2.0 : 1.0) / 3.0) / n);
    }
    offset[kMaxSamplesPerSide + 1] = uv.size();
  }
};
const SampleLattice& sampleLattice() {
  static const SampleLattice lattice;
  return lattice;
}

}  // namespace

SurfaceSupport::SurfaceSupport(const SubDomain& domain, double cell_spacings, double reach_spacings) {
  const auto n = domain.sites.size();
  if (n == 0) return;
  const geometry::SubDomainBounds box = geometry::boundsOf(domain);
  const double lo_s = box.lo_s, hi_s = box.hi_s, lo_t = box.lo_t, hi_t = box.hi_t, lo_h = box.lo_h;
  // Spacing: from the bounding box first, then twice from the area the points occupy.
  spacing_ = std::sqrt(box.area() / static_cast<double>(n));
  for (int round = 0; round < 2; ++round)
    spacing_ = std::sqrt(occupiedArea(domain, lo_s, lo_t, 1.5 * spacing_) / static_cast<double>(n));
  cell_ = cell_spacings * spacing_;
  // At most 2^24 cells: coarser cells for very sparse domains.
  auto cells = [&](double c) { return (std::floor((hi_s - lo_s) / c) + 5) * (std::floor((hi_t - lo_t) / c) + 5); };
  while (cells(cell_) > 16777216.0) cell_ *= 1.25;
  // A margin of two cells on every side: a point's cell and its neighbours always lie inside.
  s0_ = lo_s - 2.0 * cell_;
  t0_ = lo_t - 2.0 * cell_;
  h0_ = lo_h;
  ns_ = static_cast<std::int64_t>(std::floor((hi_s - lo_s) / cell_)) + 5;
  nt_ = static_cast<std::int64_t>(std::floor((hi_t - lo_t) / cell_)) + 5;
  const auto total = static_cast<std::size_t>(ns_ * nt_);

  // 1. Every point in its cell: (cell, height) pairs, sorted, and where each grid row's pairs begin.
  std::vector<std::pair<std::uint32_t, float>> entries(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = std::clamp<std::int64_t>(static_cast<std::int64_t>((domain.sites[i].x - s0_) / cell_), 1, ns_ - 2);
    const auto b = std::clamp<std::int64_t>(static_cast<std::int64_t>((domain.sites[i].y - t0_) / cell_), 1, nt_ - 2);
    entries[i] = {static_cast<std::uint32_t>(a * nt_ + b), static_cast<float>(domain.heights[i] - h0_)};
  }
  std::sort(entries.begin(), entries.end());
  std::vector<std::size_t> row_begin(static_cast<std::size_t>(ns_) + 1, 0);
  for (const auto& e : entries) ++row_begin[e.first / static_cast<std::uint32_t>(nt_) + 1];
  for (std::size_t x = 0; x < static_cast<std::size_t>(ns_); ++x) row_begin[x + 1] += row_begin[x];
  // 2. Per cell, the heights of its points and of the 8 cells around it, merged into ranges
  //    wherever two are less than two cells apart; the first inline, the others in ranges_.
  cells_.assign(total, Cell{});
  std::vector<char> marked(static_cast<std::size_t>(nt_), 0);
  std::vector<float> heights;
  for (std::int64_t x = 0; x < ns_; ++x) {
    const std::int64_t x_lo = std::max<std::int64_t>(0, x - 1), x_hi = std::min(ns_ - 1, x + 1);
    // The cells of row x with a point around them.
    for (std::int64_t r = x_lo; r <= x_hi; ++r)
      for (std::size_t k = row_begin[r]; k < row_begin[r + 1]; ++k) {
        const std::int64_t y = entries[k].first - r * nt_;
        for (std::int64_t dy = -1; dy <= 1; ++dy) marked[static_cast<std::size_t>(y + dy)] = 1;
      }
    for (std::int64_t y = 0; y < nt_; ++y) {
      if (!marked[static_cast<std::size_t>(y)]) continue;
      marked[static_cast<std::size_t>(y)] = 0;
      heights.clear();
      for (std::int64_t r = x_lo; r <= x_hi; ++r) {
        const auto first = static_cast<std::uint32_t>(r * nt_ + std::max<std::int64_t>(0, y - 1));
        const auto last = static_cast<std::uint32_t>(r * nt_ + std::min(nt_ - 1, y + 1));
        auto it = std::lower_bound(entries.begin() + static_cast<std::ptrdiff_t>(row_begin[r]),
                                   entries.begin() + static_cast<std::ptrdiff_t>(row_begin[r + 1]),
                                   std::pair<std::uint32_t, float>{first, -HUGE_VALF});
        for (; it != entries.end() && it->first <= last; ++it) heights.push_back(it->second);
      }
      std::sort(heights.begin(), heights.end());
      addRanges(cells_[static_cast<std::size_t>(x * nt_ + y)], heights);
    }
  }
  // 3. The far islands' mass per cell.
  island_ = islandMass(entries, CellGrid{ns_, nt_, cell_}, reach_spacings * spacing_);
}

void SurfaceSupport::addRanges(Cell& c, const std::vector<float>& sorted_heights) {
  const auto gap = static_cast<float>(2.0 * cell_);
  c.more = c.end = static_cast<std::uint32_t>(ranges_.size());
  bool first = true;
  auto close = [&](float lo, float hi) {
    if (first) c.first = {lo, hi};
    else ranges_.push_back({lo, hi});
    first = false;
  };
  float lo = sorted_heights.front(), hi = lo;
  for (std::size_t k = 1; k < sorted_heights.size(); ++k) {
    if (sorted_heights[k] - hi > gap) {
      close(lo, hi);
      lo = sorted_heights[k];
    }
    hi = sorted_heights[k];
  }
  close(lo, hi);
  c.end = static_cast<std::uint32_t>(ranges_.size());
}

std::int64_t SurfaceSupport::cellAt(double fa, double fb) const {
  if (!(fa >= 0.0 && fb >= 0.0)) return -1;
  const auto a = static_cast<std::int64_t>(fa), b = static_cast<std::int64_t>(fb);
  if (a >= ns_ || b >= nt_) return -1;
  return a * nt_ + b;
}

double SurfaceSupport::distance(std::int64_t cell_index, double q) const {
  if (cell_index < 0) return HUGE_VAL;
  const Cell& cell = cells_[static_cast<std::size_t>(cell_index)];
  auto from = [&](const Range& r) { return q < r.lo ? r.lo - q : (q > r.hi ? q - r.hi : 0.0); };
  double best = cell.first.lo <= cell.first.hi ? from(cell.first) : HUGE_VAL;
  for (std::uint32_t k = cell.more; k < cell.end; ++k) best = std::min(best, from(ranges_[k]));
  return best;
}

SurfaceSupport::Coverage SurfaceSupport::coverage(const geometry::Point2& a, double ha, const geometry::Point2& b,
                                                  double hb, const geometry::Point2& c, double hc,
                                                  double reach_spacings, double chord_share, double far_cap,
                                                  bool island, double island_below) const {
  Coverage result;
  if (cells_.empty()) return result;
  auto len = [](double ds, double dt, double dh) { return std::sqrt(ds * ds + dt * dt + dh * dh); };
  const double longest = std::max({len(b.x - a.x, b.y - a.y, hb - ha), len(c.x - b.x, c.y - b.y, hc - hb),
                                   len(a.x - c.x, a.y - c.y, ha - hc)});
  // The chord term grows with the triangle's size, not its length: a long sliver over a gap gains
  // no reach.
  const double ux = b.x - a.x, uy = b.y - a.y, uz = hb - ha, vx = c.x - a.x, vy = c.y - a.y, vz = hc - ha;
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  const double size = std::sqrt(std::sqrt(cx * cx + cy * cy + cz * cz));  // sqrt(2 * area)
  const double reach = reach_spacings * spacing_ + chord_share * size;
  // n x n sub-triangles, each sampled at its centroid: n^2 samples spread evenly over the surface,
  // interpolated in grid coordinates.
  const int n = std::clamp(static_cast<int>(std::ceil(longest / (2.0 * cell_))), 1, kMaxSamplesPerSide);
  const double as = (a.x - s0_) / cell_, at = (a.y - t0_) / cell_, aq = ha - h0_;
  const double bs = (b.x - s0_) / cell_ - as, bt = (b.y - t0_) / cell_ - at, bq = hb - h0_ - aq;
  const double cs = (c.x - s0_) / cell_ - as, ct = (c.y - t0_) / cell_ - at, cq = hc - h0_ - aq;
  // The samples' cells first, each asked of the memory system at once (a large cloud's grid is far
  // from the cache, and a triangle's samples lie in different rows), then tested: one flat loop
  // each (a loop nest of varying short lengths mispredicts its exits).
  const SampleLattice& lattice = sampleLattice();
  const std::size_t first = lattice.offset[n], count = lattice.offset[n + 1] - first;
  std::int64_t cell[kMaxSamplesPerSide * kMaxSamplesPerSide];
  double height[kMaxSamplesPerSide * kMaxSamplesPerSide];
  for (std::size_t k = 0; k < count; ++k) {
    const double u = lattice.uv[first + k].first, v = lattice.uv[first + k].second;
    cell[k] = cellAt(as + u * bs + v * cs, at + u * bt + v * ct);
    height[k] = aq + u * bq + v * cq;
    if (cell[k] >= 0) __builtin_prefetch(&cells_[static_cast<std::size_t>(cell[k])]);
  }
  // A sample out of reach costs by how far out it is, up to the cap: an overhang far from the data
  // is worse than one that just misses it.
  int inside = 0;
  double far_sum = 0.0;
  const double root_cap = std::sqrt(far_cap);
  for (std::size_t k = 0; k < count; ++k) {
    const double d = distance(cell[k], height[k]);
    if (d <= reach) {
      ++inside;
    } else if (far_cap > 1.0) {
      const double ratio = d / reach;
      far_sum += ratio < root_cap ? ratio * ratio : far_cap;
    }
  }
  result.share = static_cast<double>(inside) / static_cast<double>(count);
  if (far_cap > 1.0 && inside < static_cast<int>(count))
    result.far_factor = far_sum / static_cast<double>(static_cast<int>(count) - inside);
  if (island && result.share < island_below) {
    // Each sample stands for an equal share of the triangle's projected area.
    double mass = 0.0;
    if (!island_.empty())
      for (std::size_t k = 0; k < count; ++k)
        if (cell[k] >= 0) mass += island_[static_cast<std::size_t>(cell[k])];
    result.island = mass * 0.5 * std::fabs(bs * ct - bt * cs) * cell_ * cell_ / static_cast<double>(count);
  }
  return result;
}

}  // namespace olsa::annealing
