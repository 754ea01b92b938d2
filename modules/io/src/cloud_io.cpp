#include <olsa/io/cloud_io.h>

#include "file_util.h"
#include "ply_reader.h"

#include <olsa/io/las_reader.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <string_view>

namespace olsa::io {
namespace {

using detail::fail;

/// Drops the non-finite points (and their attributes), counting them.
void dropNonFinite(std::vector<Eigen::Vector3d>& points, LoadReport& report, Attributes& attributes) {
  report.points_read = points.size() + report.class_skipped;
  const std::size_t n = points.size();
  if (attributes.normals.size() != n) attributes.normals.clear();
  if (attributes.colors.size() != n) attributes.colors.clear();
  if (attributes.intensities.size() != n) attributes.intensities.clear();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!points[i].allFinite()) continue;
    points[kept] = points[i];
    if (!attributes.normals.empty()) attributes.normals[kept] = attributes.normals[i];
    if (!attributes.colors.empty()) attributes.colors[kept] = attributes.colors[i];
    if (!attributes.intensities.empty()) attributes.intensities[kept] = attributes.intensities[i];
    ++kept;
  }
  report.nonfinite_skipped = n - kept;
  points.resize(kept);
  if (!attributes.normals.empty()) attributes.normals.resize(kept);
  if (!attributes.colors.empty()) attributes.colors.resize(kept);
  if (!attributes.intensities.empty()) attributes.intensities.resize(kept);
  for (auto& normal : attributes.normals)
    if (!normal.allFinite()) normal.setZero();  // a point without a usable normal
  for (auto& intensity : attributes.intensities)
    if (!std::isfinite(intensity)) intensity = 0.0f;
}

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';'; }

// The next field of `line` from position i (false at the end of the line).
bool nextField(std::string_view line, std::size_t& i, std::string_view& field) {
  while (i < line.size() && isSeparator(line[i])) ++i;
  const std::size_t start = i;
  while (i < line.size() && !isSeparator(line[i])) ++i;
  field = line.substr(start, i - start);
  return i > start;
}

// A header line: no field is a number ("//X,Y,Z,R,G,B", "x y z class").
bool isHeaderLine(std::string_view line) {
  std::size_t i = 0;
  std::string_view field;
  double value = 0;
  while (nextField(line, i, field))
    if (detail::parseDouble(field, value)) return false;
  return true;
}

// A .pts point-count line: one field, a whole number.
bool isCountLine(std::string_view line, std::uint64_t& count) {
  std::size_t i = 0;
  std::string_view field, more;
  if (!nextField(line, i, field) || nextField(line, i, more)) return false;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), count);
  return result.ec == std::errc() && result.ptr == field.data() + field.size();
}

// What the text reader saw besides points: the header line (and the attribute columns it names),
// the .pts counts.
struct TextExtras {
  std::size_t header_line = 0;  // 0: none
  std::string header;
  bool counted = false;
  std::uint64_t declared = 0;
  int rgb[3] = {-1, -1, -1};  // the columns the header names red, green, blue (-1: none)
  int intensity = -1;         // and intensity
  int last_column = -1;       // the largest of them
};

