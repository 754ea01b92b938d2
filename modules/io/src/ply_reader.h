#pragma once
// Private: a strict PLY reader (ASCII, binary little- and big-endian) for vertex positions and,
// optionally, faces. Unknown elements and properties (e.g. the `range_grid` element and
// `obj_info` lines of Stanford range scans) are parsed and skipped, so truncation anywhere in the
// file is detected.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::io::detail {

struct PlyData {
  std::string format;                  ///< "ascii", "binary_little_endian" or "binary_big_endian"
  bool float64 = false;                ///< x, y or z is stored as double
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3d> normals;  ///< per vertex when it has scalar nx, ny, nz (or normal_x, ...), else empty
  /// Per vertex when it has red, green, blue (or diffuse_red, ...): 8-bit values, 16-bit ones
  /// scaled down, floating-point ones in [0, 1] scaled up; else empty.
  std::vector<std::array<std::uint8_t, 3>> colors;
  std::vector<float> intensities;  ///< per vertex when it has `intensity` (or scalar_intensity), else empty
  std::vector<std::vector<std::int32_t>> faces;  ///< only filled when faces are requested
};

/// Reads `path`. With `want_faces`, face indices are read and checked against the vertex count.
bool readPly(const std::string& path, bool want_faces, PlyData& out, std::string* error);

}  // namespace olsa::io::detail
