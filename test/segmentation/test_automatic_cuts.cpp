// Property tests of the automatic cuts (`-cuts auto`): chooseCuts and isHeightFieldAlong.
#include <olsa/segmentation/automatic_cuts.h>
#include <olsa/segmentation/half_space_cuts.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#ifndef OLSA_TEST_DATA_DIR
#error "OLSA_TEST_DATA_DIR must name test/data"
#endif

namespace olsa::segmentation {
namespace {

using Points = std::vector<Eigen::Vector3d>;

std::vector<std::size_t> allIndices(const Points& points) {
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  return indices;
}

/// A gently rolling terrain over [0, 1]^2, then rotated and moved: a height field over its
/// least-squares plane, which is not a coordinate plane.
Points terrain(int side) {
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  Points points;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double s = double(i) / side, t = double(j) / side;
      const Eigen::Vector3d p(s, t, 0.1 * std::sin(5 * s) * std::cos(3 * t));
      points.push_back(rotation * p + Eigen::Vector3d(3.0, -2.0, 1.0));
    }
  return points;
}

/// n random points on the sphere of radius 1 around `centre`, radius perturbed by noise.
Points noisySphere(int n, double noise, std::uint64_t seed, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Points points;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    points.push_back(centre + (1.0 + noise * g(rng)) * d);
  }
  return points;
}

Points readXyz(const std::string& path) {
  std::ifstream in(path);
  Points points;
  double x = 0, y = 0, z = 0;
  while (in >> x >> y >> z) points.push_back({x, y, z});
  return points;
}

/// Every sub-domain of applyCuts(points, cuts) is a height field along its cut's normal (the
/// remainder along its least-squares plane); every cap holds at least min_points points; the
/// sub-domains partition the points. The header allows one exception: after at least one cut, a
/// remainder of a handful of stragglers (at most min_points or 0.5 % of the points), which the
/// pipeline joins to its nearest sub-domain.
void expectEverySubDomainIsAHeightField(const Points& points, const AutoCutResult& result, const AutoCutOptions& options) {
  const auto parts = applyCuts(points, result.cuts);
  const std::size_t stragglers = std::max<std::size_t>(options.min_points, points.size() / 200);
  std::size_t total = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& part = parts[i];
    total += part.indices.size();
    if (part.cut < 0 && !result.cuts.empty() && part.indices.size() <= stragglers) continue;
    const Eigen::Vector3d normal = part.has_plane ? part.normal : Eigen::Vector3d::Zero();
    if (part.cut >= 0) {
      EXPECT_GE(part.indices.size(), options.min_points) << "cap " << part.cut << " is below min_points";
    }
    EXPECT_GE(part.indices.size(), 3u) << "sub-domain " << i << " (cut " << part.cut << ") is too small to triangulate";
    EXPECT_TRUE(isHeightFieldAlong(points, part.indices, normal, options))
        << "sub-domain " << i << " (cut " << part.cut << ", " << part.indices.size() << " points) folds";
  }
  EXPECT_EQ(total, points.size());
}

void expectWellFormedCuts(const AutoCutResult& result) {
  for (const auto& c : result.cuts) {
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
    EXPECT_TRUE(std::isfinite(c.offset));
  }
}

TEST(ChooseCuts, AHeightFieldNeedsNoCut) {
  const Points points = terrain(40);
  const AutoCutResult result = chooseCuts(points);
  EXPECT_TRUE(result.complete) << result.message;
  EXPECT_TRUE(result.cuts.empty());
  EXPECT_TRUE(result.message.empty());
  EXPECT_TRUE(isHeightFieldAlong(points, allIndices(points), Eigen::Vector3d::Zero(), AutoCutOptions{}));
}

TEST(ChooseCuts, APlanarCloudNeedsNoCut) {
  Points points;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 30; ++i) points.push_back({0.1 * i, 0.1 * j, 0.5 * i - 0.2 * j});
  const AutoCutResult result = chooseCuts(points);
  EXPECT_TRUE(result.complete) << result.message;
  EXPECT_TRUE(result.cuts.empty());
}

