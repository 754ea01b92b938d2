#pragma once
// Islands of the data: small connected components of the points away from the rest (a fragment
// seen through a gap, a detail the scan cut off). Left out of the mesh, an island's points lie as
// far from it as the island lies from the other data, not a reach away: the support prices them so.

#include <cstdint>
#include <utility>
#include <vector>

namespace olsa::annealing {

/// The cell grid of the support: ns x nt cells of side `cell`, cell (a, b) at index a * nt + b.
struct CellGrid {
  std::int64_t ns = 0, nt = 0;
  double cell = 0.0;
};

/// Per cell of `grid`, the far islands' points in it times their squared distance to the other data
/// beyond `reach`, per unit of projected area; empty when no island lies farther than four reaches.
/// `sorted_entries`: every point as (cell index, height), sorted. Components join cells up to two
/// apart whose points' heights are less than two cells apart; an island is a component other than
/// the largest with 3 points to a twentieth of all.
std::vector<float> islandMass(const std::vector<std::pair<std::uint32_t, float>>& sorted_entries, const CellGrid& grid,
                              double reach);

}  // namespace olsa::annealing
