// LAS reading: files written by the tests with known content (las_writer.h), through
// io::readLas and the cloud loader (io::loadPointsWithNormals, -classes).
#include <olsa/io/cloud_io.h>
#include <olsa/io/las_reader.h>

#include "las_writer.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace olsa::io {
namespace {

using testing::LasRecord;
using testing::LasSpec;
using testing::lasBytes;
using testing::readFile;
using testing::scratchDir;
using testing::shareFile;
using testing::writeFile;

std::vector<LasRecord> knownRecords() {
  std::vector<LasRecord> r(3);
  r[0] = {12345, -200, 7, 100, 1, 2, 2};
  r[1] = {0, 99, -300000, 65535, 2, 2, 9};
  r[2] = {-1, 2147483647, -2147483647 - 1, 0, 1, 1, 5};
  return r;
}

std::string errorOf(const std::string& path) {
  LasCloud cloud;
  std::string error;
  EXPECT_FALSE(readLas(path, cloud, &error)) << path;
  EXPECT_TRUE(cloud.points.empty());
  std::vector<Eigen::Vector3d> points;
  std::string load_error;
  EXPECT_FALSE(loadPoints(path, points, nullptr, &load_error));
  EXPECT_TRUE(points.empty());
  EXPECT_EQ(load_error, error) << "the loader passes the reader's message on";
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
  return error;
}

TEST(Las, FormatsAndVersionsGiveTheRecordsPointsClassesAndReturns) {
  const std::string dir = scratchDir();
  const std::vector<LasRecord> records = knownRecords();
  for (const auto& [minor, format] : std::vector<std::pair<int, int>>{
           {0, 0}, {1, 1}, {2, 2}, {2, 3}, {3, 4}, {3, 5}, {4, 6}, {4, 7}, {4, 8}, {4, 9}, {4, 10}, {4, 1}}) {
    LasSpec spec;
    spec.minor = minor;
    spec.format = format;
    spec.scale[2] = 0.001;
    spec.offset[0] = 1000;
    spec.offset[1] = -5;
    spec.offset[2] = 0.5;
    spec.legacy_count = format < 6;
    const std::string path = writeFile(dir + "/f" + std::to_string(format) + ".las", lasBytes(spec, records));
    LasCloud cloud;
    std::string error;
    ASSERT_TRUE(readLas(path, cloud, &error)) << error;
    SCOPED_TRACE("LAS 1." + std::to_string(minor) + " format " + std::to_string(format));
    EXPECT_EQ(cloud.header.point_format, format);
    EXPECT_EQ(cloud.header.version_minor, minor);
    ASSERT_EQ(cloud.points.size(), 3u);
    // X * 0.01 + 1000 as the decimal it stands for (the double a text file "1123.45" gives).
    EXPECT_EQ(cloud.points[0], Eigen::Vector3d(1123.45, -7.0, 0.507));
    EXPECT_EQ(cloud.points[1], Eigen::Vector3d(1000.0, -4.01, -299.5));
    EXPECT_EQ(cloud.points[2], Eigen::Vector3d(999.99, 21474831.47, -2147483.148));
    EXPECT_EQ(cloud.classification, (std::vector<std::uint8_t>{2, 9, 5}));
    EXPECT_EQ(cloud.return_number, (std::vector<std::uint8_t>{1, 2, 1}));
    EXPECT_EQ(cloud.number_of_returns, (std::vector<std::uint8_t>{2, 2, 1}));
    EXPECT_EQ(cloud.intensity, (std::vector<std::uint16_t>{100, 65535, 0}));
    std::vector<Eigen::Vector3d> points;
    LoadReport report;
    ASSERT_TRUE(loadPoints(path, points, &report, &error)) << error;
    EXPECT_EQ(points, cloud.points);
    EXPECT_EQ(report.format, "las-1." + std::to_string(minor) + "-format-" + std::to_string(format));
    pcl::PointCloud<pcl::PointXYZ> pcl_cloud;  // the PCL-side loader reads LAS too
    ASSERT_TRUE(loadCloud(path, pcl_cloud, nullptr, &error)) << error;
    ASSERT_EQ(pcl_cloud.size(), 3u);
    EXPECT_EQ(pcl_cloud[0].x, static_cast<float>(1123.45));
  }
}

TEST(Las, ClassesAboveThirtyOneSurviveOnlyInTheExtendedFormats) {
  const std::string dir = scratchDir();
  std::vector<LasRecord> records(1);
  records[0].classification = 200;
  LasSpec spec;
  spec.minor = 4;
  spec.format = 6;
  LasCloud cloud;
  std::string error;
  ASSERT_TRUE(readLas(writeFile(dir + "/a.las", lasBytes(spec, records)), cloud, &error)) << error;
  EXPECT_EQ(cloud.classification[0], 200);
  spec.format = 1;  // 5 bits of class, the writer sets the synthetic flag above them
  ASSERT_TRUE(readLas(writeFile(dir + "/b.las", lasBytes(spec, records)), cloud, &error)) << error;
  EXPECT_EQ(cloud.classification[0], 200 & 0x1F);
}

TEST(Las, ExtendedPointCountOfLas14WithLegacyCountZero) {
  const std::string dir = scratchDir();
  LasSpec spec;
  spec.minor = 4;
  spec.format = 6;
  spec.legacy_count = false;
  const std::string path = writeFile(dir + "/a.las", lasBytes(spec, knownRecords()));
  LasCloud cloud;
  std::string error;
  ASSERT_TRUE(readLas(path, cloud, &error)) << error;
  EXPECT_EQ(cloud.header.point_count, 3u);
  EXPECT_EQ(cloud.points.size(), 3u);
  // Both counts set and different: refused.
  std::string bytes = lasBytes(spec, knownRecords());
  testing::putLittleEndian<std::uint32_t>(bytes, 107, 2);
  const std::string error2 = errorOf(writeFile(dir + "/b.las", bytes));
  EXPECT_NE(error2.find("point counts disagree (legacy 2, 64-bit 3)"), std::string::npos) << error2;
}

TEST(Las, VariableLengthRecordsAndExtraBytesAreSkipped) {
  const std::string dir = scratchDir();
  LasSpec spec;
  spec.format = 3;
  spec.vlr_payload = 300;
  spec.record_length = 34 + 9;  // extra bytes per point
  spec.minor = 4;
  spec.header_size = 375;
  const std::string path = writeFile(dir + "/a.las", lasBytes(spec, knownRecords()) + std::string(120, 'E'));  // an EVLR's worth after the points
  LasCloud cloud;
  std::string error;
  ASSERT_TRUE(readLas(path, cloud, &error)) << error;
  ASSERT_EQ(cloud.points.size(), 3u);
  EXPECT_EQ(cloud.points[0].x(), 123.45);
  EXPECT_EQ(cloud.classification[2], 5);
}

TEST(Las, ScaleThatIsNotADecimalPowerUsesScaleTimesXPlusOffset) {
  const std::string dir = scratchDir();
  LasSpec spec;
  spec.scale[0] = 0.0025;
  spec.offset[0] = 0.1;
  spec.scale[1] = 0.01;
  spec.offset[1] = 0.005;  // not a multiple of the scale
  LasCloud cloud;
  std::string error;
  ASSERT_TRUE(readLas(writeFile(dir + "/a.las", lasBytes(spec, knownRecords())), cloud, &error)) << error;
  EXPECT_EQ(cloud.points[0].x(), 12345 * 0.0025 + 0.1);
  EXPECT_EQ(cloud.points[0].y(), -200 * 0.01 + 0.005);
}

TEST(Las, HeaderClaimingMorePointsThanTheFileHoldsIsTruncated) {
  const std::string dir = scratchDir();
  LasSpec spec;
  spec.format = 1;
  spec.declared_points = 4;
  std::string error = errorOf(writeFile(dir + "/a.las", lasBytes(spec, knownRecords())));
  EXPECT_NE(error.find("truncated: the header declares 4 points of 28 bytes, the file holds 3"), std::string::npos) << error;
  // A 1.4 header with a 64-bit count far beyond any file (no allocation, no overflow).
  spec.minor = 4;
  spec.format = 6;
  spec.legacy_count = false;
  spec.declared_points = std::int64_t{1} << 62;
  error = errorOf(writeFile(dir + "/b.las", lasBytes(spec, knownRecords())));
  EXPECT_NE(error.find("truncated: the header declares 4611686018427387904 points"), std::string::npos) << error;
  // Cut inside the header.
  error = errorOf(writeFile(dir + "/c.las", lasBytes(LasSpec{}, knownRecords()).substr(0, 100)));
  EXPECT_NE(error.find("truncated: 100 bytes"), std::string::npos) << error;
}

TEST(Las, WrongHeaderSizeAndPointOffsetAreRefused) {
  const std::string dir = scratchDir();
  LasSpec spec;
  spec.minor = 4;
  spec.format = 6;
  spec.header_size = 227;  // a 1.2 header size in a 1.4 file
  std::string error = errorOf(writeFile(dir + "/a.las", lasBytes(spec, knownRecords())));
  EXPECT_NE(error.find("header size 227 is wrong for LAS 1.4 (at least 375)"), std::string::npos) << error;
  spec = LasSpec{};
  spec.header_size = 100;
  error = errorOf(writeFile(dir + "/b.las", lasBytes(spec, knownRecords())));
  EXPECT_NE(error.find("header size 100 is wrong for LAS 1.2 (at least 227)"), std::string::npos) << error;
  std::string bytes = lasBytes(LasSpec{}, knownRecords());
  testing::putLittleEndian<std::uint32_t>(bytes, 96, 200);
  error = errorOf(writeFile(dir + "/c.las", bytes));
  EXPECT_NE(error.find("offset to point data 200 lies inside the 227-byte header"), std::string::npos) << error;
}

TEST(Las, LazIsRefusedWithTheCommandsThatDecompressIt) {
  const std::string dir = scratchDir();
  LasSpec spec;
  spec.format = 0x80 | 1;  // LASzip's compression bit
  for (const std::string& name : {std::string("a.las"), std::string("a.laz"), std::string("B.LAZ")}) {
    const std::string path = writeFile(dir + "/" + name, lasBytes(spec, knownRecords()));
    std::vector<Eigen::Vector3d> points;
    std::string error;
    EXPECT_FALSE(loadPoints(path, points, nullptr, &error));
    EXPECT_TRUE(points.empty());
    EXPECT_NE(error.find("LAZ"), std::string::npos) << error;
    EXPECT_NE(error.find("laszip -i in.laz -o out.las"), std::string::npos) << error;
    EXPECT_NE(error.find("pdal translate in.laz out.las"), std::string::npos) << error;
  }
}

TEST(Las, BadSignatureVersionFormatAndRecordLengthAreRefused) {
  const std::string dir = scratchDir();
  LasSpec spec;
  spec.signature = "LASX";
  EXPECT_NE(errorOf(writeFile(dir + "/a.las", lasBytes(spec, knownRecords()))).find("not a LAS file (no 'LASF' signature)"),
            std::string::npos);
  EXPECT_NE(errorOf(writeFile(dir + "/t.las", "1 2 3\n")).find("not a LAS file"), std::string::npos);
  spec = LasSpec{};
  spec.minor = 5;
  EXPECT_NE(errorOf(writeFile(dir + "/b.las", lasBytes(spec, knownRecords()))).find("unsupported LAS version 1.5"),
            std::string::npos);
  spec = LasSpec{};
  spec.format = 11;
  spec.record_length = 80;
  EXPECT_NE(errorOf(writeFile(dir + "/c.las", lasBytes(spec, knownRecords())))
                .find("unsupported point data record format 11 (LAS has formats 0-10)"),
            std::string::npos);
  spec = LasSpec{};
  spec.format = 3;
  spec.record_length = 28;
  EXPECT_NE(errorOf(writeFile(dir + "/d.las", lasBytes(spec, knownRecords())))
                .find("point data record length 28 is shorter than format 3's 34 bytes"),
            std::string::npos);
  spec = LasSpec{};
  spec.scale[1] = 0;
  EXPECT_NE(errorOf(writeFile(dir + "/e.las", lasBytes(spec, knownRecords()))).find("the y scale or offset is zero"),
            std::string::npos);
  spec = LasSpec{};
  spec.declared_points = 0;
  EXPECT_NE(errorOf(writeFile(dir + "/f.las", lasBytes(spec, {}))).find("the header declares no points"), std::string::npos);
  EXPECT_NE(errorOf(writeFile(dir + "/g.las", "")).find("file is empty"), std::string::npos);
}

TEST(Las, ClassesKeepOnlyThoseClassesAndCountTheRest) {
  const std::string dir = scratchDir();
  const std::string path = writeFile(dir + "/a.las", lasBytes(LasSpec{}, knownRecords()));  // classes 2, 9, 5
  std::vector<Eigen::Vector3d> points;
  LoadReport report;
  std::string error;
  LoadOptions options;
  options.classes = {2, 9};
  ASSERT_TRUE(loadPointsWithNormals(path, points, nullptr, options, &report, &error)) << error;
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].x(), 123.45);
  EXPECT_EQ(points[1].x(), 0.0);
  EXPECT_EQ(report.points_read, 3u);
  EXPECT_EQ(report.class_skipped, 1u);
  EXPECT_EQ(report.points_kept(), 2u);
  options.classes = {3};
  EXPECT_FALSE(loadPointsWithNormals(path, points, nullptr, options, &report, &error));
  EXPECT_TRUE(points.empty());
  EXPECT_NE(error.find("no point of classes 3 (the file has 2 (1 point), 5 (1 point), 9 (1 point))"), std::string::npos)
      << error;
  // A format without classes.
  const std::string text = writeFile(dir + "/a.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  options.classes = {2};
  EXPECT_FALSE(loadPointsWithNormals(text, points, nullptr, options, &report, &error));
  EXPECT_NE(error.find("point classes can only be chosen in a .las file"), std::string::npos) << error;
}

