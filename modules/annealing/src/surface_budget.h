#pragma once
// The data domain's vertex budget: the output holds only the vertices that surface triangles use
// (SplineModel::isSurface), so after annealing the budget is made exact on those.

#include "spline_model.h"

#include <cstdint>
#include <vector>

namespace olsa::annealing {

/// Per vertex slot: 1 if a surface triangle uses it.
std::vector<char> usedBySurface(const SplineModel& model);

/// Until exactly `vertices` vertices are used by surface triangles, a vertex no surface triangle
/// uses (or, when it cannot move, a new vertex) goes to the worst point of the costliest surface
/// triangle (then of any triangle with points); a change is kept only when it adds exactly one
/// used vertex and leaves no new unused one. Unused hull corners and fixed sites (ids below
/// `fixed_vertices`) stay in the triangulation but not in the output. False when no triangle is
/// left to try.
bool spendBudgetOnSurface(SplineModel& model, std::int32_t vertices, std::int32_t fixed_vertices, HeightMode mode);

}  // namespace olsa::annealing
