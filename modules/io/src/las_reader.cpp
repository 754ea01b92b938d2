#include <olsa/io/las_reader.h>

#include "file_util.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace olsa::io {
namespace {

// Little-endian fields of the public header and the point records.
std::uint64_t littleEndian(const unsigned char* p, int bytes) {
  std::uint64_t bits = 0;
  for (int i = 0; i < bytes; ++i) bits |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return bits;
}
std::uint16_t u16(const unsigned char* p) { return static_cast<std::uint16_t>(littleEndian(p, 2)); }
std::uint32_t u32(const unsigned char* p) { return static_cast<std::uint32_t>(littleEndian(p, 4)); }
std::uint64_t u64(const unsigned char* p) { return littleEndian(p, 8); }
std::int32_t i32(const unsigned char* p) {
  const std::uint32_t bits = u32(p);
  std::int32_t value;
  std::memcpy(&value, &bits, 4);
  return value;
}
double f64(const unsigned char* p) {
  const std::uint64_t bits = u64(p);
  double value;
  std::memcpy(&value, &bits, 8);
  return value;
}

// Header offsets (LAS 1.4 specification, table 3; 1.0-1.3 are its prefixes).
constexpr std::size_t kVersionMajor = 24, kVersionMinor = 25, kHeaderSize = 94, kPointOffset = 96, kFormat = 104,
                      kRecordLength = 105, kLegacyCount = 107, kScale = 131, kOffset = 155, kCount14 = 247;

// The smallest header of each minor version: 1.0-1.2 227 bytes, 1.3 235, 1.4 375.
std::size_t minimumHeaderSize(int minor) { return minor <= 2 ? 227 : minor == 3 ? 235 : 375; }

// X * scale + offset, or, for a decimal scale with an offset in its units, the exact decimal rounded once.
struct AxisDecoder {
  double scale = 1, offset = 0;
  bool decimal = false;
  double divisor = 1;          // 10^k
  std::int64_t offset_units = 0;  // offset / scale

  AxisDecoder(double s, double o) : scale(s), offset(o) {
    double p = 1;
    for (int k = 0; k <= 9; ++k, p *= 10) {
      if (s != 1.0 / p) continue;
      const double units = std::nearbyint(o * p);
      if (!(std::fabs(units) < 4e15) || units / p != o) return;  // keeps X + units exact in a double
      decimal = true;
      divisor = p;
      offset_units = static_cast<std::int64_t>(units);
      return;
    }
  }
  double operator()(std::int32_t x) const {
    if (decimal) return static_cast<double>(offset_units + x) / divisor;
    return static_cast<double>(x) * scale + offset;
  }
};

bool checkFormat(const unsigned char* bytes, LasHeader& h, std::string& problem) {
  const int id = bytes[kFormat];
  if (id & 0xC0) {
    problem = "LAZ-compressed points (point format id " + std::to_string(id) +
              "): decompress first, e.g. 'laszip -i in.laz -o out.las' or 'pdal translate in.laz out.las'";
    return false;
  }
  h.point_format = id;
  h.record_length = u16(bytes + kRecordLength);
  const std::size_t minimum = lasMinimumRecordLength(id);
  if (minimum == 0) {
    problem = "unsupported point data record format " + std::to_string(id) + " (LAS has formats 0-10)";
    return false;
  }
  if (h.record_length < minimum) {
    problem = "point data record length " + std::to_string(h.record_length) + " is shorter than format " +
              std::to_string(id) + "'s " + std::to_string(minimum) + " bytes";
    return false;
  }
  return true;
}

// The legacy 32-bit count, or from 1.4 on the 64-bit one (the legacy count is 0 for formats 6-10
// and for more than 2^32 - 1 points); both set and different is an error.
bool readPointCount(const unsigned char* bytes, LasHeader& h, std::string& problem) {
  const std::uint64_t legacy = u32(bytes + kLegacyCount);
  h.point_count = legacy;
  if (h.version_minor < 4) return true;
  const std::uint64_t extended = u64(bytes + kCount14);
  if (extended != 0 && legacy != 0 && extended != legacy) {
    problem = "the header's point counts disagree (legacy " + std::to_string(legacy) + ", 64-bit " +
              std::to_string(extended) + ")";
    return false;
  }
  if (extended != 0) h.point_count = extended;
  return true;
}

bool checkScaleAndOffset(const unsigned char* bytes, LasHeader& h, std::string& problem) {
  for (int k = 0; k < 3; ++k) {
    h.scale[k] = f64(bytes + kScale + 8 * k);
    h.offset[k] = f64(bytes + kOffset + 8 * k);
    if (!std::isfinite(h.scale[k]) || h.scale[k] == 0.0 || !std::isfinite(h.offset[k])) {
      problem = std::string("the ") + static_cast<char>('x' + k) + " scale or offset is zero or not finite";
      return false;
    }
  }
  return true;
}

// Record count times length fits between the point offset and the end of the file.
bool checkPointsInFile(const LasHeader& h, std::uint64_t file_size, std::string& problem) {
  const std::uint64_t available = file_size > h.point_offset ? file_size - h.point_offset : 0;
  if (h.point_count == 0) {
    problem = "the header declares no points";
    return false;
  }
  if (h.point_count > available / h.record_length) {
    problem = "truncated: the header declares " + std::to_string(h.point_count) + " points of " +
              std::to_string(h.record_length) + " bytes, the file holds " +
              std::to_string(available / h.record_length) + " after the point offset " + std::to_string(h.point_offset);
    return false;
  }
  return true;
}

void decodeRecords(const unsigned char* records, std::size_t n, const LasHeader& h, const AxisDecoder (&axes)[3],
                   LasCloud& out) {
  const bool extended = h.point_format >= 6;
  const std::size_t color = lasColorOffset(h.point_format);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char* r = records + i * h.record_length;
    out.points.emplace_back(axes[0](i32(r)), axes[1](i32(r + 4)),
                            axes[2](i32(r + 8)));
    out.intensity.push_back(u16(r + 12));
    if (extended) {  // return byte: return 0-3, count 4-7; classification a byte of its own
      out.return_number.push_back(r[14] & 0x0F);
      out.number_of_returns.push_back(static_cast<std::uint8_t>(r[14] >> 4));
      out.classification.push_back(r[16]);
    } else {  // return 0-2, count 3-5; classification bits 0-4 (5-7 are flags)
      out.return_number.push_back(r[14] & 0x07);
      out.number_of_returns.push_back(static_cast<std::uint8_t>((r[14] >> 3) & 0x07));
      out.classification.push_back(r[15] & 0x1F);
    }
    if (color) out.rgb.push_back({u16(r + color), u16(r + color + 2), u16(r + color + 4)});
  }
}

}  // namespace

