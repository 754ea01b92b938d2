#include <olsa/tiling/tiled_survey.h>

#include <olsa/mesh/edge_table.h>
#include <olsa/tiling/survey_budget.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>

namespace olsa::tiling {

namespace {

/// Runs job(i) for every i in [0, count) on up to `threads` threads (0: hardware concurrency),
/// each taking the next index when it comes free. After a failure no new index starts; the
/// failure of the lowest index is rethrown once every thread has stopped.
void forEachIndex(std::int32_t count, unsigned threads, const std::function<void(std::int32_t)>& job) {
  unsigned n = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  n = static_cast<unsigned>(std::min<std::int64_t>(n, std::max<std::int32_t>(count, 1)));
  std::atomic<std::int32_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr failure;
  std::int32_t failure_index = std::numeric_limits<std::int32_t>::max();
  auto work = [&] {
    for (std::int32_t i = next++; i < count && !failed; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (i < failure_index) {
          failure = std::current_exception();
          failure_index = i;
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

std::string tileName(const TileGrid& grid, std::int32_t tile) {
  return "tile (" + std::to_string(grid.column(tile)) + ", " + std::to_string(grid.row(tile)) + ")";
}

/// What the first pass keeps of a tile: its point count and the points near its sides.
struct TileSummary {
  std::size_t points = 0;
  std::vector<StripPoint> strip;
  double complexity = 0.0, height_sum = 0.0;
};

/// The strips are taken three times as wide as the survey's spacing would ask, from the tile's
/// spacing (the survey's is known only once every tile is counted); decideBorders keeps those
/// within the survey's strip (twice it around a node).
TileSummary summarize(const TileGrid& grid, std::int32_t tile, const TilePoints& points, const SurveyOptions& options) {
  if (points.sites.size() != points.heights.size())
    throw std::invalid_argument("olsa: " + tileName(grid, tile) + ": sites and heights differ in size");
  for (const Point2& p : points.sites)
    if (grid.tileOf(p) != tile)
      throw std::invalid_argument("olsa: " + tileName(grid, tile) + ": a point at (" + std::to_string(p.x) + ", " +
                                  std::to_string(p.y) + ") lies outside it");
  TileSummary s;
  s.points = points.sites.size();
  if (s.points == 0) return s;
  for (const double h : points.heights) s.height_sum += h;
  const double spacing = std::sqrt(grid.tile_width * grid.tile_height / static_cast<double>(s.points));
  appendStripPoints(grid, tile, points.sites, points.heights, 3.0 * options.border.strip_spacings * spacing, s.strip);
  if (options.complexity_vertices > 0 && s.points >= options.min_points)
    s.complexity = tileComplexity(points.sites, points.heights, options.complexity_vertices);
  return s;
}

TileResult annealTile(const TileGrid& grid, std::int32_t tile, const SurveyBorders& borders, TilePoints points,
                      std::int32_t budget, const SurveyOptions& options) {
  annealing::Options o = options.tile;
  o.vertices = budget;
  o.seed = options.tile.seed + static_cast<std::uint64_t>(tile);
  tileOutline(borders, tile, o.outline_sites, o.outline_heights);
  TileResult r;
  r.meshed = true;
  r.points = points.sites.size();
  r.outline_vertices = static_cast<std::int32_t>(o.outline_sites.size());
  const geometry::SubDomain domain{std::move(points.sites), std::move(points.heights)};
  try {
    r.result = options.max_error ? annealing::approximateToError(domain, o, *options.max_error, options.max_error_norm)
                                 : annealing::approximate(domain, o);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    throw std::invalid_argument("olsa: " + tileName(grid, tile) + ": " + (what.rfind("olsa: ", 0) == 0 ? what.substr(6) : what));
  }
  return r;
}


}  // namespace

void checkSizes(const TileGrid& grid, const std::vector<std::int32_t>& budgets) {
  validateGrid(grid);
  if (budgets.size() != static_cast<std::size_t>(grid.tiles()))
    throw std::invalid_argument("olsa: " + std::to_string(budgets.size()) + " tile budgets for " + std::to_string(grid.tiles()) +
                                " tiles");
}

SurveySummary summarizeTiles(const TileGrid& grid, const TileLoader& load, const std::vector<std::int32_t>& tiles,
                             const SurveyOptions& options) {
  validateGrid(grid);
  std::vector<TileSummary> summaries(tiles.size());
  forEachIndex(static_cast<std::int32_t>(tiles.size()), options.threads,
               [&](std::int32_t k) { summaries[k] = summarize(grid, tiles[k], load(tiles[k]), options); });
  SurveySummary out;
  out.points.assign(static_cast<std::size_t>(grid.tiles()), 0);
  out.complexity.assign(static_cast<std::size_t>(grid.tiles()), 0.0);
  out.height_sums.assign(static_cast<std::size_t>(grid.tiles()), 0.0);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    out.points[tiles[k]] = summaries[k].points;
    out.complexity[tiles[k]] = summaries[k].complexity;
    out.height_sums[tiles[k]] = summaries[k].height_sum;
    out.strips.insert(out.strips.end(), summaries[k].strip.begin(), summaries[k].strip.end());
    summaries[k].strip = {};
  }
  return out;
}

SurveyBorders decideSurveyBorders(const TileGrid& grid, SurveySummary all, const std::vector<std::int32_t>& budgets,
                                  const SurveyOptions& options, double& spacing, const std::vector<std::int32_t>& for_tiles) {
  checkSizes(grid, budgets);
  std::size_t points = 0, meshed = 0;
  for (const std::size_t n : all.points)
    if (n >= options.min_points) {
      points += n;
      ++meshed;
    }
  if (meshed == 0) throw std::invalid_argument("olsa: no tile has " + std::to_string(options.min_points) + " points or more");
  spacing = std::sqrt(static_cast<double>(meshed) * grid.tile_width * grid.tile_height / static_cast<double>(points));
  std::vector<double> tile_heights(all.points.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t t = 0; t < all.points.size(); ++t)
    if (all.points[t] > 0 && t < all.height_sums.size()) tile_heights[t] = all.height_sums[t] / static_cast<double>(all.points[t]);
  return decideBorders(grid, std::move(all.strips), budgets, spacing, options.border, tile_heights, for_tiles);
}

std::vector<TileResult> annealTiles(const TileGrid& grid, const SurveyBorders& borders, const TileLoader& load,
                                    const std::vector<std::int32_t>& budgets, const std::vector<std::size_t>& points,
                                    const std::vector<std::int32_t>& tiles, const SurveyOptions& options) {
  checkSizes(grid, budgets);
  std::vector<char> meshed(points.size());
  for (std::size_t t = 0; t < points.size(); ++t) meshed[t] = points[t] >= options.min_points ? 1 : 0;
  std::vector<TileResult> out(tiles.size());
  forEachIndex(static_cast<std::int32_t>(tiles.size()), options.threads, [&](std::int32_t k) {
    const std::int32_t t = tiles[k];
    if (!meshed[t]) {
      out[k].points = points[t];
      return;
    }
    out[k] = annealTile(grid, t, borders, load(t), budgets[t], options);
    out[k].owned_below = verticesOwnedBelow(borders, t, meshed);
  });
  return out;
}

std::vector<char> meshedTiles(const SurveySummary& all, const SurveyOptions& options) {
  std::vector<char> meshed(all.points.size());
  for (std::size_t t = 0; t < meshed.size(); ++t) meshed[t] = all.points[t] >= options.min_points ? 1 : 0;
  return meshed;
}

std::vector<std::int32_t> estimateBudgets(const SurveySummary& all, const SurveyOptions& options) {
  if (!options.max_error || !(*options.max_error > 0.0) || !std::isfinite(*options.max_error))
    throw std::invalid_argument("olsa: a survey error bound must be a finite value > 0");
  const std::vector<char> meshed = meshedTiles(all, options);
  std::vector<std::int32_t> out(meshed.size(), 0);
  const double e2 = *options.max_error * *options.max_error;
  for (std::size_t t = 0; t < meshed.size(); ++t) {
    if (!meshed[t]) continue;
    const double wanted = all.complexity[t] / (e2 * static_cast<double>(all.points[t]));
    out[t] = static_cast<std::int32_t>(std::min(std::max(std::ceil(wanted), double{kLeastTileVertices}), 1e8));
  }
  return out;
}

std::vector<std::int32_t> splitSurveyTotal(const SurveySummary& all, std::int32_t total, const SurveyOptions& options) {
  return splitSurveyBudget(all.complexity, meshedTiles(all, options), total);
}

namespace {

/// Every tile of the grid on this process: the summaries, then `border_budgets` of them sizing
/// the borders, then `tile_budgets` of the borders (and those budgets) annealing the tiles.
SurveyResult runSurvey(const TileGrid& grid, const TileLoader& load, const SurveyOptions& options,
                       const std::function<std::vector<std::int32_t>(const SurveySummary&)>& border_budgets,
                       const std::function<std::vector<std::int32_t>(const SurveyBorders&, const std::vector<std::int32_t>&,
                                                                     const std::vector<char>&)>& tile_budgets) {
  validateGrid(grid);
  std::vector<std::int32_t> all(static_cast<std::size_t>(grid.tiles()));
  for (std::int32_t t = 0; t < grid.tiles(); ++t) all[t] = t;
  SurveySummary summary = summarizeTiles(grid, load, all, options);
  const std::vector<std::size_t> points = summary.points;
  const std::vector<char> meshed = meshedTiles(summary, options);
  const std::vector<std::int32_t> sizing = border_budgets(summary);
  SurveyResult out;
  out.borders = decideSurveyBorders(grid, std::move(summary), sizing, options, out.spacing);
  out.tiles = annealTiles(grid, out.borders, load, tile_budgets(out.borders, sizing, meshed), points, all, options);
  return out;
}

std::vector<std::int32_t> sameBudgets(const SurveyBorders&, const std::vector<std::int32_t>& budgets, const std::vector<char>&) {
  return budgets;
}

}  // namespace

SurveyResult approximateSurveyToError(const TileGrid& grid, const TileLoader& load, SurveyOptions options) {
  options.complexity_vertices = kErrorComplexityVertices;
  return runSurvey(grid, load, options, [&](const SurveySummary& s) { return estimateBudgets(s, options); }, sameBudgets);
}

SurveyResult approximateSurvey(const TileGrid& grid, const TileLoader& load, std::int32_t total, SurveyOptions options) {
  validateGrid(grid);
  options.complexity_vertices = complexityVertices(total, grid.tiles());
  return runSurvey(grid, load, options, [&](const SurveySummary& s) { return splitSurveyTotal(s, total, options); },
                   budgetsForMergedCount);
}

SurveyResult approximateSurvey(const TileGrid& grid, const TileLoader& load, const std::vector<std::int32_t>& budgets,
                               const SurveyOptions& options) {
  checkSizes(grid, budgets);
  return runSurvey(grid, load, options, [&](const SurveySummary&) { return budgets; }, sameBudgets);
}

MergedMesh mergeTiles(const std::vector<TileResult>& tiles) {
  MergedMesh m;
  std::unordered_map<Point2, std::int32_t, geometry::Point2Hash> outline_index;
  std::vector<std::int32_t> index;
  for (const TileResult& tile : tiles) {
    if (!tile.meshed) continue;
    const annealing::Result& r = tile.result;
    index.assign(r.sites.size(), -1);
    for (std::size_t v = 0; v < r.sites.size(); ++v) {
      // Only outline vertices are shared: every other one lies strictly inside its tile.
      if (static_cast<std::int32_t>(v) < tile.outline_vertices) {
        const auto [it, fresh] = outline_index.emplace(r.sites[v], static_cast<std::int32_t>(m.sites.size()));
        if (!fresh) {
          if (m.heights[it->second] != r.heights[v]) ++m.height_conflicts;
          index[v] = it->second;
          continue;
        }
      }
      index[v] = static_cast<std::int32_t>(m.sites.size());
      m.sites.push_back(r.sites[v]);
      m.heights.push_back(r.heights[v]);
    }
    for (const auto& t : r.triangles) m.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  }
  return m;
}

SeamReport checkSeams(const MergedMesh& mesh, const TileGrid& grid) {
  const double x1 = grid.lineX(grid.columns), y1 = grid.lineY(grid.rows);
  auto on_outer_line = [&](const Point2& a, const Point2& b) {
    return (a.x == 0.0 && b.x == 0.0) || (a.x == x1 && b.x == x1) || (a.y == 0.0 && b.y == 0.0) || (a.y == y1 && b.y == y1);
  };
  SeamReport s;
  const mesh::EdgeTable table(mesh.triangles);
  for (const auto& [key, use] : table.edges()) {
    ++s.edges;
    if (use.nonManifold()) ++s.non_manifold_edges;
    if (!use.boundary()) continue;
    const auto a = static_cast<std::int32_t>(key >> 32), b = static_cast<std::int32_t>(key & 0xFFFFFFFFu);
    if (on_outer_line(mesh.sites[a], mesh.sites[b]))
      ++s.outer_edges;
    else
      ++s.open_edges;
  }
  return s;
}

}  // namespace olsa::tiling
