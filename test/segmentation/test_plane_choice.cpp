#include <olsa/segmentation/height_field_check.h>
#include <olsa/segmentation/plane_choice.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace olsa::segmentation {
namespace {

using Points = std::vector<Eigen::Vector3d>;

/// A height field over z on a grid of n x n points in [0, 1]^2.
template <typename F>
Points heightField(int n, F height) {
  Points points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = i / (n - 1.0), y = j / (n - 1.0);
      points.emplace_back(x, y, height(x, y));
    }
  return points;
}

TEST(PlaneChoice, ASteepRippledSlopeIsProjectedAlongZNotItsLeastSquaresNormal) {
  // Slope 1.7 with ripples of slope +-2.5 (height +-0.25): the ripples' back sides fold over the tilted
  // least-squares plane, never over z.
  const Points points = heightField(120, [](double x, double) { return 1.7 * x + 0.25 * std::sin(10.0 * x); });
  const AutomaticPlane chosen = chooseProjectionPlane(points);
  ASSERT_EQ(chosen.candidates.size(), 4u);
  EXPECT_EQ(chosen.candidates[0].name, "least-squares");
  EXPECT_GT(chosen.candidates[0].folded_share, 0.02);
  EXPECT_EQ(chosen.candidates[1].name, "z axis");
  EXPECT_EQ(chosen.candidates[1].folded_share, 0.0);
  EXPECT_EQ(chosen.name, "z axis");
  EXPECT_EQ(chosen.choice.kind, geometry::PlaneChoice::Kind::Normal);
  // The axis faces the way the least-squares normal does.
  EXPECT_EQ(chosen.choice.normal, chosen.candidates[1].normal);
  EXPECT_GT(chosen.choice.normal.dot(chosen.candidates[0].normal), 0.0);
  EXPECT_DOUBLE_EQ(std::fabs(chosen.choice.normal.z()), 1.0);
}

TEST(PlaneChoice, ATieKeepsTheLeastSquaresPlane) {
  // A gentle plane folds over neither: the least-squares plane stays (the paper's choice).
  const Points points = heightField(60, [](double x, double y) { return 0.1 * x + 0.2 * y; });
  const AutomaticPlane chosen = chooseProjectionPlane(points);
  EXPECT_EQ(chosen.name, "least-squares");
  EXPECT_EQ(chosen.choice.kind, geometry::PlaneChoice::Kind::LeastSquares);
  for (const auto& c : chosen.candidates) EXPECT_GE(c.folded_share, 0.0);
}

TEST(PlaneChoice, TheChoiceIsTheLeastFoldedCandidateByTheFoldCheck) {
  const Points points = heightField(120, [](double x, double) { return 1.7 * x + 0.25 * std::sin(10.0 * x); });
  const AutomaticPlane chosen = chooseProjectionPlane(points);
  const geometry::HeightFieldProblem p = geometry::projectHeightField(points, chosen.choice);
  EXPECT_EQ(checkHeightField(p.domain).foldedShare(), chosen.candidates[1].folded_share);
  for (const auto& c : chosen.candidates) EXPECT_GE(c.folded_share, chosen.candidates[1].folded_share);
}

TEST(PlaneChoice, FewerThanThreePointsAreRefused) {
  EXPECT_THROW(chooseProjectionPlane(Points{{0, 0, 0}, {1, 0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace olsa::segmentation
