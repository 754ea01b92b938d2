#include <olsa/geometry/principal_axes.h>
#include <olsa/geometry/projection.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace olsa::geometry {
namespace {

void requireFinite(const std::vector<Eigen::Vector3d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
}

}  // namespace

double SubDomainBounds::area() const { return std::max((hi_s - lo_s) * (hi_t - lo_t), 1e-300); }

SubDomainBounds boundsOf(const SubDomain& domain) {
  SubDomainBounds b;
  if (domain.sites.empty()) return b;
  b.lo_s = b.hi_s = domain.sites[0].x;
  b.lo_t = b.hi_t = domain.sites[0].y;
  b.lo_h = b.hi_h = domain.heights[0];
  for (std::size_t i = 0; i < domain.sites.size(); ++i) {
    b.lo_s = std::min(b.lo_s, domain.sites[i].x);
    b.hi_s = std::max(b.hi_s, domain.sites[i].x);
    b.lo_t = std::min(b.lo_t, domain.sites[i].y);
    b.hi_t = std::max(b.hi_t, domain.sites[i].y);
    b.lo_h = std::min(b.lo_h, domain.heights[i]);
    b.hi_h = std::max(b.hi_h, domain.heights[i]);
  }
  return b;
}

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) throw std::invalid_argument("centroid of no points");
  requireFinite(points);
  // Sum the offsets from the first point: they are small where the coordinates are large.
  const Eigen::Vector3d base = points.front();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p - base;
  const Eigen::Vector3d mean = sum / static_cast<double>(points.size());
  // A second pass removes the rounding error of the first.
  const Eigen::Vector3d centre = base + mean;
  Eigen::Vector3d correction = Eigen::Vector3d::Zero();
  for (const auto& p : points) correction += p - centre;
  return centre + correction / static_cast<double>(points.size());
}

ProjectionFrame fitLeastSquaresPlane(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) {
    throw std::invalid_argument("a least-squares plane needs at least 3 points, got " + std::to_string(points.size()));
  }
  ProjectionFrame frame;
  frame.origin = centroid(points);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - frame.origin;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(points.size());
  const PrincipalAxes pca = principalAxes(cov);
  if (!pca.valid) throw std::invalid_argument("plane fit: eigen decomposition failed");
  frame.n = withCanonicalSign(pca.axes.col(0).normalized());
  Eigen::Vector3d u = pca.axes.col(2);
  u = (u - u.dot(frame.n) * frame.n).normalized();  // re-orthogonalize against rounding
  frame.u = withCanonicalSign(u);
  frame.v = frame.n.cross(frame.u).normalized();
  return frame;
}

ProjectionFrame frameFromPlane(const Eigen::Vector4d& abcd, const std::vector<Eigen::Vector3d>& points) {
  if (!abcd.allFinite()) throw std::invalid_argument("plane coefficients must be finite");
  const Eigen::Vector3d normal = abcd.head<3>();
  const double length = normal.norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument("plane normal (a, b, c) must not be zero");
  }
  ProjectionFrame frame;
  frame.n = normal / length;
  const double offset = abcd[3] / length;  // plane: n . x + offset = 0
  const Eigen::Vector3d c = points.empty() ? Eigen::Vector3d::Zero() : centroid(points);
  frame.origin = c - (frame.n.dot(c) + offset) * frame.n;
  int axis = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::fabs(frame.n[i]) < std::fabs(frame.n[axis])) axis = i;
  }
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  frame.u = (e - e.dot(frame.n) * frame.n).normalized();
  frame.v = frame.n.cross(frame.u).normalized();
  return frame;
}

SubDomain toSites(const std::vector<Eigen::Vector3d>& points, const ProjectionFrame& frame) {
  SubDomain out;
  out.sites.reserve(points.size());
  out.heights.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d local = frame.toLocal(p);
    out.sites.push_back(Point2{local.x(), local.y()});
    out.heights.push_back(local.z());
  }
  return out;
}

Recentred recentre(const std::vector<Eigen::Vector3d>& points, bool keep_indices) {
  Recentred out;
  out.points.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      ++out.skipped;
      continue;
    }
    if (out.points.empty()) out.pivot = points[i];
    out.points.push_back(points[i] - out.pivot);
    if (keep_indices) out.kept.push_back(i);
  }
  return out;
}

std::string PlaneChoice::describe() const {
  switch (kind) {
    case Kind::LeastSquares:
      return "least-squares";
    case Kind::Plane:
      return "given";
    case Kind::Normal:
      return "normal";
    case Kind::SensorView:
      return "viewpoint";
    case Kind::Automatic:
      return "automatic";
  }
  return "unknown";
}

ProjectionFrame HeightFieldProblem::worldFrame() const {
  ProjectionFrame f = local_frame;
  f.origin = pivot + local_frame.origin;
  return f;
}

HeightFieldProblem projectHeightField(const std::vector<Eigen::Vector3d>& points, const PlaneChoice& plane) {
  HeightFieldProblem problem;
  problem.input_points = points.size();
  Recentred local = recentre(points);
  problem.pivot = local.pivot;
  problem.skipped_points = local.skipped;
  if (local.points.size() < 3) {
    throw std::invalid_argument("olsa: need at least 3 usable points, got " + std::to_string(local.points.size()) +
                                (problem.skipped_points > 0
                                     ? " (" + std::to_string(problem.skipped_points) + " non-finite skipped)"
                                     : std::string()));
  }

  try {
    switch (plane.kind) {
      case PlaneChoice::Kind::LeastSquares:
        problem.local_frame = fitLeastSquaresPlane(local.points);
        break;
      case PlaneChoice::Kind::Plane: {
        // n . (q + pivot) + d = 0  <=>  n . q + (d + n . pivot) = 0.
        Eigen::Vector4d abcd = plane.plane;
        if (abcd.allFinite()) abcd[3] += abcd.head<3>().dot(problem.pivot);
        problem.local_frame = frameFromPlane(abcd, local.points);
        break;
      }
      case PlaneChoice::Kind::Normal:
      case PlaneChoice::Kind::SensorView: {
        const Eigen::Vector4d abcd(plane.normal.x(), plane.normal.y(), plane.normal.z(), 0.0);
        problem.local_frame = frameFromPlane(abcd, local.points);
        break;
      }
      case PlaneChoice::Kind::Automatic:
        throw std::invalid_argument("the automatic choice is resolved by segmentation::chooseProjectionPlane first");
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("olsa: projection plane (") + plane.describe() + "): " + e.what());
  }
  problem.domain = toSites(local.points, problem.local_frame);
  return problem;
}

}  // namespace olsa::geometry