// A header field's name: lower case, without the leading "//" of CloudCompare and quotes.
std::string columnName(std::string_view field) {
  std::string name;
  for (const char c : field)
    if (c != '/' && c != '"' && c != '\'') name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

// The attribute columns a header line names: r/red, g/green, b/blue (all three), intensity
// (i, intensity, scalar_intensity).
void readHeaderColumns(std::string_view line, TextExtras& extras) {
  std::size_t i = 0;
  std::string_view field;
  int rgb[3] = {-1, -1, -1};
  for (int column = 0; column < 256 && nextField(line, i, field); ++column) {
    const std::string name = columnName(field);
    if (name == "r" || name == "red") rgb[0] = column;
    if (name == "g" || name == "green") rgb[1] = column;
    if (name == "b" || name == "blue") rgb[2] = column;
    if (name == "i" || name == "intensity" || name == "scalar_intensity") extras.intensity = column;
  }
  if (rgb[0] >= 3 && rgb[1] >= 3 && rgb[2] >= 3) std::copy(rgb, rgb + 3, extras.rgb);
  if (extras.intensity < 3) extras.intensity = -1;
  extras.last_column = std::max({extras.rgb[0], extras.rgb[1], extras.rgb[2], extras.intensity});
}

// Leica .pts without a header: "x y z intensity r g b", "x y z intensity" or "x y z r g b", by
// the first point line's field count.
void ptsColumns(std::string_view line, TextExtras& extras) {
  std::size_t i = 0;
  std::string_view field;
  int fields = 0;
  while (nextField(line, i, field)) ++fields;
  if (fields == 7 || fields == 4) extras.intensity = 3;
  const int first_color = fields == 7 ? 4 : (fields == 6 ? 3 : -1);
  if (first_color >= 0)
    for (int k = 0; k < 3; ++k) extras.rgb[k] = first_color + k;
  extras.last_column = std::max({extras.rgb[0], extras.rgb[1], extras.rgb[2], extras.intensity});
}

// The attribute columns of a point line (after its x y z): false with the line named if one is
// missing or not a number.
bool readTextAttributes(std::string_view line, std::size_t number, const TextExtras& extras, Attributes& attributes,
                        const std::string& path, std::string* error) {
  double values[256];
  std::size_t i = 0;
  std::string_view field;
  int column = 0;
  for (; column <= extras.last_column && column < 256 && nextField(line, i, field); ++column)
    if (column >= 3 && !detail::parseDouble(field, values[column]))
      return fail(error, path, "line " + std::to_string(number) + ": column " + std::to_string(column + 1) +
                                   " (named in the header) is not a number: '" + detail::excerpt(field) + "'");
  if (column <= extras.last_column)
    return fail(error, path, "line " + std::to_string(number) + ": the header names " +
                                 std::to_string(extras.last_column + 1) + " columns, the line has " + std::to_string(column));
  if (extras.rgb[0] >= 0) {
    std::array<std::uint8_t, 3> color{};
    for (int k = 0; k < 3; ++k) {
      const double v = std::round(values[extras.rgb[k]]);
      color[k] = v >= 0.0 ? static_cast<std::uint8_t>(std::min(v, 255.0)) : 0;  // NaN and negatives: 0
    }
    attributes.colors.push_back(color);
  }
  if (extras.intensity >= 0) attributes.intensities.push_back(static_cast<float>(values[extras.intensity]));
  return true;
}

// One line that is neither blank nor a comment: a point, or (before any point) the header line,
// or in .pts a count line. False with the line named otherwise.
bool readTextLine(std::string_view line, std::size_t number, bool pts, std::vector<Eigen::Vector3d>& out,
                  Attributes& attributes, TextExtras& extras, const std::string& path, std::string* error) {
  double xyz[3];
  std::size_t i = 0;
  std::string_view field;
  int k = 0;
  while (k < 3 && nextField(line, i, field) && detail::parseDouble(field, xyz[k])) ++k;
  if (k == 3) {
    if (pts && out.empty() && extras.header_line == 0) ptsColumns(line, extras);
    out.emplace_back(xyz[0], xyz[1], xyz[2]);
    return extras.last_column < 0 || readTextAttributes(line, number, extras, attributes, path, error);
  }
  std::uint64_t count = 0;
  if (pts && isCountLine(line, count)) {
    extras.counted = true;
    extras.declared += count;
    return true;
  }
  if (out.empty() && extras.header_line == 0 && isHeaderLine(line)) {
    extras.header_line = number;
    extras.header = detail::excerpt(line);
    readHeaderColumns(line, extras);
    return true;
  }
  return fail(error, path, "line " + std::to_string(number) + ": expected 'x y z', got '" + detail::excerpt(line) + "'");
}

bool loadText(const std::string& path, bool pts, std::vector<Eigen::Vector3d>& out, Attributes& attributes,
              std::string* error) {
  std::string data;
  if (!detail::readWholeFile(path, data, error)) return false;
  const std::string_view text(data);
  TextExtras extras;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end;
    std::string_view line = text.substr(pos, stop - pos);
    pos = end == std::string_view::npos ? text.size() : end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t i = 0;
    while (i < line.size() && isSeparator(line[i])) ++i;
    if (i == line.size() || line[i] == '#') continue;  // blank or comment
    if (!readTextLine(line, line_number, pts, out, attributes, extras, path, error)) return false;
  }
  if (out.empty() && extras.header_line != 0)
    return fail(error, path, "no points (only the header line " + std::to_string(extras.header_line) + " '" +
                                 extras.header + "' and blank or comment lines)");
  if (out.empty()) return fail(error, path, "no points (only blank or comment lines)");
  if (extras.counted && extras.declared != out.size())
    return fail(error, path, "the point count lines declare " + std::to_string(extras.declared) +
                                 " points, the file holds " + std::to_string(out.size()));
  return true;
}

