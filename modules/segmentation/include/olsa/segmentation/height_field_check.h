#pragma once
// Is a projected sub-domain a height field? Fold-over detection before optimizing, so a cloud that
// folds over its plane is refused with a clear message instead of producing a wrong mesh.
//
// Sites are binned on a grid whose cell is about twice the mean point spacing (the spacing is
// estimated from the bounding box area and the point count). A cell folds when the heights of its
// points spread over more than `spread_cells` cells: two sheets of the surface project onto it.
// Single-pass range scans and airborne LiDAR have a few percent of such cells (occlusion edges,
// walls); closed objects have most of their cells folded.

#include <olsa/geometry/projection.h>

#include <cstddef>

namespace olsa::segmentation {

struct HeightFieldCheck {
  double spacing = 0.0;             ///< estimated mean point spacing
  std::size_t occupied_cells = 0;
  std::size_t folded_cells = 0;
  std::size_t folded_points = 0;    ///< points in folded cells
  double min_s = 0, min_t = 0, max_s = 0, max_t = 0;  ///< bounding box of the folded points, in (s, t)
  double foldedShare() const {
    return occupied_cells ? static_cast<double>(folded_cells) / static_cast<double>(occupied_cells) : 0.0;
  }
  /// Whether the share of folded cells stays at or below `max_share`.
  bool isHeightField(double max_share) const { return foldedShare() <= max_share; }
};

/// Checks a sub-domain (sites and heights in its projection frame).
HeightFieldCheck checkHeightField(const geometry::SubDomain& domain, double spread_cells = 5.0);

/// The default share of folded cells above which a sub-domain is refused: every single-pass scan
/// and airborne tile of the shared data passes it, every closed object fails it by far
/// (docs/benchmarks.md, "Fold shares").
constexpr double kMaxFoldedShare = 0.2;

}  // namespace olsa::segmentation
