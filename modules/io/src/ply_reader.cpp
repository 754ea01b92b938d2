#include "ply_reader.h"

#include "file_util.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

namespace olsa::io::detail {
namespace {

enum class Type : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool typeFromName(std::string_view name, Type& type) {
  static const struct {
    const char* name;
    Type type;
  } kTypes[] = {{"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},
                {"uint8", Type::UInt8},   {"short", Type::Int16},     {"int16", Type::Int16},
                {"ushort", Type::UInt16}, {"uint16", Type::UInt16},   {"int", Type::Int32},
                {"int32", Type::Int32},   {"uint", Type::UInt32},     {"uint32", Type::UInt32},
                {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64},
                {"float64", Type::Float64}};
  for (const auto& t : kTypes) {
    if (name == t.name) {
      type = t.type;
      return true;
    }
  }
  return false;
}

std::size_t sizeOf(Type type) {
  switch (type) {
    case Type::Int8:
    case Type::UInt8: return 1;
    case Type::Int16:
    case Type::UInt16: return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 1;
}

bool isInteger(Type type) { return type != Type::Float32 && type != Type::Float64; }

struct Property {
  std::string name;
  Type type = Type::Float32;
  bool is_list = false;
  Type count_type = Type::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Reads values from the body, ASCII or binary, with position information for messages.
class BodyReader {
 public:
  BodyReader(std::string_view body, const std::string& format, std::size_t first_line)
      : body_(body), ascii_(format == "ascii"), swap_(needsSwap(format)), line_(first_line) {}

  // Reads one value of `type`; false at the end of the data or on a malformed ASCII token.
  bool read(Type type, double& value, std::string& problem) {
    if (ascii_) return readAscii(value, problem);
    const std::size_t size = sizeOf(type);
    if (body_.size() - pos_ < size) {
      problem = "unexpected end of file";
      return false;
    }
    unsigned char bytes[8];
    std::memcpy(bytes, body_.data() + pos_, size);
    pos_ += size;
    if (swap_) std::reverse(bytes, bytes + size);
    value = decode(type, bytes);
    return true;
  }

  std::string where() const {
    if (ascii_) return "line " + std::to_string(line_);
    return "byte " + std::to_string(pos_) + " of the body";
  }
  bool ascii() const { return ascii_; }
  std::size_t remaining() const { return body_.size() - pos_; }

 private:
  static bool needsSwap(const std::string& format) {
    const std::uint16_t probe = 1;
    unsigned char first = 0;
    std::memcpy(&first, &probe, 1);
    const bool little_host = first == 1;
    if (format == "binary_little_endian") return !little_host;
    if (format == "binary_big_endian") return little_host;
    return false;
  }

  static double decode(Type type, const unsigned char* b) {
    switch (type) {
      case Type::Int8: {
        std::int8_t x;
        std::memcpy(&x, b, 1);
        return x;
      }
      case Type::UInt8: return b[0];
      case Type::Int16: {
        std::int16_t x;
        std::memcpy(&x, b, 2);
        return x;
      }
      case Type::UInt16: {
        std::uint16_t x;
        std::memcpy(&x, b, 2);
        return x;
      }
      case Type::Int32: {
        std::int32_t x;
        std::memcpy(&x, b, 4);
        return x;
      }
      case Type::UInt32: {
        std::uint32_t x;
        std::memcpy(&x, b, 4);
        return x;
      }
      case Type::Float32: {
        float x;
        std::memcpy(&x, b, 4);
        return static_cast<double>(x);
      }
      case Type::Float64: {
        double x;
        std::memcpy(&x, b, 8);
        return x;
      }
    }
    return 0.0;
  }

  bool readAscii(double& value, std::string& problem) {
    while (pos_ < body_.size()) {
      const char c = body_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        break;
      }
      ++pos_;
    }
    if (pos_ == body_.size()) {
      problem = "unexpected end of file";
      return false;
    }
    const std::size_t start = pos_;
    while (pos_ < body_.size() && body_[pos_] != ' ' && body_[pos_] != '\t' && body_[pos_] != '\r' &&
           body_[pos_] != '\n') {
      ++pos_;
    }
    const std::string_view token = body_.substr(start, pos_ - start);
    if (!parseDouble(token, value)) {
      problem = "malformed number '" + excerpt(token) + "'";
      return false;
    }
    return true;
  }

  std::string_view body_;
  std::size_t pos_ = 0;
  bool ascii_;
  bool swap_;
  std::size_t line_;
};

// The header's lines after the magic line, up to end_header, one at a time.
struct HeaderLines {
  const std::string& data;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  bool next(std::string_view& line) {
    if (pos >= data.size()) return false;
    const std::size_t end = data.find('\n', pos);
    const std::size_t stop = end == std::string::npos ? data.size() : end;
    line = std::string_view(data).substr(pos, stop - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end == std::string::npos ? data.size() : end + 1;
    ++line_number;
    return true;
  }
};

// A "property" line appended to the last element; false with `problem` set if malformed.
bool readPropertyLine(const std::vector<std::string_view>& words, std::string_view line, std::vector<Element>& elements,
                      std::string& problem) {
  if (elements.empty()) {
    problem = "property before any element";
    return false;
  }
  Property property;
  if (words.size() == 5 && words[1] == "list") {
    property.is_list = true;
    if (!typeFromName(words[2], property.count_type) || !isInteger(property.count_type) ||
        !typeFromName(words[3], property.type)) {
      problem = "malformed list property '" + excerpt(line) + "'";
      return false;
    }
    property.name = std::string(words[4]);
  } else if (words.size() == 3) {
    if (!typeFromName(words[1], property.type)) {
      problem = "unknown type '" + excerpt(words[1]) + "'";
      return false;
    }
    property.name = std::string(words[2]);
  } else {
    problem = "malformed property line '" + excerpt(line) + "'";
    return false;
  }
  elements.back().properties.push_back(std::move(property));
  return true;
}

// The header: magic line, format, elements and their properties, up to end_header.
bool readHeader(HeaderLines& lines, const std::string& path, PlyData& out, std::vector<Element>& elements,
                std::string* error) {
  auto headerError = [&](const std::string& message) {
    return fail(error, path, "PLY header line " + std::to_string(lines.line_number) + ": " + message);
  };
  std::string_view line;
  if (!lines.next(line) || line != "ply") return fail(error, path, "not a PLY file (no 'ply' magic line)");
  bool have_format = false;
  bool ended = false;
  while (lines.next(line)) {
    const auto words = splitWords(line);
    if (words.empty()) continue;
    const std::string_view key = words[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "format") {
      if (words.size() != 3) return headerError("malformed format line");
      const std::string_view f = words[1];
      if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian") {
        return headerError("unknown format '" + excerpt(f) + "'");
      }
      if (words[2] != "1.0") return headerError("unsupported PLY version '" + excerpt(words[2]) + "'");
      out.format = std::string(f);
      have_format = true;
    } else if (key == "element") {
      double count = 0.0;
      if (words.size() != 3 || !parseDouble(words[2], count) || !(count >= 0.0) || count != std::floor(count) ||
          count > 9.0e15) {
        return headerError("malformed element line '" + excerpt(line) + "'");
      }
      Element element;
      element.name = std::string(words[1]);
      element.count = static_cast<std::uint64_t>(count);
      elements.push_back(std::move(element));
    } else if (key == "property") {
      std::string problem;
      if (!readPropertyLine(words, line, elements, problem)) return headerError(problem);
    } else {
      return headerError("unknown keyword '" + excerpt(key) + "'");
    }
  }
  if (!ended) return fail(error, path, "truncated PLY header (no end_header)");
  if (!have_format) return fail(error, path, "PLY header has no format line");
  return true;
}

// Which element and properties we need: the first "vertex" element (its x, y, z and normal
// properties) and the first "face" element (its vertex index list).
struct PlyLayout {
  int vertex_element = -1;
  int face_element = -1;
  int xyz[3] = {-1, -1, -1};
  int nxyz[3] = {-1, -1, -1};
  int rgb[3] = {-1, -1, -1};
  Type rgb_type = Type::UInt8;
  int intensity = -1;
  int face_list = -1;
  bool hasNormals() const { return nxyz[0] >= 0 && nxyz[1] >= 0 && nxyz[2] >= 0; }
  bool hasColors() const { return rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0; }
};

// The vertex properties of one record that we keep.
struct VertexRecord {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double rgb[3] = {0.0, 0.0, 0.0};
  double intensity = 0.0;
};

// An 8-bit colour channel from a stored value of type `type`.
std::uint8_t colorChannel(double value, Type type) {
  double v = value;
  if (type == Type::Float32 || type == Type::Float64) v = value * 255.0;
  else if (type == Type::UInt16 || type == Type::Int16) v = value / 257.0;
  if (!(v > 0.0)) return 0;
  return static_cast<std::uint8_t>(std::min(255.0, std::round(v)));
}

PlyLayout findLayout(const std::vector<Element>& elements, PlyData& out) {
  PlyLayout l;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    if (elements[e].name == "vertex" && l.vertex_element < 0) {
      l.vertex_element = static_cast<int>(e);
      for (std::size_t p = 0; p < elements[e].properties.size(); ++p) {
        const Property& property = elements[e].properties[p];
        for (int k = 0; k < 3; ++k) {
          if (property.name == std::string(1, static_cast<char>('x' + k)) && !property.is_list) {
            l.xyz[k] = static_cast<int>(p);
            if (property.type == Type::Float64) out.float64 = true;
          }
          const std::string axis(1, static_cast<char>('x' + k));
          if ((property.name == "n" + axis || property.name == "normal_" + axis) && !property.is_list) l.nxyz[k] = static_cast<int>(p);
          static const char* const channel[3] = {"red", "green", "blue"};
          if ((property.name == channel[k] || property.name == std::string("diffuse_") + channel[k]) && !property.is_list) {
            l.rgb[k] = static_cast<int>(p);
            l.rgb_type = property.type;
          }
        }
        if ((property.name == "intensity" || property.name == "scalar_intensity") && !property.is_list)
          l.intensity = static_cast<int>(p);
      }
    } else if (elements[e].name == "face" && l.face_element < 0) {
      l.face_element = static_cast<int>(e);
      for (std::size_t p = 0; p < elements[e].properties.size(); ++p) {
        const Property& property = elements[e].properties[p];
        if (property.is_list && isInteger(property.type) &&
            (property.name == "vertex_indices" || property.name == "vertex_index")) {
          l.face_list = static_cast<int>(p);
        }
      }
    }
  }
  return l;
}

// One record of an element: the vertex position and normal or the face's indices when the
// element is the one kept; false with `problem` set on a read error.
bool readRecord(BodyReader& reader, const Element& element, const PlyLayout& layout, bool is_vertex, bool is_face,
                std::uint64_t vertex_count, VertexRecord& vertex, std::vector<std::int32_t>& face,
                std::string& problem) {
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    const Property& property = element.properties[p];
    double value = 0.0;
    if (!property.is_list) {
      if (!reader.read(property.type, value, problem)) return false;
      if (is_vertex) {
        for (int k = 0; k < 3; ++k) {
          if (layout.xyz[k] == static_cast<int>(p)) vertex.position[k] = value;
          if (layout.nxyz[k] == static_cast<int>(p)) vertex.normal[k] = value;
          if (layout.rgb[k] == static_cast<int>(p)) vertex.rgb[k] = value;
        }
        if (layout.intensity == static_cast<int>(p)) vertex.intensity = value;
      }
      continue;
    }
    if (!reader.read(property.count_type, value, problem)) return false;
    if (!(value >= 0.0) || value != std::floor(value) || value > 1.0e6) {
      problem = "invalid list length " + std::to_string(value);
      return false;
    }
    const auto length = static_cast<std::size_t>(value);
    const bool keep = is_face && static_cast<int>(p) == layout.face_list;
    for (std::size_t i = 0; i < length; ++i) {
      if (!reader.read(property.type, value, problem)) return false;
      if (keep) {
        if (!(value >= 0.0) || value != std::floor(value) || value >= static_cast<double>(vertex_count)) {
          problem = "face index " + std::to_string(value) + " out of range";
          return false;
        }
        face.push_back(static_cast<std::int32_t>(value));
      }
    }
    if (keep && length < 3) {
      problem = "face with " + std::to_string(length) + " vertices";
      return false;
    }
  }
  return true;
}

void keepVertex(const VertexRecord& vertex, const PlyLayout& layout, bool normals, bool colors, bool intensities,
                PlyData& out) {
  out.vertices.push_back(vertex.position);
  if (normals) out.normals.push_back(vertex.normal);
  if (colors)
    out.colors.push_back({colorChannel(vertex.rgb[0], layout.rgb_type), colorChannel(vertex.rgb[1], layout.rgb_type),
                          colorChannel(vertex.rgb[2], layout.rgb_type)});
  if (intensities) out.intensities.push_back(static_cast<float>(vertex.intensity));
}

}  // namespace

bool readPly(const std::string& path, bool want_faces, PlyData& out, std::string* error) {
  out = PlyData{};
  std::string data;
  if (!readWholeFile(path, data, error)) return false;
  HeaderLines lines{data};
  std::vector<Element> elements;
  if (!readHeader(lines, path, out, elements, error)) return false;
  const PlyLayout layout = findLayout(elements, out);
  if (layout.vertex_element < 0) return fail(error, path, "PLY file has no 'vertex' element");
  if (layout.xyz[0] < 0 || layout.xyz[1] < 0 || layout.xyz[2] < 0) {
    return fail(error, path, "PLY 'vertex' element lacks scalar x, y and z properties");
  }
  if (want_faces && layout.face_element >= 0 && layout.face_list < 0) {
    return fail(error, path, "PLY 'face' element has no integer vertex_indices list");
  }

  // --- Body ---
  BodyReader reader(std::string_view(data).substr(lines.pos), out.format, lines.line_number + 1);
  // Cheap plausibility check before reserving: every record needs at least one byte (binary) or
  // two characters (ASCII) per property.
  for (const Element& element : elements) {
    if (element.properties.empty()) continue;
    const std::uint64_t min_bytes = (reader.ascii() ? 2u : 1u) * element.properties.size();
    if (element.count > reader.remaining() / min_bytes + 1) {
      return fail(error, path,
                  "truncated: element '" + element.name + "' declares " + std::to_string(element.count) +
                      " records, more than the file can hold");
    }
  }
  const std::uint64_t vertex_count = elements[static_cast<std::size_t>(layout.vertex_element)].count;
  out.vertices.reserve(static_cast<std::size_t>(vertex_count));
  const bool normals = layout.hasNormals(), colors = layout.hasColors(), intensities = layout.intensity >= 0;
  if (normals) out.normals.reserve(static_cast<std::size_t>(vertex_count));
  if (colors) out.colors.reserve(static_cast<std::size_t>(vertex_count));
  if (intensities) out.intensities.reserve(static_cast<std::size_t>(vertex_count));
  std::string problem;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const Element& element = elements[e];
    const bool is_vertex = static_cast<int>(e) == layout.vertex_element;
    const bool is_face = want_faces && static_cast<int>(e) == layout.face_element;
    if (is_face) out.faces.reserve(static_cast<std::size_t>(element.count));
    for (std::uint64_t r = 0; r < element.count; ++r) {
      VertexRecord vertex;
      std::vector<std::int32_t> face;
      if (!readRecord(reader, element, layout, is_vertex, is_face, vertex_count, vertex, face, problem)) {
        return fail(error, path,
                    problem + " in element '" + element.name + "' record " + std::to_string(r + 1) + " of " +
                        std::to_string(element.count) + " (" + reader.where() + ")");
      }
      if (is_vertex) keepVertex(vertex, layout, normals, colors, intensities, out);
      if (is_face) out.faces.push_back(std::move(face));
    }
  }
  if (vertex_count > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) {
    return fail(error, path, "too many vertices");
  }
  return true;
}

}  // namespace olsa::io::detail
