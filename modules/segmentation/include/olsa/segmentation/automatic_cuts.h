#pragma once
// Automatic half-space cutting (`-cuts halfspaces`): the half-spaces of paper section 2 chosen
// without a person.
//
// A cloud that passes the check a single scan must pass (kMaxFoldedShare over its least-squares
// plane, which range scans and airborne LiDAR pass and closed objects fail by far; docs/benchmarks.md,
// "Fold shares") needs no cut: it is one height field, as without -cuts. Otherwise,
// greedy, in the paper's own model (cuts applied in order, each splitting what is left):
//   while what is left is not a height field over its least-squares plane,
//     for each candidate direction n (the 26 directions of a cube in the principal frame of what
//     is left), find by bisection the largest cap {x : n . x >= c} whose points pass the
//     height-field check projected along n and, optionally, face n: at most max_steep_share of
//     them have a normal (estimateNormals) more than max_normal_angle away from +-n (the fold
//     check alone accepts a hemisphere, whose rim is a vertical wall over its plane, and thin
//     slabs of a closed surface, whose hull is then spanned by a lid); when no cap of
//     min_points passes, the angle is relaxed to 75 and then 90 degrees;
//     cut off the largest of these caps (ties: the first direction);
//   what is left at the end may also be a handful of stragglers (at most min_points or 0.5 % of
//   the points) that no cap takes: they are the last sub-domain.
// Every cap passes the check over its own cut plane by construction, so every sub-domain of
// applyCuts(points, cuts) is a height field under the same check. The result is deterministic.

#include <olsa/segmentation/half_space_cuts.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace olsa::segmentation {

struct AutoCutOptions {
  double scan_folded_share = 0.2;  ///< the whole cloud within this share: no cut (segmentation::kMaxFoldedShare)
  double max_folded_share = 0.02;  ///< checkHeightField's share for caps, stricter than a single scan's limit
  /// Degrees between a point's normal and the projection direction beyond which it is steep; 90
  /// (default) turns the normal test off: a stricter angle keeps walls out of the caps but gives
  /// many more sub-domains, whose seams the stitching does not all close (docs/benchmarks.md, "Closed
  /// objects", "Choices measured on these three").
  double max_normal_angle = 90.0;
  double max_steep_share = 0.05;   ///< share of points beyond max_normal_angle that a cap may hold
  /// Share of a cap's points that may lie outside the convex hull of its rim (the points along the
  /// cut) in projection; 1 turns the test off. A cap larger than a hemisphere overhangs its plane.
  double max_overhang_share = 0.01;
  int normal_neighbours = 12;      ///< k of the normal estimation
  double spread_cells = 5.0;       ///< checkHeightField's fold threshold
  std::size_t min_points = 20;     ///< a cap must have at least this many points to count as progress
  int max_cuts = 64;
  int bisection_steps = 10;
};

struct AutoCutResult {
  std::vector<HalfSpace> cuts;
  bool complete = false;        ///< every sub-domain passes the check (false: gave up, see message)
  std::string message;          ///< why it gave up
};

/// Chooses cuts for `points` (finite; re-centre UTM-sized coordinates before calling).
AutoCutResult chooseCuts(const std::vector<Eigen::Vector3d>& points, const AutoCutOptions& options = {});

/// Whether the points with these indices are a height field projected along `normal`
/// (least-squares plane if `normal` is zero), by checkHeightField.
bool isHeightFieldAlong(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices,
                        const Eigen::Vector3d& normal, const AutoCutOptions& options);

/// checkHeightField's folded share of the points with these indices projected along `normal`
/// (least-squares plane if zero); 1 for fewer than 3 points.
double foldedShareAlong(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& indices,
                        const Eigen::Vector3d& normal, double spread_cells = 5.0);

}  // namespace olsa::segmentation
