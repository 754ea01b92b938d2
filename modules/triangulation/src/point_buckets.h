#pragma once
// Point bucketing: every data point belongs to exactly one triangle and is stored contiguously
// with the other points of that triangle. After an operation only the points of the triangles it
// touched are re-assigned, so an annealing step costs O(points in its triangles), never O(N).
//
// Ownership of points on edges and at vertices follows Triangulation::ownsPoint (a symbolic
// perturbation toward an interior reference point), so the partition is exact and unambiguous.

#include <olsa/triangulation/triangulation.h>

#include <cstdint>
#include <string>
#include <vector>

namespace olsa::triangulation {

/// A data point: its site (s, t) in the plane and a value carried along (the annealer's height).
/// 24 bytes: an annealing step streams the points of a dozen triangles, so size is speed.
struct BucketPoint {
  double s = 0.0;
  double t = 0.0;
  double value = 0.0;
  Point2 site() const { return {s, t}; }
};

class PointBuckets {
 public:
  /// Assigns every point to its triangle. Throws std::invalid_argument if a point lies outside
  /// the closed domain (or is not finite).
  void assign(const Triangulation& tri, const std::vector<BucketPoint>& points);

  /// The points of triangle slot t (empty for dead or unknown slots).
  const std::vector<BucketPoint>& points(std::int32_t t) const {
    return static_cast<std::size_t>(t) < buckets_.size() ? buckets_[t] : empty_;
  }
  std::size_t pointCount() const { return point_count_; }

  /// Re-assigns the points of the triangles the triangulation touched since the last update (or
  /// its beginStep()), then starts its next touched list. Call it after the operations of a step
  /// and before reading points(); at the end of the step call commit() or rollback() together with
  /// Triangulation::commitStep() / rollbackStep().
  void update(Triangulation& tri);
  /// Keeps the buckets as they are now (and moves the staged points, see stage()).
  void commit();
  /// Restores the buckets as they were before the first update() of this step (and drops the
  /// staged assignment).
  void rollback();

  /// update() without moving a point, in two parts: stage() takes the touched triangles' points as
  /// the sources and the touched triangles alive now as the region; classify(j) decides the new
  /// owner of source j's points. The buckets stay as they were, so a step rejected on the way costs
  /// no copy and no undo. commit() moves the points (the same buckets, in the same order, as
  /// update() would give), rollback() drops them. A pending stage must be committed or rolled back
  /// before the next stage() or update().
  void stage(Triangulation& tri);
  bool staged() const { return staged_; }
  /// The region's triangles: index k in [0, stagedTriangles()) is triangle slot stagedSlot(k).
  std::int32_t stagedTriangles() const { return static_cast<std::int32_t>(region_.size()); }
  std::int32_t stagedSlot(std::int32_t k) const { return region_[k].slot; }
  /// Region index of slot t, or -1 when t is not in the staged region.
  std::int32_t stagedIndex(std::int32_t t) const {
    return static_cast<std::size_t>(t) < region_stamp_.size() && region_stamp_[t] == region_epoch_ ? region_index_[t] : -1;
  }
  std::size_t stagedSources() const { return staged_sources_.size(); }
  /// The points of source j (as points() of its slot).
  const std::vector<BucketPoint>& stagedPoints(std::size_t j) const { return buckets_[staged_sources_[j]]; }
  /// The region index of each point of source j, in order. Sources are classified in order
  /// 0, 1, ... (each once).
  const std::int32_t* classify(const Triangulation& tri, std::size_t j);

  /// Releases the spare capacity that re-bucketing leaves behind (a bucket keeps the capacity of
  /// the largest set of points it ever held; greedy insertion starts from a few huge triangles).
  /// Call between steps.
  void compact();
  /// Releases the spare capacity of the buckets holding less than half of it (re-bucketing grows a
  /// bucket's vector to the most points it ever held, and swaps vectors between slots): O(slots)
  /// plus the copies. Call between steps, e.g. once per temperature level.
  void trim();

  /// Cross-check against brute force: every point owned by exactly the triangle it is stored in,
  /// every alive triangle's bucket consistent, no point lost or duplicated. O(N T): for tests.
  bool matchesBruteForce(const Triangulation& tri, std::string* why = nullptr) const;

 private:
  /// Asks the memory system for every cache line of slot t's points (a hint, no effect on results).
  void prefetch(std::int32_t t) const;
  /// Copies the touched triangles alive now (candidates_) into the region.
  void buildRegion(const Triangulation& tri);
  /// The region index of the triangle owning site (exact), walking from region index `current`.
  std::int32_t regionOwner(const Triangulation& tri, const Point2& site, std::int32_t& current) const;
  /// Moves the staged points to their new buckets.
  void moveStaged();

  std::vector<std::vector<BucketPoint>> buckets_;
  std::size_t point_count_ = 0;
  const std::vector<BucketPoint> empty_{};

  // Undo: the original bucket of each slot re-bucketed in this step, swapped out (no copies).
  std::vector<std::vector<BucketPoint>> saved_buckets_;
  std::vector<std::int32_t> saved_slots_;
  std::size_t saved_count_ = 0;
  std::vector<std::uint32_t> saved_stamp_;
  std::uint32_t step_epoch_ = 1;

  // Scratch reused across updates: the buckets of slots that were sources twice in one step, and
  // where each source's points are in moveStaged().
  std::vector<std::vector<BucketPoint>> pool_;
  std::vector<const std::vector<BucketPoint>*> source_points_;
  std::vector<std::int32_t> candidates_;
  // The re-triangulated region, copied compactly for the distribution walk.
  struct RegionTriangle {
    geometry::LineSideFilter edge[3];  // edge i: corner i -> corner i + 1, over the region's box
    std::int32_t slot;
    std::int32_t neighbour[3];  // region index across edge i (corner[i] -> corner[i+1]), or -1
  };
  std::vector<RegionTriangle> region_;
  std::vector<std::int32_t> region_index_;  // slot -> region index, valid where region_stamp_ matches
  std::vector<std::uint32_t> region_stamp_;
  std::uint32_t region_epoch_ = 0;

  // stage(): the touched slots whose points move, and each classified point's new owner (region
  // index), in the order of the slots and of their buckets.
  bool staged_ = false;
  std::size_t staged_classified_ = 0;
  const Triangulation* staged_tri_ = nullptr;
  std::vector<std::int32_t> staged_sources_;
  std::vector<std::int32_t> staged_owner_;
  std::vector<std::size_t> region_counts_;  // moveStaged(): points per region triangle
};

}  // namespace olsa::triangulation
