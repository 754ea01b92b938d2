#pragma once
// Trimming a shell to its data. The optimizer triangulates the convex hull of a sub-domain's
// projection (paper, section 3); where the projection is not convex (between a dragon's legs, or
// the far side of a cap of a non-convex object) the hull is spanned by "webbing": triangles
// without a single point that float over empty space and would overlap the neighbouring shells.
// Removing them changes neither E nor any point's residual (they hold no point), and lets the
// stitching follow the data's own outline.

#include <olsa/geometry/predicates.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace olsa::topology {

/// Median distance from a point to its nearest other point (in 2D; up to `sample` points,
/// evenly spaced in index order, are measured). 0 for fewer than two distinct points.
double medianSpacing(const std::vector<geometry::Point2>& points, std::size_t sample = 2000);

struct TrimOptions {
  double min_area = 4.0;  ///< only triangles larger than min_area * spacing^2 are candidates
};

/// Per triangle of a 2D triangulation (counter-clockwise `triangles` over `vertices`): true if it
/// is kept. A triangle goes when no data point lies in it (closed triangle, exact orient2d; the
/// data points its corners sit on do not count: hull corners are data points), its
/// area exceeds options.min_area * spacing^2 and it is reached from the outer boundary through
/// such triangles (peeling: no holes open inside a shell), unless a vertex would be left without
/// any triangle (the vertex count stays exact).
std::vector<char> keepSupportedTriangles(const std::vector<geometry::Point2>& vertices,
                                         const std::vector<std::array<std::int32_t, 3>>& triangles,
                                         const std::vector<geometry::Point2>& points, double spacing,
                                         const TrimOptions& options = {});

}  // namespace olsa::topology
