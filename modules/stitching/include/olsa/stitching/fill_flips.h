#pragma once
// Unfolding the fill: edge flips between fill triangles that bring them closer to the data.
//
// A gap closed by ear clipping or the front fill follows its boundary loop, not the surface: where
// the loop is not flat its lid can fold over itself, away from the points, and the folded part
// faces into the model. Flipping the diagonal of two fill triangles changes neither a vertex nor
// the boundary of the pair, so the model stays closed, manifold and consistently oriented, and
// keeps its vertex count. A flip is made when it lowers the pair's squared distance to the data,
// estimated per triangle as its area times the mean squared distance of its centroid and edge
// midpoints to the nearest point.

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace olsa::stitching {

/// The squared distance from a point to the data (the nearest point of the cloud).
using SquaredDistanceToData = std::function<double(const Eigen::Vector3d&)>;

/// Flips the shared edge of two fill triangles (indices >= first_fill) while a flip lowers their
/// squared distance to the data by more than a thousandth, in passes over the fill's edges in a
/// fixed order (at most `max_passes`); the triangles before first_fill are never changed. A flip
/// is not made where its new edge exists already or a new triangle would have no area. Returns
/// the flips made.
std::size_t unfoldFill(const std::vector<Eigen::Vector3d>& vertices, std::vector<std::array<std::int32_t, 3>>& triangles,
                       std::size_t first_fill, const SquaredDistanceToData& squared_distance, int max_passes = 16);

}  // namespace olsa::stitching
