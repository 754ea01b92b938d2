#pragma once
// Unoriented surface normals of a cloud by principal component analysis of each point's k
// nearest neighbours (a uniform grid finds them; no PCL in the core). Automatic cutting uses
// them to keep steep walls out of a cap: a height field over a plane is only a good domain where
// the surface faces the plane.

#include <Eigen/Core>

#include <vector>

namespace olsa::topology {

/// Unit normals (sign arbitrary but deterministic: largest component positive). Points with
/// fewer than 3 neighbours, or degenerate neighbourhoods, get the zero vector.
std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points, int k = 12);

}  // namespace olsa::topology