TEST(Las, IntensitiesAreAttributesUnlessNoneWasRecorded) {
  const std::string dir = scratchDir();
  const std::string path = writeFile(dir + "/a.las", lasBytes(LasSpec{}, knownRecords()));  // 100, 65535, 0
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  std::string error;
  ASSERT_TRUE(loadPointsWithAttributes(path, points, &attributes, nullptr, &error)) << error;
  EXPECT_EQ(attributes.intensities, (std::vector<float>{100.0f, 65535.0f, 0.0f}));
  LoadOptions options;
  options.classes = {9, 5};
  ASSERT_TRUE(loadPointsWithAttributes(path, points, &attributes, options, nullptr, &error)) << error;
  EXPECT_EQ(attributes.intensities, (std::vector<float>{65535.0f, 0.0f}));
  std::vector<LasRecord> dark = knownRecords();
  for (auto& r : dark) r.intensity = 0;
  const std::string unrecorded = writeFile(dir + "/b.las", lasBytes(LasSpec{}, dark));
  ASSERT_TRUE(loadPointsWithAttributes(unrecorded, points, &attributes, nullptr, &error)) << error;
  EXPECT_EQ(points.size(), 3u);
  EXPECT_TRUE(attributes.intensities.empty());
}

TEST(Las, ColoursOfTheFormatsThatHaveThemAreAttributes) {
  const std::string dir = scratchDir();
  std::vector<LasRecord> records = knownRecords();
  records[0].rgb[0] = 65535;  // 16-bit colours, as the specification has them
  records[1].rgb[1] = 257;
  records[2].rgb[2] = 32896;
  std::vector<Eigen::Vector3d> points;
  Attributes attributes;
  std::string error;
  for (const int format : {2, 3, 5, 7, 8, 10}) {
    LasSpec spec;
    spec.format = format;
    spec.minor = format >= 6 ? 4 : 2;
    const std::string path = writeFile(dir + "/c" + std::to_string(format) + ".las", lasBytes(spec, records));
    ASSERT_TRUE(loadPointsWithAttributes(path, points, &attributes, nullptr, &error)) << format << ": " << error;
    ASSERT_EQ(attributes.colors.size(), 3u) << format;
    EXPECT_EQ(attributes.colors[0], (std::array<std::uint8_t, 3>{255, 0, 0})) << format;
    EXPECT_EQ(attributes.colors[1], (std::array<std::uint8_t, 3>{0, 1, 0})) << format;
    EXPECT_EQ(attributes.colors[2], (std::array<std::uint8_t, 3>{0, 0, 128})) << format;
  }
  // 8-bit values stored in the 16-bit fields stay as they are; classes choose their colours too.
  records[0].rgb[0] = 200;
  records[1].rgb[1] = 7;
  records[2].rgb[2] = 99;
  LasSpec spec;
  spec.format = 2;
  const std::string narrow = writeFile(dir + "/narrow.las", lasBytes(spec, records));
  LoadOptions options;
  options.classes = {9, 5};
  ASSERT_TRUE(loadPointsWithAttributes(narrow, points, &attributes, options, nullptr, &error)) << error;
  ASSERT_EQ(attributes.colors.size(), 2u);
  EXPECT_EQ(attributes.colors[0], (std::array<std::uint8_t, 3>{0, 7, 0}));
  EXPECT_EQ(attributes.colors[1], (std::array<std::uint8_t, 3>{0, 0, 99}));
  // Formats without colour give none.
  const std::string plain = writeFile(dir + "/plain.las", lasBytes(LasSpec{}, records));
  ASSERT_TRUE(loadPointsWithAttributes(plain, points, &attributes, nullptr, &error)) << error;
  EXPECT_TRUE(attributes.colors.empty());
}

