#include <olsa/io/mesh_io.h>

#include <olsa/io/cloud_io.h>

#include "file_util.h"
#include "mesh_readers.h"
#include "ply_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <type_traits>

namespace olsa::io {
namespace {

using detail::fail;

const char* const kMeshExtensions = ".ply, .obj, .vtk, .stl or .off";

std::string randomSuffix() {
  static thread_local std::mt19937_64 engine([] {
    std::random_device device;
    const auto now = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    return (static_cast<std::uint64_t>(device()) << 32) ^ device() ^ now ^ static_cast<std::uint64_t>(::getpid());
  }());
  static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::string suffix;
  for (int i = 0; i < 6; ++i) suffix.push_back(kAlphabet[engine() % (sizeof kAlphabet - 1)]);
  return suffix;
}

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// Shortest decimal text that reads back to the same float / double; plain notation (5000000, not
// 5e+06) for magnitudes in [1e-4, 1e15).
template <typename T>
void appendNumber(std::string& out, T value) {
  char buffer[400];
  const T magnitude = value < 0 ? -value : value;
  const bool plain = magnitude == 0 || (magnitude >= T(1e-4) && magnitude < T(1e15));
  const auto result = plain ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
                            : std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void appendInt(std::string& out, std::uint64_t value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

/// "n i0 i1 ...\n": one face of an ASCII PLY or legacy VTK file.
void appendAsciiPolygon(std::string& out, const pcl::Vertices& polygon) {
  appendInt(out, polygon.vertices.size());
  for (const auto index : polygon.vertices) {
    out += ' ';
    appendInt(out, index);
  }
  out += '\n';
}

template <typename T>
void appendBinary(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

bool hostIsLittleEndian() {
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// Vertices, their storage type and the polygons of a mesh, validated.
struct MeshView {
  std::vector<Eigen::Vector3d> vertices;
  Attributes attributes;
  bool float64 = false;
  const std::vector<pcl::Vertices>* polygons = nullptr;
};

bool viewOf(const std::string& path, const pcl::PolygonMesh& mesh, MeshView& view, std::string* error) {
  std::string why;
  if (!meshVertices(mesh, view.vertices, &why)) return fail(error, path, why);
  for (const auto& f : mesh.cloud.fields) {
    if ((f.name == "x" || f.name == "y" || f.name == "z") && f.datatype == pcl::PCLPointField::FLOAT64) {
      view.float64 = true;
    }
  }
  for (std::size_t i = 0; i < mesh.polygons.size(); ++i) {
    const auto& polygon = mesh.polygons[i].vertices;
    if (polygon.size() < 3 || polygon.size() > 255) {
      return fail(error, path, "polygon " + std::to_string(i) + " has " + std::to_string(polygon.size()) + " vertices");
    }
    for (const auto index : polygon) {
      if (static_cast<std::size_t>(index) >= view.vertices.size()) {
        return fail(error, path,
                    "polygon " + std::to_string(i) + " references vertex " + std::to_string(index) + " of " +
                        std::to_string(view.vertices.size()));
      }
    }
  }
  view.polygons = &mesh.polygons;
  view.attributes = meshAttributes(mesh);
  return true;
}

void appendPlyAttributeProperties(std::string& out, const Attributes& attributes) {
  if (!attributes.normals.empty()) out += "\nproperty float nx\nproperty float ny\nproperty float nz";
  if (!attributes.colors.empty()) out += "\nproperty uchar red\nproperty uchar green\nproperty uchar blue";
  if (!attributes.intensities.empty()) out += "\nproperty float intensity";
}

void appendPlyAttributes(std::string& out, const Attributes& attributes, std::size_t i, bool binary) {
  auto put = [&](auto value) {
    if (binary) {
      appendBinary(out, value);
    } else if constexpr (std::is_same_v<decltype(value), std::uint8_t>) {
      out += ' ';
      appendInt(out, value);
    } else {
      out += ' ';
      appendNumber(out, value);
    }
  };
  if (!attributes.normals.empty())
    for (int k = 0; k < 3; ++k) put(static_cast<float>(attributes.normals[i][k]));
  if (!attributes.colors.empty())
    for (const std::uint8_t channel : attributes.colors[i]) put(channel);
  if (!attributes.intensities.empty()) put(attributes.intensities[i]);
}

std::string plyText(const MeshView& view, bool binary) {
  std::string out;
  const bool little = hostIsLittleEndian();
  out += "ply\nformat ";
  out += binary ? (little ? "binary_little_endian" : "binary_big_endian") : "ascii";
  out += " 1.0\ncomment written by olsa\nelement vertex ";
  appendInt(out, view.vertices.size());
  const char* type = view.float64 ? "double" : "float";
  for (const char* axis : {"x", "y", "z"}) {
    out += "\nproperty ";
    out += type;
    out += ' ';
    out += axis;
  }
  appendPlyAttributeProperties(out, view.attributes);
  out += "\nelement face ";
  appendInt(out, view.polygons->size());
  out += "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < view.vertices.size(); ++i) {
    const Eigen::Vector3d& p = view.vertices[i];
    for (int k = 0; k < 3; ++k) {
      if (binary) {
        if (view.float64) {
          appendBinary(out, p[k]);
        } else {
          appendBinary(out, static_cast<float>(p[k]));
        }
      } else {
        if (k) out += ' ';
        if (view.float64) {
          appendNumber(out, p[k]);
        } else {
          appendNumber(out, static_cast<float>(p[k]));
        }
      }
    }
    appendPlyAttributes(out, view.attributes, i, binary);
    if (!binary) out += '\n';
  }
  for (const auto& polygon : *view.polygons) {
    if (binary) {
      appendBinary(out, static_cast<std::uint8_t>(polygon.vertices.size()));
      for (const auto index : polygon.vertices) appendBinary(out, static_cast<std::int32_t>(index));
    } else {
      appendAsciiPolygon(out, polygon);
    }
  }
  return out;
}

void appendCoordinate(std::string& out, const MeshView& view, double value) {
  if (view.float64) {
    appendNumber(out, value);
  } else {
    appendNumber(out, static_cast<float>(value));
  }
}

void appendCoordinates(std::string& out, const MeshView& view, const Eigen::Vector3d& p) {
  for (int k = 0; k < 3; ++k) {
    if (k) out += ' ';
    appendCoordinate(out, view, p[k]);
  }
}

std::string objText(const MeshView& view) {
  std::string out = "# written by olsa\n";
  for (const auto& p : view.vertices) {
    out += "v ";
    appendCoordinates(out, view, p);
    out += '\n';
  }
  // Vertex normals, one per vertex: face corner i//i refers to vertex i and normal i.
  const bool normals = !view.attributes.normals.empty();
  for (const auto& n : view.attributes.normals) {
    out += "vn";
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendNumber(out, static_cast<float>(n[k]));
    }
    out += '\n';
  }
  for (const auto& polygon : *view.polygons) {
    out += 'f';
    for (const auto index : polygon.vertices) {
      out += ' ';
      appendInt(out, static_cast<std::uint64_t>(index) + 1);
      if (normals) {
        out += "//";
        appendInt(out, static_cast<std::uint64_t>(index) + 1);
      }
    }
    out += '\n';
  }
  return out;
}

void appendVtkAttributes(std::string& out, const Attributes& attributes, std::size_t n) {
  if (attributes.empty()) return;
  out += "POINT_DATA ";
  appendInt(out, n);
  out += '\n';
  if (!attributes.normals.empty()) {
    out += "NORMALS normals float\n";
    for (const auto& v : attributes.normals) {
      for (int k = 0; k < 3; ++k) {
        if (k) out += ' ';
        appendNumber(out, static_cast<float>(v[k]));
      }
      out += '\n';
    }
  }
  if (!attributes.colors.empty()) {
    // VTK's colour scalars are floats in [0, 1].
    out += "COLOR_SCALARS rgb 3\n";
    for (const auto& c : attributes.colors) {
      for (int k = 0; k < 3; ++k) {
        if (k) out += ' ';
        appendNumber(out, static_cast<float>(c[k]) / 255.0f);
      }
      out += '\n';
    }
  }
  if (!attributes.intensities.empty()) {
    out += "SCALARS intensity float 1\nLOOKUP_TABLE default\n";
    for (const float v : attributes.intensities) {
      appendNumber(out, v);
      out += '\n';
    }
  }
}

std::string vtkText(const MeshView& view) {
  std::string out = "# vtk DataFile Version 3.0\nwritten by olsa\nASCII\nDATASET POLYDATA\nPOINTS ";
  appendInt(out, view.vertices.size());
  out += view.float64 ? " double\n" : " float\n";
  for (const auto& p : view.vertices) {
    appendCoordinates(out, view, p);
    out += '\n';
  }
  std::size_t total = 0;
  for (const auto& polygon : *view.polygons) total += polygon.vertices.size() + 1;
  out += "POLYGONS ";
  appendInt(out, view.polygons->size());
  out += ' ';
  appendInt(out, total);
  out += '\n';
  for (const auto& polygon : *view.polygons) {
    appendAsciiPolygon(out, polygon);
  }
  appendVtkAttributes(out, view.attributes, view.vertices.size());
  return out;
}

/// Fan triangles of every polygon (olsa writes triangles; a polygon is split at its first vertex).
template <class Triangle>
void forEachTriangle(const MeshView& view, Triangle&& triangle) {
  for (const auto& polygon : *view.polygons)
    for (std::size_t k = 1; k + 1 < polygon.vertices.size(); ++k)
      triangle(view.vertices[polygon.vertices[0]], view.vertices[polygon.vertices[k]], view.vertices[polygon.vertices[k + 1]]);
}

/// The unit normal of a triangle as the STL facet gives it (zero for a degenerate one).
Eigen::Vector3d facetNormal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

void appendLittleEndian32(std::string& out, std::uint32_t value) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((value >> (8 * k)) & 0xffu));
}

/// Binary STL: an 80-byte header (not starting with "solid"), the triangle count, and per triangle
/// its normal and corners as little-endian float32 and a zero attribute word.
std::string binaryStlText(const MeshView& view) {
  std::string out = "binary STL written by olsa";
  out.resize(80, ' ');
  std::size_t count = 0;
  forEachTriangle(view, [&](const auto&, const auto&, const auto&) { ++count; });
  appendLittleEndian32(out, static_cast<std::uint32_t>(count));
  auto appendVector = [&out](const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) {
      const auto value = static_cast<float>(v[k]);
      std::uint32_t bits;
      std::memcpy(&bits, &value, 4);
      appendLittleEndian32(out, bits);
    }
  };
  forEachTriangle(view, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    appendVector(facetNormal(a, b, c));
    appendVector(a);
    appendVector(b);
    appendVector(c);
    out.append(2, '\0');
  });
  return out;
}