double readField(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: {
      std::int8_t x;
      std::memcpy(&x, p, 1);
      return x;
    }
    case pcl::PCLPointField::UINT8: return *p;
    case pcl::PCLPointField::INT16: {
      std::int16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    case pcl::PCLPointField::UINT16: {
      std::uint16_t x;
      std::memcpy(&x, p, 2);
      return x;
    }
    case pcl::PCLPointField::INT32: {
      std::int32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
    case pcl::PCLPointField::UINT32: {
      std::uint32_t x;
      std::memcpy(&x, p, 4);
      return x;
    }
    case pcl::PCLPointField::FLOAT32: {
      float x;
      std::memcpy(&x, p, 4);
      return static_cast<double>(x);
    }
    case pcl::PCLPointField::FLOAT64: {
      double x;
      std::memcpy(&x, p, 8);
      return x;
    }
    default: return std::nan("");
  }
}

std::size_t fieldSize(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8: return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16: return 2;
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32: return 4;
    case pcl::PCLPointField::FLOAT64: return 8;
    default: return 0;
  }
}

// What the PCD header declares, and where its data starts.
struct PcdHeader {
  std::vector<std::string> fields;
  std::vector<double> sizes, counts;
  std::size_t types = 0;
  double width = -1, height = 1, points = -1;
  std::string format;
  std::size_t line_number = 0;  // of the DATA line
  std::size_t data_start = 0;   // byte offset of the data
};

// Plain decimal digits only: PCL reads these with `>> int`, which stops at '.', 'e' or '+' and
// would then disagree with us about the layout.
bool pcdNumbers(const std::vector<std::string_view>& words, std::vector<double>& out) {
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (words[i].find_first_not_of("0123456789") != std::string_view::npos) return false;
    double value = 0;
    if (!detail::parseDouble(words[i], value)) return false;
    out.push_back(value);
  }
  return true;
}

// One header line's keyword and values into h (the keyword's order is checked by the caller);
// false with `problem` set if malformed.
bool readPcdHeaderLine(const std::vector<std::string_view>& words, PcdHeader& h, std::string& problem) {
  const std::string_view key = words[0];
  std::vector<double> values;
  auto bad = [&problem](const std::string& message) {
    problem = message;
    return false;
  };
  if (key == "VERSION" || key == "VIEWPOINT") {
    return true;
  } else if (key == "FIELDS" || key == "COLUMNS") {
    for (std::size_t i = 1; i < words.size(); ++i) h.fields.emplace_back(words[i]);
  } else if (key == "SIZE") {
    if (!pcdNumbers(words, h.sizes)) return bad("malformed SIZE");
    for (const double size : h.sizes) {
      if (size != 1 && size != 2 && size != 4 && size != 8) return bad("SIZE values must be 1, 2, 4 or 8");
    }
  } else if (key == "TYPE") {
    for (std::size_t i = 1; i < words.size(); ++i) {
      if (words[i] != "F" && words[i] != "I" && words[i] != "U") return bad("malformed TYPE");
    }
    h.types = words.size() - 1;
  } else if (key == "COUNT") {
    if (!pcdNumbers(words, h.counts)) return bad("malformed COUNT");
    for (const double count : h.counts) {
      if (count > 1e6) return bad("COUNT value too large");  // PCL's point size is 32-bit
    }
  } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
    if (words.size() != 2 || !pcdNumbers(words, values)) return bad("malformed " + std::string(key));
    if (values[0] > 4294967295.0) return bad(std::string(key) + " does not fit in 32 bits");  // PCL's uint32
    (key == "WIDTH" ? h.width : key == "HEIGHT" ? h.height : h.points) = values[0];
  } else if (key == "DATA") {
    if (words.size() != 2 || (words[1] != "ascii" && words[1] != "binary" && words[1] != "binary_compressed")) {
      return bad("unknown DATA format");
    }
    h.format = std::string(words[1]);
  } else {
    return bad("unknown keyword '" + detail::excerpt(key) + "' (not a PCD file?)");
  }
  return true;
}

