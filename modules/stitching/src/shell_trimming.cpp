#include <olsa/stitching/shell_trimming.h>

#include <olsa/mesh/edge_table.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace olsa::stitching {

namespace {

/// Points bucketed in square cells.
class PointGrid {
 public:
  PointGrid(const std::vector<geometry::Point2>& points, double cell) : cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(cellOf(points[i].x), cellOf(points[i].y))].push_back(i);
  }
  std::int64_t cellOf(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }
  static std::uint64_t key(std::int64_t i, std::int64_t j) {
    return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint64_t>(j & 0xFFFFFFFF);
  }
  const std::vector<std::size_t>* at(std::int64_t i, std::int64_t j) const {
    const auto it = cells_.find(key(i, j));
    return it == cells_.end() ? nullptr : &it->second;
  }

 private:
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

/// Cells of about one spacing that hold a point or touch one that does: the data's footprint.
class Footprint {
 public:
  Footprint(const std::vector<geometry::Point2>& points, double spacing) : cell_(1.5 * spacing) {
    for (const auto& p : points) {
      const std::int64_t i = cellOf(p.x), j = cellOf(p.y);
      for (std::int64_t a = i - 1; a <= i + 1; ++a)
        for (std::int64_t b = j - 1; b <= j + 1; ++b) cells_.emplace(PointGrid::key(a, b), 1);
    }
  }
  std::int64_t cellOf(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }
  bool covers(double x, double y) const { return cells_.count(PointGrid::key(cellOf(x), cellOf(y))) != 0; }
  double cell() const { return cell_; }

  /// Covered share of triangle (a, b, c): samples at the centres of an n x n subdivision of it
  /// (n^2 small triangles, half a cell apart, 8 <= n <= 64).
  double coverage(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c) const {
    const double longest = std::sqrt(std::max({(b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y),
                                               (c.x - b.x) * (c.x - b.x) + (c.y - b.y) * (c.y - b.y),
                                               (a.x - c.x) * (a.x - c.x) + (a.y - c.y) * (a.y - c.y)}));
    const int n = static_cast<int>(std::clamp(std::ceil(2.0 * longest / cell_), 8.0, 64.0));
    const double ux = (b.x - a.x) / n, uy = (b.y - a.y) / n, vx = (c.x - a.x) / n, vy = (c.y - a.y) / n;
    std::int64_t covered = 0, total = 0;
    auto sample = [&](double i, double j) {
      ++total;
      covered += covers(a.x + ux * i + vx * j, a.y + uy * i + vy * j) ? 1 : 0;
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        sample(i + 1.0 / 3.0, j + 1.0 / 3.0);                    // the small triangle pointing like (a, b, c)
        if (i + j < n - 1) sample(i + 2.0 / 3.0, j + 2.0 / 3.0);  // and the one beside it, turned round
      }
    return static_cast<double>(covered) / static_cast<double>(total);
  }

 private:
  double cell_;
  std::unordered_map<std::uint64_t, char> cells_;
};

}  // namespace

double dataCoverage(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                    const std::vector<geometry::Point2>& points, double spacing) {
  if (!(spacing > 0.0)) return points.empty() ? 0.0 : 1.0;
  return Footprint(points, spacing).coverage(a, b, c);
}

double medianSpacing(const std::vector<geometry::Point2>& points, std::size_t sample) {
  const std::size_t n = points.size();
  if (n < 2) return 0.0;
  double lo_x = points[0].x, hi_x = lo_x, lo_y = points[0].y, hi_y = lo_y;
  for (const auto& p : points) {
    lo_x = std::min(lo_x, p.x);
    hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_y = std::max(hi_y, p.y);
  }
  const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
  if (!(extent > 0.0)) return 0.0;
  const double area = std::max((hi_x - lo_x) * (hi_y - lo_y), extent * extent * 1e-6);
  const double cell = std::sqrt(area / static_cast<double>(n));
  const PointGrid grid(points, cell);
  std::vector<double> nearest;
  const std::size_t count = std::min(n, std::max<std::size_t>(sample, 1));
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = k * n / count;
    const auto& p = points[i];
    const std::int64_t ci = grid.cellOf(p.x), cj = grid.cellOf(p.y);
    double best = std::numeric_limits<double>::infinity();
    // Rings of cells until the best distance found is within the searched radius.
    for (std::int64_t r = 0; r < 1 << 20; ++r) {
      for (std::int64_t a = ci - r; a <= ci + r; ++a)
        for (std::int64_t b = cj - r; b <= cj + r; ++b) {
          if (std::max(std::abs(a - ci), std::abs(b - cj)) != r) continue;
          if (const auto* list = grid.at(a, b))
            for (const std::size_t j : *list) {
              const double dx = points[j].x - p.x, dy = points[j].y - p.y;
              const double d = dx * dx + dy * dy;
              if (j != i && d > 0.0) best = std::min(best, d);
            }
        }
      if (best <= static_cast<double>(r) * cell * static_cast<double>(r) * cell) break;
      if (static_cast<double>(r) * cell > 2.0 * extent) break;
    }
    if (std::isfinite(best)) nearest.push_back(std::sqrt(best));
  }
  if (nearest.empty()) return 0.0;
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
  return nearest[nearest.size() / 2];
}

