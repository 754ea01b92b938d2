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

namespace olsa::stitching {

/// Median distance from a point to its nearest other point (in 2D; up to `sample` points,
/// evenly spaced in index order, are measured). 0 for fewer than two distinct points.
double medianSpacing(const std::vector<geometry::Point2>& points, std::size_t sample = 2000);

struct TrimOptions {
  double min_area = 4.0;  ///< only triangles larger than min_area * spacing^2 are candidates
  /// A candidate goes when less than this share of its area is covered by data: the area within
  /// about one spacing of a point (cells of 1.5 spacings holding a point, grown by one cell). 0
  /// takes the point rule instead: only triangles without a single point go.
  double min_coverage = 0.5;
};

/// Share of triangle (a, b, c) covered by data in the sense of TrimOptions::min_coverage (about 64
/// samples or more, evenly spread over the triangle). Exposed for tests.
double dataCoverage(const geometry::Point2& a, const geometry::Point2& b, const geometry::Point2& c,
                    const std::vector<geometry::Point2>& points, double spacing);

/// Per triangle of a 2D triangulation (counter-clockwise `triangles` over `vertices`): true if it
/// is kept. A triangle goes when no data point lies in it (closed triangle, exact orient2d; the
/// data points its corners sit on do not count: hull corners are data points) or, with
/// options.min_coverage > 0, when data covers less than that share of it; when its
/// area exceeds options.min_area * spacing^2 and it is reached from the outer boundary through
/// such triangles (peeling: no holes open inside a shell), unless a vertex would be left without
/// any triangle (the vertex count stays exact).
std::vector<char> keepSupportedTriangles(const std::vector<geometry::Point2>& vertices,
                                         const std::vector<std::array<std::int32_t, 3>>& triangles,
                                         const std::vector<geometry::Point2>& points, double spacing,
                                         const TrimOptions& options = {});

}  // namespace olsa::stitching
