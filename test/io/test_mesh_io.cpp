#include <olsa/io/mesh_io.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

namespace olsa::io {
namespace {

using testing::listDir;
using testing::readFile;
using testing::scratchDir;
using testing::writeFile;

pcl::PolygonMesh sampleMesh(bool float64) {
  // A square split into two CCW triangles plus an apex; coordinates exercise float64 precision.
  const double base = float64 ? 5.0e6 : 0.0;
  const std::vector<Eigen::Vector3d> vertices = {
      {base + 0.0, 1.0, 0.125}, {base + 1.0, 1.0, -2.5}, {base + 1.0, 2.0, 3.0}, {base + 0.0, 2.0, 1e-3},
      {base + 0.01, 1.5, 7.0}};
  const std::vector<std::array<std::int32_t, 3>> triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  return makeMesh(vertices, triangles, float64);
}

void expectSameMesh(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b) {
  std::vector<Eigen::Vector3d> va, vb;
  ASSERT_TRUE(meshVertices(a, va));
  ASSERT_TRUE(meshVertices(b, vb));
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i) EXPECT_EQ(va[i], vb[i]) << "vertex " << i;
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t i = 0; i < a.polygons.size(); ++i) EXPECT_EQ(a.polygons[i].vertices, b.polygons[i].vertices);
}

TEST(MeshIo, MakeMeshStoresFloat32OrFloat64) {
  std::vector<Eigen::Vector3d> v;
  const pcl::PolygonMesh m32 = sampleMesh(false);
  ASSERT_TRUE(meshVertices(m32, v));
  EXPECT_EQ(v.size(), 5u);
  EXPECT_EQ(m32.cloud.point_step, 12u);
  EXPECT_EQ(m32.cloud.fields[0].datatype, pcl::PCLPointField::FLOAT32);
  const pcl::PolygonMesh m64 = sampleMesh(true);
  ASSERT_TRUE(meshVertices(m64, v));
  EXPECT_EQ(v[4].x(), 5.0e6 + 0.01);
  EXPECT_EQ(m64.cloud.fields[0].datatype, pcl::PCLPointField::FLOAT64);
}

TEST(MeshIo, PlyRoundTripBinaryAndAscii) {
  const std::string dir = scratchDir();
  for (const bool float64 : {false, true}) {
    for (const bool binary : {true, false}) {
      const pcl::PolygonMesh mesh = sampleMesh(float64);
      const std::string path = dir + "/m.ply";
      std::string error;
      ASSERT_TRUE(saveMesh(path, mesh, binary, &error)) << error;
      const std::string text = readFile(path);
      EXPECT_NE(text.find(binary ? "format binary_little_endian 1.0" : "format ascii 1.0"), std::string::npos);
      EXPECT_NE(text.find(float64 ? "property double x" : "property float x"), std::string::npos);
      pcl::PolygonMesh back;
      ASSERT_TRUE(loadMesh(path, back, &error)) << error;
      expectSameMesh(mesh, back);
      EXPECT_EQ(listDir(dir).size(), 1u) << "no temporary file may remain";
    }
  }
}

TEST(MeshIo, ObjAndVtkAreWritten) {
  const std::string dir = scratchDir();
  std::string error;
  ASSERT_TRUE(saveMesh(dir + "/m.obj", sampleMesh(false), true, &error)) << error;
  const std::string obj = readFile(dir + "/m.obj");
  EXPECT_NE(obj.find("\nv 0 1 0.125\n"), std::string::npos) << obj;
  EXPECT_NE(obj.find("\nf 1 2 5\n"), std::string::npos) << obj;
  ASSERT_TRUE(saveMesh(dir + "/m.vtk", sampleMesh(true), true, &error)) << error;
  const std::string vtk = readFile(dir + "/m.vtk");
  EXPECT_NE(vtk.find("POINTS 5 double\n5000000 1 0.125\n"), std::string::npos) << vtk;
  EXPECT_NE(vtk.find("POLYGONS 4 16\n3 0 1 4\n"), std::string::npos) << vtk;
  EXPECT_EQ(listDir(dir).size(), 2u);
}

