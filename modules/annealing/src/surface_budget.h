#pragma once
// The data domain's vertex budget: the output holds only the vertices that surface triangles use
// (SplineModel::isSurface), so after annealing the budget is made exact on those.

#include "spline_model.h"

#include <cstdint>
#include <vector>

namespace olsa::annealing {

/// Per vertex slot: 1 if a surface triangle uses it.
std::vector<char> usedBySurface(const SplineModel& model);

/// Until exactly `vertices` vertices are used by surface triangles, a vertex goes to the worst
/// point of one of the `candidates_per_vertex` costliest untried surface triangles (then of any
/// triangle with points): an unused vertex (neither a hull corner nor a fixed site, ids below
/// `fixed_vertices`) moved there or a new one, whichever change of all adds exactly one used vertex
/// and no unused one at the lowest E. Unused hull corners and fixed sites stay in the triangulation
/// but not in the output. False when no triangle is left to try.
bool spendBudgetOnSurface(SplineModel& model, std::int32_t vertices, std::int32_t fixed_vertices, HeightMode mode,
                          std::size_t candidates_per_vertex);

}  // namespace olsa::annealing
