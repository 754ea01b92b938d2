#pragma once
// Surface normals of a cloud by principal component analysis of each point's k nearest
// neighbours (a uniform grid finds them; no PCL in the core). Automatic cutting uses them to keep
// steep walls out of a cap; surface patches (segmentation/patches.h) group points by the direction
// they face, which needs the normals oriented consistently: orientNormals propagates one sign over
// the neighbour graph (Hoppe et al. 1992, a minimum spanning tree over 1 - |n_i . n_j|).

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace olsa::segmentation {

/// The k nearest other points of every point (Euclidean, exact distances; ties by index), flat:
/// row i is [i * k, i * k + k); -1 fills a row when fewer than k other points exist. From 20,000
/// points on, the search runs on `threads` threads (0: the hardware's), each a contiguous range of
/// rows: the rows do not depend on the thread count.
std::vector<std::int32_t> nearestNeighbours(const std::vector<Eigen::Vector3d>& points, int k, unsigned threads = 0);

/// The neighbour rows made symmetric (i ~ j when either lists the other; an edge listed twice
/// appears twice), in compressed rows: the neighbours of i are adjacent[offsets[i] .. offsets[i + 1]).
struct NeighbourGraph {
  std::vector<std::size_t> offsets;
  std::vector<std::int32_t> adjacent;
};
NeighbourGraph symmetricGraph(const std::vector<std::int32_t>& neighbours, std::size_t points, int k);

/// Unit normals (sign arbitrary but deterministic: largest component positive). Points with
/// fewer than 3 neighbours, or degenerate neighbourhoods, get the zero vector.
std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points, int k = 12);
/// The same from neighbour rows of nearestNeighbours(points, k).
std::vector<Eigen::Vector3d> estimateNormals(const std::vector<Eigen::Vector3d>& points,
                                             const std::vector<std::int32_t>& neighbours, int k);

/// Flips normals so that neighbours agree: per connected part of the (symmetrised) neighbour
/// graph, starting at the point farthest from the cloud's centroid, whose normal is turned away
/// from the centroid (on a closed surface: outward), then along a maximum spanning tree of
/// |n_i . n_j|. Zero normals are left alone and do not pass the sign on. Deterministic.
void orientNormals(const std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& normals,
                   const std::vector<std::int32_t>& neighbours, int k);

}  // namespace olsa::segmentation