TEST(MeshIo, OverwritesAnExistingFileAtomically) {
  const std::string dir = scratchDir();
  const std::string path = writeFile(dir + "/m.ply", "old contents");
  std::string error;
  ASSERT_TRUE(saveMesh(path, sampleMesh(false), true, &error)) << error;
  pcl::PolygonMesh back;
  ASSERT_TRUE(loadMesh(path, back, &error)) << error;
  expectSameMesh(sampleMesh(false), back);
  EXPECT_EQ(listDir(dir).size(), 1u);
}

TEST(MeshIo, MissingDirectoryFailsAndLeavesNoFile) {
  const std::string dir = scratchDir();
  const std::string path = dir + "/no/such/dir/m.ply";
  std::string error;
  EXPECT_FALSE(saveMesh(path, sampleMesh(false), true, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
  EXPECT_TRUE(listDir(dir).empty());
}

TEST(MeshIo, ParentIsAFileFails) {
  const std::string dir = scratchDir();
  writeFile(dir + "/plain", "x");
  std::string error;
  EXPECT_FALSE(saveMesh(dir + "/plain/m.ply", sampleMesh(false), true, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(listDir(dir).size(), 1u);
}

TEST(MeshIo, TargetIsADirectoryFailsAndLeavesNoTemporary) {
  const std::string dir = scratchDir();
  std::filesystem::create_directories(dir + "/m.ply");
  std::string error;
  EXPECT_FALSE(saveMesh(dir + "/m.ply", sampleMesh(false), true, &error));
  EXPECT_NE(error.find("directory"), std::string::npos) << error;
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"m.ply"});
}

TEST(MeshIo, RenameFailureRemovesTheTemporary) {
  // rename(file, non-empty directory) fails even for root; writeFileAtomically must clean up.
  const std::string dir = scratchDir();
  std::filesystem::create_directories(dir + "/target");
  writeFile(dir + "/target/keep", "x");
  std::string error;
  EXPECT_FALSE(writeFileAtomically(dir + "/target", "data", &error));
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"target"});
}

TEST(MeshIo, UnwritableDirectoryFailsAndLeavesNoFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can write into read-only directories";
  const std::string dir = scratchDir() + "/ro";
  std::filesystem::create_directories(dir);
  ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
  std::string error;
  const bool saved = saveMesh(dir + "/m.ply", sampleMesh(false), true, &error);
  ::chmod(dir.c_str(), 0755);
  EXPECT_FALSE(saved);
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  EXPECT_TRUE(listDir(dir).empty());
}

TEST(MeshIo, InvalidMeshesAreRejectedBeforeWriting) {
  const std::string dir = scratchDir();
  pcl::PolygonMesh bad = sampleMesh(false);
  bad.polygons[0].vertices[1] = 99;
  std::string error;
  EXPECT_FALSE(saveMesh(dir + "/m.ply", bad, true, &error));
  EXPECT_NE(error.find("vertex 99"), std::string::npos) << error;
  EXPECT_FALSE(saveMesh(dir + "/m.ply", pcl::PolygonMesh(), true, &error));
  EXPECT_FALSE(saveMesh(dir + "/m.3ds", sampleMesh(false), true, &error));
  EXPECT_NE(error.find("unsupported"), std::string::npos) << error;
  EXPECT_TRUE(listDir(dir).empty());
}

TEST(MeshIo, LoadMeshRejectsBadFaces) {
  const std::string dir = scratchDir();
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  pcl::PolygonMesh mesh;
  std::string error;
  ASSERT_TRUE(loadMesh(writeFile(dir + "/ok.ply", head + "3 0 1 2\n"), mesh, &error)) << error;
  EXPECT_EQ(mesh.polygons.size(), 1u);
  EXPECT_FALSE(loadMesh(writeFile(dir + "/range.ply", head + "3 0 1 3\n"), mesh, &error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
  EXPECT_FALSE(loadMesh(writeFile(dir + "/short.ply", head + "3 0 1\n"), mesh, &error));
  EXPECT_NE(error.find("end of file"), std::string::npos) << error;
}

}  // namespace
}  // namespace olsa::io
