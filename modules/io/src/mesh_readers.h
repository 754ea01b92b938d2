#pragma once
// Private: readers of the mesh formats other than PLY (ply_reader.h): Wavefront OBJ, OFF, legacy
// VTK polydata (ASCII, file versions 2-5) and STL (binary or ASCII). Each reads vertex positions
// and polygons only and checks every index against the vertex count.
//
// Text coordinates are kept as float32 when every one of them is the shortest text of a float32
// (a float32 mesh written with round-trip digits reads back bit for bit), else as float64. STL
// stores each triangle's corners: equal positions become one vertex, numbered in order of first
// appearance.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace olsa::io::detail {

struct MeshData {
  std::vector<Eigen::Vector3d> vertices;
  bool float64 = false;  ///< the coordinates need float64 (see above)
  std::vector<std::vector<std::int32_t>> faces;
};

/// `data` is the whole file `path` (named in messages). False with "<path>: <problem>".
bool readObjMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error);
bool readOffMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error);
bool readVtkMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error);
bool readStlMesh(const std::string& path, const std::string& data, MeshData& out, std::string* error);

/// Whether `value` needs float64: the shortest text of float(value) does not read back as value.
bool needsFloat64(double value);

}  // namespace olsa::io::detail
