#pragma once
// A small LAS 1.0-1.4 writer for the tests: point records with known content, and headers that can
// be made wrong on purpose (header size, declared point count, compression bit, signature).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace olsa::io::testing {

struct LasRecord {
  std::int32_t x = 0, y = 0, z = 0;
  std::uint16_t intensity = 0;
  std::uint8_t return_number = 1, number_of_returns = 1, classification = 0;
  std::uint16_t rgb[3] = {0, 0, 0};  ///< written by the formats that have colour
};

/// Where red, green, blue sit in a record of `format` (0: none), as the specification lays out.
inline std::size_t lasWriterColorOffset(int format) {
  switch (format) {
    case 2: return 20;
    case 3: case 5: return 28;
    case 7: case 8: case 10: return 30;
    default: return 0;
  }
}

struct LasSpec {
  int minor = 2;                     ///< LAS 1.minor
  int format = 0;                    ///< point data record format id as written (bit 7: LAZ)
  std::uint16_t record_length = 0;   ///< 0: the format's minimum
  std::uint16_t header_size = 0;     ///< 0: the version's (227, 235, 375)
  double scale[3] = {0.01, 0.01, 0.01};
  double offset[3] = {0, 0, 0};
  std::uint32_t vlr_payload = 0;     ///< > 0: one VLR with this many payload bytes before the points
  bool legacy_count = true;          ///< false: the 32-bit count is 0 (LAS 1.4, formats 6-10)
  std::int64_t declared_points = -1; ///< -1: the records' count
  const char* signature = "LASF";
};

inline std::size_t lasRecordMinimum(int format) {
  static const std::size_t length[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  return length[format & 0x3F];
}

template <typename T>
void putLittleEndian(std::string& bytes, std::size_t at, T value) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // the tests run on little-endian machines (x86-64, arm64)
  if (bytes.size() < at + sizeof(T)) bytes.resize(at + sizeof(T), '\0');
  std::memcpy(&bytes[at], raw, sizeof(T));
}

/// The bytes of a LAS file holding `records` as `spec` says.
inline std::string lasBytes(const LasSpec& spec, const std::vector<LasRecord>& records) {
  const std::uint16_t header_size =
      spec.header_size ? spec.header_size : static_cast<std::uint16_t>(spec.minor <= 2 ? 227 : spec.minor == 3 ? 235 : 375);
  const std::size_t natural_header = spec.minor <= 2 ? 227 : spec.minor == 3 ? 235 : 375;
  const std::uint16_t length =
      spec.record_length ? spec.record_length : static_cast<std::uint16_t>(lasRecordMinimum(spec.format));
  const std::size_t vlr_bytes = spec.vlr_payload ? 54 + spec.vlr_payload : 0;
  const std::size_t header_bytes = std::max<std::size_t>(header_size, natural_header);
  const auto point_offset = static_cast<std::uint32_t>(header_bytes + vlr_bytes);
  const std::uint64_t declared = spec.declared_points < 0 ? records.size() : static_cast<std::uint64_t>(spec.declared_points);
  std::string b(point_offset, '\0');
  std::memcpy(&b[0], spec.signature, 4);
  b[24] = 1;
  b[25] = static_cast<char>(spec.minor);
  std::memcpy(&b[26], "olsa test", 9);
  putLittleEndian<std::uint16_t>(b, 94, header_size);
  putLittleEndian<std::uint32_t>(b, 96, point_offset);
  putLittleEndian<std::uint32_t>(b, 100, spec.vlr_payload ? 1 : 0);
  b[104] = static_cast<char>(spec.format);
  putLittleEndian<std::uint16_t>(b, 105, length);
  putLittleEndian<std::uint32_t>(b, 107, spec.legacy_count ? static_cast<std::uint32_t>(declared) : 0u);
  for (int k = 0; k < 3; ++k) {
    putLittleEndian<double>(b, 131 + 8 * k, spec.scale[k]);
    putLittleEndian<double>(b, 155 + 8 * k, spec.offset[k]);
  }
  if (spec.minor >= 4) putLittleEndian<std::uint64_t>(b, 247, declared);
  if (vlr_bytes) {
    std::memcpy(&b[header_bytes + 2], "olsa_test", 9);
    putLittleEndian<std::uint16_t>(b, header_bytes + 20, 7);
    putLittleEndian<std::uint16_t>(b, header_bytes + 22, static_cast<std::uint16_t>(spec.vlr_payload));
    for (std::size_t i = 0; i < spec.vlr_payload; ++i) b[header_bytes + 54 + i] = 'V';
  }
  const bool extended = (spec.format & 0x3F) >= 6;
  for (const LasRecord& r : records) {
    std::string record(length, '\xAB');  // extra bytes and unused fields: a pattern the reader must skip
    putLittleEndian(record, 0, r.x);
    putLittleEndian(record, 4, r.y);
    putLittleEndian(record, 8, r.z);
    putLittleEndian(record, 12, r.intensity);
    if (extended) {
      record[14] = static_cast<char>((r.return_number & 0x0F) | (r.number_of_returns << 4));
      record[15] = 0;
      record[16] = static_cast<char>(r.classification);
    } else {
      record[14] = static_cast<char>((r.return_number & 0x07) | ((r.number_of_returns & 0x07) << 3));
      record[15] = static_cast<char>((r.classification & 0x1F) | 0x20);  // the synthetic flag set: not part of the class
    }
    if (const std::size_t color = lasWriterColorOffset(spec.format & 0x3F))
      for (int k = 0; k < 3; ++k) putLittleEndian(record, color + 2 * static_cast<std::size_t>(k), r.rgb[k]);
    b += record;
  }
  return b;
}