/// ASCII STL, the corners with the mesh's coordinate type's round-trip digits.
std::string asciiStlText(const MeshView& view) {
  std::string out = "solid olsa\n";
  forEachTriangle(view, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d n = facetNormal(a, b, c);
    out += "facet normal";
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      appendNumber(out, static_cast<float>(n[k]));
    }
    out += "\n outer loop\n";
    for (const Eigen::Vector3d* p : {&a, &b, &c}) {
      out += "  vertex ";
      appendCoordinates(out, view, *p);
      out += '\n';
    }
    out += " endloop\nendfacet\n";
  });
  out += "endsolid olsa\n";
  return out;
}

std::string offText(const MeshView& view) {
  std::string out = "OFF\n";
  appendInt(out, view.vertices.size());
  out += ' ';
  appendInt(out, view.polygons->size());
  out += " 0\n";
  for (const auto& p : view.vertices) {
    appendCoordinates(out, view, p);
    out += '\n';
  }
  for (const auto& polygon : *view.polygons) appendAsciiPolygon(out, polygon);
  return out;
}

void addField(pcl::PCLPointCloud2& cloud, const std::string& name, std::uint8_t datatype, std::uint32_t size) {
  pcl::PCLPointField field;
  field.name = name;
  field.offset = cloud.point_step;
  field.datatype = datatype;
  field.count = 1;
  cloud.fields.push_back(field);
  cloud.point_step += size;
}