// The shared airborne cloud (cm precision) converted to LAS at scale 0.01 with the offset at its
// minimum: the LAS reader gives back the very doubles the text reader parses, in 1.2 format 1 and
// 1.4 format 6; its class column becomes the LAS classes.
TEST(Las, AirborneCloudAsLasGivesTheTextPointsBitForBit) {
  const std::string dir = scratchDir();
  std::vector<Eigen::Vector3d> text_points;
  std::string error;
  ASSERT_TRUE(loadPoints(shareFile("samp54.txt"), text_points, nullptr, &error)) << error;
  for (const int format : {1, 6}) {
    LasSpec spec;
    spec.format = format;
    spec.minor = format == 6 ? 4 : 2;
    spec.legacy_count = format < 6;
    std::string las, problem;
    ASSERT_TRUE(testing::lasFromText(readFile(shareFile("samp54.txt")), spec, las, problem)) << problem;
    const std::string path = writeFile(dir + "/samp54_" + std::to_string(format) + ".las", las);
    std::vector<Eigen::Vector3d> las_points;
    ASSERT_TRUE(loadPoints(path, las_points, nullptr, &error)) << error;
    ASSERT_EQ(las_points.size(), text_points.size());
    EXPECT_TRUE(las_points == text_points) << "format " << format;
    LasCloud cloud;
    ASSERT_TRUE(readLas(path, cloud, &error)) << error;
    std::size_t ground = 0;
    for (const std::uint8_t c : cloud.classification) ground += c == 0;
    EXPECT_GT(ground, 0u);
    EXPECT_LT(ground, cloud.classification.size());
  }
}

}  // namespace
}  // namespace olsa::io
