#include <olsa/tiling/survey_budget.h>

#include <olsa/annealing/approximate.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace olsa::tiling {

std::int32_t complexityVertices(std::int32_t total, std::int32_t tiles) {
  const std::int64_t twice_share = 2 * static_cast<std::int64_t>(total) / std::max<std::int32_t>(tiles, 1);
  return static_cast<std::int32_t>(std::min<std::int64_t>(std::max<std::int64_t>(twice_share, 16), 8192));
}

double tileComplexity(const std::vector<Point2>& sites, const std::vector<double>& heights, std::int32_t vertices) {
  if (sites.size() < 3) return 0.0;
  annealing::Options o;
  o.domain = annealing::DomainMode::Hull;
  o.iterations = 0;
  o.vertices = static_cast<std::int32_t>(std::min<std::size_t>(static_cast<std::size_t>(std::max(vertices, 3)), sites.size() / 4));
  for (; o.vertices >= 3; o.vertices /= 2) {  // a hull with more corners than the count: fewer
    try {
      const annealing::Result r = annealing::approximate({sites, heights}, o);
      return r.stats.final_error * static_cast<double>(r.sites.size());
    } catch (const std::invalid_argument&) {
    }
  }
  return 0.0;  // collinear, or a hull above every count tried
}

std::vector<std::int32_t> splitSurveyBudget(const std::vector<double>& complexity, const std::vector<char>& meshed,
                                            std::int32_t total) {
  const std::size_t n = complexity.size();
  const auto tiles = static_cast<std::int64_t>(std::count(meshed.begin(), meshed.end(), 1));
  if (tiles == 0) throw std::invalid_argument("olsa: no tile to give vertices to");
  if (total < kLeastTileVertices * tiles)
    throw std::invalid_argument("olsa: " + std::to_string(total) + " vertices are fewer than " +
                                std::to_string(kLeastTileVertices) + " for each of the " + std::to_string(tiles) + " tiles");
  std::vector<double> weight(n, 0.0);
  double sum = 0.0;
  for (std::size_t t = 0; t < n; ++t)
    if (meshed[t]) sum += weight[t] = std::sqrt(std::max(complexity[t], 0.0));
  if (!(sum > 0.0)) {
    for (std::size_t t = 0; t < n; ++t) weight[t] = meshed[t] ? 1.0 : 0.0;
    sum = static_cast<double>(tiles);
  }
  // The least for every tile, the rest by weight: floors, then largest remainders.
  const double spare = static_cast<double>(total - kLeastTileVertices * tiles);
  std::vector<std::int32_t> out(n, 0);
  std::vector<std::pair<double, std::size_t>> remainders;
  std::int64_t given = 0;
  for (std::size_t t = 0; t < n; ++t) {
    if (!meshed[t]) continue;
    const double share = spare * weight[t] / sum;
    out[t] = kLeastTileVertices + static_cast<std::int32_t>(std::floor(share));
    given += out[t];
    remainders.push_back({share - std::floor(share), t});
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  for (std::size_t k = 0; given < total; ++k, ++given) ++out[remainders[k % remainders.size()].second];
  return out;
}

std::int32_t verticesOwnedBelow(const SurveyBorders& borders, std::int32_t tile, const std::vector<char>& meshed) {
  const TileGrid& g = borders.grid;
  const std::int32_t c = g.column(tile), r = g.row(tile);
  auto lower = [&](std::int32_t cc, std::int32_t rr) {
    return cc >= 0 && rr >= 0 && cc < g.columns && rr < g.rows && g.index(cc, rr) < tile && meshed[g.index(cc, rr)];
  };
  std::vector<Point2> sites;
  std::vector<double> heights;
  tileOutline(borders, tile, sites, heights);
  std::int32_t owned = 0;
  // Only this tile's own outline is needed: a vertex's place on it (a side, or a node) says which
  // tiles share it.
  for (const Point2& p : sites) {
    const bool left = p.x == g.lineX(c), right = p.x == g.lineX(c + 1);
    const bool bottom = p.y == g.lineY(r), top = p.y == g.lineY(r + 1);
    if ((left || right) && (bottom || top)) {
      const std::int32_t i = left ? c : c + 1, j = bottom ? r : r + 1;  // the node
      owned += lower(i - 1, j - 1) || lower(i, j - 1) || lower(i - 1, j) || lower(i, j) ? 1 : 0;
    } else {
      owned += (left && lower(c - 1, r)) || (right && lower(c + 1, r)) || (bottom && lower(c, r - 1)) || (top && lower(c, r + 1)) ? 1 : 0;
    }
  }
  return owned;
}

std::vector<std::int32_t> budgetsForMergedCount(const SurveyBorders& borders, const std::vector<std::int32_t>& allocation,
                                                const std::vector<char>& meshed) {
  std::vector<std::int32_t> out = allocation;
  for (std::int32_t t = 0; t < borders.grid.tiles(); ++t)
    if (meshed[t]) out[t] += verticesOwnedBelow(borders, t, meshed);
  return out;
}

}  // namespace olsa::tiling
