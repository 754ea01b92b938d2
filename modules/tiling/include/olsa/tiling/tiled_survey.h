#pragma once
// A survey too big for one field: a grid of tiles, each annealed on its own with the vertices on
// its borders fixed (survey_borders.h), so that the tiles' meshes join without a crack or a
// T-junction. The points come from a loader, tile by tile, so a caller can stream them from
// files: what is held at once is the tiles being annealed plus the strips along the borders.
// Tile i is annealed with seed = options.tile.seed + i, so the meshes do not depend on the
// number of threads (or of processes sharing the tiles).

#include <olsa/annealing/approximate.h>
#include <olsa/tiling/survey_borders.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace olsa::tiling {

/// A tile's points in the survey frame, each inside the tile (TileGrid::tileOf).
struct TilePoints {
  std::vector<Point2> sites;
  std::vector<double> heights;
};

/// Gives tile i's points; called from several threads at once (at most twice per tile: for the
/// strips, then for the annealing). It may throw std::runtime_error naming what failed.
using TileLoader = std::function<TilePoints(std::int32_t tile)>;

struct SurveyOptions {
  annealing::Options tile;     ///< for every tile; `vertices` is its budget, outline_sites are set per tile
  BorderOptions border;
  std::size_t min_points = 3;  ///< a tile with fewer points is not meshed (its borders are still decided)
  unsigned threads = 0;        ///< tiles annealed at once; 0: hardware concurrency
  /// With more than 0, the first pass also measures each tile's complexity at this many vertices
  /// (survey_budget.h: tileComplexity, complexityVertices), for a survey total split by need.
  std::int32_t complexity_vertices = 0;
  /// Each tile the fewest vertices whose vertical error (RMS or max |residual|) is at most this
  /// (annealing::approximateToError inside its outline); the budgets then only size the borders.
  std::optional<double> max_error;
  annealing::ErrorNorm max_error_norm = annealing::ErrorNorm::Rms;
};

struct TileResult {
  bool meshed = false;
  std::size_t points = 0;
  std::int32_t outline_vertices = 0;
  /// Outline vertices a lower tile owns (survey_budget.h: verticesOwnedBelow): the merged mesh
  /// has the sum over meshed tiles of result.sites.size() - owned_below vertices.
  std::int32_t owned_below = 0;
  annealing::Result result;  ///< in the survey frame; the first outline_vertices vertices are the outline
};

struct SurveyResult {
  SurveyBorders borders;
  double spacing = 0.0;  ///< the survey's point spacing, sqrt(area of the meshed tiles / points)
  std::vector<TileResult> tiles;
};

/// Decides the borders from every tile's strip points, then anneals every tile with at least
/// `options.min_points` points with its budget (`budgets`, indexed by tile). Throws
/// std::invalid_argument naming the tile when a tile cannot be meshed (e.g. a budget below its
/// outline), or what the loader threw. The three steps below, for all tiles on this machine.
SurveyResult approximateSurvey(const TileGrid& grid, const TileLoader& load, const std::vector<std::int32_t>& budgets,
                               const SurveyOptions& options);
/// The same with an error bound for every tile (`options.max_error`, which must be set): each tile
/// gets the vertices it needs (estimateBudgets sizes its borders first), so the survey's error
/// meets the bound too (RMS: a weighted mean of squares; max: the largest).
SurveyResult approximateSurveyToError(const TileGrid& grid, const TileLoader& load, SurveyOptions options);
/// The same with `total` vertices for the whole merged mesh, exactly: split over the meshed tiles
/// by their complexity (splitSurveyBudget), the borders decided for that split, then every tile
/// topped up by the border vertices its neighbours own (budgetsForMergedCount).
SurveyResult approximateSurvey(const TileGrid& grid, const TileLoader& load, std::int32_t total, SurveyOptions options);

// --- The same in steps, for tiles shared among processes (each takes some tiles; the summaries
// --- of all are combined before the borders; every process decides the same borders) ---------

/// What the borders need from tiles: each tile's point count, and the points near its sides.
struct SurveySummary {
  std::vector<std::size_t> points;  ///< per tile of the grid (0 for tiles not summarized)
  std::vector<StripPoint> strips;
  std::vector<double> complexity;   ///< per tile, with SurveyOptions::complexity_vertices (else 0)
  std::vector<double> height_sums;  ///< per tile, the sum of its points' heights
};
/// The first pass over `tiles` (indices), on options.threads threads.
SurveySummary summarizeTiles(const TileGrid& grid, const TileLoader& load, const std::vector<std::int32_t>& tiles,
                             const SurveyOptions& options);
/// The borders from the summary of every tile (the points and height sums of all; the strips of
/// all in any order, or of the tiles around those whose borders are wanted: see decideBorders),
/// and the survey's spacing (sqrt of the meshed tiles' area per point).
SurveyBorders decideSurveyBorders(const TileGrid& grid, SurveySummary all, const std::vector<std::int32_t>& budgets,
                                  const SurveyOptions& options, double& spacing, const std::vector<std::int32_t>& for_tiles = {});
/// The second pass over `tiles`: each with at least options.min_points points (`points`, per
/// tile of the grid) annealed inside its outline; one result per tile of `tiles`, in its order.
/// For options.max_error: each meshed tile's vertex count estimated from its complexity
/// (measured at kErrorComplexityVertices) as C / (bound^2 points), at least kLeastTileVertices:
/// what its borders are sized for before the tile's own search.
std::vector<std::int32_t> estimateBudgets(const SurveySummary& all, const SurveyOptions& options);
inline constexpr std::int32_t kErrorComplexityVertices = 64;
/// Per tile of the grid: whether it has options.min_points points or more (it is meshed).
std::vector<char> meshedTiles(const SurveySummary& all, const SurveyOptions& options);
/// A survey total split by complexity and topped up for an exact merged count (see the
/// approximateSurvey overload): the split (allocation) and, after the borders, the budgets.
std::vector<std::int32_t> splitSurveyTotal(const SurveySummary& all, std::int32_t total, const SurveyOptions& options);
std::vector<TileResult> annealTiles(const TileGrid& grid, const SurveyBorders& borders, const TileLoader& load,
                                    const std::vector<std::int32_t>& budgets, const std::vector<std::size_t>& points,
                                    const std::vector<std::int32_t>& tiles, const SurveyOptions& options);

/// The tiles' meshes as one: vertices at one position (the tiles' shared border vertices) merged.
struct MergedMesh {
  std::vector<Point2> sites;
  std::vector<double> heights;
  std::vector<std::array<std::int32_t, 3>> triangles;
  /// Positions met in two tiles with two heights (never, for borders decided once).
  std::size_t height_conflicts = 0;
};
MergedMesh mergeTiles(const std::vector<TileResult>& tiles);

/// The seams of a merged mesh: edges in one triangle that do not lie on the survey's outer
/// boundary (a crack, a T-junction or an unmeshed tile's side) and edges in more than two.
struct SeamReport {
  std::size_t edges = 0;
  std::size_t outer_edges = 0;      ///< on the grid's outer boundary, in one triangle: fine
  std::size_t open_edges = 0;       ///< in one triangle, inside the grid
  std::size_t non_manifold_edges = 0;
};
SeamReport checkSeams(const MergedMesh& mesh, const TileGrid& grid);

}  // namespace olsa::tiling
