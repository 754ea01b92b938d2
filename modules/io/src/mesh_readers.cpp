#include "mesh_readers.h"

#include "file_util.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>
#include <unordered_map>

namespace olsa::io::detail {
namespace {

// The lines of a text file, numbered from 1; `next` skips empty lines and, when asked, '#' comments.
class Lines {
 public:
  Lines(std::string_view data, bool comments) : data_(data), comments_(comments) {}

  bool raw(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = data_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? data_.size() : end;
    line = data_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? data_.size() : end + 1;
    ++number_;
    return true;
  }
  bool next(std::vector<std::string_view>& words) {
    std::string_view line;
    while (raw(line)) {
      if (comments_) line = line.substr(0, line.find('#'));
      words = splitWords(line);
      if (!words.empty()) return true;
    }
    return false;
  }
  std::string where() const { return "line " + std::to_string(number_); }
  std::string_view rest() const { return data_.substr(pos_); }
  std::size_t number() const { return number_; }

 private:
  std::string_view data_;
  bool comments_;
  std::size_t pos_ = 0, number_ = 0;
};

bool parseInteger(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  return !token.empty() && result.ec == std::errc() && result.ptr == token.data() + token.size();
}

/// words[first..first+2] as a position.
bool parsePosition(const std::vector<std::string_view>& words, std::size_t first, Eigen::Vector3d& p) {
  if (words.size() < first + 3) return false;
  for (int k = 0; k < 3; ++k)
    if (!parseDouble(words[first + static_cast<std::size_t>(k)], p[k])) return false;
  return true;
}

/// A vertex read from text: float64 from then on if it needs it.
void addTextVertex(MeshData& out, const Eigen::Vector3d& p) {
  out.vertices.push_back(p);
  out.float64 = out.float64 || needsFloat64(p.x()) || needsFloat64(p.y()) || needsFloat64(p.z());
}

/// Every face has at least 3 vertices, every index names a vertex.
bool checkFaces(const std::string& path, const MeshData& out, std::string* error) {
  if (out.vertices.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    return fail(error, path, "too many vertices");
  for (std::size_t f = 0; f < out.faces.size(); ++f) {
    if (out.faces[f].size() < 3)
      return fail(error, path, "face " + std::to_string(f) + " has " + std::to_string(out.faces[f].size()) + " vertices");
    for (const std::int32_t v : out.faces[f])
      if (v < 0 || static_cast<std::size_t>(v) >= out.vertices.size())
        return fail(error, path,
                    "face " + std::to_string(f) + " references vertex " + std::to_string(v) + " of " +
                        std::to_string(out.vertices.size()));
  }
  return true;
}

/// An OBJ face corner "i", "i/t", "i//n" or "i/t/n" (1-based, or negative: relative to the end).
bool objCorner(std::string_view word, std::size_t vertices_so_far, std::int32_t& index) {
  std::int64_t i = 0;
  if (!parseInteger(word.substr(0, word.find('/')), i) || i == 0) return false;
  const std::int64_t zero_based = i > 0 ? i - 1 : static_cast<std::int64_t>(vertices_so_far) + i;
  if (zero_based < 0 || zero_based > std::numeric_limits<std::int32_t>::max()) return false;
  index = static_cast<std::int32_t>(zero_based);
  return true;
}

// --- VTK legacy: whitespace-separated tokens after the four header lines -------------------------

class Tokens {
 public:
  explicit Tokens(std::string_view data) : data_(data) {}
  bool next(std::string_view& token) {
    while (pos_ < data_.size() && std::strchr(" \t\r\n", data_[pos_]) != nullptr) ++pos_;
    if (pos_ >= data_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < data_.size() && std::strchr(" \t\r\n", data_[pos_]) == nullptr) ++pos_;
    token = data_.substr(start, pos_ - start);
    return true;
  }
  bool number(double& value) {
    std::string_view t;
    return next(t) && parseDouble(t, value);
  }
  bool integer(std::int64_t& value) {
    std::string_view t;
    return next(t) && parseInteger(t, value);
  }
  /// Past the rest of this line and the next empty one (the end of a METADATA block).
  void skipBlock() {
    const std::size_t eol = data_.find('\n', pos_);
    pos_ = eol == std::string_view::npos ? data_.size() : eol + 1;
    for (;;) {
      const std::size_t end = data_.find('\n', pos_);
      if (end == std::string_view::npos) {
        pos_ = data_.size();
        return;
      }
      std::string_view line = data_.substr(pos_, end - pos_);
      pos_ = end + 1;
      if (line.find_first_not_of(" \t\r") == std::string_view::npos) return;
    }
  }
  std::size_t remaining() const { return data_.size() - pos_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
};

/// `count` cells in either layout: "k i0 .. ik-1" each, `size` numbers in all (file versions 2-4),
/// or OFFSETS and CONNECTIVITY arrays (version 5: `count` offsets). False with `problem`.
bool readCells(Tokens& tokens, std::int64_t count, std::int64_t size, std::vector<std::vector<std::int32_t>>& cells,
               std::string& problem) {
  if (count < 0 || size < 0 || static_cast<std::uint64_t>(size) > tokens.remaining() / 2 + 1) {
    problem = "cell counts " + std::to_string(count) + " " + std::to_string(size) + " are negative or beyond the file";
    return false;
  }
  auto index = [&](std::int32_t& v) {
    std::int64_t i = 0;
    if (!tokens.integer(i) || i < 0 || i > std::numeric_limits<std::int32_t>::max()) return false;
    v = static_cast<std::int32_t>(i);
    return true;
  };
  Tokens look = tokens;
  std::string_view word;
  if (look.next(word) && word == "OFFSETS") {
    std::vector<std::int32_t> offsets(static_cast<std::size_t>(count)), connectivity(static_cast<std::size_t>(size));
    bool ok = tokens.next(word) && tokens.next(word);  // OFFSETS <type>
    for (auto& o : offsets) ok = ok && index(o);
    ok = ok && tokens.next(word) && word == "CONNECTIVITY" && tokens.next(word);
    for (auto& c : connectivity) ok = ok && index(c);
    for (std::size_t k = 0; ok && k + 1 < offsets.size(); ++k) {
      ok = offsets[k] <= offsets[k + 1] && offsets[k + 1] <= size;
      if (ok) cells.emplace_back(connectivity.begin() + offsets[k], connectivity.begin() + offsets[k + 1]);
    }
    if (!ok) problem = "malformed OFFSETS / CONNECTIVITY arrays";
    return ok;
  }
  std::int64_t used = 0;
  for (std::int64_t c = 0; c < count; ++c) {
    std::int64_t k = 0;
    if (!tokens.integer(k) || k < 0 || used + k + 1 > size) {
      problem = "cell " + std::to_string(c) + " is malformed or overruns the declared size";
      return false;
    }
    used += k + 1;
    std::vector<std::int32_t> cell(static_cast<std::size_t>(k));
    for (auto& v : cell)
      if (!index(v)) {
        problem = "cell " + std::to_string(c) + " has a malformed index";
        return false;
      }
    cells.push_back(std::move(cell));
  }
  if (used != size) {
    problem = "the cells hold " + std::to_string(used) + " numbers, the header says " + std::to_string(size);
    return false;
  }
  return true;
}

/// Triangle strips as triangles, every other one turned so that all keep the strip's orientation.
void addStrips(const std::vector<std::vector<std::int32_t>>& strips, std::vector<std::vector<std::int32_t>>& faces) {
  for (const auto& s : strips)
    for (std::size_t i = 0; i + 2 < s.size(); ++i)
      faces.push_back(i % 2 == 0 ? std::vector<std::int32_t>{s[i], s[i + 1], s[i + 2]}
                                 : std::vector<std::int32_t>{s[i + 1], s[i], s[i + 2]});
}

/// The POINTS section after its keyword: "n type" and 3 n numbers.
bool readVtkPoints(Tokens& tokens, MeshData& out, std::string& problem) {
  std::int64_t n = 0;
  std::string_view type;
  if (!tokens.integer(n) || n < 0 || !tokens.next(type) || static_cast<std::uint64_t>(n) > tokens.remaining() / 6 + 1) {
    problem = "malformed POINTS line";
    return false;
  }
  out.float64 = type == "double";
  out.vertices.resize(static_cast<std::size_t>(n));
  for (auto& p : out.vertices)
    if (!tokens.number(p.x()) || !tokens.number(p.y()) || !tokens.number(p.z())) {
      problem = "POINTS: a malformed or missing coordinate";
      return false;
    }
  return true;
}

// --- STL ---------------------------------------------------------------------------------------------

std::uint32_t littleEndian32(const char* bytes) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) value = (value << 8) | static_cast<unsigned char>(bytes[k]);
  return value;
}

/// One vertex per distinct position, numbered in order of first appearance.
class CornerIndex {
 public:
  explicit CornerIndex(MeshData& out) : out_(out) {}
  std::int32_t add(const Eigen::Vector3d& p, bool text) {
    std::array<std::uint64_t, 3> key{};
    for (int k = 0; k < 3; ++k) {
      const double value = p[k] + 0.0;  // -0 and +0 are one position
      std::memcpy(&key[static_cast<std::size_t>(k)], &value, 8);
    }
    const auto found = index_.find(key);
    if (found != index_.end()) return found->second;
    const auto v = static_cast<std::int32_t>(out_.vertices.size());
    if (text)
      addTextVertex(out_, p);
    else
      out_.vertices.push_back(p);
    index_.emplace(key, v);
    return v;
  }