// The header lines up to DATA, each keyword at most once and in the order of the PCD
// specification. PCL sizes the data at POINTS with the point size known so far: "POINTS" before
// "SIZE 8 8 8" made PCL 1.13's ASCII reader write past its buffer (found with fuzz_cloud_load +
// valgrind).
bool readPcdHeaderLines(const std::string& data, const std::string& path, PcdHeader& h, std::string* error) {
  static constexpr std::string_view kOrder[] = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT",
                                                "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  auto bad = [&](const std::string& message) {
    return fail(error, path, "PCD header line " + std::to_string(h.line_number) + ": " + message);
  };
  std::size_t pos = 0;
  int last_rank = -1;
  while (h.format.empty()) {
    if (pos >= data.size()) return fail(error, path, "not a PCD file (no DATA line in the header)");
    const std::size_t end = data.find('\n', pos);
    const std::size_t stop = end == std::string::npos ? data.size() : end;
    const std::string_view line = std::string_view(data).substr(pos, stop - pos);
    pos = end == std::string::npos ? data.size() : end + 1;
    ++h.line_number;
    std::vector<std::string_view> words;
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > start) words.push_back(line.substr(start, i - start));
    }
    // PCL 1.13's header parser crashes (null dereference) on a line of only blanks (e.g. " " or
    // "\r"): found by fuzz_cloud_load.
    if (words.empty() && !line.empty()) return bad("blank line with spaces (PCL cannot read it)");
    if (words.empty() || words[0].front() == '#') continue;
    const std::string_view key = words[0];
    for (int rank = 0; rank < static_cast<int>(std::size(kOrder)); ++rank) {
      if (key != kOrder[rank] && !(rank == 1 && key == "COLUMNS")) continue;
      if (rank <= last_rank) {
        return bad(std::string(key) + " repeated or out of order (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, "
                                      "HEIGHT, VIEWPOINT, POINTS, DATA)");
      }
      last_rank = rank;
    }
    std::string problem;
    if (!readPcdHeaderLine(words, h, problem)) return bad(problem);
  }
  h.data_start = pos;
  return true;
}

// Consistent field counts, x/y/z present, WIDTH * HEIGHT = POINTS > 0.
bool checkPcdLayout(PcdHeader& h, const std::string& path, std::string* error) {
  if (h.fields.empty()) return fail(error, path, "PCD header has no FIELDS");
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1.0);
  if (h.sizes.size() != h.fields.size() || h.types != h.fields.size() || h.counts.size() != h.fields.size()) {
    return fail(error, path, "PCD header: FIELDS, SIZE, TYPE and COUNT differ in length");
  }
  for (const char* axis : {"x", "y", "z"}) {
    if (std::find(h.fields.begin(), h.fields.end(), axis) == h.fields.end()) {
      return fail(error, path, "PCD file has no x, y and z fields");
    }
  }
  if (h.width < 0) return fail(error, path, "PCD header has no WIDTH");
  if (h.points < 0) h.points = h.width * h.height;
  if (h.points != h.width * h.height) return fail(error, path, "PCD header: POINTS differs from WIDTH * HEIGHT");
  if (h.points == 0) return fail(error, path, "PCD file has no points");
  return true;
}

