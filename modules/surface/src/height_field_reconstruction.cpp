#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/topology/height_field_check.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace olsa::surface {

std::string PlaneChoice::describe() const {
  switch (kind) {
    case Kind::LeastSquares:
      return "least-squares";
    case Kind::Plane:
      return "given";
    case Kind::Normal:
      return "normal";
  }
  return "unknown";
}

io::ProjectionFrame HeightFieldProblem::worldFrame() const {
  io::ProjectionFrame f = local_frame;
  f.origin = pivot + local_frame.origin;
  return f;
}

HeightFieldProblem projectHeightField(const std::vector<Eigen::Vector3d>& points, const PlaneChoice& plane) {
  HeightFieldProblem problem;
  problem.input_points = points.size();

  // Re-centre on the first finite point before anything else, in double precision.
  std::vector<Eigen::Vector3d> local;
  local.reserve(points.size());
  bool have_pivot = false;
  for (const auto& p : points) {
    if (!p.allFinite()) {
      ++problem.skipped_points;
      continue;
    }
    if (!have_pivot) {
      problem.pivot = p;
      have_pivot = true;
    }
    local.push_back(p - problem.pivot);
  }
  if (local.size() < 3) {
    throw std::invalid_argument("olsa: need at least 3 usable points, got " + std::to_string(local.size()) +
                                (problem.skipped_points > 0
                                     ? " (" + std::to_string(problem.skipped_points) + " non-finite skipped)"
                                     : std::string()));
  }

  try {
    switch (plane.kind) {
      case PlaneChoice::Kind::LeastSquares:
        problem.local_frame = io::fitLeastSquaresPlane(local);
        break;
      case PlaneChoice::Kind::Plane: {
        // n . (q + pivot) + d = 0  <=>  n . q + (d + n . pivot) = 0.
        Eigen::Vector4d abcd = plane.plane;
        if (abcd.allFinite()) abcd[3] += abcd.head<3>().dot(problem.pivot);
        problem.local_frame = io::frameFromPlane(abcd, local);
        break;
      }
      case PlaneChoice::Kind::Normal: {
        const Eigen::Vector4d abcd(plane.normal.x(), plane.normal.y(), plane.normal.z(), 0.0);
        problem.local_frame = io::frameFromPlane(abcd, local);
        break;
      }
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("olsa: projection plane (") + plane.describe() + "): " + e.what());
  }

  const io::ProjectedPoints projected = io::toSites(local, problem.local_frame);
  problem.domain.sites = projected.sites;
  problem.domain.heights = projected.heights;
  return problem;
}

HeightFieldResult toHeightFieldResult(const HeightFieldProblem& problem, annealing::Result result) {
  HeightFieldResult out;
  out.result = std::move(result);
  out.frame = problem.worldFrame();
  // Plane n . x + d = 0 through the world origin of the frame; d from the pivot-relative origin
  // plus the pivot, so that the large part is added once.
  out.plane.head<3>() = out.frame.n;
  out.plane[3] = -(problem.local_frame.n.dot(problem.local_frame.origin) + problem.local_frame.n.dot(problem.pivot));
  out.skipped_points = problem.skipped_points;
  out.vertices.reserve(out.result.sites.size());
  for (std::size_t i = 0; i < out.result.sites.size(); ++i) {
    out.vertices.push_back(problem.toWorld(out.result.sites[i].x, out.result.sites[i].y, out.result.heights[i]));
  }
  out.triangles = out.result.triangles;  // counter-clockwise in (u, v): normals along +n
  return out;
}

void requireHeightField(const HeightFieldProblem& problem, double max_folded_share) {
  requireHeightField(problem, topology::checkHeightField(problem.domain), max_folded_share);
}

void requireHeightField(const HeightFieldProblem& problem, const topology::HeightFieldCheck& check, double max_folded_share) {
  if (check.isHeightField(max_folded_share)) return;
  const double s = 0.5 * (check.min_s + check.max_s), t = 0.5 * (check.min_t + check.max_t);
  const Eigen::Vector3d centre = problem.toWorld(s, t, 0.0);
  char where[256];
  std::snprintf(where, sizeof where, "around (%.6g, %.6g, %.6g), extent %.3g x %.3g in the plane", centre.x(), centre.y(),
                centre.z(), check.max_s - check.min_s, check.max_t - check.min_t);
  throw std::invalid_argument("olsa: the points are not a height field over the projection plane: " +
                              std::to_string(check.folded_points) + " points fold over it (" +
                              std::to_string(static_cast<int>(100.0 * check.foldedShare() + 0.5)) +
                              " % of the occupied cells, limit " +
                              std::to_string(static_cast<int>(100.0 * max_folded_share + 0.5)) + " %), " + where +
                              "; cut the cloud into height fields, choose another plane, or force it");
}

bool needsFloat64(const std::vector<Eigen::Vector3d>& vertices) {
  if (vertices.empty()) return false;
  Eigen::Vector3d lo = vertices.front(), hi = vertices.front();
  double max_abs = 0.0;
  for (const auto& p : vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    max_abs = std::max(max_abs, p.cwiseAbs().maxCoeff());
  }
  return max_abs > 100.0 * (hi - lo).norm();
}

}  // namespace olsa::surface