 private:
  struct Hash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
      return static_cast<std::size_t>((k[0] * 0x9E3779B97F4A7C15ull) ^ (k[1] * 0xC2B2AE3D27D4EB4Full) ^ (k[2] * 0x165667B19E3779F9ull));
    }
  };
  MeshData& out_;
  std::unordered_map<std::array<std::uint64_t, 3>, std::int32_t, Hash> index_;
};

bool readBinaryStl(const std::string& data, MeshData& out) {
  const std::uint32_t count = littleEndian32(data.data() + 80);
  CornerIndex corners(out);
  out.faces.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* facet = data.data() + 84 + 50 * static_cast<std::size_t>(t);
    std::vector<std::int32_t> face;
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t bits = littleEndian32(facet + 12 + 12 * c + 4 * k);
        float value;
        std::memcpy(&value, &bits, 4);
        p[k] = static_cast<double>(value);
      }
      face.push_back(corners.add(p, false));
    }
    out.faces.push_back(std::move(face));
  }
  return true;
}

bool readAsciiStl(const std::string& path, const std::string& data, MeshData& out, std::string* error) {
  Lines lines(data, false);
  CornerIndex corners(out);
  std::vector<std::string_view> w;
  std::vector<std::int32_t> loop;
  bool in_loop = false;
  while (lines.next(w)) {
    const std::string_view key = w[0];
    if (key == "vertex") {
      Eigen::Vector3d p;
      if (!in_loop || w.size() != 4 || !parsePosition(w, 1, p))
        return fail(error, path, lines.where() + ": malformed or misplaced 'vertex' line");
      loop.push_back(corners.add(p, true));
    } else if (key == "outer") {
      if (in_loop) return fail(error, path, lines.where() + ": 'outer loop' inside a loop");
      in_loop = true;
      loop.clear();
    } else if (key == "endloop") {
      if (!in_loop || loop.size() != 3) return fail(error, path, lines.where() + ": a facet needs exactly 3 vertices");
      out.faces.push_back(loop);
      in_loop = false;
    } else if (key != "solid" && key != "endsolid" && key != "facet" && key != "endfacet") {
      return fail(error, path, lines.where() + ": unexpected '" + excerpt(key) + "' in an ASCII STL file");
    }
  }
  if (in_loop) return fail(error, path, "truncated: the last facet has no 'endloop'");
  return true;
}

}  // namespace