// PCL 1.13 keeps parsing header lines after DATA (skipping empty lines) until one is not a
// keyword, and matches keywords by prefix: data starting like a header line ("COLUMNS...",
// "SIZE...", "#...") is read as one and corrupts its layout (out-of-bounds reads, found by
// fuzz_cloud_load), a line of blanks crashes it.
bool checkPcdDataStart(const std::string& data, std::size_t pos, const std::string& path, std::string* error) {
  for (std::size_t i = pos; i < data.size();) {
    const std::size_t end = data.find('\n', i);
    const std::size_t stop = end == std::string::npos ? data.size() : end;
    std::size_t j = i;
    while (j < stop && std::isspace(static_cast<unsigned char>(data[j]))) ++j;
    if (stop == i) {  // empty: PCL skips it
      i = end == std::string::npos ? data.size() : end + 1;
      continue;
    }
    if (j == stop) return fail(error, path, "PCD data starts with a line of blanks (PCL cannot read it)");
    const std::string_view first = std::string_view(data).substr(j, stop - j);
    for (const std::string_view keyword : {"#", "VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH",
                                           "HEIGHT", "VIEWPOINT", "POINTS", "DATA"}) {
      if (first.substr(0, keyword.size()) == keyword) {
        return fail(error, path, "PCD data starts with '" + detail::excerpt(first, 12) +
                                     "', which PCL would read as a header line");
      }
    }
    break;
  }
  return true;
}

// Binary data at least as long as the header requires; compressed sizes describing exactly the
// header's points.
bool checkPcdBinaryBody(const std::string& data, const PcdHeader& h, const std::string& path, std::string* error) {
  const std::size_t pos = h.data_start;
  const std::size_t body = data.size() - pos;
  double point_size = 0;
  for (std::size_t i = 0; i < h.sizes.size(); ++i) point_size += h.sizes[i] * h.counts[i];
  if (h.format == "binary") {
    if (static_cast<double>(body) < point_size * h.points) {
      char needed[32];  // may exceed 64 bits: printed from the double
      std::snprintf(needed, sizeof needed, "%.0f", point_size * h.points);
      return fail(error, path, "truncated: binary data has " + std::to_string(body) + " bytes, the header needs " + needed);
    }
    return true;
  }
  std::uint32_t compressed = 0, uncompressed = 0;
  if (body < 8) return fail(error, path, "truncated: no compressed data");
  std::memcpy(&compressed, data.data() + pos, 4);
  std::memcpy(&uncompressed, data.data() + pos + 4, 4);
  if (body - 8 < compressed) return fail(error, path, "truncated: compressed data is shorter than its header says");
  // PCL copies from the decompressed buffer without checking either size (a zero size makes it
  // copy from a null pointer): the sizes must describe exactly the header's points.
  if (h.points > 0 && (compressed == 0 || static_cast<double>(uncompressed) != point_size * h.points)) {
    return fail(error, path, "corrupt binary_compressed data: sizes " + std::to_string(compressed) + " -> " +
                                 std::to_string(uncompressed) + " bytes do not match the header's points");
  }
  return true;
}

// ASCII: PCL skips (with a warning) a line whose value count is wrong and pads a short file with
// zero points, so both are errors here: the first `points` non-blank lines must each hold exactly
// the values the header declares (split as PCL does, on spaces, tabs and CR).
bool checkPcdAsciiBody(const std::string& data, const PcdHeader& h, const std::string& path, std::string* error) {
  double per_line = 0;
  for (const double c : h.counts) per_line += c;
  std::size_t lines = 0;
  std::size_t line = h.line_number;
  for (std::size_t i = h.data_start; i < data.size() && static_cast<double>(lines) < h.points;) {
    const std::size_t end = data.find('\n', i);
    const std::size_t stop = end == std::string::npos ? data.size() : end;
    ++line;
    std::size_t values = 0;
    for (std::size_t j = i; j < stop;) {
      while (j < stop && std::isspace(static_cast<unsigned char>(data[j]))) ++j;
      if (j == stop) break;
      ++values;
      while (j < stop && !std::isspace(static_cast<unsigned char>(data[j]))) ++j;
    }
    i = end == std::string::npos ? data.size() : end + 1;
    if (values == 0) continue;
    if (static_cast<double>(values) != per_line) {
      return fail(error, path, "line " + std::to_string(line) + ": " + std::to_string(values) +
                                   " values, the PCD header declares " +
                                   std::to_string(static_cast<std::uint64_t>(per_line)) + " per point");
    }
    ++lines;
  }
  if (static_cast<double>(lines) < h.points) {
    return fail(error, path, "truncated: " + std::to_string(lines) + " data lines, the header declares " +
                                 std::to_string(static_cast<std::uint64_t>(h.points)) + " points");
  }
  return true;
}

