// surface::checkFloat32Rounding / needsFloat64: a mesh is written with float32 coordinates only if
// rounding them folds or flattens no triangle (in its frame, or in 3D without one); a file written by that choice and read
// back is as valid as the mesh in memory (olsa::evaluation's counts).
#include <olsa/evaluation/mesh_evaluation.h>
#include <olsa/io/mesh_io.h>
#include <olsa/surface/float32_rounding.h>
#include <olsa/surface/scan_pipeline.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using olsa::surface::checkFloat32Rounding;
using olsa::surface::needsFloat64;
using olsa::surface::VertexFrame;
using Triangle = std::array<std::int32_t, 3>;

/// A unit-ish square of two triangles at z = 0 and above its top edge a sliver (0, 1, 4) whose
/// apex lies `apex_y - 1` above the line y = 1 + 1e-7 x: counter-clockwise in double precision.
/// float32 rounds y = 1 + 2e-7 up to 1 + 2^-22 and y = 1 + 1.6e-7 down to 1 + 2^-23, which puts
/// the apex below the rounded line (a fold); y = 1 + 1.1e-7 at x = 1 rounds onto it (flat).
struct Sliver {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
};

Sliver sliverMesh(double apex_x, double apex_y) {
  Sliver m;
  m.vertices = {{0.0, 1.0, 0.0}, {2.0, 1.0 + 2e-7, 0.0}, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, {apex_x, apex_y, 0.0}};
  m.triangles = {{2, 3, 1}, {2, 1, 0}, {0, 1, 4}};
  return m;
}

std::vector<VertexFrame> zFrame(std::size_t vertices) { return {VertexFrame{0, vertices, {}}}; }

/// The mesh written as binary PLY with the given coordinate type, read back and evaluated
/// against its own vertices projected on z = 0.
olsa::evaluation::Evaluation writtenAndRead(const Sliver& m, bool float64, const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  std::string error;
  EXPECT_TRUE(olsa::io::saveMesh(path, olsa::io::makeMesh(m.vertices, m.triangles, float64), true, &error)) << error;
  pcl::PolygonMesh read;
  EXPECT_TRUE(olsa::io::loadMesh(path, read, &error)) << error;
  std::remove(path.c_str());
  olsa::evaluation::Options options;
  options.plane = olsa::geometry::PlaneChoice::fromPlane({0.0, 0.0, 1.0, 0.0});
  options.samples = 0;
  return olsa::evaluation::evaluateMesh(m.vertices, read, options);
}

TEST(Float32Rounding, SliverThatFoldsWhenRoundedGetsFloat64AndIsWrittenValid) {
  const Sliver m = sliverMesh(1.5, 1.0 + 1.6e-7);
  const auto check = checkFloat32Rounding(m.vertices, m.triangles, zFrame(m.vertices.size()));
  EXPECT_EQ(check.folded, 1u);
  EXPECT_EQ(check.flattened, 0u);
  EXPECT_FALSE(check.large_offset);
  ASSERT_TRUE(check.needsFloat64());
  // What the reader sees: float32 folds the sliver, the chosen float64 does not.
  const auto as_float32 = writtenAndRead(m, false, "olsa_sliver_float32.ply");
  EXPECT_EQ(as_float32.validity.folded_triangles, 1u);
  const auto as_chosen = writtenAndRead(m, true, "olsa_sliver_float64.ply");
  EXPECT_EQ(as_chosen.validity.folded_triangles, 0u);
  EXPECT_EQ(as_chosen.validity.degenerate_triangles, 0u);
  EXPECT_EQ(as_chosen.validity.ccw_triangles, 3u);
}

TEST(Float32Rounding, SliverThatRoundsOntoALineGetsFloat64) {
  const Sliver m = sliverMesh(1.0, 1.0 + 1.1e-7);
  const auto check = checkFloat32Rounding(m.vertices, m.triangles, zFrame(m.vertices.size()));
  EXPECT_EQ(check.flattened, 1u);
  EXPECT_EQ(check.folded, 0u);
  EXPECT_TRUE(check.needsFloat64());
  EXPECT_EQ(writtenAndRead(m, false, "olsa_flat_float32.ply").validity.degenerate_triangles, 1u);
  EXPECT_EQ(writtenAndRead(m, true, "olsa_flat_float64.ply").validity.degenerate_triangles, 0u);
}

