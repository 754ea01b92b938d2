#include "point_buckets.h"

#include "hilbert.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace olsa::triangulation {

void PointBuckets::assign(const Triangulation& tri, const std::vector<BucketPoint>& points) {
  buckets_.assign(tri.triangleSlots(), {});
  saved_count_ = 0;
  saved_stamp_.assign(tri.triangleSlots(), 0);
  point_count_ = points.size();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].s) || !std::isfinite(points[i].t))
      throw std::invalid_argument("olsa: point " + std::to_string(i) + " is not finite");
  // Locate in Hilbert order so each walk starts next to its point; buckets keep input order.
  const HilbertFrame frame(points);
  std::vector<std::uint64_t> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keyed[i] = frame.key(points[i].site(), static_cast<std::uint32_t>(i));
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::int32_t> owner(points.size(), kNone);
  std::int32_t hint = kNone;
  for (const std::uint64_t key : keyed) {
    const std::size_t i = key & 0xFFFFFFFFu;
    const std::int32_t t = tri.locateOwner(points[i].site(), hint);
    if (t == kNone)
      throw std::invalid_argument("olsa: point " + std::to_string(i) + " lies outside the triangulated domain");
    owner[i] = hint = t;
  }
  for (std::size_t i = 0; i < points.size(); ++i) buckets_[owner[i]].push_back(points[i]);
}

void PointBuckets::prefetch(std::int32_t t) const {
  if (static_cast<std::size_t>(t) >= buckets_.size()) return;
  const auto& bucket = buckets_[t];
  const char* bytes = reinterpret_cast<const char*>(bucket.data());
  const std::size_t size = bucket.size() * sizeof(BucketPoint);
  for (std::size_t offset = 0; offset < size; offset += 64) __builtin_prefetch(bytes + offset);
}

void PointBuckets::update(Triangulation& tri) {
  if (tri.touchedTriangles().empty()) return;
  stage(tri);
  moveStaged();
  if (!tri.inStep()) commit();
}

// The touched triangles alive now, copied into a compact array with local adjacency: the region
// over which regionOwner() walks.
void PointBuckets::buildRegion(const Triangulation& tri) {
  const auto slots = static_cast<std::size_t>(tri.triangleSlots());
  if (region_stamp_.size() < slots) {
    region_stamp_.resize(slots, 0);
    region_index_.resize(slots, -1);
  }
  if (++region_epoch_ == 0) {
    std::fill(region_stamp_.begin(), region_stamp_.end(), 0u);
    region_epoch_ = 1;
  }
  region_.clear();
  // The region's box holds every point to distribute (each lies in one of its triangles).
  Point2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
  for (const std::int32_t t : candidates_)
    for (std::int32_t i = 0; i < 3; ++i) {
      const Point2& c = tri.site(tri.origin(3 * t + i));
      lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
      hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
    }
  for (const std::int32_t t : candidates_) {
    region_stamp_[t] = region_epoch_;
    region_index_[t] = static_cast<std::int32_t>(region_.size());
    RegionTriangle r;
    r.slot = t;
    for (std::int32_t i = 0; i < 3; ++i)
      r.edge[i] = geometry::LineSideFilter(tri.site(tri.origin(3 * t + i)), tri.site(tri.origin(3 * t + (i + 1) % 3)), lo, hi);
    region_.push_back(r);
  }
  for (RegionTriangle& r : region_) {
    for (std::int32_t i = 0; i < 3; ++i) {
      const std::int32_t f = tri.twin(3 * r.slot + i);
      const std::int32_t n = f == kNone ? kNone : f / 3;
      r.neighbour[i] = (n != kNone && region_stamp_[n] == region_epoch_) ? region_index_[n] : -1;
    }
  }
}

