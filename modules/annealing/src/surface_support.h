#pragma once
// Where the data is, for a domain that follows it: per cell of a grid over the sub-domain's
// projection plane, the height ranges its points (and its neighbour cells' points) occupy, so that
// the optimizer can ask of any triangle how much of its surface lies near the data. A triangle
// over a gap, a hole or a concavity of the outline has no data under it; a triangle across an
// occlusion jump (a "skirt") has data under it only at the two heights of the jump, far from the
// middle of its face. Both are found by sampling the triangle's surface.

#include <olsa/geometry/projection.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace olsa::annealing {

using geometry::SubDomain;

class SurfaceSupport {
 public:
  /// Cells of `cell_spacings` times the points' spacing in the plane; an island's points left out
  /// cost their squared distance beyond `reach_spacings` (what any point left out costs already).
  explicit SurfaceSupport(const SubDomain& domain, double cell_spacings = 1.5, double reach_spacings = 3.0);

  /// How much of a triangle's surface lies near the data, from a lattice of samples over it (about
  /// two cells apart), each tested against the height ranges of its cell.
  struct Coverage {
    double share = 1.0;       ///< of the samples within reach of a height range of their cell
    double far_factor = 1.0;  ///< mean, over the samples out of reach, of (distance / reach)^2, each at
                              ///< most the cap (a sample over no data: the cap); 1 when none is out
    double island = 0.0;      ///< island mass under the triangle, when asked for and share < island_below
  };
  /// Corners in (s, t) and heights. The reach is `reach_spacings` point spacings plus `chord_share`
  /// times the triangle's size, sqrt(2 * area) (a coarse triangle is a chord of a curved surface).
  /// `far_cap` <= 1 leaves far_factor at 1 without measuring distances. `island`: also estimate the
  /// island mass (the sum, over the islands' points under it, of their squared distance to the other
  /// data) from the samples' cells.
  Coverage coverage(const geometry::Point2& a, double ha, const geometry::Point2& b, double hb, const geometry::Point2& c,
                    double hc, double reach_spacings = 2.0, double chord_share = 0.1, double far_cap = 1.0,
                    bool island = false, double island_below = 1.0) const;

  /// The spacing of the points in the plane: sqrt(occupied area / points).
  double spacing() const { return spacing_; }
  /// Projected area per point (spacing squared).
  double areaPerPoint() const { return spacing_ * spacing_; }
  /// Whether any point lies in a far island (data_islands.h).
  bool hasIslands() const { return !island_.empty(); }

 private:
  /// The index of the cell at grid coordinates (fa, fb), or -1 outside the grid.
  std::int64_t cellAt(double fa, double fb) const;
  /// The distance of height q (relative to h0_) from the nearest height range of cell
  /// `cell_index` (infinite for an empty cell or -1).
  double distance(std::int64_t cell_index, double q) const;

  double spacing_ = 0.0, cell_ = 0.0;
  double s0_ = 0.0, t0_ = 0.0;
  std::int64_t ns_ = 0, nt_ = 0;
  struct Range {
    float lo, hi;  ///< relative to h0_
  };
  /// A cell: its first height range inline (empty: lo > hi), the others in ranges_[more, end).
  struct Cell {
    Range first{1.0f, 0.0f};
    std::uint32_t more = 0, end = 0;
  };
  /// Sets c's ranges from the heights around it (ascending, at least one).
  void addRanges(Cell& c, const std::vector<float>& sorted_heights);

  /// Per cell, the far islands' mass (data_islands.h: their points times their squared distance to
  /// the other data beyond the reach, per unit of projected area); empty when there is none.
  std::vector<float> island_;

  std::vector<Cell> cells_;
  std::vector<Range> ranges_;
  double h0_ = 0.0;
};

}  // namespace olsa::annealing
