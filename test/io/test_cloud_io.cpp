#include <olsa/io/cloud_io.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace olsa::io {
namespace {

using testing::readFile;
using testing::scratchDir;
using testing::shareFile;
using testing::writeFile;

struct Loaded {
  bool ok = false;
  std::vector<Eigen::Vector3d> points;
  LoadReport report;
  std::string error;
};

Loaded load(const std::string& path) {
  Loaded l;
  l.ok = loadPoints(path, l.points, &l.report, &l.error);
  return l;
}

// --- The real scans in share/ ---------------------------------------------------------------------

TEST(CloudIo, LoadsStanfordRangeScanPly) {
  const Loaded l = load(shareFile("bun045.ply"));
  ASSERT_TRUE(l.ok) << l.error;
  EXPECT_EQ(l.points.size(), 40097u);
  EXPECT_EQ(l.report.points_read, 40097u);
  EXPECT_EQ(l.report.nonfinite_skipped, 0u);
  EXPECT_EQ(l.report.format, "ply-ascii");
  // First vertex line of the file: ASCII values keep the digits as written.
  EXPECT_EQ(l.points.front(), Eigen::Vector3d(-0.0075, 0.0342091, 0.0703997));
  // Bounding box from share/README.md.
  Eigen::Vector3d lo = l.points.front(), hi = l.points.front();
  for (const auto& p : l.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(lo.x(), -0.0633, 1e-4);
  EXPECT_NEAR(hi.y(), 0.1876, 1e-4);
}

TEST(CloudIo, NormalsComeWithTheirPointsFromPlyAndPcd) {
  // PLY: nx ny nz (float) after double x y z; the NaN point goes, and its normal with it; a NaN
  // normal becomes zero (unknown), its point stays.
  const std::string dir = scratchDir();
  const std::string ply = writeFile(dir + "/normals.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                                    "property double z\nproperty float nx\nproperty float ny\nproperty float nz\nend_header\n"
                                    "0 0 0 0 0 1\nnan 1 1 1 0 0\n2 2 2 0 1 0\n3 3 3 nan 0 0\n");
  std::vector<Eigen::Vector3d> points, normals;
  LoadReport report;
  std::string error;
  ASSERT_TRUE(loadPointsWithNormals(ply, points, &normals, &report, &error)) << error;
  ASSERT_EQ(points.size(), 3u);
  ASSERT_EQ(normals.size(), 3u);
  EXPECT_EQ(report.nonfinite_skipped, 1u);
  EXPECT_EQ(points[1], Eigen::Vector3d(2, 2, 2));
  EXPECT_EQ(normals[0], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(normals[1], Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(normals[2], Eigen::Vector3d::Zero());
  // PCD: PCL's normal_x, normal_y, normal_z fields (the chef scan, binary_compressed).
  ASSERT_TRUE(loadPointsWithNormals(std::string(OLSA_TEST_DATA_DIR) + "/chef.pcd", points, &normals, &report, &error)) << error;
  EXPECT_EQ(points.size(), normals.size());
  EXPECT_GT(points.size(), 0u);
  std::size_t unit = 0;
  for (const auto& n : normals) unit += std::abs(n.norm() - 1.0) < 1e-3 ? 1 : 0;
  EXPECT_GT(unit, normals.size() * 9 / 10);
  // Without normal fields the list stays empty; the points load as before.
  ASSERT_TRUE(loadPointsWithNormals(shareFile("bun045.ply"), points, &normals, &report, &error)) << error;
  EXPECT_EQ(points.size(), 40097u);
  EXPECT_TRUE(normals.empty());
}

TEST(CloudIo, LoadsStanfordRangeScanIntoPclCloud) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  LoadReport report;
  std::string error;
  ASSERT_TRUE(loadCloud(shareFile("bun045.ply"), cloud, &report, &error)) << error;
  EXPECT_EQ(cloud.size(), 40097u);
  EXPECT_EQ(cloud.width, 40097u);
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_TRUE(cloud.is_dense);
  EXPECT_FLOAT_EQ(cloud[0].x, -0.0075f);
}

TEST(CloudIo, LoadsAirborneLidarTextWithCrlfAndClassColumn) {
  const Loaded l = load(shareFile("samp54.txt"));
  ASSERT_TRUE(l.ok) << l.error;
  EXPECT_EQ(l.points.size(), 8608u);
  EXPECT_EQ(l.report.format, "xyz");
  // First line: "493814.37\t5420476.91\t264.93\t0\r\n" -- full double precision is kept.
  EXPECT_EQ(l.points.front().x(), 493814.37);
  EXPECT_EQ(l.points.front().y(), 5420476.91);
  EXPECT_EQ(l.points.front().z(), 264.93);
}

TEST(CloudIo, LoadsPclAsciiPcd) {
  const Loaded l = load(shareFile("bun0.pcd"));
  ASSERT_TRUE(l.ok) << l.error;
  EXPECT_EQ(l.points.size(), 397u);
  EXPECT_EQ(l.report.format, "pcd");
  EXPECT_DOUBLE_EQ(l.points.front().x(), static_cast<double>(0.0054215998f));
}

// --- Text files -------------------------------------------------------------------------------------

TEST(CloudIo, TextAcceptsCrlfCommentsBlankLinesExtraColumnsAndCommas) {
  const std::string dir = scratchDir();
  const std::string path = writeFile(dir + "/a.xyz",
                                     "# x y z intensity\r\n"
                                     "1 2 3 7 extra words\r\n"
                                     "\r\n"
                                     "   \t\r\n"
                                     "  # indented comment\n"
                                     "4.5\t-5e-1\t+6\n"
                                     "7,8,9,10\n"
                                     "1e3 2E-3 -0");  // no final newline
  const Loaded l = load(path);
  ASSERT_TRUE(l.ok) << l.error;
  ASSERT_EQ(l.points.size(), 4u);
  EXPECT_EQ(l.points[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(l.points[1], Eigen::Vector3d(4.5, -0.5, 6));
  EXPECT_EQ(l.points[2], Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(l.points[3], Eigen::Vector3d(1000, 0.002, 0));
}

TEST(CloudIo, TextSkipsNonFinitePointsWithCount) {
  const std::string dir = scratchDir();
  const std::string path = writeFile(dir + "/nan.txt", "1 2 3\nnan 0 0\n0 inf 0\n0 0 -inf\n4 5 6\n");
  const Loaded l = load(path);
  ASSERT_TRUE(l.ok) << l.error;
  EXPECT_EQ(l.points.size(), 2u);
  EXPECT_EQ(l.report.points_read, 5u);
  EXPECT_EQ(l.report.nonfinite_skipped, 3u);
  EXPECT_EQ(l.report.points_kept(), 2u);
}

TEST(CloudIo, AllNonFiniteIsAnError) {
  const std::string dir = scratchDir();
  const std::string path = writeFile(dir + "/allnan.txt", "nan nan nan\ninf 0 0\n");
  const Loaded l = load(path);
  EXPECT_FALSE(l.ok);
  EXPECT_TRUE(l.points.empty());
  EXPECT_EQ(l.report.nonfinite_skipped, 2u);
  EXPECT_NE(l.error.find("no finite point"), std::string::npos) << l.error;
}

TEST(CloudIo, MalformedTextLineNamesTheLine) {
  const std::string dir = scratchDir();
  for (const std::string& bad : {std::string("1 2\n"), std::string("1 2 x\n"), std::string("1 2 3abc\n"),
                                 std::string("1 2 --3\n")}) {
    const std::string path = writeFile(dir + "/bad.txt", "# header\n0 0 0\n" + bad + "4 5 6\n");
    const Loaded l = load(path);
    EXPECT_FALSE(l.ok) << bad;
    EXPECT_TRUE(l.points.empty());
    EXPECT_NE(l.error.find("bad.txt"), std::string::npos) << l.error;
    EXPECT_NE(l.error.find("line 3"), std::string::npos) << l.error;
  }
}

TEST(CloudIo, CommentOnlyTextIsAnError) {
  const std::string dir = scratchDir();
  const Loaded l = load(writeFile(dir + "/c.xyz", "# nothing here\n\n"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.error.find("no points"), std::string::npos) << l.error;
}

TEST(CloudIo, TextHeaderLineOfCloudCompareAndOthersIsSkipped) {
  const std::string dir = scratchDir();
  const std::vector<std::pair<std::string, std::string>> files = {
      {"cc.txt", "//X,Y,Z,R,G,B\r\n1,2,3,255,0,0\r\n4,5,6,0,255,0\r\n"},      // CloudCompare
      {"class.xyz", "x y z class\n1 2 3 2\n4 5 6 9\n"},
      {"pdal.csv", "\"X\",\"Y\",\"Z\",\"Intensity\"\n1.0,2.0,3.0,17\n4,5,6,18\n"},  // PDAL's text writer
      {"semicolon.csv", "# exported\nX;Y;Z\n1;2;3\n4;5;6\n"},
      {"tabs.txt", "x\ty\tz\n1\t2\t3\n4\t5\t6\n"}};
  for (const auto& [name, bytes] : files) {
    const Loaded l = load(writeFile(dir + "/" + name, bytes));
    ASSERT_TRUE(l.ok) << name << ": " << l.error;
    ASSERT_EQ(l.points.size(), 2u) << name;
    EXPECT_EQ(l.points[0], Eigen::Vector3d(1, 2, 3)) << name;
    EXPECT_EQ(l.points[1], Eigen::Vector3d(4, 5, 6)) << name;
  }
  EXPECT_EQ(load(dir + "/pdal.csv").report.format, "csv");
  EXPECT_EQ(load(dir + "/class.xyz").report.format, "xyz");
}

TEST(CloudIo, LeicaPtsCountLinesMustAddUpToThePoints) {
  const std::string dir = scratchDir();
  // x y z intensity r g b, one count line per scan.
  const Loaded l = load(writeFile(dir + "/a.pts", "2\r\n1 2 3 -1200 10 20 30\r\n4 5 6 0 1 2 3\r\n1\n7 8 9 5 5 5 5\n"));
  ASSERT_TRUE(l.ok) << l.error;
  ASSERT_EQ(l.points.size(), 3u);
  EXPECT_EQ(l.points[2], Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(l.report.format, "pts");
  const Loaded short_file = load(writeFile(dir + "/b.pts", "3\n1 2 3 0 0 0 0\n4 5 6 0 0 0 0\n"));
  EXPECT_FALSE(short_file.ok);
  EXPECT_NE(short_file.error.find("the point count lines declare 3 points, the file holds 2"), std::string::npos)
      << short_file.error;
  // A one-number line is a count only in .pts.
  const Loaded xyz = load(writeFile(dir + "/c.xyz", "2\n1 2 3\n4 5 6\n"));
  EXPECT_FALSE(xyz.ok);
  EXPECT_NE(xyz.error.find("line 1: expected 'x y z', got '2'"), std::string::npos) << xyz.error;
}

TEST(CloudIo, HeaderOnlyTextIsAnErrorNamingTheHeader) {
  const std::string dir = scratchDir();
  for (const char* name : {"h.txt", "h.csv", "h.pts", "h.xyz"}) {
    const Loaded l = load(writeFile(dir + "/" + name, "# exported by hand\n//X,Y,Z,R,G,B\n\n"));
    EXPECT_FALSE(l.ok) << name;
    EXPECT_TRUE(l.points.empty());
    EXPECT_NE(l.error.find("no points (only the header line 2 '//X,Y,Z,R,G,B' and blank or comment lines)"),
              std::string::npos)
        << l.error;
  }
}

TEST(CloudIo, MalformedLineAfterAHeaderNamesTheLine) {
  const std::string dir = scratchDir();
  // A second header-like line, a line of two numbers, a line with a word among the coordinates.
  for (const std::string& bad : {std::string("x y z\n"), std::string("7 8\n"), std::string("7 eight 9\n")}) {
    const Loaded l = load(writeFile(dir + "/bad.csv", "X,Y,Z\n1,2,3\n" + bad + "4,5,6\n"));
    EXPECT_FALSE(l.ok) << bad;
    EXPECT_TRUE(l.points.empty());
    EXPECT_NE(l.error.find("bad.csv: line 3: expected 'x y z'"), std::string::npos) << l.error;
  }
  // A first line with numbers among words is a malformed point, not a header.
  const Loaded l = load(writeFile(dir + "/first.txt", "1 2 z\n4 5 6\n"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.error.find("line 1: expected 'x y z', got '1 2 z'"), std::string::npos) << l.error;
}

// --- Missing, empty, corrupt, truncated -------------------------------------------------------------

TEST(CloudIo, MissingFileIsRejectedWithItsName) {
  for (const char* name : {"missing.ply", "missing.pcd", "missing.txt"}) {
    const std::string path = scratchDir() + "/" + name;
    const Loaded l = load(path);
    EXPECT_FALSE(l.ok);
    EXPECT_NE(l.error.find(path), std::string::npos) << l.error;
    EXPECT_NE(l.error.find("No such file"), std::string::npos) << l.error;
    EXPECT_EQ(l.error.find('\n'), std::string::npos) << "one line: " << l.error;
  }
}

TEST(CloudIo, DirectoryIsRejected) {
  const std::string dir = scratchDir();
  std::filesystem::create_directories(dir + "/d.ply");
  const Loaded l = load(dir + "/d.ply");
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.error.find("directory"), std::string::npos) << l.error;
}

TEST(CloudIo, EmptyFilesAreRejected) {
  const std::string dir = scratchDir();
  for (const char* name : {"e.ply", "e.pcd", "e.xyz", "e.txt"}) {
    const Loaded l = load(writeFile(dir + "/" + name, ""));
    EXPECT_FALSE(l.ok) << name;
    EXPECT_NE(l.error.find("empty"), std::string::npos) << l.error;
  }
}

TEST(CloudIo, UnknownExtensionIsRejected) {
  const std::string dir = scratchDir();
  const Loaded l = load(writeFile(dir + "/a.e57", "1 2 3\n"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.error.find("unsupported extension '.e57' (expected .pcd, .ply, .las, .xyz, .txt, .csv or .pts)"),
            std::string::npos)
      << l.error;
}

TEST(CloudIo, CorruptPlyHeadersAreRejected) {
  const std::string dir = scratchDir();
  const std::string good_tail = "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n";
  const std::vector<std::string> bad = {
      "not a ply file\n",
      "ply\n" + good_tail,                                                                 // no format
      "ply\nformat ascii 2.0\n" + good_tail,                                               // version
      "ply\nformat text 1.0\n" + good_tail,                                                // format
      "ply\nformat ascii 1.0\nelement vertex -1\nproperty float x\nend_header\n",          // count
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",  // no z
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n1\n",     // type
      "ply\nformat ascii 1.0\nbogus line\n" + good_tail,                                    // keyword
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",                       // no end_header
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n3 0 1 2\n",
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const Loaded l = load(writeFile(dir + "/bad.ply", bad[i]));
    EXPECT_FALSE(l.ok) << "case " << i;
    EXPECT_NE(l.error.find("bad.ply"), std::string::npos) << l.error;
    EXPECT_EQ(l.error.find('\n'), std::string::npos) << l.error;
  }
}

TEST(CloudIo, TruncatedPlyIsRejected) {
  const std::string dir = scratchDir();
  const std::string full = readFile(shareFile("bun045.ply"));
  ASSERT_GT(full.size(), 1000000u);
  // In the vertex section, in the range_grid section, and one byte short of complete.
  for (const std::size_t size : {full.size() / 3, full.size() - 100000, full.size() - 3}) {
    const Loaded l = load(writeFile(dir + "/cut.ply", full.substr(0, size)));
    EXPECT_FALSE(l.ok) << size;
    EXPECT_NE(l.error.find("end of file"), std::string::npos) << l.error;
  }
}

TEST(CloudIo, CorruptPlyBodyIsRejected) {
  const std::string dir = scratchDir();
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const Loaded l = load(writeFile(dir + "/bad.ply", head + "1 2 3\n4 five 6\n"));
  EXPECT_FALSE(l.ok);
  EXPECT_NE(l.error.find("record 2 of 2"), std::string::npos) << l.error;
  EXPECT_NE(l.error.find("line 9"), std::string::npos) << l.error;
}

std::string binaryPly(bool little, bool with_nan) {
  std::string s = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                  " 1.0\ncomment test\nelement vertex 3\nproperty double x\nproperty float y\nproperty uchar "
                  "flag\nproperty float z\nelement extra 1\nproperty list uchar int idx\nend_header\r\n";
  auto put = [&](const void* p, std::size_t n) {
    std::string bytes(static_cast<const char*>(p), n);
    const std::uint16_t probe = 1;
    const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if (host_little != little) std::reverse(bytes.begin(), bytes.end());
    s += bytes;
  };
  for (int i = 0; i < 3; ++i) {
    const double x = 5e6 + 0.25 * i;
    const float y = with_nan && i == 1 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(i);
    const unsigned char flag = 7;
    const float z = -1.5f * static_cast<float>(i);
    put(&x, 8);
    put(&y, 4);
    put(&flag, 1);
    put(&z, 4);
  }
  const unsigned char n = 2;
  const std::int32_t a = 1, b = 2;
  put(&n, 1);
  put(&a, 4);
  put(&b, 4);
  return s;
}

TEST(CloudIo, BinaryPlyBothEndiannesses) {
  const std::string dir = scratchDir();
  for (const bool little : {true, false}) {
    const Loaded l = load(writeFile(dir + "/b.ply", binaryPly(little, true)));
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_EQ(l.report.format, little ? "ply-binary_little_endian" : "ply-binary_big_endian");
    ASSERT_EQ(l.points.size(), 2u);
    EXPECT_EQ(l.report.nonfinite_skipped, 1u);
    EXPECT_EQ(l.points[0], Eigen::Vector3d(5e6, 0, 0));
    EXPECT_EQ(l.points[1], Eigen::Vector3d(5e6 + 0.5, 2, -3));
    // Truncated by one byte: the trailing list element is incomplete.
    const std::string full = binaryPly(little, false);
    const Loaded cut = load(writeFile(dir + "/cut.ply", full.substr(0, full.size() - 1)));
    EXPECT_FALSE(cut.ok);
    EXPECT_NE(cut.error.find("end of file"), std::string::npos) << cut.error;
  }
}

TEST(CloudIo, CorruptAndTruncatedPcdAreRejected) {
  const std::string dir = scratchDir();
  const std::string full = readFile(shareFile("bun0.pcd"));
  EXPECT_FALSE(load(writeFile(dir + "/junk.pcd", "this is not a pcd file\n1 2 3\n")).ok);
  const Loaded header_only = load(writeFile(dir + "/cut.pcd", full.substr(0, full.find("DATA ascii"))));
  EXPECT_FALSE(header_only.ok);
  EXPECT_NE(header_only.error.find("cut.pcd"), std::string::npos) << header_only.error;
  const Loaded cut = load(writeFile(dir + "/cut2.pcd", full.substr(0, full.size() / 2)));
  EXPECT_FALSE(cut.ok) << "a PCD with half its points must not load";
}

TEST(CloudIo, NonFinitePcdPointsAreSkipped) {
  const std::string dir = scratchDir();
  const std::string path = writeFile(dir + "/nan.pcd",
                                     "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\n"
                                     "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3\nnan nan nan\n4 5 6\n");
  const Loaded l = load(path);
  ASSERT_TRUE(l.ok) << l.error;
  EXPECT_EQ(l.points.size(), 2u);
  EXPECT_EQ(l.report.nonfinite_skipped, 1u);
}

TEST(CloudIo, SensorViewDirectionIsTheViewpointOrientationAppliedToZ) {
  const std::string dir = scratchDir();
  const std::string body = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n";
  const std::string data = "POINTS 3\nDATA ascii\n1 2 3\n0 0 0\n4 5 6\n";
  Eigen::Vector3d view;
  std::string error;
  // Identity: the sensor looks along +z.
  ASSERT_TRUE(readSensorViewDirection(writeFile(dir + "/id.pcd", body + "VIEWPOINT 0 0 0 1 0 0 0\n" + data), view, &error)) << error;
  EXPECT_NEAR((view - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  // A half turn about x (w = 0, x = 1): it looks along -z.
  ASSERT_TRUE(readSensorViewDirection(writeFile(dir + "/flip.pcd", body + "VIEWPOINT 0 0 0 0 1 0 0\n" + data), view, &error)) << error;
  EXPECT_NEAR((view + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  // Not a quaternion, not a PCD, no file: false with a message naming the file.
  EXPECT_FALSE(readSensorViewDirection(writeFile(dir + "/zero.pcd", body + "VIEWPOINT 0 0 0 0 0 0 0\n" + data), view, &error));
  EXPECT_NE(error.find("zero.pcd"), std::string::npos) << error;
  EXPECT_FALSE(readSensorViewDirection(dir + "/points.xyz", view, &error));
  EXPECT_NE(error.find(".pcd"), std::string::npos) << error;
  EXPECT_FALSE(readSensorViewDirection(dir + "/missing.pcd", view, &error));
  EXPECT_NE(error.find("missing.pcd"), std::string::npos) << error;
}

TEST(CloudIo, ExtensionIsCaseInsensitive) {
  EXPECT_EQ(extensionOf("a/b/C.PLY"), ".ply");
  EXPECT_EQ(extensionOf("a.b/c"), "");
  EXPECT_EQ(extensionOf("noext"), "");
}

}  // namespace
}  // namespace olsa::io
