// Point and vertex attributes through files: colours, intensities and normals read from PLY and
// PCD clouds (kept aligned with their points when non-finite points are dropped), and written
// with a mesh (PLY both ways, VTK, OBJ).
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <limits>

namespace olsa::io {
namespace {

using testing::readFile;
using testing::scratchDir;
using testing::writeFile;

using Color = std::array<std::uint8_t, 3>;

TEST(Attributes, PlyColoursAndIntensitiesFollowTheirPointsPastADroppedNaN) {
  const std::string path = writeFile(scratchDir() + "/c.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                                     "property float intensity\nend_header\n"
                                     "0 0 0 10 20 30 0.5\nnan 0 0 1 2 3 9\n1 0 0 200 100 50 1.5\n");
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  std::string error;
  ASSERT_TRUE(loadPointsWithAttributes(path, points, &attributes, nullptr, &error)) << error;
  ASSERT_EQ(points.size(), 2u);
  ASSERT_EQ(attributes.colors.size(), 2u);
  EXPECT_EQ(attributes.colors[0], (Color{10, 20, 30}));
  EXPECT_EQ(attributes.colors[1], (Color{200, 100, 50}));
  ASSERT_EQ(attributes.intensities.size(), 2u);
  EXPECT_EQ(attributes.intensities[1], 1.5f);
  EXPECT_TRUE(attributes.normals.empty());
}

TEST(Attributes, PlyFloatAndSixteenBitColoursBecomeEightBit) {
  const std::string path = writeFile(scratchDir() + "/c.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                     "property float z\nproperty float diffuse_red\nproperty float diffuse_green\n"
                                     "property float diffuse_blue\nend_header\n0 0 0 1 0.5 0\n");
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  ASSERT_TRUE(loadPointsWithAttributes(path, points, &attributes));
  ASSERT_EQ(attributes.colors.size(), 1u);
  EXPECT_EQ(attributes.colors[0], (Color{255, 128, 0}));
  const std::string wide = writeFile(scratchDir() + "/w.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                     "property float z\nproperty ushort red\nproperty ushort green\nproperty ushort blue\n"
                                     "end_header\n0 0 0 65535 257 0\n");
  ASSERT_TRUE(loadPointsWithAttributes(wide, points, &attributes));
  EXPECT_EQ(attributes.colors[0], (Color{255, 1, 0}));
}

TEST(Attributes, PcdRgbAndIntensityAreRead) {
  const std::string dir = scratchDir();
  pcl::PointCloud<pcl::PointXYZRGB> rgb;
  for (int i = 0; i < 3; ++i) {
    pcl::PointXYZRGB p(static_cast<std::uint8_t>(10 * i), 7, static_cast<std::uint8_t>(250 - i));
    p.x = static_cast<float>(i);
    p.y = 1.0f;
    p.z = 2.0f;
    rgb.push_back(p);
  }
  rgb[1].x = std::numeric_limits<float>::quiet_NaN();
  rgb.is_dense = false;
  ASSERT_EQ(pcl::io::savePCDFileBinary(dir + "/rgb.pcd", rgb), 0);
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  std::string error;
  ASSERT_TRUE(loadPointsWithAttributes(dir + "/rgb.pcd", points, &attributes, nullptr, &error)) << error;
  ASSERT_EQ(points.size(), 2u);
  ASSERT_EQ(attributes.colors.size(), 2u);
  EXPECT_EQ(attributes.colors[0], (Color{0, 7, 250}));
  EXPECT_EQ(attributes.colors[1], (Color{20, 7, 248}));

  pcl::PointCloud<pcl::PointXYZI> xyzi;
  pcl::PointXYZI q;
  q.x = 1.0f;
  q.y = 2.0f;
  q.z = 3.0f;
  q.intensity = 42.25f;
  xyzi.push_back(q);
  ASSERT_EQ(pcl::io::savePCDFileASCII(dir + "/i.pcd", xyzi), 0);
  ASSERT_TRUE(loadPointsWithAttributes(dir + "/i.pcd", points, &attributes, nullptr, &error)) << error;
  ASSERT_EQ(attributes.intensities.size(), 1u);
  EXPECT_EQ(attributes.intensities[0], 42.25f);
  EXPECT_TRUE(attributes.colors.empty());
}

TEST(Attributes, TextColumnsNamedInTheHeaderAreColoursAndIntensities) {
  const std::string dir = scratchDir();
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  std::string error;
  const std::string cc = writeFile(dir + "/cc.txt", "//X,Y,Z,R,G,B\n0,0,0,10,20,30\n1,0,0,255,0,300\n");
  ASSERT_TRUE(loadPointsWithAttributes(cc, points, &attributes, nullptr, &error)) << error;
  ASSERT_EQ(attributes.colors.size(), 2u);
  EXPECT_EQ(attributes.colors[0], (Color{10, 20, 30}));
  EXPECT_EQ(attributes.colors[1], (Color{255, 0, 255}));  // clamped to 8 bits
  EXPECT_TRUE(attributes.intensities.empty());
  const std::string named = writeFile(dir + "/i.csv", "x;y;z;class;Intensity\n0;0;0;2;0.25\n1;0;0;9;7\n");
  ASSERT_TRUE(loadPointsWithAttributes(named, points, &attributes, nullptr, &error)) << error;
  EXPECT_EQ(attributes.intensities, (std::vector<float>{0.25f, 7.0f}));
  EXPECT_TRUE(attributes.colors.empty());
  // Red and green without blue are no colour.
  const std::string partial = writeFile(dir + "/p.txt", "x y z r g\n0 0 0 1 2\n");
  ASSERT_TRUE(loadPointsWithAttributes(partial, points, &attributes, nullptr, &error)) << error;
  EXPECT_TRUE(attributes.colors.empty());
  // Without a header, further columns are ignored.
  const std::string plain = writeFile(dir + "/n.xyz", "0 0 0 1 2 3\n1 0 0 4 5 6\n");
  ASSERT_TRUE(loadPointsWithAttributes(plain, points, &attributes, nullptr, &error)) << error;
  EXPECT_TRUE(attributes.empty());
}

TEST(Attributes, LeicaPtsColumnsAreIntensityThenColour) {
  const std::string dir = scratchDir();
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  std::string error;
  const std::string pts = writeFile(dir + "/a.pts", "2\n0 0 0 -120 10 20 30\n1 0 0 45 40 50 60\n");
  ASSERT_TRUE(loadPointsWithAttributes(pts, points, &attributes, nullptr, &error)) << error;
  EXPECT_EQ(attributes.intensities, (std::vector<float>{-120.0f, 45.0f}));
  ASSERT_EQ(attributes.colors.size(), 2u);
  EXPECT_EQ(attributes.colors[1], (Color{40, 50, 60}));
  // x y z r g b: a colour that is not a finite number in range becomes 0 or 255.
  const std::string odd = writeFile(dir + "/b.pts", "0 0 0 nan -7 1e9\n1 0 0 1 2 3\n");
  ASSERT_TRUE(loadPointsWithAttributes(odd, points, &attributes, nullptr, &error)) << error;
  ASSERT_EQ(attributes.colors.size(), 2u);
  EXPECT_EQ(attributes.colors[0], (Color{0, 0, 255}));
  EXPECT_TRUE(attributes.intensities.empty());
}

TEST(Attributes, ATextLineWithoutTheNamedColumnsIsAnErrorNamingIt) {
  const std::string dir = scratchDir();
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  std::string error;
  const std::string short_line = writeFile(dir + "/s.txt", "x y z r g b\n0 0 0 1 2 3\n1 0 0 4 5\n");
  EXPECT_FALSE(loadPointsWithAttributes(short_line, points, &attributes, nullptr, &error));
  EXPECT_NE(error.find("line 3: the header names 6 columns, the line has 5"), std::string::npos) << error;
  EXPECT_TRUE(points.empty());
  EXPECT_TRUE(attributes.empty());
  const std::string word = writeFile(dir + "/w.txt", "x y z intensity\n0 0 0 high\n");
  EXPECT_FALSE(loadPointsWithAttributes(word, points, &attributes, nullptr, &error));
  EXPECT_NE(error.find("line 2: column 4 (named in the header) is not a number: 'high'"), std::string::npos) << error;
}

Attributes sampleAttributes() {
  Attributes a;
  a.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0.6, 0.8, 0}};
  a.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {12, 34, 56}};
  a.intensities = {0.0f, 1.5f, -2.0f, 1000.0f};
  return a;
}

