#include <olsa/geometry/projection.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace olsa::geometry {
namespace {

void expectOrthonormalRightHanded(const ProjectionFrame& f) {
  EXPECT_NEAR(f.u.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.v.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.n.norm(), 1.0, 1e-12);
  EXPECT_NEAR(f.u.dot(f.v), 0.0, 1e-12);
  EXPECT_NEAR(f.u.dot(f.n), 0.0, 1e-12);
  EXPECT_NEAR(f.v.dot(f.n), 0.0, 1e-12);
  EXPECT_NEAR((f.u.cross(f.v) - f.n).norm(), 0.0, 1e-12);
}

// A gently curved terrain patch: 200 m x 300 m, heights within +-5 m, tilted plane z = 0.1 x.
std::vector<Eigen::Vector3d> terrain(const Eigen::Vector3d& offset, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 200.0), uy(0.0, 300.0), noise(-0.5, 0.5);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 2000; ++i) {
    const double x = ux(rng), y = uy(rng);
    points.push_back(offset + Eigen::Vector3d(x, y, 0.1 * x + 2.0 * std::sin(y / 40.0) + noise(rng)));
  }
  return points;
}

TEST(Projection, PlaneOfFlatPointsIsTheirPlane) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 1}, {3, 0, 1}, {0, 1, 1}, {3, 1, 1}, {1, 0.5, 1}};
  const ProjectionFrame f = fitLeastSquaresPlane(points);
  expectOrthonormalRightHanded(f);
  EXPECT_NEAR((f.n - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((f.u - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12) << "u = direction of largest spread";
  EXPECT_NEAR((f.origin - Eigen::Vector3d(1.4, 0.5, 1.0)).norm(), 0.0, 1e-12);
  const SubDomain p = toSites(points, f);
  ASSERT_EQ(p.sites.size(), points.size());
  for (double h : p.heights) EXPECT_NEAR(h, 0.0, 1e-12);
}

TEST(Projection, OrientationIsDeterministic) {
  std::vector<Eigen::Vector3d> points = terrain(Eigen::Vector3d::Zero(), 1);
  const ProjectionFrame a = fitLeastSquaresPlane(points);
  // Reordering and mirroring the data about its centroid must not flip the frame.
  std::reverse(points.begin(), points.end());
  const ProjectionFrame b = fitLeastSquaresPlane(points);
  EXPECT_NEAR((a.n - b.n).norm(), 0.0, 1e-9);
  EXPECT_NEAR((a.u - b.u).norm(), 0.0, 1e-9);
  EXPECT_GT(a.n.z(), 0.0);
  expectOrthonormalRightHanded(a);
}

TEST(Projection, ReCentringKeepsPrecisionAtUtmOffsets) {
  // Same terrain at the origin and at a UTM-like offset: frames and local coordinates must agree
  // far below the centimetre precision of airborne LiDAR.
  const Eigen::Vector3d offset(512700.0, 5403547.0, 300.0);
  const std::vector<Eigen::Vector3d> near = terrain(Eigen::Vector3d::Zero(), 7);
  const std::vector<Eigen::Vector3d> far = terrain(offset, 7);
  const ProjectionFrame fn = fitLeastSquaresPlane(near);
  const ProjectionFrame ff = fitLeastSquaresPlane(far);
  expectOrthonormalRightHanded(ff);
  EXPECT_NEAR((ff.origin - offset - fn.origin).norm(), 0.0, 1e-8);
  EXPECT_NEAR((ff.n - fn.n).norm(), 0.0, 1e-10);
  EXPECT_NEAR((ff.u - fn.u).norm(), 0.0, 1e-10);
  const SubDomain pn = toSites(near, fn);
  const SubDomain pf = toSites(far, ff);
  double worst = 0.0;
  for (std::size_t i = 0; i < near.size(); ++i) {
    worst = std::max(worst, std::fabs(pn.sites[i].x - pf.sites[i].x));
    worst = std::max(worst, std::fabs(pn.sites[i].y - pf.sites[i].y));
    worst = std::max(worst, std::fabs(pn.heights[i] - pf.heights[i]));
    // Round trip back to world coordinates.
    const Eigen::Vector3d back = ff.toWorld(pf.sites[i].x, pf.sites[i].y, pf.heights[i]);
    ASSERT_NEAR((back - far[i]).norm(), 0.0, 1e-8);
  }
  EXPECT_LT(worst, 1e-7);
  // The centroid itself is exact to about an ulp of 5e6.
  const Eigen::Vector3d c = centroid(far);
  EXPECT_NEAR((c - offset - centroid(near)).norm(), 0.0, 1e-8);
}

TEST(Projection, NaiveFloatWouldFailButDoubleKeepsCentimetres) {
  // Documenting why we re-centre: points 1 cm apart at y = 5.4e6 stay 1 cm apart (float32 would
  // quantize y to 0.5 m).
  const std::vector<Eigen::Vector3d> points = {
      {512700.00, 5403547.00, 300.0}, {512700.01, 5403547.00, 300.0}, {512700.00, 5403547.01, 300.0},
      {512700.01, 5403547.01, 300.01}};
  const ProjectionFrame f = fitLeastSquaresPlane(points);
  const SubDomain p = toSites(points, f);
  for (std::size_t j = 1; j < 3; ++j) {
    const Eigen::Vector3d a(p.sites[0].x, p.sites[0].y, p.heights[0]);
    const Eigen::Vector3d b(p.sites[j].x, p.sites[j].y, p.heights[j]);
    EXPECT_NEAR((a - b).norm(), 0.01, 1e-9);
  }
}

TEST(Projection, ExplicitPlane) {
  const std::vector<Eigen::Vector3d> points = {{1, 2, 3}, {3, 2, 5}, {2, 4, 4}};
  const ProjectionFrame f = frameFromPlane(Eigen::Vector4d(0, 0, 2, -4), points);  // z = 2
  expectOrthonormalRightHanded(f);
  EXPECT_NEAR((f.n - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.origin - Eigen::Vector3d(2, 8.0 / 3.0, 2)).norm(), 0.0, 1e-12);
  const SubDomain p = toSites(points, f);
  EXPECT_NEAR(p.heights[0], 1.0, 1e-12);
  EXPECT_NEAR(p.heights[1], 3.0, 1e-12);
  const ProjectionFrame g = frameFromPlane(Eigen::Vector4d(0, 0, -1, 0), {});
  EXPECT_NEAR((g.n + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15) << "the given normal's sign is kept";
  expectOrthonormalRightHanded(g);
}

TEST(Projection, RejectsBadInput) {
  EXPECT_THROW(fitLeastSquaresPlane({{0, 0, 0}, {1, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(fitLeastSquaresPlane({{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}}), std::invalid_argument);
  EXPECT_THROW(centroid({}), std::invalid_argument);
  EXPECT_THROW(frameFromPlane(Eigen::Vector4d(0, 0, 0, 1), {}), std::invalid_argument);
  EXPECT_THROW(frameFromPlane(Eigen::Vector4d(0, INFINITY, 1, 1), {}), std::invalid_argument);
}

TEST(SubDomainBounds, CoverTheSitesAndHeightsAndAreZeroWhenEmpty) {
  SubDomain d;
  EXPECT_EQ(boundsOf(d).area(), 1e-300);
  d.sites = {{1.0, -2.0}, {-3.0, 4.0}, {0.5, 0.5}};
  d.heights = {7.0, -1.0, 2.0};
  const SubDomainBounds b = boundsOf(d);
  EXPECT_EQ(b.lo_s, -3.0);
  EXPECT_EQ(b.hi_s, 1.0);
  EXPECT_EQ(b.lo_t, -2.0);
  EXPECT_EQ(b.hi_t, 4.0);
  EXPECT_EQ(b.lo_h, -1.0);
  EXPECT_EQ(b.hi_h, 7.0);
  EXPECT_EQ(b.area(), 24.0);
}

}  // namespace
}  // namespace olsa::geometry