// The attributes that have one value per vertex.
Attributes perVertex(const Attributes* attributes, std::size_t n) {
  Attributes kept;
  if (!attributes) return kept;
  if (attributes->normals.size() == n) kept.normals = attributes->normals;
  if (attributes->colors.size() == n) kept.colors = attributes->colors;
  if (attributes->intensities.size() == n) kept.intensities = attributes->intensities;
  return kept;
}

// Writes vertex i's attributes into its record, after its x, y, z.
void writeAttributes(std::uint8_t* record, const Attributes& a, std::size_t i) {
  if (!a.normals.empty())
    for (int k = 0; k < 3; ++k) {
      const auto value = static_cast<float>(a.normals[i][k]);
      std::memcpy(record, &value, 4);
      record += 4;
    }
  if (!a.colors.empty()) {
    const std::uint32_t packed = packRgb(a.colors[i]);
    std::memcpy(record, &packed, 4);
    record += 4;
  }
  if (!a.intensities.empty()) std::memcpy(record, &a.intensities[i], 4);
}

pcl::PCLPointCloud2 makeCloud(const std::vector<Eigen::Vector3d>& vertices, bool float64, const Attributes& attributes) {
  pcl::PCLPointCloud2 cloud;
  const std::uint32_t size = float64 ? 8u : 4u;
  const std::uint8_t type = float64 ? pcl::PCLPointField::FLOAT64 : pcl::PCLPointField::FLOAT32;
  for (const char* axis : {"x", "y", "z"}) addField(cloud, axis, type, size);
  const std::uint32_t position_bytes = cloud.point_step;
  if (!attributes.normals.empty())
    for (const char* name : {"normal_x", "normal_y", "normal_z"}) addField(cloud, name, pcl::PCLPointField::FLOAT32, 4);
  if (!attributes.colors.empty()) addField(cloud, "rgb", pcl::PCLPointField::FLOAT32, 4);
  if (!attributes.intensities.empty()) addField(cloud, "intensity", pcl::PCLPointField::FLOAT32, 4);
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(vertices.size());
  cloud.is_bigendian = !hostIsLittleEndian();
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  cloud.data.resize(static_cast<std::size_t>(cloud.row_step));
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    std::uint8_t* out = cloud.data.data() + i * cloud.point_step;
    writeAttributes(out + position_bytes, attributes, i);
    const Eigen::Vector3d& p = vertices[i];
    for (int k = 0; k < 3; ++k) {
      if (float64) {
        const double value = p[k];
        std::memcpy(out, &value, 8);
      } else {
        const auto value = static_cast<float>(p[k]);
        std::memcpy(out, &value, 4);
      }
      out += size;
    }
  }
  return cloud;
}

}  // namespace

