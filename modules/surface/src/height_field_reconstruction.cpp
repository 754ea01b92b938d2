#include <olsa/surface/height_field_reconstruction.h>
#include <olsa/segmentation/height_field_check.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace olsa::surface {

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
  requireHeightField(problem, segmentation::checkHeightField(problem.domain), max_folded_share);
}

void requireHeightField(const HeightFieldProblem& problem, const segmentation::HeightFieldCheck& check, double max_folded_share) {
  if (check.isHeightField(max_folded_share)) return;
  const double s = 0.5 * (check.min_s + check.max_s), t = 0.5 * (check.min_t + check.max_t);
  const Eigen::Vector3d centre = problem.toWorld(s, t, 0.0);
  char where[256];
  std::snprintf(where, sizeof where, "around (%.6g, %.6g, %.6g), extent %.3g x %.3g in the plane", centre.x(), centre.y(),
                centre.z(), check.max_s - check.min_s, check.max_t - check.min_t);
  throw NotAHeightField("olsa: the points are not a height field over the projection plane: " +
                              std::to_string(check.folded_points) + " points fold over it (" +
                              std::to_string(static_cast<int>(100.0 * check.foldedShare() + 0.5)) +
                              " % of the occupied cells, limit " +
                              std::to_string(static_cast<int>(100.0 * max_folded_share + 0.5)) + " %), " + where +
                              "; cut the cloud into height fields, choose another plane, or force it");
}

}  // namespace olsa::surface
