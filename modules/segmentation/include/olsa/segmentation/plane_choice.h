#pragma once
// The automatic projection plane of one height field: the least-squares plane, or the plane
// normal to a coordinate axis where that one folds clearly less. A range scan stored in its
// scanner's frame (Stanford's PLYs, a depth image's cloud) is a height field along the scanner's
// axis; its least-squares plane can be tens of degrees off it (an oblique view, an elongated
// object), and the sheets it folds over become webbing and lost points. Airborne tiles are
// height fields along z. Which plane folds less is measured by the fold-over check
// (checkHeightField) of each candidate's projection.

#include <olsa/geometry/projection.h>
#include <olsa/segmentation/height_field_check.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace olsa::segmentation {

struct PlaneCandidate {
  std::string name;            ///< "least-squares", "x axis", "y axis", "z axis"
  Eigen::Vector3d normal;      ///< unit; an axis candidate takes the sign facing the least-squares normal
  double folded_share = 0.0;   ///< HeightFieldCheck::foldedShare of the projection
};

struct AutomaticPlane {
  geometry::PlaneChoice choice;          ///< Kind::LeastSquares or Kind::Normal
  std::string name;                      ///< the chosen candidate's name
  std::vector<PlaneCandidate> candidates;  ///< least-squares first, then z, y, x
  geometry::HeightFieldProblem problem;  ///< the points projected onto the chosen plane
  HeightFieldCheck check;                ///< its fold-over check
};

/// An axis candidate replaces the least-squares plane only if its folded share is below
/// `relative` times the plane's and lower by more than `absolute` (so that a tie, as on a flat
/// tile, keeps the least-squares plane); the lowest such axis wins, ties in the order z, y, x.
/// Throws std::invalid_argument (from the projection) for fewer than 3 points.
AutomaticPlane chooseProjectionPlane(const std::vector<Eigen::Vector3d>& points, double relative = 0.8,
                                     double absolute = 0.002);

}  // namespace olsa::segmentation