bool writeFileAtomically(const std::string& path, const std::string& data, std::string* error) {
  if (path.empty()) return fail(error, "(empty path)", "no output file name");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return fail(error, path, "is a directory");
  const std::string directory = directoryOf(path);
  std::string temporary;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temporary = path + ".tmp-" + randomSuffix();
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) {
      return fail(error, path, "cannot create a file in '" + directory + "': " + std::strerror(errno));
    }
  }
  if (fd < 0) return fail(error, path, "cannot create a temporary file in '" + directory + "'");
  auto abandon = [&](const std::string& what) {
    const int saved = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(temporary.c_str());
    return fail(error, path, what + ": " + std::strerror(saved));
  };
  std::size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return abandon("write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) return abandon("fsync failed");
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) return abandon("close failed");
  if (std::rename(temporary.c_str(), path.c_str()) != 0) return abandon("cannot rename the temporary file");
  return true;
}

namespace {

// A float32 / float64 field named `name` (or a 4-byte one, for `four_bytes`) inside the point.
const pcl::PCLPointField* attributeField(const pcl::PCLPointCloud2& cloud, const std::string& name, bool four_bytes) {
  for (const auto& f : cloud.fields) {
    if (f.name != name) continue;
    const bool is_float = f.datatype == pcl::PCLPointField::FLOAT32 || f.datatype == pcl::PCLPointField::FLOAT64;
    const bool is_four = f.datatype == pcl::PCLPointField::FLOAT32 || f.datatype == pcl::PCLPointField::UINT32 ||
                         f.datatype == pcl::PCLPointField::INT32;
    const std::uint32_t size = f.datatype == pcl::PCLPointField::FLOAT64 ? 8u : 4u;
    if ((four_bytes ? is_four : is_float) && f.offset + size <= cloud.point_step) return &f;
  }
  return nullptr;
}

double floatAt(const std::uint8_t* point, const pcl::PCLPointField& f) {
  if (f.datatype == pcl::PCLPointField::FLOAT64) {
    double v;
    std::memcpy(&v, point + f.offset, 8);
    return v;
  }
  float v;
  std::memcpy(&v, point + f.offset, 4);
  return static_cast<double>(v);
}

}  // namespace

