#include <olsa/tiling/survey_borders.h>

#include <olsa/tiling/border_polyline.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace olsa::tiling {

namespace {

/// The grid line nearest to v among lines 0..count of spacing `size`.
std::int32_t nearestLine(double v, double size, std::int32_t count) {
  const double guess = std::round(v / size);
  return static_cast<std::int32_t>(std::min(std::max(guess, 0.0), static_cast<double>(count)));
}

/// The cell of v between lines 0..count (as TileGrid::tileOf, the last cell closed); -1 outside.
std::int32_t cellAlong(double v, double size, std::int32_t count) {
  TileGrid line;
  line.tile_width = size;
  line.columns = count;
  return line.tileOf({v, 0.0});
}

/// A strip point of a side: along it (u), across it (d, signed) and its height.
struct SideSample {
  double u = 0.0, d = 0.0, h = 0.0;
};

/// The points each node and each side is decided from.
struct Gathered {
  std::vector<std::vector<StripPoint>> nodes;  ///< within 2 w (a node takes its nearest ones)
  std::vector<std::vector<SideSample>> horizontal, vertical;  ///< within w
};

Gathered gather(const TileGrid& g, const std::vector<StripPoint>& strips, double w) {
  Gathered out;
  out.nodes.resize(static_cast<std::size_t>(g.columns + 1) * (g.rows + 1));
  out.horizontal.resize(static_cast<std::size_t>(g.columns) * (g.rows + 1));
  out.vertical.resize(static_cast<std::size_t>(g.columns + 1) * g.rows);
  for (const StripPoint& p : strips) {
    const std::int32_t i = nearestLine(p.site.x, g.tile_width, g.columns);
    const std::int32_t j = nearestLine(p.site.y, g.tile_height, g.rows);
    const double dx = std::fabs(p.site.x - g.lineX(i)), dy = std::fabs(p.site.y - g.lineY(j));
    if (dx <= 2.0 * w && dy <= 2.0 * w) out.nodes[static_cast<std::size_t>(j) * (g.columns + 1) + i].push_back(p);
    if (dx <= w) {
      const std::int32_t row = cellAlong(p.site.y, g.tile_height, g.rows);
      if (row >= 0)
        out.vertical[static_cast<std::size_t>(row) * (g.columns + 1) + i].push_back({p.site.y, p.site.x - g.lineX(i), p.height});
    }
    if (dy <= w) {
      const std::int32_t column = cellAlong(p.site.x, g.tile_width, g.columns);
      if (column >= 0)
        out.horizontal[static_cast<std::size_t>(j) * g.columns + column].push_back({p.site.x, p.site.y - g.lineY(j), p.height});
    }
  }
  return out;
}

/// The least-squares plane h = a + b x + c y through points (x, y, h), x and y of order 1: (a, b,
/// c), or empty when they do not determine one (fewer than 3, or nearly collinear).
struct Plane {
  bool valid = false;
  double a = 0.0, b = 0.0, c = 0.0;
};
Plane fitPlane(const std::vector<std::array<double, 3>>& points) {
  double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, r[3] = {0, 0, 0};
  for (const auto& p : points) {
    const double v[3] = {1.0, p[0], p[1]};
    for (int i = 0; i < 3; ++i) {
      r[i] += v[i] * p[2];
      for (int j = 0; j < 3; ++j) m[i][j] += v[i] * v[j];
    }
  }
  auto det3 = [](const double c0[3], const double c1[3], const double c2[3]) {
    return c0[0] * (c1[1] * c2[2] - c2[1] * c1[2]) - c1[0] * (c0[1] * c2[2] - c2[1] * c0[2]) + c2[0] * (c0[1] * c1[2] - c1[1] * c0[2]);
  };
  const double col0[3] = {m[0][0], m[1][0], m[2][0]}, col1[3] = {m[0][1], m[1][1], m[2][1]}, col2[3] = {m[0][2], m[1][2], m[2][2]};
  const double det = det3(col0, col1, col2);
  const double n = static_cast<double>(points.size());
  Plane plane;
  if (points.size() < 3 || !(std::fabs(det) > 1e-9 * n * n * n)) return plane;
  // Cramer's rule.
  plane.valid = true;
  plane.a = det3(r, col1, col2) / det;
  plane.b = det3(col0, r, col2) / det;
  plane.c = det3(col0, col1, r) / det;
  return plane;
}

/// Points a node's height is fitted to: the nearest ones.
constexpr std::size_t kNodePoints = 24;

/// The height at `node` of the least-squares plane through its nearest points (coordinates
/// relative to the node, scaled by `w`, heights to their mean); their mean when they do not span
/// a plane; NaN without points.
double planeHeightAt(std::vector<StripPoint> points, const Point2& node, double w) {
  if (points.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto distance2 = [&](const StripPoint& p) {
    const double dx = p.site.x - node.x, dy = p.site.y - node.y;
    return dx * dx + dy * dy;
  };
  const std::size_t k = std::min(kNodePoints, points.size());
  std::partial_sort(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(k), points.end(),
                    [&](const StripPoint& a, const StripPoint& b) { return distance2(a) < distance2(b); });
  double mean = 0.0;
  for (std::size_t i = 0; i < k; ++i) mean += points[i].height;
  mean /= static_cast<double>(k);
  std::vector<std::array<double, 3>> relative;
  for (std::size_t i = 0; i < k; ++i)
    relative.push_back({(points[i].site.x - node.x) / w, (points[i].site.y - node.y) / w, points[i].height - mean});
  const Plane plane = fitPlane(relative);
  return plane.valid ? mean + plane.a : mean;
}

/// Samples a stretch of a side needs for its plane (samplesOnLine).
constexpr std::size_t kStretchSamples = 16;

/// The side's samples with their heights carried onto the line: a plane in (u, d) per stretch of
/// at least 4 w and kStretchSamples samples removes the slope across the side, which would bias
/// a side with points on one side of it only (the survey's outer sides) or unevenly spread. A
/// stretch whose points do not span a plane takes the previous stretch's slope.
std::vector<BorderSample> samplesOnLine(std::vector<SideSample> samples, double w) {
  std::sort(samples.begin(), samples.end(), [](const SideSample& a, const SideSample& b) {
    return a.u != b.u ? a.u < b.u : (a.d != b.d ? a.d < b.d : a.h < b.h);
  });
  std::vector<BorderSample> out;
  out.reserve(samples.size());
  std::vector<std::array<double, 3>> stretch;
  double across = 0.0;  // the slope across the side
  for (std::size_t begin = 0; begin < samples.size();) {
    std::size_t end = begin;
    while (end < samples.size() && (samples[end].u < samples[begin].u + 4.0 * w || end - begin < kStretchSamples)) ++end;
    if (samples.size() - end < kStretchSamples) end = samples.size();  // no short last stretch
    const double u0 = samples[begin].u, h0 = samples[begin].h;
    stretch.clear();
    for (std::size_t i = begin; i < end; ++i) stretch.push_back({(samples[i].u - u0) / w, samples[i].d / w, samples[i].h - h0});
    const Plane plane = fitPlane(stretch);
    if (plane.valid) across = plane.c / w;
    for (std::size_t i = begin; i < end; ++i) out.push_back({samples[i].u, samples[i].h - across * samples[i].d});
    begin = end;
  }
  return out;
}

/// The tiles around node (i, j) (up to four).
std::vector<std::int32_t> tilesAroundNode(const TileGrid& g, std::int32_t i, std::int32_t j) {
  std::vector<std::int32_t> out;
  for (std::int32_t r = j - 1; r <= j; ++r)
    for (std::int32_t c = i - 1; c <= i; ++c)
      if (c >= 0 && r >= 0 && c < g.columns && r < g.rows) out.push_back(g.index(c, r));
  return out;
}

/// The height of node (i, j) with no point near it: the mean of the (up to) 8 strip points of
/// its tiles nearest to it, else the mean of its tiles' heights (0 without any).
double fallbackNodeHeight(const TileGrid& g, std::int32_t i, std::int32_t j, const std::vector<StripPoint>& strips,
                          const std::vector<double>& tile_heights) {
  const Point2 node{g.lineX(i), g.lineY(j)};
  const std::vector<std::int32_t> around = tilesAroundNode(g, i, j);
  std::vector<std::pair<double, double>> by_distance;  // (squared distance, height)
  for (const StripPoint& p : strips) {
    if (std::find(around.begin(), around.end(), g.tileOf(p.site)) == around.end()) continue;
    const double dx = p.site.x - node.x, dy = p.site.y - node.y;
    by_distance.push_back({dx * dx + dy * dy, p.height});
  }
  if (by_distance.empty()) {
    double sum = 0.0;
    int n = 0;
    for (const std::int32_t t : around)
      if (static_cast<std::size_t>(t) < tile_heights.size() && !std::isnan(tile_heights[t])) {
        sum += tile_heights[t];
        ++n;
      }
    return n ? sum / n : 0.0;
  }
  const std::size_t k = std::min<std::size_t>(8, by_distance.size());
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k), by_distance.end());
  double sum = 0.0;
  for (std::size_t n = 0; n < k; ++n) sum += by_distance[n].second;
  return sum / static_cast<double>(k);
}

