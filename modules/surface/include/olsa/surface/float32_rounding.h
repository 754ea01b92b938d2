#pragma once
// Whether a mesh stays valid when written with float32 coordinates (PCL's convention, half the
// size of float64): every coordinate rounded to the nearest float, as a float PLY, OBJ or VTK
// stores it. The writers choose float64 when it would not (needsFloat64).
//
// A triangle breaks when rounded if, with the rounded coordinates,
//   - it becomes exactly collinear in 3D (olsa_evaluate's degenerate triangle): flattened;
//   - its 3D normal reverses: folded;
//   - it has a projection frame (its vertices lie in a VertexFrame's range) and its orientation
//     in that frame reverses (olsa_evaluate's folded triangle) or becomes zero (vertical).
// A model's triangles have frames when the model is one height field: a single field (the frame
// olsa_evaluate projects on, with the same plane) or an open sheet cut into shells facing one
// plane (orientationFrames). A closed object's shell frames are the optimizer's own: a triangle
// vertical in its shell may turn over there without changing in 3D, so only its 3D normal counts.
// Orientations are exact (geometry::orient2d) on the frame coordinates of the double and of the
// rounded vertices; a triangle already degenerate in double precision is not counted.

#include <olsa/geometry/projection.h>
#include <olsa/surface/scan_pipeline.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace olsa::surface {

/// The vertices [first, first + count) of a mesh and the projection frame (world coordinates) of
/// the triangles among them.
struct VertexFrame {
  std::size_t first = 0;
  std::size_t count = 0;
  geometry::ProjectionFrame frame;
};

/// What float32 rounding does to a mesh.
struct Float32Rounding {
  /// The largest coordinate magnitude exceeds 100 times the extent (e.g. UTM coordinates): float32
  /// would visibly quantize the vertices.
  bool large_offset = false;
  std::size_t folded = 0;     ///< triangles whose 3D normal or orientation in their frame reverses
  std::size_t flattened = 0;  ///< triangles that become exactly collinear, or vertical in their frame
  bool needsFloat64() const { return large_offset || folded > 0 || flattened > 0; }
};

/// Rounds every vertex to float32 and compares each triangle with its double-precision original.
/// Throws std::invalid_argument on a vertex index out of range or frames that overlap or exceed
/// the vertices.
Float32Rounding checkFloat32Rounding(const std::vector<Eigen::Vector3d>& vertices,
                                     const std::vector<std::array<std::int32_t, 3>>& triangles,
                                     const std::vector<VertexFrame>& frames);

/// The frames a model's triangles keep their orientation in: one per shell, over its vertices
/// (shells are stored one after another), if the model is a single field or an open sheet
/// (Reconstruction::open_sheet); none for a closed object.
std::vector<VertexFrame> orientationFrames(const Reconstruction& r, const Model& model);

/// True when the mesh must be written with float64 coordinates (checkFloat32Rounding).
bool needsFloat64(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<std::int32_t, 3>>& triangles,
                  const std::vector<VertexFrame>& frames);
/// The same for a level of a reconstruction, in its orientationFrames.
bool needsFloat64(const Reconstruction& r, const Model& model);

}  // namespace olsa::surface
