#pragma once
// Reading ASPRS LAS 1.0-1.4 point clouds (uncompressed; LAZ is refused with the commands that
// decompress it).
//
// The public header is checked (signature "LASF", version 1.0-1.4, header size at least the
// version's, point data after the header, point data record format 0-10 with a record length at
// least the format's, the 1.4 64-bit point count agreeing with the legacy one where both are set,
// the points inside the file); variable-length records (VLRs, EVLRs) and extra bytes are skipped.
// Coordinates are X * scale + offset in double. Where the scale is 10^-k (k = 0..9) and the offset
// a whole multiple of it (the usual 0.01 / 0.001 with an offset in those units), the coordinate is
// computed as (X + offset / scale) / 10^k: the double nearest the decimal the file stands for, the
// value a text file with k decimals gives, so UTM coordinates keep their centimetres exactly.

#include <Eigen/Core>

#include <cstddef>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::io {

/// What the public header of a LAS file says (the fields olsa uses).
struct LasHeader {
  int version_major = 0, version_minor = 0;
  std::uint16_t header_size = 0;
  std::uint32_t point_offset = 0;    ///< byte offset of the first point record
  int point_format = 0;              ///< 0-10
  std::uint16_t record_length = 0;   ///< bytes per point record (>= the format's minimum)
  std::uint64_t point_count = 0;     ///< the 1.4 64-bit count where set, else the legacy 32-bit one
  double scale[3] = {1, 1, 1};
  double offset[3] = {0, 0, 0};
};

/// The points of a LAS file and the attributes olsa uses, one entry per point record.
struct LasCloud {
  LasHeader header;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::uint8_t> classification;  ///< formats 0-5: bits 0-4 (0-31); formats 6-10: the whole byte
  std::vector<std::uint8_t> return_number;   ///< 1-5 (formats 0-5) or 1-15 (formats 6-10); 0 if unset
  std::vector<std::uint8_t> number_of_returns;
  std::vector<std::uint16_t> intensity;
  /// Formats 2, 3, 5, 7, 8 and 10: red, green, blue as stored (16-bit by the specification; some
  /// writers store 8-bit values); empty for the other formats.
  std::vector<std::array<std::uint16_t, 3>> rgb;
};

/// The byte offset of red, green, blue in a record of point format `format`, or 0 if it has none.
std::size_t lasColorOffset(int format);

/// The smallest record length of point data record format `format` (0-10), 0 for other formats.
std::size_t lasMinimumRecordLength(int format);

/// Parses and checks the public header from the file's first `size` bytes (at least the header
/// size, or all of a shorter file) of a file of `file_size` bytes. False with `problem` set
/// (LAZ: the commands to decompress it).
bool parseLasHeader(const unsigned char* bytes, std::size_t size, std::uint64_t file_size, LasHeader& header,
                    std::string& problem);

/// Reads the whole file. False with "<path>: <problem>" in *error and `cloud` emptied.
bool readLas(const std::string& path, LasCloud& cloud, std::string* error = nullptr);

}  // namespace olsa::io
