#pragma once
// Saving and loading triangle meshes (pcl::PolygonMesh).
//
// saveMesh writes .ply (binary little-endian by default, or ASCII), .obj and .vtk (legacy ASCII)
// with our own writers, with the vertex attributes the cloud has (see makeMesh): PLY vertex
// properties nx ny nz, red green blue (uchar) and intensity; VTK POINT_DATA NORMALS,
// COLOR_SCALARS and SCALARS intensity; OBJ vertex normals (vn, referenced by the faces). Vertex coordinates are taken from the x, y, z fields of mesh.cloud, which
// may be float32 (PCL's convention) or float64; the file keeps that type (OBJ and VTK are text
// with round-trip precision). Writing is atomic: the data goes to `<path>.tmp-XXXXXX` in the same
// directory, which is renamed over `path` only once it is complete; on any failure the temporary
// file is removed and `path` is left as it was.

#include <pcl/PolygonMesh.h>

#include <olsa/io/attributes.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace olsa::io {

/// Writes `mesh` to `path`; the format follows the extension (.ply, .obj, .vtk). `binary` applies
/// to .ply only. Returns false with a one-line message on failure.
bool saveMesh(const std::string& path, const pcl::PolygonMesh& mesh, bool binary = true,
              std::string* error = nullptr);

/// Reads a .ply mesh (ASCII or binary): the vertex x, y, z (kept as float32 or float64 as stored)
/// and the faces (`vertex_indices` or `vertex_index` lists), with the vertex normals, colours and
/// intensities it has (see Attributes). Other properties are ignored.
bool loadMesh(const std::string& path, pcl::PolygonMesh& mesh, std::string* error = nullptr);

/// Builds a mesh whose cloud has x, y, z fields of type float32, or float64 if `float64`, and
/// PCL's fields for the vertex attributes given: normal_x/y/z (float32), rgb (float32 holding
/// 0x00RRGGBB, PCL's convention) and intensity (float32). Attribute vectors whose size is not the
/// vertex count are left out.
pcl::PolygonMesh makeMesh(const std::vector<Eigen::Vector3d>& vertices,
                          const std::vector<std::array<std::int32_t, 3>>& triangles, bool float64 = false,
                          const Attributes* attributes = nullptr);

/// The vertex attributes of mesh.cloud, from the fields makeMesh writes (rgb may also be rgba or
/// uint32; normals and intensity any numeric type).
Attributes meshAttributes(const pcl::PolygonMesh& mesh);

/// The x, y, z of every vertex of mesh.cloud (float32 or float64 fields). Returns false (and
/// leaves `out` empty) when the cloud has no such fields or is malformed.
bool meshVertices(const pcl::PolygonMesh& mesh, std::vector<Eigen::Vector3d>& out, std::string* error = nullptr);

/// Writes `data` to `path` atomically (see above). Used by saveMesh; exposed for tools and tests.
bool writeFileAtomically(const std::string& path, const std::string& data, std::string* error = nullptr);

}  // namespace olsa::io
