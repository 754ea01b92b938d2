#pragma once
// What a reconstructed mesh's vertices carry besides their positions: the colours and intensities
// of the data around them and the mesh's own normals.

#include <olsa/io/attributes.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace olsa::surface {

/// Area-weighted vertex normals of an oriented triangle mesh (they point to the side its
/// triangles face); zero for a vertex without area around it.
std::vector<Eigen::Vector3d> vertexNormals(const std::vector<Eigen::Vector3d>& vertices,
                                           const std::vector<std::array<std::int32_t, 3>>& triangles);

/// The mesh's vertex attributes from the cloud's: a vertex's colour and intensity are the means
/// over the points nearer to it than to any other vertex (its Voronoi cell), or the nearest
/// point's where no point is nearest to it; its normal is vertexNormals' (zero normals stay zero).
/// Only the attributes the points have (one per point) are given; normals with `normals`.
io::Attributes transferAttributes(const std::vector<Eigen::Vector3d>& points, const io::Attributes& point_attributes,
                                  const std::vector<Eigen::Vector3d>& vertices,
                                  const std::vector<std::array<std::int32_t, 3>>& triangles, bool normals);

}  // namespace olsa::surface
