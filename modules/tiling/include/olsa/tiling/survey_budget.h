#pragma once
// A vertex total for a whole survey (olsa_tiles -vertices): split over the tiles by how much
// each needs, then topped up so that the merged mesh has exactly that many vertices.

#include <olsa/tiling/survey_borders.h>

#include <cstdint>
#include <vector>

namespace olsa::tiling {

/// The fewest vertices a meshed tile gets from a split.
inline constexpr std::int32_t kLeastTileVertices = 16;

/// The greedy start's vertex count that measures complexity for a survey total: twice a tile's
/// mean share, at least 16 and at most 8192.
std::int32_t complexityVertices(std::int32_t total, std::int32_t tiles);

/// How many vertices a tile's points need, as C in E(V) ~ C / V: E of the greedy start (hull
/// domain, least-squares heights) at `vertices` vertices (fewer for tiny tiles), times that
/// count. Measured near the count the tile will get, since that is where the rate matters: on the
/// airborne tiles of docs/benchmarks.md ("Tiled surveys") 1 / V fits better than the 1 / V^2 of a
/// smooth surface. 0 for fewer than 3 points or collinear ones.
double tileComplexity(const std::vector<Point2>& sites, const std::vector<double>& heights, std::int32_t vertices);

/// `total` vertices over the tiles with `meshed` set, in proportion to the square root of their
/// complexity (which minimizes the sum of C_t / V_t), at least kLeastTileVertices each (evenly
/// when every complexity is 0); largest remainders, ties by tile index. Throws
/// std::invalid_argument when total is below kLeastTileVertices per meshed tile.
std::vector<std::int32_t> splitSurveyBudget(const std::vector<double>& complexity, const std::vector<char>& meshed,
                                            std::int32_t total);

/// How many of `tile`'s outline vertices a lower meshed tile's outline holds too (a vertex on a
/// border belongs to the lowest meshed tile whose outline holds it): the merged mesh has
/// sum over meshed tiles of (vertices - this). Needs only the tile's own outline and `meshed`.
std::int32_t verticesOwnedBelow(const SurveyBorders& borders, std::int32_t tile, const std::vector<char>& meshed);

/// Tile budgets under which the merged mesh has exactly sum(allocation) vertices: every meshed
/// tile gets one vertex more for each outline vertex a lower tile owns (verticesOwnedBelow).
std::vector<std::int32_t> budgetsForMergedCount(const SurveyBorders& borders, const std::vector<std::int32_t>& allocation,
                                                const std::vector<char>& meshed);

}  // namespace olsa::tiling