// PCL 1.13's PCDReader dereferences garbage on some malformed files (e.g. text without a header),
// so the header is checked here first: the keywords PCL needs, consistent field counts, x/y/z
// present, and a body at least as long as binary data requires.
bool validatePcdHeader(const std::string& path, std::string* error) {
  std::string data;
  if (!detail::readWholeFile(path, data, error)) return false;
  PcdHeader h;
  if (!readPcdHeaderLines(data, path, h, error) || !checkPcdLayout(h, path, error) ||
      !checkPcdDataStart(data, h.data_start, path, error))
    return false;
  return h.format == "ascii" ? checkPcdAsciiBody(data, h, path, error) : checkPcdBinaryBody(data, h, path, error);
}

// The field named `name` if it is numeric and lies inside the point, else null.
const pcl::PCLPointField* pcdField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const auto& f : cloud.fields)
    if (f.name == name && fieldSize(f.datatype) != 0 && f.offset + fieldSize(f.datatype) <= cloud.point_step) return &f;
  return nullptr;
}

// The colours and intensities of a PCD cloud, when it has rgb / rgba and intensity fields.
void readPcdColorsAndIntensities(const pcl::PCLPointCloud2& cloud, std::size_t count, Attributes& attributes) {
  const pcl::PCLPointField* rgb = pcdField(cloud, "rgb");
  if (!rgb) rgb = pcdField(cloud, "rgba");
  if (rgb && fieldSize(rgb->datatype) != 4) rgb = nullptr;
  const pcl::PCLPointField* intensity = pcdField(cloud, "intensity");
  if (rgb) attributes.colors.reserve(count);
  if (intensity) attributes.intensities.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
    if (rgb) {
      // PCL packs 0x00RRGGBB into the field's four bytes, whatever its declared type.
      std::uint32_t packed = 0;
      std::memcpy(&packed, point + rgb->offset, 4);
      attributes.colors.push_back(unpackRgb(packed));
    }
    if (intensity) attributes.intensities.push_back(static_cast<float>(readField(point + intensity->offset, intensity->datatype)));
  }
}

bool loadPcd(const std::string& path, std::vector<Eigen::Vector3d>& out, std::string* error,
             Attributes* attributes = nullptr) {
  std::vector<Eigen::Vector3d>* normals = attributes ? &attributes->normals : nullptr;
  if (!validatePcdHeader(path, error)) return false;
  pcl::PCLPointCloud2 cloud;
  pcl::PCDReader reader;
  if (reader.read(path, cloud) < 0) return fail(error, path, "not a valid PCD file (PCL's reader failed)");
  const pcl::PCLPointField* fields[3] = {nullptr, nullptr, nullptr};
  for (const auto& f : cloud.fields) {
    for (int k = 0; k < 3; ++k) {
      if (f.name == std::string(1, static_cast<char>('x' + k))) fields[k] = &f;
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (!fields[k] || fieldSize(fields[k]->datatype) == 0) {
      return fail(error, path, "PCD file has no numeric x, y and z fields");
    }
    if (fields[k]->offset + fieldSize(fields[k]->datatype) > cloud.point_step) {
      return fail(error, path, "PCD field layout is inconsistent");
    }
  }
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (count == 0) return fail(error, path, "PCD file has no points");
  if (cloud.data.size() < count * cloud.point_step) return fail(error, path, "PCD data is shorter than its header says");
  const pcl::PCLPointField* normal_fields[3] = {pcdField(cloud, "normal_x"), pcdField(cloud, "normal_y"),
                                                pcdField(cloud, "normal_z")};
  const bool with_normals = normals && normal_fields[0] && normal_fields[1] && normal_fields[2];
  out.reserve(count);
  if (with_normals) normals->reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
    out.emplace_back(readField(point + fields[0]->offset, fields[0]->datatype),
                     readField(point + fields[1]->offset, fields[1]->datatype),
                     readField(point + fields[2]->offset, fields[2]->datatype));
    if (with_normals)
      normals->emplace_back(readField(point + normal_fields[0]->offset, normal_fields[0]->datatype),
                            readField(point + normal_fields[1]->offset, normal_fields[1]->datatype),
                            readField(point + normal_fields[2]->offset, normal_fields[2]->datatype));
  }
  if (attributes) readPcdColorsAndIntensities(cloud, count, *attributes);
  return true;
}