TEST(Float32Rounding, SliverWellAboveTheLineStaysFloat32) {
  const Sliver m = sliverMesh(1.5, 1.0 + 1e-3);
  const auto check = checkFloat32Rounding(m.vertices, m.triangles, zFrame(m.vertices.size()));
  EXPECT_EQ(check.folded + check.flattened, 0u);
  EXPECT_FALSE(needsFloat64(m.vertices, m.triangles, zFrame(m.vertices.size())));
  EXPECT_EQ(writtenAndRead(m, false, "olsa_fine_float32.ply").validity.folded_triangles, 0u);
}

TEST(Float32Rounding, TriangleOutsideEveryFrameIsCheckedByItsNormal) {
  // The same fold with no frame (a closed object's triangle): its 3D normal reverses.
  const Sliver m = sliverMesh(1.5, 1.0 + 1.6e-7);
  EXPECT_EQ(checkFloat32Rounding(m.vertices, m.triangles, {}).folded, 1u);
  // A frame over some of its vertices only does not apply to it either.
  EXPECT_EQ(checkFloat32Rounding(m.vertices, m.triangles, {VertexFrame{0, 1, {}}, VertexFrame{1, 4, {}}}).folded, 1u);
}

TEST(Float32Rounding, WallTurnsOverInItsFrameOnly) {
  // The sliver's apex lifted to z = 1: a wall, vertical in the z frame. Rounding turns its thin
  // projection over (a fold for olsa_evaluate's projection), while its 3D normal hardly moves.
  Sliver m = sliverMesh(1.5, 1.0 + 1.6e-7);
  m.vertices[4].z() = 1.0;
  EXPECT_EQ(checkFloat32Rounding(m.vertices, m.triangles, zFrame(m.vertices.size())).folded, 1u);
  const auto without_frame = checkFloat32Rounding(m.vertices, m.triangles, {});
  EXPECT_EQ(without_frame.folded + without_frame.flattened, 0u);
  EXPECT_FALSE(without_frame.needsFloat64());
}

TEST(Float32Rounding, LargeOffsetNeedsFloat64) {
  Sliver m = sliverMesh(1.5, 2.0);
  for (auto& p : m.vertices) p += Eigen::Vector3d(5e6, 5e6, 0.0);
  const auto check = checkFloat32Rounding(m.vertices, m.triangles, zFrame(m.vertices.size()));
  EXPECT_TRUE(check.large_offset);
  EXPECT_TRUE(check.needsFloat64());
}

TEST(Float32Rounding, ReconstructedHeightFieldStaysFloat32) {
  olsa::surface::ReconstructOptions o;
  o.annealing.vertices = 60;
  o.annealing.iterations = 3000;
  const olsa::surface::Reconstruction r = olsa::surface::reconstruct(olsa::surface::testing::heightFieldPoints(), o);
  const auto frames = olsa::surface::orientationFrames(r, r.finest());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].count, r.finest().vertices.size());
  const auto check = checkFloat32Rounding(r.finest().vertices, r.finest().triangles, frames);
  EXPECT_EQ(check.folded + check.flattened, 0u);
  EXPECT_FALSE(needsFloat64(r, r.finest()));
}

TEST(Float32Rounding, ShellFramesCountForAnOpenSheetOnly) {
  // Two shells of 3 and 2 vertices: a closed object's triangles are judged by their 3D normals,
  // an open sheet's in their shells' frames, over each shell's vertex range.
  olsa::surface::Reconstruction r;
  olsa::surface::Model model;
  model.vertices.resize(5);
  model.shells.resize(2);
  model.shells[0].vertices = 3;
  model.shells[1].vertices = 2;
  model.shells[1].frame.origin = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_TRUE(olsa::surface::orientationFrames(r, model).empty());
  r.open_sheet = true;
  const auto frames = olsa::surface::orientationFrames(r, model);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].first, 0u);
  EXPECT_EQ(frames[0].count, 3u);
  EXPECT_EQ(frames[1].first, 3u);
  EXPECT_EQ(frames[1].count, 2u);
  EXPECT_EQ(frames[1].frame.origin, model.shells[1].frame.origin);
}

TEST(Float32Rounding, BadIndexOrFramesThrow) {
  const Sliver m = sliverMesh(1.5, 2.0);
  EXPECT_THROW(checkFloat32Rounding(m.vertices, {{0, 1, 5}}, {}), std::invalid_argument);
  EXPECT_THROW(checkFloat32Rounding(m.vertices, m.triangles, {VertexFrame{3, 3, {}}}), std::invalid_argument);
  EXPECT_THROW(checkFloat32Rounding(m.vertices, m.triangles, {VertexFrame{0, 3, {}}, VertexFrame{2, 2, {}}}),
               std::invalid_argument);
}

}  // namespace
