#pragma once
// Loading point clouds: .pcd (PCL), .ply (our own reader: ASCII and binary, any extra elements such
// as the `range_grid` of Stanford range scans), .las (LAS 1.0-1.4, las_reader.h; .laz is refused
// with the commands that decompress it), and text: .xyz / .txt / .csv / .pts, one point a line,
// fields separated by spaces, tabs, commas or semicolons, x y z the first three fields (further
// fields only as the header names them: see Attributes), CRLF accepted, '#' comment lines skipped. The first line that is not blank or a
// comment may be a header (every field not a number: "//X,Y,Z,R,G,B", "x y z class"); in .pts a
// line holding one whole number is a point count (Leica), and the counts must add up to the points.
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
  std::string format;                ///< "pcd", "ply-ascii", "ply-binary_little_endian", "xyz" (.xyz, .txt), "csv",
                                     ///< "pts", "las-1.4-format-6", ...
  std::size_t points_read = 0;       ///< point records found in the file
  std::size_t nonfinite_skipped = 0; ///< of those, dropped because a coordinate was NaN or Inf
  std::size_t class_skipped = 0;     ///< of the finite ones, dropped by LoadOptions::classes
  std::size_t points_kept() const { return points_read - nonfinite_skipped - class_skipped; }
};

struct LoadOptions {
  /// LAS classification codes to keep (e.g. 2 ground, 9 water); empty keeps every point. Given
  /// for a file without classes (any format but .las), loading fails; no point of these classes
  /// fails too (naming the classes the file has).
  std::vector<int> classes;
};

/// Loads the x, y, z of every point in double precision: text and ASCII PLY values keep the
/// digits as written, binary PLY and PCD fields are widened exactly (PCL parses ASCII PCD values
/// as their declared type), LAS coordinates are scaled and offset in double (readLas). Prefer this
/// over loadCloud for georeferenced data.
bool loadPoints(const std::string& path, std::vector<Eigen::Vector3d>& out, LoadReport* report = nullptr,
                std::string* error = nullptr);

/// Same, and the points' normals when the file has them (PCD fields normal_x, normal_y,
/// normal_z; PLY vertex properties nx, ny, nz or normal_x, normal_y, normal_z): `normals` gets
/// one per kept point (a non-finite normal becomes zero), or stays empty without such fields.
bool loadPointsWithNormals(const std::string& path, std::vector<Eigen::Vector3d>& out, std::vector<Eigen::Vector3d>* normals,
                LoadReport* report = nullptr, std::string* error = nullptr);

/// Same, with the points chosen by `options` (see LoadOptions).
bool loadPointsWithNormals(const std::string& path, std::vector<Eigen::Vector3d>& out, std::vector<Eigen::Vector3d>* normals,
                           const LoadOptions& options, LoadReport* report = nullptr, std::string* error = nullptr);

/// Same as loadPoints, and every attribute the file has (a non-finite normal becomes zero; LAS
/// gives intensities), with the points chosen by `options`.
bool loadPointsWithAttributes(const std::string& path, std::vector<Eigen::Vector3d>& out, Attributes* attributes,
                              const LoadOptions& options, LoadReport* report = nullptr, std::string* error = nullptr);
/// Same, every point.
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
