#pragma once
// Surface patches (`-cuts patches`): sub-domains grown from the directions the surface faces,
// instead of the paper's half-spaces. A cap {n . x >= c} of a closed object is steep at its rim,
// and its convex hull spans the concavities of its projection: the shell then has "skirts" and
// "webbing" that lie off the surface in 3D and face the wrong way (docs/benchmarks.md, "Closed
// objects"). A patch holds only points whose normal is within about 55 degrees of its direction,
// so its projection has no steep part, and it is connected, so its data covers its footprint;
// trimming its hull to the data (shell_trimming.h) leaves a shell that ends where its data ends.
//
//   normals: given (the scan's own, oriented) or estimated by PCA and oriented by propagation
//            (normals.h);
//   label:   each point the direction of the 6 of the cloud's principal frame (+-e1, +-e2,
//            +-e3) closest to its normal; labels smoothed by a majority of the neighbours;
//   patches: connected parts of one label over the neighbour graph; parts smaller than
//            min_points go to the neighbouring patch they touch most whose union with them
//            still passes the height-field check;
//   check:   each patch, projected along its direction, must pass the height-field check
//            (AutoCutOptions::max_folded_share); a patch that fails is reported (its index and
//            share), the caller refuses it unless forced.
// Deterministic.

#include <olsa/segmentation/half_space_cuts.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace olsa::segmentation {

struct PatchOptions {
  int neighbours = 12;              ///< k of the neighbour graph and the PCA normals
  int smoothing_rounds = 3;         ///< majority-vote rounds over the labels
  /// Parts smaller than this are merged into a neighbour (if the union stays a height field);
  /// 0: max(30, min_share of the points).
  std::size_t min_points = 0;
  double min_share = 0.005;
  double max_folded_share = 0.02;   ///< checkHeightField's share, as for automatic caps
  double spread_cells = 5.0;        ///< checkHeightField's fold threshold
  unsigned threads = 0;             ///< of the neighbour search (nearestNeighbours); 0: the hardware's
};

struct PatchResult {
  /// One selection per patch: its points, has_plane, normal = its direction (outward when the
  /// normals are), cut = -1.
  std::vector<SubDomainSelection> patches;
  std::vector<double> folded_share;  ///< per patch, along its direction
  bool complete = false;             ///< every patch passes the height-field check
  std::string message;               ///< the first patch that does not
};

/// Patches of `points` (finite, re-centred). `normals`: one per point, oriented consistently
/// (outward on a closed object), or empty to estimate them.
PatchResult choosePatches(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals = {},
                          const PatchOptions& options = {});

}  // namespace olsa::segmentation
