#pragma once
// The vertices on the tile borders of a survey, decided once for both tiles of every side: the
// grid nodes' heights (a least-squares plane of the points around the node), then each side's
// vertices, a 1D least-squares polyline of the points in a strip along it (border_polyline.h)
// with the nodes as its ends. Both tiles take these vertices as fixed outline
// (annealing::Options::outline_sites), so their meshes meet edge to edge.

#include <olsa/tiling/tile_grid.h>

#include <cstdint>
#include <vector>

namespace olsa::tiling {

/// A point of the survey near a grid line (in the survey frame).
struct StripPoint {
  Point2 site;
  double height = 0.0;
};

/// The vertices of one side, from its lower node to its upper one (increasing x or y), both
/// nodes included.
struct SideVertices {
  std::vector<Point2> sites;
  std::vector<double> heights;
};

struct BorderOptions {
  double strip_spacings = 2.0;          ///< the strip's half width, in point spacings
  double knots_per_sqrt_vertex = 0.5;   ///< vertices inside a side: this * sqrt(mean budget of its tiles) - 1
  double min_gap_spacings = 0.5;        ///< least distance between a side's vertices, in point spacings
  double height_prior = 0.5;            ///< as annealing::Options::height_prior, for the side heights
};

struct SurveyBorders {
  TileGrid grid;
  /// Node (i, j), i in [0, columns], j in [0, rows]: index j * (columns + 1) + i.
  std::vector<double> node_heights;
  /// Side from node (i, j) to (i + 1, j): index j * columns + i, j in [0, rows].
  std::vector<SideVertices> horizontal;
  /// Side from node (i, j) to (i, j + 1): index j * (columns + 1) + i, j in [0, rows).
  std::vector<SideVertices> vertical;
};

/// The points of a tile within `half_width` of one of its sides: what the borders need from it.
/// Appended to `out`.
void appendStripPoints(const TileGrid& grid, std::int32_t tile, const std::vector<Point2>& sites,
                       const std::vector<double>& heights, double half_width, std::vector<StripPoint>& out);

/// Every node height and side of the grid from the strip points of the tiles (in any order: the
/// result does not depend on it), the tiles' vertex budgets (indexed by tile) and the survey's
/// point spacing. A node and a side depend only on the strips of the tiles around them (a node:
/// its up to four tiles; a side: its two), so a process that holds the strips of its tiles'
/// neighbours decides their borders as every other process does. A node with no point within two
/// strip widths takes the mean of the 8 nearest strip points of its tiles, else the mean of
/// `tile_heights` over its tiles (per tile, NaN for a tile without points; empty: 0). With
/// `for_tiles` (tile indices), only the nodes and sides of those tiles are decided (a process's
/// own: the others' stay empty); empty: all. Throws std::invalid_argument on a bad grid, budget
/// count or option.
SurveyBorders decideBorders(const TileGrid& grid, std::vector<StripPoint> strips, const std::vector<std::int32_t>& budgets,
                            double spacing, const BorderOptions& options, const std::vector<double>& tile_heights = {},
                            const std::vector<std::int32_t>& for_tiles = {});

/// Tile `tile`'s outline, counter-clockwise from its lower left node (each vertex once).
void tileOutline(const SurveyBorders& borders, std::int32_t tile, std::vector<Point2>& sites, std::vector<double>& heights);

}  // namespace olsa::tiling
