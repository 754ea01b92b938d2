#include <olsa/tiling/tile_grid.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace olsa::tiling {

namespace {

/// The cell of v among `count` cells of `size` from 0, the last one closed; -1 outside. The
/// division only guesses: the comparisons with the grid lines decide.
std::int32_t cellOf(double v, double size, std::int32_t count) {
  const auto line = [size](std::int32_t i) { return static_cast<double>(i) * size; };
  if (!(v >= 0.0) || v > line(count)) return -1;
  double guess = std::floor(v / size);
  guess = std::min(std::max(guess, 0.0), static_cast<double>(count - 1));
  auto c = static_cast<std::int32_t>(guess);
  while (c > 0 && v < line(c)) --c;
  while (c + 1 < count && v >= line(c + 1)) ++c;
  return c;
}

}  // namespace

std::int32_t TileGrid::tileOf(const Point2& p) const {
  const std::int32_t c = cellOf(p.x, tile_width, columns), r = cellOf(p.y, tile_height, rows);
  return c < 0 || r < 0 ? -1 : index(c, r);
}

void validateGrid(const TileGrid& g) {
  if (!(g.tile_width > 0.0 && std::isfinite(g.tile_width) && g.tile_height > 0.0 && std::isfinite(g.tile_height)))
    throw std::invalid_argument("olsa: tile sizes must be finite and > 0");
  if (g.columns < 1 || g.rows < 1) throw std::invalid_argument("olsa: a tile grid needs at least one column and one row");
  if (static_cast<std::int64_t>(g.columns) * g.rows > 0x7FFFFFFF)
    throw std::invalid_argument("olsa: too many tiles (" + std::to_string(g.columns) + " x " + std::to_string(g.rows) + ")");
}

}  // namespace olsa::tiling
