#pragma once
// One height field of the reconstruction pipeline (surface::reconstruct, scan_pipeline.h): 3D
// points (double precision) + a choice of projection plane -> the projected problem the optimizer
// sees; the optimizer's result -> its vertices mapped back to 3D in double precision.
//
// Precision: before anything else every point is re-centred on a pivot (the first finite point),
// in double precision; the plane fit, the projection and the optimization all work on the
// re-centred coordinates, and the pivot is added back to the final vertices only. Airborne LiDAR
// in UTM coordinates (~5e6 m) therefore keeps its centimetres, and a cloud shifted by a constant
// whose coordinates stay exactly representable gives the same mesh, shifted.
//
// Orientation: the frame (u, v, n) is right-handed and every triangle is counter-clockwise in
// (u, v), i.e. its normal (b - a) x (c - a) points along +n, the projection plane's normal.
//
// Failures throw std::invalid_argument with a message starting "olsa:" (no finite point, fewer
// than 3 usable points, a bad plane, collinear or too few distinct sites, a vertex budget below
// the hull size or above the distinct sites, bad option values).

#include <olsa/annealing/approximate.h>
#include <olsa/geometry/projection.h>
#include <olsa/segmentation/height_field_check.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace olsa::surface {

// The projection (re-centring, plane choice, sites and heights) is geometry's.
using geometry::HeightFieldProblem;
using geometry::PlaneChoice;
using geometry::projectHeightField;

/// The reconstruction: the optimizer's result plus the 3D mesh.
struct HeightFieldResult {
  annealing::Result result;                          ///< in the frame: sites, heights, triangles, statistics
  geometry::ProjectionFrame frame;                         ///< world frame used (see HeightFieldProblem::worldFrame)
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();   ///< that frame's plane a, b, c, d (unit normal = n)
  std::vector<Eigen::Vector3d> vertices;             ///< world coordinates, double precision
  std::vector<std::array<std::int32_t, 3>> triangles; ///< counter-clockwise seen from +n
  std::size_t skipped_points = 0;                    ///< non-finite input points dropped
  const annealing::Statistics& statistics() const { return result.stats; }
};

/// Maps an optimizer result on `problem` back to 3D.
HeightFieldResult toHeightFieldResult(const HeightFieldProblem& problem, annealing::Result result);

/// The refusal of points that fold over their projection plane (a std::invalid_argument, so that a
/// caller can tell it apart and name its own ways out).
struct NotAHeightField : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Throws NotAHeightField ("olsa: ... is not a height field ...", with the share of folded cells,
/// the number of points in them and where they are) unless the projected points pass
/// segmentation::checkHeightField with at most `max_folded_share` folded cells.
void requireHeightField(const HeightFieldProblem& problem, double max_folded_share);
/// The same with the check already made (segmentation::checkHeightField of problem.domain).
void requireHeightField(const HeightFieldProblem& problem, const segmentation::HeightFieldCheck& check, double max_folded_share);

}  // namespace olsa::surface
