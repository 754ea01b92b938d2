// Every mesh format saveMesh writes reads back through loadMesh with the same positions, triangles
// and coordinate type; the readers also take such files from other writers, and refuse broken ones.
#include <olsa/io/mesh_io.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

namespace olsa::io {
namespace {

using testing::readFile;
using testing::scratchDir;
using testing::writeFile;

// A square pyramid with coordinates that need float64 at a UTM offset (centimetres at 5e6 m) and
// whose float32 digits are not short decimals otherwise.
pcl::PolygonMesh pyramid(bool float64) {
  const double base = float64 ? 5.0e6 : 0.0;
  const std::vector<Eigen::Vector3d> vertices = {{base + 0.0, 1.0, 0.125},    {base + 1.0, 1.0, -2.5},
                                                 {base + 1.0, 2.0, 3.1},      {base + 0.0, 2.0, 1e-3},
                                                 {base + 0.01, 1.5, 7.123456789}};
  const std::vector<std::array<std::int32_t, 3>> triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 2, 1}, {0, 3, 2}};
  return makeMesh(vertices, triangles, float64);
}

bool isFloat64(const pcl::PolygonMesh& mesh) { return mesh.cloud.fields.at(0).datatype == pcl::PCLPointField::FLOAT64; }

/// The corners of every triangle, in order: what a mesh is, whatever its vertex numbering.
std::vector<std::array<Eigen::Vector3d, 3>> corners(const pcl::PolygonMesh& mesh) {
  std::vector<Eigen::Vector3d> v;
  EXPECT_TRUE(meshVertices(mesh, v));
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  for (const auto& p : mesh.polygons) {
    EXPECT_EQ(p.vertices.size(), 3u);
    out.push_back({v.at(p.vertices[0]), v.at(p.vertices[1]), v.at(p.vertices[2])});
  }
  return out;
}

struct Format {
  const char* extension;
  bool binary;
  bool numbered;  ///< keeps the vertex numbering (every format but STL)
};

void PrintTo(const Format& format, std::ostream* out) { *out << format.extension << (format.binary ? " binary" : " ascii"); }

class MeshFormatRoundTrip : public ::testing::TestWithParam<Format> {};