Attributes meshAttributes(const pcl::PolygonMesh& mesh) {
  Attributes a;
  const pcl::PCLPointCloud2& cloud = mesh.cloud;
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (cloud.data.size() < count * cloud.point_step) return a;
  const pcl::PCLPointField* normal[3] = {attributeField(cloud, "normal_x", false), attributeField(cloud, "normal_y", false),
                                         attributeField(cloud, "normal_z", false)};
  const pcl::PCLPointField* rgb = attributeField(cloud, "rgb", true);
  if (!rgb) rgb = attributeField(cloud, "rgba", true);
  const pcl::PCLPointField* intensity = attributeField(cloud, "intensity", false);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
    if (normal[0] && normal[1] && normal[2]) a.normals.emplace_back(floatAt(point, *normal[0]), floatAt(point, *normal[1]), floatAt(point, *normal[2]));
    if (rgb) {
      std::uint32_t packed = 0;
      std::memcpy(&packed, point + rgb->offset, 4);
      a.colors.push_back(unpackRgb(packed));
    }
    if (intensity) a.intensities.push_back(static_cast<float>(floatAt(point, *intensity)));
  }
  return a;
}

bool meshVertices(const pcl::PolygonMesh& mesh, std::vector<Eigen::Vector3d>& out, std::string* error) {
  out.clear();
  const pcl::PCLPointCloud2& cloud = mesh.cloud;
  const pcl::PCLPointField* fields[3] = {nullptr, nullptr, nullptr};
  for (const auto& f : cloud.fields) {
    for (int k = 0; k < 3; ++k) {
      if (f.name == std::string(1, static_cast<char>('x' + k))) fields[k] = &f;
    }
  }
  for (int k = 0; k < 3; ++k) {
    const pcl::PCLPointField* f = fields[k];
    if (!f || (f->datatype != pcl::PCLPointField::FLOAT32 && f->datatype != pcl::PCLPointField::FLOAT64)) {
      if (error) *error = "mesh cloud has no float32/float64 x, y and z fields";
      return false;
    }
    const std::uint32_t size = f->datatype == pcl::PCLPointField::FLOAT64 ? 8u : 4u;
    if (f->offset + size > cloud.point_step) {
      if (error) *error = "mesh cloud field layout is inconsistent";
      return false;
    }
  }
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (cloud.height > 1 && cloud.row_step != cloud.point_step * cloud.width) {
    if (error) *error = "mesh cloud rows are padded (unsupported)";
    return false;
  }
  if (cloud.data.size() < count * cloud.point_step) {
    if (error) *error = "mesh cloud data is shorter than width * height * point_step";
    return false;
  }
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) {
      if (fields[k]->datatype == pcl::PCLPointField::FLOAT64) {
        std::memcpy(&p[k], point + fields[k]->offset, 8);
      } else {
        float value;
        std::memcpy(&value, point + fields[k]->offset, 4);
        p[k] = static_cast<double>(value);
      }
    }
    out.push_back(p);
  }
  return true;
}