bool needsFloat64(double value) {
  if (!std::isfinite(value)) return false;
  const auto f = static_cast<float>(value);
  char buffer[64];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, f);
  double back = 0.0;
  std::from_chars(buffer, written.ptr, back);
  return back != value;
}

bool readObjMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error) {
  out = MeshData();
  Lines lines(data, true);
  std::vector<std::string_view> w;
  while (lines.next(w)) {
    if (w[0] == "v") {
      Eigen::Vector3d p;
      if (!parsePosition(w, 1, p)) return fail(error, path, lines.where() + ": malformed vertex");
      addTextVertex(out, p);
    } else if (w[0] == "f") {
      std::vector<std::int32_t> face(w.size() - 1);
      for (std::size_t k = 1; k < w.size(); ++k)
        if (!objCorner(w[k], out.vertices.size(), face[k - 1]))
          return fail(error, path, lines.where() + ": malformed face corner '" + excerpt(w[k]) + "'");
      out.faces.push_back(std::move(face));
    }  // vt, vn, g, o, s, l, usemtl, mtllib, ...: not positions or faces
  }
  if (out.vertices.empty()) return fail(error, path, "no 'v' lines: not a Wavefront OBJ mesh");
  return checkFaces(path, out, error);
}

bool readOffMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error) {
  out = MeshData();
  Lines lines(data, true);
  std::vector<std::string_view> w;
  const std::string_view magic = lines.next(w) ? w[0] : std::string_view();
  const std::size_t prefix = magic.size() >= 3 ? magic.size() - 3 : 0;
  if (magic.size() < 3 || magic.substr(prefix) != "OFF" || magic.substr(0, prefix).find_first_not_of("STCN") != std::string_view::npos)
    return fail(error, path, "not an OFF file (no OFF, COFF, NOFF, ... magic word)");
  if (w.size() > 1 && w[1] == "BINARY") return fail(error, path, "binary OFF is not supported (only text)");
  if (w.size() == 1 && !lines.next(w)) return fail(error, path, "truncated: no vertex and face counts");
  const std::size_t c = w.size() >= 3 && w[0] == magic ? 1 : 0;
  std::int64_t nv = 0, nf = 0;
  if (w.size() < c + 2 || !parseInteger(w[c], nv) || !parseInteger(w[c + 1], nf) || nv < 0 || nf < 0)
    return fail(error, path, lines.where() + ": malformed vertex and face counts");
  if (static_cast<std::uint64_t>(nv) + static_cast<std::uint64_t>(nf) > data.size() / 2 + 1)
    return fail(error, path, "truncated: " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                 " faces declared, more than the file can hold");
  out.vertices.reserve(static_cast<std::size_t>(nv));
  for (std::int64_t v = 0; v < nv; ++v) {
    Eigen::Vector3d p;
    if (!lines.next(w)) return fail(error, path, "truncated: " + std::to_string(v) + " of " + std::to_string(nv) + " vertices");
    if (!parsePosition(w, 0, p)) return fail(error, path, lines.where() + ": malformed vertex");
    addTextVertex(out, p);
  }
  for (std::int64_t f = 0; f < nf; ++f) {
    std::int64_t n = 0;
    if (!lines.next(w)) return fail(error, path, "truncated: " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    if (!parseInteger(w[0], n) || n < 0 || static_cast<std::size_t>(n) + 1 > w.size())
      return fail(error, path, lines.where() + ": malformed face");
    std::vector<std::int32_t> face(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < face.size(); ++k) {
      std::int64_t i = 0;
      if (!parseInteger(w[k + 1], i) || i < 0 || i > std::numeric_limits<std::int32_t>::max())
        return fail(error, path, lines.where() + ": malformed vertex index '" + excerpt(w[k + 1]) + "'");
      face[k] = static_cast<std::int32_t>(i);
    }
    out.faces.push_back(std::move(face));
  }
  return checkFaces(path, out, error);
}

bool readVtkMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error) {
  out = MeshData();
  Lines lines(data, false);
  std::string_view line;
  if (!lines.raw(line) || line.rfind("# vtk DataFile Version", 0) != 0)
    return fail(error, path, "not a legacy VTK file (no '# vtk DataFile Version' line)");
  std::vector<std::string_view> w;
  if (!lines.raw(line) || !lines.next(w)) return fail(error, path, "truncated VTK header");
  if (w[0] != "ASCII") return fail(error, path, "'" + excerpt(w[0]) + "' legacy VTK is not supported (only ASCII)");
  if (!lines.next(w) || w.size() != 2 || w[0] != "DATASET" || w[1] != "POLYDATA")
    return fail(error, path, "only DATASET POLYDATA is read (a surface mesh)");
  Tokens tokens(lines.rest());
  std::string_view key;
  std::string problem;
  bool points = false;
  while (problem.empty() && tokens.next(key)) {
    if (key == "POINTS") {
      points = readVtkPoints(tokens, out, problem);
    } else if (key == "POLYGONS" || key == "TRIANGLE_STRIPS" || key == "VERTICES" || key == "LINES") {
      std::int64_t count = 0, size = 0;
      std::vector<std::vector<std::int32_t>> cells;
      if (!tokens.integer(count) || !tokens.integer(size)) {
        problem = std::string(key) + ": malformed counts";
      } else if (readCells(tokens, count, size, cells, problem)) {
        if (key == "POLYGONS") out.faces.insert(out.faces.end(), cells.begin(), cells.end());
        if (key == "TRIANGLE_STRIPS") addStrips(cells, out.faces);
      }
    } else if (key == "METADATA") {
      tokens.skipBlock();
    } else if (key == "POINT_DATA" || key == "CELL_DATA" || key == "FIELD") {
      break;  // attributes: not read
    } else {
      problem = "unexpected '" + excerpt(key) + "'";
    }
  }
  if (!problem.empty()) return fail(error, path, problem);
  if (!points) return fail(error, path, "no POINTS section");
  return checkFaces(path, out, error);
}

bool readStlMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error) {
  out = MeshData();
  if (data.size() >= 84 && 84 + 50 * static_cast<std::uint64_t>(littleEndian32(data.data() + 80)) == data.size())
    return readBinaryStl(data, out) && checkFaces(path, out, error);
  const std::size_t start = data.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || data.compare(start, 5, "solid") != 0) {
    const std::string declared =
        data.size() >= 84 ? " (a binary header declaring " + std::to_string(littleEndian32(data.data() + 80)) + " triangles)" : "";
    return fail(error, path, "neither binary STL (84 + 50 N bytes for N triangles; the file has " + std::to_string(data.size()) +
                                 declared + ") nor ASCII STL (starting with 'solid')");
  }
  return readAsciiStl(path, data, out, error) && checkFaces(path, out, error);
}

}  // namespace olsa::io::detail