// "1 (1200 points), 5 (300 points)": the classes a file has, for the message when none is kept.
std::string classCounts(const std::vector<std::uint8_t>& classification) {
  std::size_t counts[256] = {};
  for (const std::uint8_t c : classification) ++counts[c];
  std::string text;
  for (int c = 0; c < 256; ++c) {
    if (counts[c] == 0) continue;
    if (!text.empty()) text += ", ";
    text += std::to_string(c) + " (" + std::to_string(counts[c]) + (counts[c] == 1 ? " point)" : " points)");
  }
  return text;
}

// LAS colours as 8-bit channels: 16-bit values scaled down, unless no value exceeds 255 (a
// writer that stored 8-bit values).
std::vector<std::array<std::uint8_t, 3>> lasColors(const std::vector<std::array<std::uint16_t, 3>>& rgb) {
  bool wide = false;
  for (const auto& c : rgb) wide = wide || c[0] > 255 || c[1] > 255 || c[2] > 255;
  std::vector<std::array<std::uint8_t, 3>> colors(rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i)
    for (int k = 0; k < 3; ++k)
      colors[i][k] = static_cast<std::uint8_t>(wide ? (rgb[i][k] + 128u) / 257u : rgb[i][k]);
  return colors;
}

bool loadLas(const std::string& path, const LoadOptions& options, std::vector<Eigen::Vector3d>& out,
             Attributes& attributes, LoadReport& report, std::string* error) {
  std::vector<float>& intensities = attributes.intensities;
  LasCloud cloud;
  if (!readLas(path, cloud, error)) return false;
  const LasHeader& h = cloud.header;
  report.format = "las-" + std::to_string(h.version_major) + "." + std::to_string(h.version_minor) + "-format-" +
                  std::to_string(h.point_format);
  // LAS records always hold an intensity; zero everywhere means none was recorded.
  const bool recorded = std::any_of(cloud.intensity.begin(), cloud.intensity.end(), [](std::uint16_t v) { return v != 0; });
  if (options.classes.empty()) {
    out = std::move(cloud.points);
    if (recorded) intensities.assign(cloud.intensity.begin(), cloud.intensity.end());
    attributes.colors = lasColors(cloud.rgb);
    return true;
  }
  bool keep[256] = {};
  std::string wanted;
  for (const int c : options.classes) {
    if (c < 0 || c > 255) return fail(error, path, "LAS classes are 0-255, got " + std::to_string(c));
    keep[c] = true;
    wanted += (wanted.empty() ? "" : ",") + std::to_string(c);
  }
  std::vector<std::array<std::uint16_t, 3>> kept_rgb;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!keep[cloud.classification[i]]) continue;
    out.push_back(cloud.points[i]);
    if (recorded) intensities.push_back(static_cast<float>(cloud.intensity[i]));
    if (!cloud.rgb.empty()) kept_rgb.push_back(cloud.rgb[i]);
  }
  report.class_skipped = cloud.points.size() - out.size();
  attributes.colors = lasColors(kept_rgb);
  if (out.empty())
    return fail(error, path, "no point of classes " + wanted + " (the file has " + classCounts(cloud.classification) + ")");
  return true;
}

}  // namespace

std::string extensionOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool loadPoints(const std::string& path, std::vector<Eigen::Vector3d>& out, LoadReport* report, std::string* error) {
  return loadPointsWithNormals(path, out, nullptr, report, error);
}

bool loadPointsWithNormals(const std::string& path, std::vector<Eigen::Vector3d>& out, std::vector<Eigen::Vector3d>* normals,
                LoadReport* report, std::string* error) {
  return loadPointsWithNormals(path, out, normals, LoadOptions{}, report, error);
}