pcl::PolygonMesh attributedMesh(bool float64) {
  const std::vector<Eigen::Vector3d> vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0.25}};
  const Attributes a = sampleAttributes();
  return makeMesh(vertices, {{0, 1, 2}, {0, 2, 3}}, float64, &a);
}

TEST(Attributes, MakeMeshAddsPclFieldsThatMeshAttributesReadBack) {
  for (const bool float64 : {false, true}) {
    const pcl::PolygonMesh mesh = attributedMesh(float64);
    std::vector<std::string> names;
    for (const auto& f : mesh.cloud.fields) names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "normal_x", "normal_y", "normal_z", "rgb", "intensity"}));
    const Attributes back = meshAttributes(mesh);
    const Attributes a = sampleAttributes();
    EXPECT_EQ(back.colors, a.colors);
    EXPECT_EQ(back.intensities, a.intensities);
    ASSERT_EQ(back.normals.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(back.normals[i], a.normals[i].cast<float>().cast<double>());
    std::vector<Eigen::Vector3d> vertices;
    ASSERT_TRUE(meshVertices(mesh, vertices));
    EXPECT_EQ(vertices[2], Eigen::Vector3d(1, 1, 0.5));
  }
}

TEST(Attributes, AttributesOfAnotherSizeAreLeftOut) {
  Attributes a = sampleAttributes();
  a.colors.pop_back();
  const pcl::PolygonMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}}, false, &a);
  const Attributes back = meshAttributes(mesh);
  EXPECT_TRUE(back.colors.empty());
  EXPECT_EQ(back.intensities.size(), 4u);
}