// Points come in runs from the same old triangle, so a walk from the last owner ends after a step
// or two. The inline filter decides almost every edge test; exact ties go to the triangulation's
// perturbed rule.
std::int32_t PointBuckets::regionOwner(const Triangulation& tri, const Point2& site, std::int32_t& current) const {
  auto inside = [&](const RegionTriangle& r, std::int32_t& exit_edge) {
    // All three filters first (no data-dependent branch between them): the common case is a
    // point decisively inside.
    const int s0 = r.edge[0].side(site), s1 = r.edge[1].side(site), s2 = r.edge[2].side(site);
    if (s0 + s1 + s2 == 3) return true;  // all +1
    const int sides[3] = {s0, s1, s2};
    for (std::int32_t i = 0; i < 3; ++i) {
      const int side = sides[i] != 0 ? sides[i] : (tri.ownsPointAcross(3 * r.slot + i, site) ? 1 : -1);
      if (side < 0) {
        exit_edge = i;
        return false;
      }
    }
    return true;
  };
  const auto region_size = static_cast<std::int32_t>(region_.size());
  // Walk inside the region; the region need not be convex, so a walk that would leave it falls
  // back to scanning the region's few triangles.
  for (std::int32_t step = 0; step <= region_size; ++step) {
    std::int32_t exit_edge = -1;
    if (inside(region_[current], exit_edge)) return current;
    const std::int32_t n = region_[current].neighbour[exit_edge];
    if (n < 0) break;
    current = n;
  }
  for (std::int32_t k = 0; k < region_size; ++k) {
    std::int32_t exit_edge = -1;
    if (inside(region_[k], exit_edge)) return current = k;
  }
  throw std::logic_error("olsa: internal error: a bucketed point left its region");
}

void PointBuckets::stage(Triangulation& tri) {
  if (staged_) throw std::logic_error("olsa: internal error: a second stage in one step");
  staged_sources_.clear();
  staged_owner_.clear();
  staged_classified_ = 0;
  staged_tri_ = &tri;
  candidates_.clear();
  const auto& touched = tri.touchedTriangles();
  const auto slots = static_cast<std::size_t>(tri.triangleSlots());
  if (buckets_.size() < slots) buckets_.resize(slots);
  if (saved_stamp_.size() < buckets_.size()) saved_stamp_.resize(buckets_.size(), 0);
  // The touched buckets lie anywhere in memory (a step goes to a random place): ask for all of
  // their cache lines at once, so the misses overlap instead of stalling one by one.
  for (const std::int32_t t : touched) prefetch(t);
  for (const std::int32_t t : touched) {
    staged_sources_.push_back(t);
    if (static_cast<std::size_t>(t) < slots && tri.triangleAlive(t)) candidates_.push_back(t);
  }
  buildRegion(tri);
  staged_ = true;
  tri.markTouched();
}

const std::int32_t* PointBuckets::classify(const Triangulation& tri, std::size_t j) {
  if (j != staged_classified_) throw std::logic_error("olsa: internal error: staged sources classified out of order");
  const std::size_t first = staged_owner_.size();
  const std::int32_t t = staged_sources_[j];
  const auto& points = buckets_[t];
  staged_owner_.resize(first + points.size());
  std::int32_t* owner = staged_owner_.data() + first;
  // Most points of a slot alive in the region stay in it (a slide reshapes its star's slots, a
  // flip reuses both of its slots): test that triangle first, in registers.
  const std::int32_t home = stagedIndex(t);
  std::int32_t current = home >= 0 ? home : first == 0 ? 0 : owner[-1];
  if (home >= 0) {
    const geometry::LineSideFilter e0 = region_[home].edge[0], e1 = region_[home].edge[1], e2 = region_[home].edge[2];
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point2 site = points[i].site();
      owner[i] = e0.side(site) + e1.side(site) + e2.side(site) == 3 ? home : regionOwner(tri, site, current);
    }
  } else {
    for (std::size_t i = 0; i < points.size(); ++i) owner[i] = regionOwner(tri, points[i].site(), current);
  }
  ++staged_classified_;
  return owner;
}

