#include <olsa/segmentation/plane_choice.h>
#include <olsa/segmentation/height_field_check.h>

namespace olsa::segmentation {

AutomaticPlane chooseProjectionPlane(const std::vector<Eigen::Vector3d>& points, double relative, double absolute) {
  using geometry::PlaneChoice;
  AutomaticPlane out;
  const geometry::HeightFieldProblem fitted = geometry::projectHeightField(points, PlaneChoice::leastSquares());
  const Eigen::Vector3d n = fitted.local_frame.n;
  out.candidates.push_back({"least-squares", n, checkHeightField(fitted.domain).foldedShare()});
  const char* names[3] = {"x axis", "y axis", "z axis"};
  for (const int axis : {2, 1, 0}) {
    Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    if (e.dot(n) < 0.0) e = -e;  // the mesh faces the way the least-squares plane would make it face
    const geometry::HeightFieldProblem p = geometry::projectHeightField(points, PlaneChoice::fromNormal(e));
    out.candidates.push_back({names[axis], e, checkHeightField(p.domain).foldedShare()});
  }
  // The least-squares plane unless an axis folds clearly less.
  const double plane_share = out.candidates.front().folded_share;
  std::size_t best = 0;
  for (std::size_t i = 1; i < out.candidates.size(); ++i) {
    const double share = out.candidates[i].folded_share;
    const bool clearly_less = share < relative * plane_share && plane_share - share > absolute;
    if (clearly_less && (best == 0 || share < out.candidates[best].folded_share)) best = i;
  }
  out.name = out.candidates[best].name;
  out.choice = best == 0 ? PlaneChoice::leastSquares() : PlaneChoice::fromNormal(out.candidates[best].normal);
  return out;
}

}  // namespace olsa::segmentation