TEST(Attributes, PlyRoundTripKeepsColoursIntensitiesAndNormals) {
  const std::string dir = scratchDir();
  for (const bool binary : {true, false}) {
    const pcl::PolygonMesh mesh = attributedMesh(false);
    std::string error;
    ASSERT_TRUE(saveMesh(dir + "/m.ply", mesh, binary, &error)) << error;
    const std::string text = readFile(dir + "/m.ply");
    EXPECT_NE(text.find("property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
                        "property uchar green\nproperty uchar blue\nproperty float intensity\nelement face 2"),
              std::string::npos);
    pcl::PolygonMesh back;
    ASSERT_TRUE(loadMesh(dir + "/m.ply", back, &error)) << error;
    const Attributes a = meshAttributes(mesh), b = meshAttributes(back);
    EXPECT_EQ(a.colors, b.colors);
    EXPECT_EQ(a.intensities, b.intensities);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(back.polygons.size(), 2u);
  }
}

TEST(Attributes, VtkHasPointDataAndObjHasVertexNormalsTheFacesUse) {
  const std::string dir = scratchDir();
  std::string error;
  ASSERT_TRUE(saveMesh(dir + "/m.vtk", attributedMesh(false), true, &error)) << error;
  const std::string vtk = readFile(dir + "/m.vtk");
  EXPECT_NE(vtk.find("POINT_DATA 4\nNORMALS normals float\n0 0 1\n"), std::string::npos) << vtk;
  EXPECT_NE(vtk.find("COLOR_SCALARS rgb 3\n1 0 0\n0 1 0\n"), std::string::npos) << vtk;
  EXPECT_NE(vtk.find("SCALARS intensity float 1\nLOOKUP_TABLE default\n0\n1.5\n-2\n1000\n"), std::string::npos) << vtk;
  ASSERT_TRUE(saveMesh(dir + "/m.obj", attributedMesh(false), true, &error)) << error;
  const std::string obj = readFile(dir + "/m.obj");
  EXPECT_NE(obj.find("\nvn 0 0 1\n"), std::string::npos) << obj;
  EXPECT_NE(obj.find("\nf 1//1 2//2 3//3\n"), std::string::npos) << obj;
}

TEST(Attributes, AMeshWithoutAttributesIsWrittenAsBefore) {
  const std::string dir = scratchDir();
  const pcl::PolygonMesh mesh = makeMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1, 2}});
  std::string error;
  ASSERT_TRUE(saveMesh(dir + "/m.obj", mesh, true, &error)) << error;
  EXPECT_EQ(readFile(dir + "/m.obj"), "# written by olsa\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
  ASSERT_TRUE(saveMesh(dir + "/m.vtk", mesh, true, &error)) << error;
  EXPECT_EQ(readFile(dir + "/m.vtk").find("POINT_DATA"), std::string::npos);
}

}  // namespace
}  // namespace olsa::io