/// Vertices inside a side whose tiles have these budgets (-1: no tile on that side).
std::int32_t interiorKnots(std::int32_t budget_a, std::int32_t budget_b, double per_sqrt_vertex) {
  double sum = 0.0, least = std::numeric_limits<double>::infinity();
  int tiles = 0;
  for (const std::int32_t b : {budget_a, budget_b}) {
    if (b < 0) continue;
    sum += b;
    least = std::min(least, static_cast<double>(b));
    ++tiles;
  }
  const double wanted = std::round(per_sqrt_vertex * std::sqrt(sum / tiles)) - 1.0;
  // At most half a tile's budget on its outline (four sides and four nodes).
  const double cap = std::floor((least / 2.0 - 4.0) / 4.0);
  return static_cast<std::int32_t>(std::max(0.0, std::min(wanted, cap)));
}

void validate(const TileGrid& grid, const std::vector<std::int32_t>& budgets, double spacing, const BorderOptions& o) {
  validateGrid(grid);
  if (budgets.size() != static_cast<std::size_t>(grid.tiles()))
    throw std::invalid_argument("olsa: " + std::to_string(budgets.size()) + " tile budgets for " + std::to_string(grid.tiles()) +
                                " tiles");
  if (!(spacing > 0.0 && std::isfinite(spacing))) throw std::invalid_argument("olsa: the point spacing must be finite and > 0");
  if (!(o.strip_spacings > 0.0 && std::isfinite(o.strip_spacings)) || !(o.knots_per_sqrt_vertex >= 0.0) ||
      !std::isfinite(o.knots_per_sqrt_vertex) || !(o.min_gap_spacings >= 0.0) || !std::isfinite(o.min_gap_spacings) ||
      !(o.height_prior >= 0.0) || !std::isfinite(o.height_prior))
    throw std::invalid_argument("olsa: invalid border options (strip > 0, knots, gap and prior >= 0, all finite)");
}

}  // namespace