TEST_P(MeshFormatRoundTrip, PositionsTrianglesAndTypeAreKept) {
  const Format format = GetParam();
  for (const bool float64 : {false, true}) {
    const pcl::PolygonMesh mesh = pyramid(float64);
    const std::string path = scratchDir() + "/m" + format.extension;
    std::string error;
    ASSERT_TRUE(saveMesh(path, mesh, format.binary, &error)) << error;
    pcl::PolygonMesh back;
    ASSERT_TRUE(loadMesh(path, back, &error)) << error;
    EXPECT_EQ(isFloat64(back), float64) << format.extension << (float64 ? " float64" : " float32");
    std::vector<Eigen::Vector3d> written, read;
    ASSERT_TRUE(meshVertices(mesh, written));
    ASSERT_TRUE(meshVertices(back, read));
    if (!float64)
      for (auto& p : written) p = p.cast<float>().cast<double>();
    ASSERT_EQ(read.size(), written.size());
    if (format.numbered) {
      for (std::size_t i = 0; i < read.size(); ++i) EXPECT_EQ(read[i], written[i]) << "vertex " << i;
      ASSERT_EQ(back.polygons.size(), mesh.polygons.size());
      for (std::size_t i = 0; i < mesh.polygons.size(); ++i) EXPECT_EQ(back.polygons[i].vertices, mesh.polygons[i].vertices);
    } else {
      pcl::PolygonMesh rounded = makeMesh(written, {}, float64);
      rounded.polygons = mesh.polygons;
      const auto want = corners(rounded), got = corners(back);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t t = 0; t < want.size(); ++t)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(got[t][c], want[t][c]) << "triangle " << t << " corner " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, MeshFormatRoundTrip,
                         ::testing::Values(Format{".ply", true, true}, Format{".ply", false, true}, Format{".obj", true, true},
                                           Format{".vtk", true, true}, Format{".off", true, true}, Format{".stl", true, false},
                                           Format{".stl", false, false}),
                         [](const ::testing::TestParamInfo<Format>& param_info) {
                           return std::string(param_info.param.extension + 1) + (param_info.param.binary ? "_binary" : "_ascii");
                         });

TEST(MeshFormats, StlIsBinaryFloat32OrAsciiWithFloat64Digits) {
  const std::string dir = scratchDir();
  std::string error;
  ASSERT_TRUE(saveMesh(dir + "/b.stl", pyramid(false), true, &error)) << error;
  const std::string binary = readFile(dir + "/b.stl");
  EXPECT_EQ(binary.size(), 84u + 50u * 6u);
  EXPECT_NE(binary.rfind("solid", 0), 0u) << "a binary STL header must not start like an ASCII one";
  ASSERT_TRUE(saveMesh(dir + "/u.stl", pyramid(true), true, &error)) << error;
  const std::string ascii = readFile(dir + "/u.stl");
  EXPECT_EQ(ascii.rfind("solid olsa\n", 0), 0u);
  EXPECT_NE(ascii.find("vertex 5000000.01 1.5 7.123456789\n"), std::string::npos) << ascii;
  EXPECT_NE(ascii.find("endfacet\nendsolid olsa\n"), std::string::npos) << ascii;
  EXPECT_EQ(meshFormatName(dir + "/u.stl", true, true), "ASCII STL");
  EXPECT_EQ(meshFormatName(dir + "/b.stl", true, false), "binary STL");
}

TEST(MeshFormats, VtkDeclaresDoubleForFloat64Meshes) {
  const std::string dir = scratchDir();
  std::string error;
  ASSERT_TRUE(saveMesh(dir + "/m.vtk", pyramid(true), true, &error)) << error;
  EXPECT_NE(readFile(dir + "/m.vtk").find("POINTS 5 double\n5000000 1 0.125\n"), std::string::npos);
  ASSERT_TRUE(saveMesh(dir + "/f.vtk", pyramid(false), true, &error)) << error;
  EXPECT_NE(readFile(dir + "/f.vtk").find("POINTS 5 float\n"), std::string::npos);
}

TEST(MeshFormats, OffHasCountsVerticesAndFaces) {
  const std::string dir = scratchDir();
  std::string error;
  ASSERT_TRUE(saveMesh(dir + "/m.off", pyramid(false), true, &error)) << error;
  EXPECT_EQ(readFile(dir + "/m.off").rfind("OFF\n5 6 0\n0 1 0.125\n", 0), 0u);
}

pcl::PolygonMesh load(const std::string& path) {
  pcl::PolygonMesh mesh;
  std::string error;
  EXPECT_TRUE(loadMesh(path, mesh, &error)) << error;
  return mesh;
}

std::vector<std::vector<pcl::index_t>> faces(const pcl::PolygonMesh& mesh) {
  std::vector<std::vector<pcl::index_t>> out;
  for (const auto& p : mesh.polygons) out.push_back(p.vertices);
  return out;
}

using Faces = std::vector<std::vector<pcl::index_t>>;

TEST(MeshFormats, ObjFromOtherWriters) {
  const std::string dir = scratchDir();
  const pcl::PolygonMesh mesh = load(writeFile(dir + "/m.obj",
      "# exported\r\nmtllib m.mtl\no quad\nv 0 0 0\nv 1 0 0\nv 1 1 0 1.0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "usemtl red\ns off\nf 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -1//1\nf 1 3 4 2\nl 1 2\n"));
  EXPECT_EQ(mesh.cloud.width, 4u);
  EXPECT_FALSE(isFloat64(mesh));
  EXPECT_EQ(faces(mesh), (Faces{{0, 1, 2}, {0, 2, 3}, {0, 2, 3, 1}}));
}

TEST(MeshFormats, OffVariantsAndComments) {
  const std::string dir = scratchDir();
  const pcl::PolygonMesh off = load(writeFile(dir + "/a.off",
      "OFF 4 2 5  # counts on the magic line\n0 0 0\n1 0 0\n\n1 1 0\n0 1 0.1234567890123\n3 0 1 2\n3 0 2 3 255 0 0\n"));
  EXPECT_EQ(faces(off), (Faces{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(isFloat64(off)) << "0.1234567890123 is no float32";
  const pcl::PolygonMesh coff = load(writeFile(dir + "/b.off", "COFF\n# colours per vertex\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 2 1 0\n"));
  EXPECT_EQ(faces(coff), (Faces{{2, 1, 0}}));
}

TEST(MeshFormats, VtkFileVersionsAndStrips) {
  const std::string dir = scratchDir();
  const std::string head = "# vtk DataFile Version 5.1\n\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0\n1 1 0 0 1 0\n";
  const pcl::PolygonMesh v5 = load(writeFile(dir + "/v5.vtk", head +
      "METADATA\nINFORMATION 0\n\nPOLYGONS 3 6\nOFFSETS vtktypeint64\n0 3 6\nCONNECTIVITY vtktypeint64\n0 1 2 0 2 3\n"
      "CELL_DATA 2\nSCALARS s float 1\nLOOKUP_TABLE default\n1 2\n"));
  EXPECT_EQ(faces(v5), (Faces{{0, 1, 2}, {0, 2, 3}}));
  const pcl::PolygonMesh strips = load(writeFile(dir + "/strip.vtk",
      "# vtk DataFile Version 3.0\nstrip\nASCII\nDATASET POLYDATA\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
      "LINES 1 3\n2 0 3\nTRIANGLE_STRIPS 1 5\n4 0 1 2 3\n"));
  EXPECT_TRUE(isFloat64(strips));
  EXPECT_EQ(faces(strips), (Faces{{0, 1, 2}, {2, 1, 3}})) << "every strip triangle keeps the strip's orientation";
}

TEST(MeshFormats, StlFromOtherWriters) {
  const std::string dir = scratchDir();
  const pcl::PolygonMesh mesh = load(writeFile(dir + "/a.stl",
      "solid cube part\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n  endloop\n endfacet\n"
      " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 1 0\n   vertex -0 1 0\n  endloop\n endfacet\nendsolid cube part\n"));
  EXPECT_EQ(mesh.cloud.width, 4u) << "shared corners are one vertex";
  EXPECT_EQ(faces(mesh), (Faces{{0, 1, 2}, {0, 2, 3}}));
  // A binary file whose header starts with "solid", as some exporters write it: the size decides.
  std::string binary = "solid but binary";
  binary.resize(80, ' ');
  binary += std::string("\x01\x00\x00\x00", 4);
  const float facet[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  binary.append(reinterpret_cast<const char*>(facet), sizeof facet);
  binary.append(2, '\0');
  const pcl::PolygonMesh b = load(writeFile(dir + "/b.stl", binary));
  EXPECT_EQ(faces(b), (Faces{{0, 1, 2}}));
}

TEST(MeshFormats, BrokenFilesAreRefusedWithTheReason) {
  const std::string dir = scratchDir();
  const struct {
    const char* name;
    std::string text;
    const char* reason;
  } cases[] = {
      {"index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "references vertex 3 of 3"},
      {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: malformed face corner '0'"},
      {"nothing.obj", "# no geometry\n", "no 'v' lines"},
      {"short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "truncated: 2 of 3 vertices"},
      {"huge.off", "OFF\n1000000000 1 0\n0 0 0\n", "more than the file can hold"},
      {"magic.off", "PLY\n3 1 0\n", "not an OFF file"},
      {"binary.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\n", "only ASCII"},
      {"grid.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n", "only DATASET POLYDATA"},
      {"cells.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 5\n3 0 1 2\n",
       "the cells hold 4 numbers, the header says 5"},
      {"cut.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", "truncated"},
      {"quad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\n",
       "exactly 3 vertices"},
      {"noise.stl", std::string(90, 'x'), "neither binary STL"},
  };
  for (const auto& c : cases) {
    pcl::PolygonMesh mesh;
    std::string error;
    EXPECT_FALSE(loadMesh(writeFile(dir + "/" + c.name, c.text), mesh, &error)) << c.name;
    EXPECT_NE(error.find(c.reason), std::string::npos) << c.name << ": " << error;
    EXPECT_NE(error.find(c.name), std::string::npos) << "the message names the file: " << error;
  }
  pcl::PolygonMesh mesh;
  std::string error;
  EXPECT_FALSE(loadMesh(writeFile(dir + "/m.xyz", "0 0 0\n"), mesh, &error));
  EXPECT_NE(error.find("expected .ply, .obj, .vtk, .stl or .off"), std::string::npos) << error;
}

}  // namespace
}  // namespace olsa::io
