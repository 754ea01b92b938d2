#pragma once
// Closing the gaps between shells triangle by triangle, guided by the surface (an advancing front
// over the boundary, in the spirit of ball pivoting, but over existing vertices only).
//
// Ear clipping closes one boundary loop at a time by its shortest diagonals; it knows nothing of
// the surface around the loop, so in 3D it can lay a fan across a body, and it cannot join two
// loops. Here every boundary edge u -> v (its triangle on the left) may grow the triangle
// (v, u, w) over it, w any vertex on the boundary within reach, when
//   - the triangle keeps the mesh consistently oriented and no edge gets a third triangle,
//   - its new edges are at most max_edge_factor times the edge it grows from (a gap between
//     shells is narrow; a hole of the data is wide and stays open),
//   - it continues the surface: its normal is within max_fold_degrees of the triangle it grows
//     from, and of the triangles across the boundary edges it closes;
//   - it overlaps no triangle at its corners (each corner lies in an open sector of the front)
//     and, if the caller can tell, it lies on the scanned surface;
// the best such triangle over the whole front comes first (a short, flat continuation that closes
// existing boundary edges), then the front moves on. No vertex is added or moved.

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace olsa::stitching {

using Triangle = std::array<std::int32_t, 3>;  ///< as in stitching.h

struct FrontFillOptions {
  double max_edge_factor = 2.5;    ///< a new edge at most this times the boundary edge it grows from
  double max_fold_degrees = 100.0; ///< largest angle between a fill triangle's normal and its neighbours'
  /// Whether a fill triangle lies on the scanned surface (the caller knows the data: a
  /// kd-tree); empty: every triangle does. Without it a front can bridge across a body and
  /// make a handle.
  std::function<bool(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)> on_surface;
};

/// Adds fill triangles to `triangles` (consistently oriented, every edge in at most two
/// triangles) until no boundary edge can grow one; returns how many were added (they are
/// appended). Deterministic.
std::size_t fillFront(const std::vector<Eigen::Vector3d>& vertices, std::vector<Triangle>& triangles,
                      const FrontFillOptions& options = {});

}  // namespace olsa::stitching
