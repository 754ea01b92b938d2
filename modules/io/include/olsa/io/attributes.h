#pragma once
// What a point of a cloud file, or a vertex of a mesh file, holds besides its position.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace olsa::io {

/// Each vector is empty or has one entry per point (vertex).
struct Attributes {
  /// Normals: PCD normal_x/y/z, PLY nx, ny, nz (or normal_x, ...); zero where not finite.
  std::vector<Eigen::Vector3d> normals;
  /// 8-bit colours: PCD rgb / rgba, PLY red, green, blue (or diffuse_red, ...), text columns a
  /// header names r g b (or red green blue; Leica .pts: x y z i r g b), LAS formats 2, 3,
  /// 5, 7, 8 and 10 (16-bit values scaled down unless none exceeds 255).
  std::vector<std::array<std::uint8_t, 3>> colors;
  /// PCD intensity, PLY intensity or scalar_intensity, a text column named intensity (or i,
  /// scalar_intensity), LAS intensity (unless zero for every point: not recorded).
  std::vector<float> intensities;
  bool empty() const { return normals.empty() && colors.empty() && intensities.empty(); }
};

/// PCL's packed colour (the rgb / rgba field): 0x00RRGGBB in four bytes, alpha (if any) above.
inline std::uint32_t packRgb(const std::array<std::uint8_t, 3>& c) {
  return (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
}
inline std::array<std::uint8_t, 3> unpackRgb(std::uint32_t packed) {
  return {static_cast<std::uint8_t>((packed >> 16) & 0xff), static_cast<std::uint8_t>((packed >> 8) & 0xff),
          static_cast<std::uint8_t>(packed & 0xff)};
}

}  // namespace olsa::io
