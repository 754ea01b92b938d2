// SurfaceSupport::coverage(): how much of a triangle lies near the data, and how far the rest is.
#include "surface_support.h"

#include <gtest/gtest.h>

namespace olsa::annealing {
namespace {

using geometry::Point2;

/// A flat 60 x 60 grid of points one unit apart at height 0.
SubDomain flatGrid() {
  SubDomain d;
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 60; ++i) {
      d.sites.push_back({static_cast<double>(i), static_cast<double>(j)});
      d.heights.push_back(0.0);
    }
  return d;
}

/// A triangle over the middle of the grid, flat at height h; no chord term, so the reach is
/// `near` spacings.
SurfaceSupport::Coverage flatAt(const SurfaceSupport& support, double h, double far_cap, double near = 2.0) {
  return support.coverage({20.0, 20.0}, h, {40.0, 20.0}, h, {20.0, 40.0}, h, near, 0.0, far_cap);
}

TEST(SurfaceSupport, ATriangleOnTheDataIsCoveredAndCostsNothingFar) {
  const SurfaceSupport support(flatGrid());
  ASSERT_NEAR(support.spacing(), 1.0, 0.1);
  const SurfaceSupport::Coverage on = flatAt(support, 0.5 * support.spacing(), 4.0);
  EXPECT_EQ(on.share, 1.0);
  EXPECT_EQ(on.far_factor, 1.0);
}

TEST(SurfaceSupport, AnOverhangCostsItsSquaredDistanceOverTheReachUpToTheCap) {
  const SurfaceSupport support(flatGrid());
  const double reach = 2.0 * support.spacing();
  const SurfaceSupport::Coverage above = flatAt(support, 1.5 * reach, 4.0);
  EXPECT_EQ(above.share, 0.0);
  EXPECT_NEAR(above.far_factor, 2.25, 1e-4);
  // Farther than twice the reach: the cap of 4; a cap of 1 prices every sample out of reach alike.
  EXPECT_NEAR(flatAt(support, 3.0 * reach, 4.0).far_factor, 4.0, 1e-9);
  EXPECT_EQ(flatAt(support, 1.5 * reach, 1.0).far_factor, 1.0);
  EXPECT_EQ(flatAt(support, 1.5 * reach, 1.0).share, 0.0);
}

TEST(SurfaceSupport, ATriangleOverNoDataCostsTheCap) {
  const SurfaceSupport support(flatGrid());
  // Beside the grid: its samples' cells hold no height range (or lie off the grid).
  const SurfaceSupport::Coverage off = support.coverage({70.0, 0.0}, 0.0, {90.0, 0.0}, 0.0, {70.0, 20.0}, 0.0, 2.0, 0.0, 3.0);
  EXPECT_EQ(off.share, 0.0);
  EXPECT_EQ(off.far_factor, 3.0);
}

TEST(SurfaceSupport, APartlyCoveredTriangleAveragesOnlyItsUncoveredSamples) {
  const SurfaceSupport support(flatGrid());
  // Half over the grid's edge (x = 59), half beyond it.
  const SurfaceSupport::Coverage edge =
      support.coverage({45.0, 20.0}, 0.0, {75.0, 20.0}, 0.0, {45.0, 50.0}, 0.0, 2.0, 0.0, 4.0);
  EXPECT_GT(edge.share, 0.3);
  EXPECT_LT(edge.share, 0.9);
  EXPECT_EQ(edge.far_factor, 4.0) << "the uncovered samples lie over no data";
}

}  // namespace
}  // namespace olsa::annealing
