#pragma once
// Plane frames and the projection of a 3D cloud onto a plane: 2D sites plus heights (a height
// field's samples) and back.
//
// Everything is computed in double precision after re-centring on the data: airborne LiDAR comes
// in UTM coordinates (~5e6 m), where float32 is quantized to 0.5 m and a naive covariance in
// double loses most of its digits.

#include <olsa/geometry/predicates.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::geometry {

/// An orthonormal, right-handed frame (u, v, n) at `origin`: world = origin + s*u + t*v + h*n.
struct ProjectionFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();

  Eigen::Vector3d toWorld(double s, double t, double h) const { return origin + s * u + t * v + h * n; }
  /// (s, t, h) of a world point.
  Eigen::Vector3d toLocal(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - origin;
    return {d.dot(u), d.dot(v), d.dot(n)};
  }
};

/// Points of a height field in its projection frame: sites (s, t) and heights h, one each.
struct SubDomain {
  std::vector<Point2> sites;
  std::vector<double> heights;
};

/// The bounding box of a sub-domain: its sites' extent in (s, t) and its heights' range.
struct SubDomainBounds {
  double lo_s = 0.0, hi_s = 0.0, lo_t = 0.0, hi_t = 0.0, lo_h = 0.0, hi_h = 0.0;
  /// The area of the (s, t) box, at least 1e-300.
  double area() const;
};
/// All zero for an empty sub-domain.
SubDomainBounds boundsOf(const SubDomain& domain);

/// Mean of the points, computed relative to the first point (exact-ish at UTM offsets).
/// Throws std::invalid_argument when `points` is empty or holds a non-finite coordinate.
Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points);

/// Least-squares plane by PCA of the re-centred points: origin = centroid, n = eigenvector of the
/// smallest eigenvalue, u = of the largest, v = n x u. Orientation is deterministic: n and u each
/// get a positive largest-magnitude component (the first one on ties). Throws
/// std::invalid_argument for fewer than 3 points or non-finite coordinates.
ProjectionFrame fitLeastSquaresPlane(const std::vector<Eigen::Vector3d>& points);

/// Frame of the plane a*x + b*y + c*z + d = 0 (n = (a, b, c) normalized, its sign kept); origin =
/// the centroid of `points` projected onto the plane (or the plane point nearest the world origin
/// if `points` is empty); u = the world axis least aligned with n, made orthogonal to n.
/// Throws std::invalid_argument if (a, b, c) is zero or a coefficient is not finite.
ProjectionFrame frameFromPlane(const Eigen::Vector4d& abcd, const std::vector<Eigen::Vector3d>& points);

/// Sites (s, t) and heights h of the points in `frame`.
SubDomain toSites(const std::vector<Eigen::Vector3d>& points, const ProjectionFrame& frame);

/// The finite points of a cloud re-centred on the first of them, in double precision.
struct Recentred {
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  ///< the first finite point (zero if none)
  std::vector<Eigen::Vector3d> points;              ///< finite points minus the pivot, in input order
  std::vector<std::size_t> kept;                    ///< input index of each (if asked for)
  std::size_t skipped = 0;                          ///< points dropped for a NaN or Inf coordinate
};
Recentred recentre(const std::vector<Eigen::Vector3d>& points, bool keep_indices = false);

/// How the projection plane is chosen.
struct PlaneChoice {
  enum class Kind : std::uint8_t {
    LeastSquares,  ///< the least-squares plane of the points (PCA); see fitLeastSquaresPlane
    Plane,         ///< the given plane a*x + b*y + c*z + d = 0; n = (a, b, c) normalized, sign kept
    Normal,        ///< the plane through the centroid with the given normal (sign kept)
    SensorView,    ///< Normal, the normal facing a sensor (fromViewDirection)
    Automatic,     ///< the least-squares plane or an axis plane that folds less (segmentation::chooseProjectionPlane)
  };
  Kind kind = Kind::LeastSquares;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();   ///< Kind::Plane, world coordinates
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< Kind::Normal and Kind::SensorView

  static PlaneChoice leastSquares() { return {}; }
  static PlaneChoice automatic() {
    PlaneChoice c;
    c.kind = Kind::Automatic;
    return c;
  }
  static PlaneChoice fromPlane(const Eigen::Vector4d& abcd) {
    PlaneChoice c;
    c.kind = Kind::Plane;
    c.plane = abcd;
    return c;
  }
  static PlaneChoice fromNormal(const Eigen::Vector3d& n) {
    PlaneChoice c;
    c.kind = Kind::Normal;
    c.normal = n;
    return c;
  }
  /// A sensor looking along `view_direction` (e.g. sensor_orientation * (0, 0, 1) of a PCD file):
  /// the plane normal is -view_direction, so the mesh faces the sensor.
  static PlaneChoice fromViewDirection(const Eigen::Vector3d& view_direction) {
    PlaneChoice c = fromNormal(-view_direction);
    c.kind = Kind::SensorView;
    return c;
  }
  /// "least-squares", "given" (Kind::Plane), "normal", "viewpoint" (Kind::SensorView) or "automatic".
  std::string describe() const;
};

/// A cloud projected onto its plane: what the optimizer sees.
struct HeightFieldProblem {
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  ///< subtracted from every point first
  ProjectionFrame local_frame;  ///< the projection frame in pivot-relative coordinates
  SubDomain domain;             ///< sites (s, t) and heights h of the usable points
  std::size_t input_points = 0;     ///< points passed in
  std::size_t skipped_points = 0;   ///< of those, dropped because a coordinate was NaN or Inf

  /// The projection frame in world coordinates (origin = pivot + local origin).
  ProjectionFrame worldFrame() const;
  /// The world point of (s, t, h), computed as pivot + local_frame.toWorld(s, t, h).
  Eigen::Vector3d toWorld(double s, double t, double h) const { return pivot + local_frame.toWorld(s, t, h); }
};

/// Drops non-finite points, re-centres on the first finite point, chooses the frame and projects.
/// Throws std::invalid_argument ("olsa: ...") for fewer than 3 usable points or a bad plane; the
/// automatic choice must be resolved first (it needs the fold-over check of the segmentation layer).
HeightFieldProblem projectHeightField(const std::vector<Eigen::Vector3d>& points, const PlaneChoice& plane);

}  // namespace olsa::geometry