/// A text cloud "x y z [class]" (any of space, tab, comma as separators; CRLF) as LAS: the same
/// points at scale 0.01 with the offset at the data's minimum, the fourth column (if any) as the
/// class. Every coordinate must be a multiple of 0.01 as written (at most two decimals: then the
/// LAS reader gives back the very doubles the text reader parses); false with `problem` otherwise.
inline bool lasFromText(const std::string& text, LasSpec spec, std::string& las, std::string& problem) {
  std::vector<double> values[3];
  std::vector<std::uint8_t> classes;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    for (char& c : line)
      if (c == '\t' || c == ',' || c == '\r') c = ' ';
    std::istringstream fields(line);
    std::string field;
    double v[4] = {0, 0, 0, 0};
    int k = 0;
    for (; k < 4 && fields >> field; ++k) {
      const auto r = std::from_chars(field.data(), field.data() + field.size(), v[k]);
      if (r.ec != std::errc() || r.ptr != field.data() + field.size()) break;
    }
    if (k == 0) continue;
    if (k < 3) return (problem = "line " + std::to_string(number) + ": not x y z", false);
    for (int a = 0; a < 3; ++a) {
      if (std::nearbyint(v[a] * 100) / 100.0 != v[a])
        return (problem = "line " + std::to_string(number) + ": " + std::to_string(v[a]) + " is not a multiple of 0.01", false);
      values[a].push_back(v[a]);
    }
    classes.push_back(static_cast<std::uint8_t>(k == 4 ? v[3] : 0));
  }
  if (classes.empty()) return (problem = "no points", false);
  std::int64_t origin[3];
  for (int a = 0; a < 3; ++a) {
    spec.scale[a] = 0.01;
    spec.offset[a] = *std::min_element(values[a].begin(), values[a].end());
    origin[a] = static_cast<std::int64_t>(std::nearbyint(spec.offset[a] * 100));
  }
  std::vector<LasRecord> records(classes.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    std::int32_t* xyz[3] = {&records[i].x, &records[i].y, &records[i].z};
    for (int a = 0; a < 3; ++a)
      *xyz[a] = static_cast<std::int32_t>(static_cast<std::int64_t>(std::nearbyint(values[a][i] * 100)) - origin[a]);
    records[i].classification = classes[i];
  }
  las = lasBytes(spec, records);
  return true;
}

}  // namespace olsa::io::testing