namespace {

using Triangle2 = std::array<std::int32_t, 3>;

/// Candidates for removal: triangles larger than min_area without a point inside, or (with
/// min_coverage) mostly off the data.
std::vector<char> emptyTriangles(const std::vector<geometry::Point2>& vertices, const std::vector<Triangle2>& triangles,
                                 const std::vector<geometry::Point2>& points, double spacing, const TrimOptions& options) {
  const double min_area = options.min_area * spacing * spacing;
  const double cell = 2.0 * spacing;
  const bool by_coverage = options.min_coverage > 0.0;
  const PointGrid grid(by_coverage ? std::vector<geometry::Point2>{} : points, cell);  // the point rule's
  const Footprint footprint = by_coverage ? Footprint(points, spacing) : Footprint({}, spacing);
  std::vector<char> empty(triangles.size(), 0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& a = vertices[triangles[t][0]];
    const auto& b = vertices[triangles[t][1]];
    const auto& c = vertices[triangles[t][2]];
    const double area = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    if (area <= min_area) continue;
    if (by_coverage) {
      empty[t] = footprint.coverage(a, b, c) < options.min_coverage ? 1 : 0;
      continue;
    }
    // Is any point in the closed triangle? Cells of its bounding box, exact tests.
    const std::int64_t i0 = grid.cellOf(std::min({a.x, b.x, c.x})), i1 = grid.cellOf(std::max({a.x, b.x, c.x}));
    const std::int64_t j0 = grid.cellOf(std::min({a.y, b.y, c.y})), j1 = grid.cellOf(std::max({a.y, b.y, c.y}));
    bool supported = false;
    for (std::int64_t i = i0; i <= i1 && !supported; ++i)
      for (std::int64_t j = j0; j <= j1 && !supported; ++j)
        if (const auto* list = grid.at(i, j))
          for (const std::size_t p : *list)
            if (!(points[p] == a) && !(points[p] == b) && !(points[p] == c) &&  // its own corners do not count
                geometry::orient2d(a, b, points[p]) >= 0 && geometry::orient2d(b, c, points[p]) >= 0 &&
                geometry::orient2d(c, a, points[p]) >= 0) {
              supported = true;
              break;
            }
    if (!supported) empty[t] = 1;
  }
  return empty;
}

/// The triangles on each edge of a triangle.
class EdgeNeighbours {
 public:
  explicit EdgeNeighbours(const std::vector<Triangle2>& triangles)
      : triangles_(triangles), users_(mesh::edgeTriangles(triangles)) {}
  /// The triangles (t among them) on edge k of triangle t.
  const std::vector<std::int32_t>& on(std::size_t t, int k) const {
    const auto it = users_.find(mesh::edgeKey(triangles_[t][k], triangles_[t][(k + 1) % 3]));
    return it == users_.end() ? none_ : it->second;
  }

 private:
  const std::vector<Triangle2>& triangles_;
  mesh::EdgeTriangles users_;
  std::vector<std::int32_t> none_;
};

/// Peels the empty triangles from the outer boundary inwards: an empty one goes once one of its
/// edges is on the boundary of what is kept. Enclosed empty triangles stay (no holes inside a shell).
void peelFromBoundary(const EdgeNeighbours& edges, const std::vector<char>& empty, std::vector<char>& keep) {
  auto onBoundary = [&](std::size_t t) {
    for (int k = 0; k < 3; ++k) {
      std::size_t kept = 0;
      for (const std::size_t u : edges.on(t, k)) kept += keep[u] ? 1 : 0;
      if (kept == 1) return true;
    }
    return false;
  };
  std::vector<std::size_t> queue;
  for (std::size_t t = 0; t < keep.size(); ++t)
    if (empty[t] && onBoundary(t)) queue.push_back(t);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t t = queue[head];
    if (!keep[t]) continue;
    keep[t] = 0;
    for (int k = 0; k < 3; ++k)
      for (const std::size_t u : edges.on(t, k))
        if (u != t && keep[u] && empty[u]) queue.push_back(u);
  }
}

/// Every vertex keeps a triangle: gives back a removed one it had, preferably one that shares an
/// edge with what is kept (a lone triangle would touch the shell at a vertex only).
void keepEveryVertex(std::size_t vertex_count, const std::vector<Triangle2>& triangles, const EdgeNeighbours& edges,
                     std::vector<char>& keep) {
  std::vector<std::int32_t> uses(vertex_count, 0);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    if (keep[t])
      for (const std::int32_t v : triangles[t]) ++uses[static_cast<std::size_t>(v)];
  auto sharesKeptEdge = [&](std::size_t t) {
    for (int k = 0; k < 3; ++k)
      for (const std::size_t u : edges.on(t, k))
        if (u != t && keep[u]) return true;
    return false;
  };
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      if (keep[t] || (pass == 0 && !sharesKeptEdge(t))) continue;
      for (const std::int32_t v : triangles[t])
        if (uses[static_cast<std::size_t>(v)] == 0) {
          keep[t] = 1;
          for (const std::int32_t w : triangles[t]) ++uses[static_cast<std::size_t>(w)];
          break;
        }
    }
}

}  // namespace

std::vector<char> keepSupportedTriangles(const std::vector<geometry::Point2>& vertices,
                                         const std::vector<std::array<std::int32_t, 3>>& triangles,
                                         const std::vector<geometry::Point2>& points, double spacing,
                                         const TrimOptions& options) {
  std::vector<char> keep(triangles.size(), 1);
  if (!(spacing > 0.0) || points.empty()) return keep;
  const std::vector<char> empty = emptyTriangles(vertices, triangles, points, spacing, options);
  const EdgeNeighbours edges(triangles);
  peelFromBoundary(edges, empty, keep);
  keepEveryVertex(vertices.size(), triangles, edges, keep);
  return keep;
}

}  // namespace olsa::stitching