std::size_t lasColorOffset(int format) {
  switch (format) {
    case 2: return 20;
    case 3: case 5: return 28;
    case 7: case 8: case 10: return 30;
    default: return 0;
  }
}

std::size_t lasMinimumRecordLength(int format) {
  static constexpr std::size_t kLength[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  return format >= 0 && format <= 10 ? kLength[format] : 0;
}

bool parseLasHeader(const unsigned char* bytes, std::size_t size, std::uint64_t file_size, LasHeader& h,
                    std::string& problem) {
  h = LasHeader{};
  if (size < 4 || std::memcmp(bytes, "LASF", 4) != 0) {
    problem = "not a LAS file (no 'LASF' signature)";
    return false;
  }
  if (size < 227) {
    problem = "truncated: " + std::to_string(size) + " bytes, shorter than a LAS public header (227)";
    return false;
  }
  h.version_major = bytes[kVersionMajor];
  h.version_minor = bytes[kVersionMinor];
  if (h.version_major != 1 || h.version_minor > 4) {
    problem = "unsupported LAS version " + std::to_string(h.version_major) + "." + std::to_string(h.version_minor) +
              " (expected 1.0-1.4)";
    return false;
  }
  h.header_size = u16(bytes + kHeaderSize);
  const std::size_t minimum = minimumHeaderSize(h.version_minor);
  if (h.header_size < minimum) {
    problem = "header size " + std::to_string(h.header_size) + " is wrong for LAS 1." +
              std::to_string(h.version_minor) + " (at least " + std::to_string(minimum) + ")";
    return false;
  }
  if (size < h.header_size) {
    problem = "truncated: " + std::to_string(size) + " bytes, the header size is " + std::to_string(h.header_size);
    return false;
  }
  h.point_offset = u32(bytes + kPointOffset);
  if (h.point_offset < h.header_size) {
    problem = "offset to point data " + std::to_string(h.point_offset) + " lies inside the " +
              std::to_string(h.header_size) + "-byte header";
    return false;
  }
  return checkFormat(bytes, h, problem) && readPointCount(bytes, h, problem) && checkScaleAndOffset(bytes, h, problem) &&
         checkPointsInFile(h, file_size, problem);
}

bool readLas(const std::string& path, LasCloud& cloud, std::string* error) {
  cloud = LasCloud{};
  auto fail = [&](const std::string& message) {
    cloud = LasCloud{};
    return detail::fail(error, path, message);
  };
  if (!detail::checkReadable(path, error)) return false;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return fail(std::strerror(errno));
  const auto file_size = static_cast<std::uint64_t>(st.st_size);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return fail(std::string("cannot open: ") + std::strerror(errno));
  // The header (at most 65,535 bytes), then the point records in blocks.
  std::vector<unsigned char> buffer(65535);
  const std::size_t head = std::fread(buffer.data(), 1, buffer.size(), file.get());
  std::string problem;
  if (!parseLasHeader(buffer.data(), head, file_size, cloud.header, problem)) return fail(problem);
  const LasHeader& h = cloud.header;
  const AxisDecoder axes[3] = {{h.scale[0], h.offset[0]}, {h.scale[1], h.offset[1]}, {h.scale[2], h.offset[2]}};
  if (std::fseek(file.get(), static_cast<long>(h.point_offset), SEEK_SET) != 0)
    return fail(std::string("cannot seek to the points: ") + std::strerror(errno));
  const auto count = static_cast<std::size_t>(h.point_count);
  cloud.points.reserve(count);
  for (auto* v : {&cloud.classification, &cloud.return_number, &cloud.number_of_returns}) v->reserve(count);
  cloud.intensity.reserve(count);
  const std::size_t block = std::min(count, std::max<std::size_t>(1, (1u << 20) / h.record_length));  // about 1 MiB
  buffer.resize(block * h.record_length);
  for (std::size_t done = 0; done < count;) {
    const std::size_t n = std::min(block, count - done);
    if (std::fread(buffer.data(), h.record_length, n, file.get()) != n)
      return fail("truncated: the point records end after " + std::to_string(done) + " points");
    decodeRecords(buffer.data(), n, h, axes, cloud);
    done += n;
  }
  return true;
}

}  // namespace olsa::io
