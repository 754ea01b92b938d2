#pragma once
// Initial configurations (paper 3.1 and greedy insertion) for the annealer.
#include "spline_model.h"

#include "random.h"

#include <memory>

namespace olsa::annealing {

/// The vertices every configuration starts from: the hull corners and any fixed sites (the
/// coarser level of a hierarchy), with their heights. Vertex ids 0..size-1 follow this order
/// (duplicates merged into the first).
struct StartVertices {
  std::vector<Point2> sites;
  std::vector<double> heights;
  /// The first `outline` start vertices are a fixed outline (Options::outline_sites): their
  /// heights are locked and no other vertex goes on the domain's boundary.
  std::int32_t outline = 0;
};

/// The start vertices plus random distinct data sites up to `vertices`; Delaunay; data heights.
std::unique_ptr<SplineModel> randomConfiguration(const SubDomain& domain, const StartVertices& start,
                                                 std::int32_t vertices, double height_prior, Random& random);

/// The start vertices, then greedy insertion up to `vertices`: into the triangle with the largest sum of
/// squared residuals (Greedy) or the largest |residual| (GreedyMax), its worst point. Heights by
/// `mode` (least squares: the new vertex's closed-form optimum, and a global refit at the end).
std::unique_ptr<SplineModel> greedyConfiguration(const SubDomain& domain, const StartVertices& start,
                                                 std::int32_t vertices, InitMode rule, HeightMode mode,
                                                 double height_prior, Random& random);

}  // namespace olsa::annealing
