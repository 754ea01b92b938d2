#include <olsa/segmentation/plane_choice.h>

namespace olsa::segmentation {

AutomaticPlane chooseProjectionPlane(const std::vector<Eigen::Vector3d>& points, double relative, double absolute) {
  using geometry::PlaneChoice;
  AutomaticPlane out;
  // The least-squares plane first: it stays unless an axis folds clearly less.
  out.problem = geometry::projectHeightField(points, PlaneChoice::leastSquares());
  out.check = checkHeightField(out.problem.domain);
  const Eigen::Vector3d n = out.problem.local_frame.n;
  const double plane_share = out.check.foldedShare();
  out.candidates.push_back({"least-squares", n, plane_share});
  out.name = "least-squares";
  out.choice = PlaneChoice::leastSquares();
  const char* names[3] = {"x axis", "y axis", "z axis"};
  for (const int axis : {2, 1, 0}) {
    Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    if (e.dot(n) < 0.0) e = -e;  // the mesh faces the way the least-squares plane would make it face
    geometry::HeightFieldProblem p = geometry::projectHeightField(points, PlaneChoice::fromNormal(e));
    HeightFieldCheck check = checkHeightField(p.domain);
    const double share = check.foldedShare();
    out.candidates.push_back({names[axis], e, share});
    const bool clearly_less = share < relative * plane_share && plane_share - share > absolute;
    if (clearly_less && share < out.check.foldedShare()) {
      out.name = names[axis];
      out.choice = PlaneChoice::fromNormal(e);
      out.problem = std::move(p);
      out.check = check;
    }
  }
  return out;
}

}  // namespace olsa::segmentation