void appendStripPoints(const TileGrid& grid, std::int32_t tile, const std::vector<Point2>& sites,
                       const std::vector<double>& heights, double half_width, std::vector<StripPoint>& out) {
  const double x0 = grid.lineX(grid.column(tile)), x1 = grid.lineX(grid.column(tile) + 1);
  const double y0 = grid.lineY(grid.row(tile)), y1 = grid.lineY(grid.row(tile) + 1);
  for (std::size_t k = 0; k < sites.size(); ++k) {
    const Point2& p = sites[k];
    const double to_side = std::min(std::min(p.x - x0, x1 - p.x), std::min(p.y - y0, y1 - p.y));
    if (to_side <= half_width) out.push_back({p, heights[k]});
  }
}

SurveyBorders decideBorders(const TileGrid& grid, std::vector<StripPoint> strips, const std::vector<std::int32_t>& budgets,
                            double spacing, const BorderOptions& options, const std::vector<double>& tile_heights,
                            const std::vector<std::int32_t>& for_tiles) {
  validate(grid, budgets, spacing, options);
  // Which tiles' borders are wanted; a node or side is decided when one of its tiles is.
  std::vector<char> wanted(static_cast<std::size_t>(grid.tiles()), for_tiles.empty() ? 1 : 0);
  for (const std::int32_t t : for_tiles) wanted.at(static_cast<std::size_t>(t)) = 1;
  auto wants = [&](std::int32_t c, std::int32_t r) {
    return c >= 0 && r >= 0 && c < grid.columns && r < grid.rows && wanted[grid.index(c, r)];
  };
  // One order whatever the order of the tiles' strips (threads, ranks).
  std::sort(strips.begin(), strips.end(), [](const StripPoint& a, const StripPoint& b) {
    if (a.site.x != b.site.x) return a.site.x < b.site.x;
    if (a.site.y != b.site.y) return a.site.y < b.site.y;
    return a.height < b.height;
  });
  const double w = options.strip_spacings * spacing;
  const Gathered near = gather(grid, strips, w);
  SurveyBorders b;
  b.grid = grid;
  const std::int32_t nodes_x = grid.columns + 1;
  b.node_heights.resize(near.nodes.size());
  for (std::int32_t j = 0; j <= grid.rows; ++j)
    for (std::int32_t i = 0; i < nodes_x; ++i) {
      const Point2 node{grid.lineX(i), grid.lineY(j)};
      const auto n = static_cast<std::size_t>(j) * nodes_x + i;
      if (!wants(i - 1, j - 1) && !wants(i, j - 1) && !wants(i - 1, j) && !wants(i, j)) continue;
      const double h = planeHeightAt(near.nodes[n], node, w);
      b.node_heights[n] = std::isnan(h) ? fallbackNodeHeight(grid, i, j, strips, tile_heights) : h;
    }
  auto budget = [&](std::int32_t c, std::int32_t r) {
    return c < 0 || r < 0 || c >= grid.columns || r >= grid.rows ? -1 : budgets[grid.index(c, r)];
  };
  const double gap = options.min_gap_spacings * spacing;
  b.horizontal.resize(near.horizontal.size());
  for (std::int32_t j = 0; j <= grid.rows; ++j)
    for (std::int32_t i = 0; i < grid.columns; ++i) {
      if (!wants(i, j - 1) && !wants(i, j)) continue;
      const double h0 = b.node_heights[static_cast<std::size_t>(j) * nodes_x + i];
      const double h1 = b.node_heights[static_cast<std::size_t>(j) * nodes_x + i + 1];
      const BorderPolyline line = fitBorderPolyline(samplesOnLine(near.horizontal[static_cast<std::size_t>(j) * grid.columns + i], w), grid.lineX(i), h0,
                                                    grid.lineX(i + 1), h1, interiorKnots(budget(i, j - 1), budget(i, j), options.knots_per_sqrt_vertex),
                                                    gap, options.height_prior);
      SideVertices& side = b.horizontal[static_cast<std::size_t>(j) * grid.columns + i];
      for (std::size_t k = 0; k < line.u.size(); ++k) side.sites.push_back({line.u[k], grid.lineY(j)});
      side.heights = line.h;
    }
  b.vertical.resize(near.vertical.size());
  for (std::int32_t j = 0; j < grid.rows; ++j)
    for (std::int32_t i = 0; i < nodes_x; ++i) {
      if (!wants(i - 1, j) && !wants(i, j)) continue;
      const double h0 = b.node_heights[static_cast<std::size_t>(j) * nodes_x + i];
      const double h1 = b.node_heights[static_cast<std::size_t>(j + 1) * nodes_x + i];
      const BorderPolyline line = fitBorderPolyline(samplesOnLine(near.vertical[static_cast<std::size_t>(j) * nodes_x + i], w), grid.lineY(j), h0,
                                                    grid.lineY(j + 1), h1, interiorKnots(budget(i - 1, j), budget(i, j), options.knots_per_sqrt_vertex),
                                                    gap, options.height_prior);
      SideVertices& side = b.vertical[static_cast<std::size_t>(j) * nodes_x + i];
      for (std::size_t k = 0; k < line.u.size(); ++k) side.sites.push_back({grid.lineX(i), line.u[k]});
      side.heights = line.h;
    }
  return b;
}

void tileOutline(const SurveyBorders& b, std::int32_t tile, std::vector<Point2>& sites, std::vector<double>& heights) {
  sites.clear();
  heights.clear();
  const TileGrid& g = b.grid;
  const std::int32_t c = g.column(tile), r = g.row(tile), nodes_x = g.columns + 1;
  // Each side without its last vertex (the next side's first), walked counter-clockwise.
  auto walk = [&](const SideVertices& side, bool forward) {
    const std::size_t n = side.sites.size();
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const std::size_t at = forward ? k : n - 1 - k;
      sites.push_back(side.sites[at]);
      heights.push_back(side.heights[at]);
    }
  };
  walk(b.horizontal[static_cast<std::size_t>(r) * g.columns + c], true);        // bottom, left to right
  walk(b.vertical[static_cast<std::size_t>(r) * nodes_x + c + 1], true);        // right, upwards
  walk(b.horizontal[static_cast<std::size_t>(r + 1) * g.columns + c], false);   // top, right to left
  walk(b.vertical[static_cast<std::size_t>(r) * nodes_x + c], false);           // left, downwards
}

}  // namespace olsa::tiling