// The staged points moved: the first time a slot is a source in this step its bucket is swapped
// out intact (for rollback()), a later time (update() called again in the step) its points are
// pooled; then every point is appended to its owner's bucket, in order.
void PointBuckets::moveStaged() {
  while (staged_classified_ < staged_sources_.size()) classify(*staged_tri_, staged_classified_);
  staged_ = false;
  // Room for every source first, so the pointers into both stay valid.
  if (saved_buckets_.size() < saved_count_ + staged_sources_.size()) {
    saved_buckets_.resize(saved_count_ + staged_sources_.size());
    saved_slots_.resize(saved_buckets_.size());
  }
  pool_.clear();
  pool_.reserve(staged_sources_.size());
  source_points_.clear();
  for (const std::int32_t t : staged_sources_) {
    std::vector<BucketPoint>* from;
    if (saved_stamp_[t] != step_epoch_) {
      saved_stamp_[t] = step_epoch_;
      saved_slots_[saved_count_] = t;
      from = &saved_buckets_[saved_count_++];
    } else {
      from = &pool_.emplace_back();
    }
    std::swap(*from, buckets_[t]);
    buckets_[t].clear();
    source_points_.push_back(from);
  }
  // Every region triangle is a source, so it is empty now and will hold exactly the points staged
  // for it: one allocation at most, instead of growing push by push.
  region_counts_.assign(region_.size(), 0);
  for (const std::int32_t k : staged_owner_) ++region_counts_[static_cast<std::size_t>(k)];
  for (std::size_t k = 0; k < region_.size(); ++k) buckets_[region_[k].slot].reserve(region_counts_[k]);
  std::size_t i = 0;
  for (const std::vector<BucketPoint>* points : source_points_)
    for (const BucketPoint& p : *points) buckets_[region_[staged_owner_[i++]].slot].push_back(p);
}

void PointBuckets::commit() {
  if (staged_) moveStaged();
  // The swapped-out vectors are reused by later steps; one that held a huge bucket (greedy
  // insertion's first triangles) would otherwise keep its capacity for ever.
  const std::size_t keep = 256 + 4 * point_count_ / std::max<std::size_t>(1, buckets_.size());
  for (std::size_t k = 0; k < saved_count_; ++k)
    if (saved_buckets_[k].capacity() > keep) std::vector<BucketPoint>().swap(saved_buckets_[k]);
  saved_count_ = 0;
  pool_.clear();
  if (++step_epoch_ == 0) {
    std::fill(saved_stamp_.begin(), saved_stamp_.end(), 0u);
    step_epoch_ = 1;
  }
}

void PointBuckets::rollback() {
  staged_ = false;
  for (std::size_t k = saved_count_; k-- > 0;) std::swap(buckets_[saved_slots_[k]], saved_buckets_[k]);
  commit();
}

void PointBuckets::compact() {
  for (auto& bucket : buckets_) bucket.shrink_to_fit();
  saved_buckets_.clear();
  saved_buckets_.shrink_to_fit();
  saved_slots_.clear();
  saved_slots_.shrink_to_fit();
  saved_count_ = 0;
  pool_.clear();
  pool_.shrink_to_fit();
  source_points_.clear();
  source_points_.shrink_to_fit();
}

void PointBuckets::trim() {
  for (auto& bucket : buckets_)
    if (bucket.capacity() > 2 * bucket.size() + 16) bucket.shrink_to_fit();
}

bool PointBuckets::matchesBruteForce(const Triangulation& tri, std::string* why) const {
  std::ostringstream msg;
  std::size_t total = 0;
  for (std::size_t t = 0; t < buckets_.size(); ++t) {
    const auto slot = static_cast<std::int32_t>(t);
    const bool alive = slot < tri.triangleSlots() && tri.triangleAlive(slot);
    if (!alive && !buckets_[t].empty()) {
      msg << "dead slot " << t << " holds " << buckets_[t].size() << " points";
      if (why) *why = msg.str();
      return false;
    }
    for (const BucketPoint& p : buckets_[t]) {
      const std::size_t position = total;
      ++total;
      std::int32_t owners = 0, owner = kNone;
      for (std::int32_t s = 0; s < tri.triangleSlots(); ++s)
        if (tri.triangleAlive(s) && tri.ownsPoint(s, p.site())) {
          ++owners;
          owner = s;
        }
      if (owners != 1 || owner != slot) {
        msg << "point (" << p.s << ", " << p.t << ") at position " << position << " is stored in triangle " << t << " but owned by " << owners
            << " triangles (last " << owner << ")";
        if (why) *why = msg.str();
        return false;
      }
    }
  }
  if (total != point_count_) {
    msg << total << " points stored, " << point_count_ << " assigned";
    if (why) *why = msg.str();
    return false;
  }
  return true;
}

}  // namespace olsa::triangulation
