#pragma once
// Loading point clouds: .pcd (PCL), .ply (our own reader: ASCII and binary, any extra elements such
// as the `range_grid` of Stanford range scans), .xyz / .txt (whitespace- or comma-separated
// "x y z [more columns]", CRLF accepted, '#' comment lines skipped).
//
// Non-finite points (NaN / Inf in any coordinate) are dropped and counted. Every failure returns
// false with a one-line message naming the file and the problem; `out` is then left empty.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <olsa/io/attributes.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::io {

struct LoadReport {
  std::string format;                ///< "pcd", "ply-ascii", "ply-binary_little_endian", "xyz", ...
  std::size_t points_read = 0;       ///< point records found in the file
  std::size_t nonfinite_skipped = 0; ///< of those, dropped because a coordinate was NaN or Inf
  std::size_t points_kept() const { return points_read - nonfinite_skipped; }
};

/// Loads the x, y, z of every point in double precision: .xyz/.txt and ASCII PLY values keep the
/// digits as written, binary PLY and PCD fields are widened exactly (PCL parses ASCII PCD values
/// as their declared type). Prefer this over loadCloud for georeferenced data.
bool loadPoints(const std::string& path, std::vector<Eigen::Vector3d>& out, LoadReport* report = nullptr,
                std::string* error = nullptr);

/// Same, and the points' normals when the file has them (PCD fields normal_x, normal_y,
/// normal_z; PLY vertex properties nx, ny, nz or normal_x, normal_y, normal_z): `normals` gets
/// one per kept point (a non-finite normal becomes zero), or stays empty without such fields.
bool loadPointsWithNormals(const std::string& path, std::vector<Eigen::Vector3d>& out, std::vector<Eigen::Vector3d>* normals,
                LoadReport* report = nullptr, std::string* error = nullptr);

/// Same as loadPoints, and every attribute the file has (a non-finite normal becomes zero).
bool loadPointsWithAttributes(const std::string& path, std::vector<Eigen::Vector3d>& out, Attributes* attributes,
                              LoadReport* report = nullptr, std::string* error = nullptr);

/// Same as loadPoints, into a PCL cloud (float32: UTM-sized coordinates lose precision).
bool loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& out, LoadReport* report = nullptr,
               std::string* error = nullptr);

/// The view direction of a .pcd file's sensor: its VIEWPOINT orientation applied to (0, 0, 1),
/// in world coordinates (a sensor looks along its +z). False with a one-line message if the file
/// is not a .pcd, its header cannot be read, or the orientation is not a valid quaternion.
bool readSensorViewDirection(const std::string& path, Eigen::Vector3d& view, std::string* error = nullptr);

/// Lower-case extension including the dot ("" if none), e.g. ".ply".
std::string extensionOf(const std::string& path);

}  // namespace olsa::io