TEST(ChooseCuts, TinyCloudsAreComplete) {
  EXPECT_TRUE(chooseCuts({}).complete);
  EXPECT_TRUE(chooseCuts({{0, 0, 0}, {1, 0, 0}}).complete);
  EXPECT_TRUE(chooseCuts({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).complete);
}

TEST(ChooseCuts, NoisySphereIsCutIntoHeightFields) {
  const Points points = noisySphere(3000, 0.003, 1);
  const AutoCutOptions options;
  const AutoCutResult result = chooseCuts(points, options);
  ASSERT_TRUE(result.complete) << result.message;
  EXPECT_GE(result.cuts.size(), 1u);
  EXPECT_LE(result.cuts.size(), static_cast<std::size_t>(options.max_cuts));
  expectWellFormedCuts(result);
  expectEverySubDomainIsAHeightField(points, result, options);
}

TEST(ChooseCuts, SphereDataFileIsCutIntoHeightFields) {
  const Points points = readXyz(std::string(OLSA_TEST_DATA_DIR) + "/sphere_3000.xyz");
  ASSERT_EQ(points.size(), 3000u);
  ASSERT_FALSE(isHeightFieldAlong(points, allIndices(points), Eigen::Vector3d::Zero(), AutoCutOptions{}));
  const AutoCutOptions options;
  const AutoCutResult result = chooseCuts(points, options);
  ASSERT_TRUE(result.complete) << result.message;
  EXPECT_GE(result.cuts.size(), 1u);
  expectWellFormedCuts(result);
  expectEverySubDomainIsAHeightField(points, result, options);
}

TEST(ChooseCuts, OffCentreSphereIsCutIntoHeightFields) {
  // Far from the origin (as a re-centred scan of an object off its first point would be).
  const Points points = noisySphere(2000, 0.002, 9, Eigen::Vector3d(40.0, -25.0, 7.0));
  const AutoCutOptions options;
  const AutoCutResult result = chooseCuts(points, options);
  ASSERT_TRUE(result.complete) << result.message;
  EXPECT_GE(result.cuts.size(), 1u);
  expectEverySubDomainIsAHeightField(points, result, options);
}

TEST(ChooseCuts, IsDeterministic) {
  const Points points = noisySphere(2000, 0.003, 2);
  const AutoCutResult a = chooseCuts(points), b = chooseCuts(points);
  EXPECT_EQ(a.complete, b.complete);
  ASSERT_EQ(a.cuts.size(), b.cuts.size());
  for (std::size_t i = 0; i < a.cuts.size(); ++i) {
    EXPECT_EQ(a.cuts[i].normal, b.cuts[i].normal) << i;  // bit for bit
    EXPECT_EQ(a.cuts[i].offset, b.cuts[i].offset) << i;
  }
}

TEST(ChooseCuts, GivesUpWithAMessageWhenNoCutIsAllowed) {
  const Points points = noisySphere(2000, 0.003, 3);
  AutoCutOptions options;
  options.max_cuts = 0;
  const AutoCutResult result = chooseCuts(points, options);
  EXPECT_FALSE(result.complete);
  EXPECT_TRUE(result.cuts.empty());
  EXPECT_NE(result.message.find("0 cuts"), std::string::npos) << result.message;
}

TEST(ChooseCuts, EitherCompleteWithHeightFieldsOrGivesUpWithAMessage) {
  // Whatever the limits: `complete` means every sub-domain passes the check, and giving up
  // always says why.
  const Points points = noisySphere(1500, 0.003, 4);
  std::vector<AutoCutOptions> variants(4);
  variants[0].max_cuts = 1;
  variants[1].max_cuts = 2;
  variants[2].min_points = 400;  // caps must be large
  variants[3].bisection_steps = 2;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const AutoCutResult result = chooseCuts(points, variants[v]);
    EXPECT_LE(result.cuts.size(), static_cast<std::size_t>(std::max(variants[v].max_cuts, 0))) << "variant " << v;
    if (result.complete) {
      SCOPED_TRACE("variant " + std::to_string(v) + ": complete with " + std::to_string(result.cuts.size()) + " cuts");
      expectEverySubDomainIsAHeightField(points, result, variants[v]);
    } else {
      EXPECT_FALSE(result.message.empty()) << "variant " << v;
    }
  }
}

TEST(ChooseCuts, AClosedCloudIsNeverCompleteWithoutACut) {
  const Points points = noisySphere(1500, 0.003, 4);
  for (const std::size_t min_points : {std::size_t{20}, std::size_t{1000}, points.size(), points.size() + 1}) {
    AutoCutOptions options;
    options.min_points = min_points;
    const AutoCutResult result = chooseCuts(points, options);
    if (result.complete) {
      EXPECT_FALSE(result.cuts.empty()) << "min_points " << min_points;
    } else {
      EXPECT_FALSE(result.message.empty()) << "min_points " << min_points;
    }
  }
}

TEST(IsHeightFieldAlong, AHemisphereIsOneAlongItsAxisButNotSideways) {
  const Points points = noisySphere(4000, 0.0, 5);
  std::vector<std::size_t> upper;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].z() >= 0.0) upper.push_back(i);
  const AutoCutOptions options;
  EXPECT_TRUE(isHeightFieldAlong(points, upper, Eigen::Vector3d::UnitZ(), options));
  EXPECT_TRUE(isHeightFieldAlong(points, upper, 3.0 * Eigen::Vector3d::UnitZ(), options));  // any length
  EXPECT_FALSE(isHeightFieldAlong(points, upper, Eigen::Vector3d::UnitX(), options));
  EXPECT_FALSE(isHeightFieldAlong(points, allIndices(points), Eigen::Vector3d::UnitZ(), options));
  EXPECT_FALSE(isHeightFieldAlong(points, allIndices(points), Eigen::Vector3d::Zero(), options));
  EXPECT_FALSE(isHeightFieldAlong(points, {0, 1}, Eigen::Vector3d::UnitZ(), options));  // too few points
}

}  // namespace
}  // namespace olsa::segmentation