pcl::PolygonMesh makeMesh(const std::vector<Eigen::Vector3d>& vertices,
                          const std::vector<std::array<std::int32_t, 3>>& triangles, bool float64,
                          const Attributes* attributes) {
  pcl::PolygonMesh mesh;
  mesh.cloud = makeCloud(vertices, float64, perVertex(attributes, vertices.size()));
  mesh.polygons.reserve(triangles.size());
  for (const auto& t : triangles) {
    pcl::Vertices polygon;
    for (const auto index : t) polygon.vertices.push_back(static_cast<pcl::index_t>(index));
    mesh.polygons.push_back(std::move(polygon));
  }
  return mesh;
}

bool saveMesh(const std::string& path, const pcl::PolygonMesh& mesh, bool binary, std::string* error) {
  MeshView view;
  if (!viewOf(path, mesh, view, error)) return false;
  const std::string ext = extensionOf(path);
  std::string text;
  if (ext == ".ply") {
    text = plyText(view, binary);
  } else if (ext == ".obj") {
    text = objText(view);
  } else if (ext == ".vtk") {
    text = vtkText(view);
  } else if (ext == ".stl") {
    text = binary && !view.float64 ? binaryStlText(view) : asciiStlText(view);
  } else if (ext == ".off") {
    text = offText(view);
  } else {
    return fail(error, path, "unsupported mesh extension '" + ext + "' (expected " + kMeshExtensions + ")");
  }
  return writeFileAtomically(path, text, error);
}

bool loadMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string* error) {
  mesh = pcl::PolygonMesh();
  const std::string ext = extensionOf(path);
  detail::MeshData data;
  Attributes attributes;
  if (ext == ".ply") {
    detail::PlyData ply;
    if (!detail::readPly(path, true, ply, error)) return false;
    data.vertices = std::move(ply.vertices);
    data.float64 = ply.float64;
    data.faces = std::move(ply.faces);
    attributes.normals = std::move(ply.normals);
    attributes.colors = std::move(ply.colors);
    attributes.intensities = std::move(ply.intensities);
  } else if (isMeshExtension(ext)) {
    std::string text;
    if (!detail::readWholeFile(path, text, error)) return false;
    const bool read = ext == ".obj"   ? detail::readObjMesh(path, text, data, error)
                      : ext == ".off" ? detail::readOffMesh(path, text, data, error)
                      : ext == ".vtk" ? detail::readVtkMesh(path, text, data, error)
                                      : detail::readStlMesh(path, text, data, error);
    if (!read) return false;
  } else {
    return fail(error, path, "unsupported mesh extension '" + ext + "' (expected " + kMeshExtensions + ")");
  }
  mesh.cloud = makeCloud(data.vertices, data.float64, perVertex(&attributes, data.vertices.size()));
  mesh.polygons.reserve(data.faces.size());
  for (const auto& face : data.faces) {
    pcl::Vertices polygon;
    for (const auto index : face) polygon.vertices.push_back(static_cast<pcl::index_t>(index));
    mesh.polygons.push_back(std::move(polygon));
  }
  return true;
}

bool isMeshExtension(const std::string& ext) {
  return ext == ".ply" || ext == ".obj" || ext == ".vtk" || ext == ".stl" || ext == ".off";
}

bool checkMeshExtension(const std::string& path, std::string* error) {
  const std::string ext = extensionOf(path);
  if (isMeshExtension(ext)) return true;
  return fail(error, path, "unsupported mesh extension '" + ext + "' (expected " + kMeshExtensions + ")");
}

std::string meshFormatName(const std::string& path, bool binary, bool float64) {
  const std::string ext = extensionOf(path);
  if (ext == ".ply") return binary ? "binary PLY" : "ASCII PLY";
  if (ext == ".stl") return binary && !float64 ? "binary STL" : "ASCII STL";
  return ext.empty() ? ext : ext.substr(1);
}

}  // namespace olsa::io
