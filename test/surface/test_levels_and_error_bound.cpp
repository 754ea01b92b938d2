// The hierarchy and the error-bounded mode through the PCL-free pipeline, in world coordinates.
#include "test_util.h"

#include <olsa/surface/scan_pipeline.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace {

using olsa::annealing::ErrorNorm;
using olsa::annealing::Options;

Options fastOptions() {
  Options o;
  o.iterations = 5000;
  return o;
}

olsa::surface::Reconstruction oneField(const std::vector<Eigen::Vector3d>& points, const Options& annealing,
                                       std::vector<std::int32_t> levels = {}, std::optional<double> max_error = {},
                                       bool force = false) {
  olsa::surface::ReconstructOptions o;
  o.annealing = annealing;
  o.levels = std::move(levels);
  o.max_error = max_error;
  o.force = force;
  return olsa::surface::reconstruct(points, o);
}

TEST(HeightFieldLevels, WorldVerticesOfEachLevelContainTheCoarserLevelAndErrorFalls) {
  const auto r = oneField(olsa::surface::testing::heightFieldPoints(1600, 3), fastOptions(), {30, 60, 120});
  ASSERT_EQ(r.levels.size(), 3u);
  for (std::size_t i = 1; i < r.levels.size(); ++i) {
    EXPECT_EQ(r.levels[i].vertices.size(), 2 * r.levels[i - 1].vertices.size());
    EXPECT_LT(r.levels[i].finalError(), r.levels[i - 1].finalError());
    // The coarser level's sites are kept (their heights are refitted): same (s, t) in the frame.
    const auto& frame = r.levels[i].shells[0].frame;
    for (const auto& v : r.levels[i - 1].vertices) {
      const Eigen::Vector2d st = frame.toLocal(v).head<2>();
      EXPECT_TRUE(std::any_of(r.levels[i].vertices.begin(), r.levels[i].vertices.end(), [&](const Eigen::Vector3d& w) {
        return (frame.toLocal(w).head<2>() - st).norm() < 1e-9;
      }));
    }
  }
}

TEST(HeightFieldErrorBound, MeetsTheRmsBoundWithFewVertices) {
  const auto points = olsa::surface::testing::heightFieldPoints(1600, 4);
  Options o = fastOptions();
  o.vertices = 60;
  const double bound = oneField(points, o).finest().shells[0].stats.final_rms;
  const auto r = oneField(points, fastOptions(), {}, bound);
  EXPECT_LE(r.finest().shells[0].stats.final_rms, bound);
  EXPECT_LT(r.finest().vertices.size(), 200u);
  EXPECT_EQ(r.finest().vertices.size(), r.field->result.sites.size());
}

}  // namespace

namespace {

std::vector<Eigen::Vector3d> spherePoints(int n) {
  std::vector<Eigen::Vector3d> points;
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  for (int i = 0; i < n; ++i) {
    // Fibonacci-like spiral with jitter: a closed surface, two sheets over any plane.
    const double z = 2.0 * (i + next()) / n - 1.0, phi = 2.399963229728653 * i;
    const double r = std::sqrt(1.0 - z * z);
    points.push_back({r * std::cos(phi), r * std::sin(phi), z});
  }
  return points;
}

TEST(HeightFieldCheckInPipeline, AClosedSurfaceIsRefusedUnlessForced) {
  const auto points = spherePoints(4000);
  try {
    oneField(points, fastOptions());
    ADD_FAILURE() << "a sphere was accepted as a height field";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a height field"), std::string::npos) << e.what();
  }
  Options o = fastOptions();
  o.vertices = 400;  // a projected sphere has a round hull: many corners
  const auto forced = oneField(points, o, {}, {}, true);
  EXPECT_EQ(forced.finest().vertices.size(), 400u);
}

}  // namespace