bool loadPointsWithNormals(const std::string& path, std::vector<Eigen::Vector3d>& out, std::vector<Eigen::Vector3d>* normals,
                           const LoadOptions& options, LoadReport* report, std::string* error) {
  Attributes attributes;
  const bool ok = loadPointsWithAttributes(path, out, normals ? &attributes : nullptr, options, report, error);
  if (normals) *normals = std::move(attributes.normals);
  return ok;
}

bool loadPointsWithAttributes(const std::string& path, std::vector<Eigen::Vector3d>& out, Attributes* attributes,
                              LoadReport* report, std::string* error) {
  return loadPointsWithAttributes(path, out, attributes, LoadOptions{}, report, error);
}

bool loadPointsWithAttributes(const std::string& path, std::vector<Eigen::Vector3d>& out, Attributes* attributes,
                              const LoadOptions& options, LoadReport* report, std::string* error) {
  out.clear();
  Attributes local_attributes;
  Attributes& attrs = attributes ? *attributes : local_attributes;
  attrs = Attributes{};
  LoadReport local;
  const std::string ext = extensionOf(path);
  bool ok = false;
  if (!options.classes.empty() && ext != ".las") {
    ok = fail(error, path, "point classes can only be chosen in a .las file ('" + ext + "' files carry no classification)");
  } else if (ext == ".las") {
    ok = loadLas(path, options, out, attrs, local, error);
  } else if (ext == ".laz") {
    ok = fail(error, path, "LAZ (compressed LAS) is not read: decompress it first, e.g. 'laszip -i in.laz -o out.las' "
                           "or 'pdal translate in.laz out.las'");
  } else if (ext == ".pcd") {
    local.format = "pcd";
    ok = loadPcd(path, out, error, &attrs);
  } else if (ext == ".ply") {
    detail::PlyData ply;
    ok = detail::readPly(path, false, ply, error);
    local.format = "ply-" + ply.format;
    out = std::move(ply.vertices);
    attrs.normals = std::move(ply.normals);
    attrs.colors = std::move(ply.colors);
    attrs.intensities = std::move(ply.intensities);
    if (ok && out.empty()) ok = fail(error, path, "PLY file has no vertices");
  } else if (ext == ".xyz" || ext == ".txt" || ext == ".csv" || ext == ".pts") {
    local.format = ext == ".xyz" || ext == ".txt" ? "xyz" : ext.substr(1);
    ok = loadText(path, ext == ".pts", out, attrs, error);
  } else {
    ok = fail(error, path,
              "unsupported extension '" + ext + "' (expected .pcd, .ply, .las, .xyz, .txt, .csv or .pts)");
  }
  if (ok) {
    dropNonFinite(out, local, attrs);
    if (out.empty()) {
      ok = fail(error, path, "no finite point (" + std::to_string(local.nonfinite_skipped) + " NaN/Inf points)");
    }
  }
  if (!ok) {
    out.clear();
    attrs = Attributes{};
  }
  if (report) *report = local;
  return ok;
}

bool loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& out, LoadReport* report, std::string* error) {
  out.clear();
  std::vector<Eigen::Vector3d> points;
  if (!loadPoints(path, points, report, error)) return false;
  out.reserve(points.size());
  for (const auto& p : points) {
    out.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  }
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  return true;
}

bool readSensorViewDirection(const std::string& path, Eigen::Vector3d& view, std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = path + ": " + what;
    return false;
  };
  if (extensionOf(path) != ".pcd") return fail("the sensor view needs a .pcd file (its VIEWPOINT header)");
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_index = 0;
  if (reader.readHeader(path, header, origin, orientation, version, data_type, data_index) != 0)
    return fail("cannot read the PCD header for the sensor view");
  const Eigen::Quaterniond q = orientation.cast<double>();
  if (!(q.norm() > 0.0) || !q.coeffs().allFinite()) return fail("the PCD VIEWPOINT orientation is not a valid quaternion");
  view = q.normalized() * Eigen::Vector3d::UnitZ();
  if (!view.allFinite()) return fail("the PCD VIEWPOINT orientation is not a valid quaternion");
  return true;
}

}  // namespace olsa::io
