#pragma once
// The grid a survey is cut into: equal tiles in the survey frame (world coordinates minus the
// grid's origin, which the caller chooses), every point in exactly one tile.

#include <olsa/geometry/predicates.h>

#include <cstdint>

namespace olsa::tiling {

using geometry::Point2;

struct TileGrid {
  double tile_width = 1.0, tile_height = 1.0;
  std::int32_t columns = 1, rows = 1;

  std::int32_t tiles() const { return columns * rows; }
  std::int32_t index(std::int32_t column, std::int32_t row) const { return row * columns + column; }
  std::int32_t column(std::int32_t tile) const { return tile % columns; }
  std::int32_t row(std::int32_t tile) const { return tile / columns; }
  /// Grid line i (j): the one double every tile and border uses for it.
  double lineX(std::int32_t i) const { return static_cast<double>(i) * tile_width; }
  double lineY(std::int32_t j) const { return static_cast<double>(j) * tile_height; }
  /// The tile holding p: [lineX(c), lineX(c + 1)) x [lineY(r), lineY(r + 1)), the last column
  /// and row closed; -1 outside the grid.
  std::int32_t tileOf(const Point2& p) const;
};

/// Throws std::invalid_argument unless the tile sizes are finite and > 0, the counts >= 1 and the
/// tile count fits an int32.
void validateGrid(const TileGrid& grid);

}  // namespace olsa::tiling
