#pragma once
// Cutting a cloud into height-field sub-domains with half-spaces (paper, section 2).
//
// A cut is an oriented plane; its half-space is the side its normal points to. Cuts are applied
// in order to what is left: cut i splits the current remainder into the points inside its
// half-space, which become a sub-domain projected orthogonally onto cut i's plane (normal = the
// cut's normal), and the rest, which the next cut splits again. What no cut selects is the last
// sub-domain, projected onto its own least-squares plane.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::segmentation {

/// The half-space normal . x + offset >= 0 (normal of unit length).
struct HalfSpace {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;

  /// a x + b y + c z + d >= 0. Throws std::invalid_argument for a zero or non-finite normal.
  static HalfSpace fromPlane(double a, double b, double c, double d);
  /// The side of the plane through `point` that `normal` points to.
  static HalfSpace fromPointNormal(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  bool contains(const Eigen::Vector3d& x) const { return normal.dot(x) + offset >= 0.0; }
};

/// Parses a cut file: one cut per line, either `a b c d` (the plane a x + b y + c z + d = 0, the
/// half-space a x + b y + c z + d >= 0) or `px py pz nx ny nz` (a point on the plane and the
/// normal pointing into the half-space). Blank lines and `#` comments are skipped; CRLF accepted.
/// Throws std::invalid_argument naming the line for anything else.
std::vector<HalfSpace> parseCuts(const std::string& text);

/// One sub-domain: the indices of its points and how to project them.
struct SubDomainSelection {
  std::vector<std::size_t> indices;
  bool has_plane = false;              ///< false: use the least-squares plane of the points
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< projection normal when has_plane
  int cut = -1;                        ///< the cut that selected it, -1 for the remainder
};

/// Applies the cuts in order (see above). Empty selections are dropped; the remainder is last.
std::vector<SubDomainSelection> applyCuts(const std::vector<Eigen::Vector3d>& points, const std::vector<HalfSpace>& cuts);

}  // namespace olsa::segmentation
